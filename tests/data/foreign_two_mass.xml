<!-- A two-mass isolator written by hand, not by havmj: joints along x, masses from the geoms,
     the lower mass on a mount that moves with the base (2000 N/m, 10 N s/m) and also on a
     fixed spring/damper (1000 N/m, 2 N s/m): the joint carries both, 3000 N/m and 12 N s/m. -->
<mujoco model="two_mass">
  <option timestep="1e-4" gravity="0 0 0" integrator="RK4"/>
  <worldbody>
    <light pos="0 0 1"/>
    <body name="lower" pos="0 0 0.1">
      <joint name="q1" type="slide" axis="1 0 0" stiffness="3000" damping="12"/>
      <geom type="sphere" size="0.02" mass="1.5" contype="0" conaffinity="0"/>
    </body>
    <body name="upper" pos="0 0 0.3">
      <joint name="q2" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.02 0.02 0.02" mass="0.4" contype="0" conaffinity="0"/>
      <site name="tip" pos="0 0 0.02"/>
    </body>
  </worldbody>
  <tendon>
    <fixed name="spring12" stiffness="8000" damping="3">
      <joint joint="q2" coef="1"/>
      <joint joint="q1" coef="-1"/>
    </fixed>
  </tendon>
  <actuator>
    <general name="mount_spring" joint="q1" gainprm="2000"/>
    <general name="mount_damper" joint="q1" gainprm="10"/>
  </actuator>
  <sensor>
    <jointpos joint="q2"/>
  </sensor>
</mujoco>
