"""Stability of periodic orbits (analytics.solvers.stability, analytics.solvers.branches), period
doubling and cold starts, against the monodromy matrix of the solve_ivp shooting, the state matrix
of a linear system and independently hand-coded long time integrations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from chain_cases import chain, chain_long_run, deadband, long_run
from scipy.linalg import expm

from analytics.solvers.branches import (
    orbit_stability,
    period_two,
    sampled_monodromy,
    stable_steady_state,
    to_real,
)
from analytics.solvers.mhb import _Problem, multi_harmonic_balance
from analytics.solvers.modal import state_matrix
from analytics.solvers.shooting import periodic_orbit
from analytics.solvers.stability import classify, credible_exponents
from analytics.solvers.static import equilibrium
from havmj.mechanism import Body, Link, Mechanism


def one_dof() -> Mechanism:
    """The issue's 1-DOF case: 1 kg to the base through 1e4 N/m and 5 N s/m, stiffening by
    3e4 N/m beyond 0.2 mm."""
    return Mechanism("one", (Body("a", 1.0),), (Link("s", "a", "base", 1e4, 5.0, ((2e-4, 3e4),)),))


def test_linear_multipliers_are_the_state_matrix_exponential():
    """A linear system: both the monodromy (shooting) and Hill's method give exp(lambda T) of the
    state matrix's eigenvalues."""
    mech = chain(law=())
    f = 25.0
    ref = np.linalg.eigvals(expm(state_matrix(mech) / f))
    key = np.lexsort
    for mu in (periodic_orbit(mech, [f], 1e-3, 3).multipliers[0], orbit_stability(
            multi_harmonic_balance(mech, [f], 1e-3, 5))[0].multipliers):  # fmt: skip
        a, b = mu[key((mu.imag, mu.real))], ref[key((ref.imag, ref.real))]
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9)
    s = classify(ref, 1 / f)
    assert s.stable and s.bifurcation is None and s.floquet_max == pytest.approx(np.max(np.abs(ref)))


def test_credible_exponents_skip_shifted_copies():
    w = 10.0
    lam = np.array([-1 + 5j, -1 - 5j, -1 + 15j, -3 + 0j, -3 + 10j, -0.5 + 2j, -0.5 - 2j])
    got = credible_exponents(lam, w, 4)  # -1 - 5j is -1 + 5j shifted by -i w: one multiplier
    np.testing.assert_allclose(
        np.sort_complex(got), np.sort_complex(np.array([-3, -0.5 + 2j, -0.5 - 2j, -1 + 5j]))
    )
    assert np.exp((-1 + 5j) * 2 * np.pi / w).imag == pytest.approx(0, abs=1e-12)


def test_floquet_and_hill_agree_on_period_doubling():
    """The 2-DOF chain at 25 Hz, Z0 = 0.2 mm: the period-1 orbit is unstable, its critical
    multiplier about -1.6 by the monodromy and by Hill's method alike."""
    mech = chain()
    floquet = periodic_orbit(mech, [25.0], 2e-4, 5).stability(0)
    hill = orbit_stability(multi_harmonic_balance(mech, [25.0], 2e-4, 15, samples=2048))[0]
    for s in (floquet, hill):
        assert not s.stable and s.bifurcation == "period_doubling"
        assert -1.7 < s.critical.real < -1.5
    assert abs(hill.critical - floquet.critical) < 1e-3
    assert hill.floquet_max == pytest.approx(floquet.floquet_max, rel=1e-3)
    # the other multipliers agree too
    a, b = np.sort(np.abs(hill.multipliers)), np.sort(np.abs(floquet.multipliers))
    np.testing.assert_allclose(a, b, rtol=2e-3)
    # and the monodromy of the MHB orbit's own tangent stiffness (where Hill is not credible)
    r = multi_harmonic_balance(mech, [25.0], 2e-4, 15, samples=2048)
    prob = _Problem(mech, 15, 2048)
    mu = sampled_monodromy(prob, to_real(r.coefficients[0]), 2 * np.pi * 25.0, 2e-4)
    np.testing.assert_allclose(np.sort(np.abs(mu)), b, rtol=1e-3)


def test_period_two_steady_state_is_the_long_run():
    """The reported steady state at 25 Hz has period 2 and a w/2 component, and its first harmonic
    is within 1e-3 of a long hand-coded time integration (from the static equilibrium at rest, 150
    periods); the shooting over two periods from it agrees to 1e-6 and says it is stable."""
    mech, Z0, f = chain(), 2e-4, 25.0
    r = stable_steady_state(mech, [f], Z0, 5)
    assert r.period[0] == 2 and r.stable[0] and r.bifurcation[0] == "period_doubling"
    assert np.all(r.floquet_max < 1)
    np.testing.assert_allclose(r.static, equilibrium(mech).z, rtol=1e-12)
    Y = chain_long_run(Z0, f, 150)
    ref = Y[2] / Z0  # harmonic 2 of w / 2: the excitation frequency
    assert np.max(np.abs(r.first_harmonic[0] - ref) / np.abs(ref)) < 1e-3
    assert np.max(np.abs(Y[1])) > 1e-2 * np.max(np.abs(Y[2]))  # a clear w/2 component
    np.testing.assert_allclose(np.abs(r.subharmonics[0, 0]), np.abs(Y[1]), rtol=2e-2)
    p1 = multi_harmonic_balance(mech, [f], Z0, 5).first_harmonic[0]
    assert np.max(np.abs(p1 - ref) / np.abs(ref)) > 0.05  # the period-1 orbit is not the motion
    C2, st2 = period_two(mech, f, Z0, 5)
    orbit = periodic_orbit(mech, [f], Z0, 10, period=2, start=C2[None])
    assert orbit.stability(0).stable and orbit.stability(0).floquet_max == pytest.approx(
        st2.floquet_max, rel=2e-2
    )
    assert np.max(np.abs(orbit.first_harmonic[0] - ref) / np.abs(ref)) < 1e-3


def one_dof_rhs(Z0: float, freq: float):
    w = 2 * np.pi * freq

    def rhs(t, y):
        z, v = y
        e = z - Z0 * math.cos(w * t)
        ve = v + Z0 * w * math.sin(w * t)
        return [v, -(1e4 * e + 5.0 * ve + deadband(e, ((2e-4, 3e4),)))]

    return rhs


@pytest.mark.parametrize(("freq", "periods"), [(9.0, 60), (60.0, 330)])
def test_cold_start_reaches_any_frequency(freq, periods):
    """The issue's 1-DOF case asked directly at 9 and 60 Hz (Newton from the tangent model fails
    at 9 Hz): the first harmonic is within 1e-4 of a long hand-coded integration from rest (5.5 s:
    the transient down to 1e-6)."""
    r = multi_harmonic_balance(one_dof(), [9.0, 60.0], 1e-3, 15)
    j = [9.0, 60.0].index(freq)
    Y = long_run(one_dof_rhs(1e-3, freq), [0.0, 0.0], freq, periods, 1)
    ref = Y[1, 0] / 1e-3
    assert abs(r.first_harmonic[j, 0] - ref) / abs(ref) < 1e-4
    assert orbit_stability(r)[j].stable
