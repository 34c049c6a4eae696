"""A time-domain reference: integrate the equations of motion with ``scipy.integrate.solve_ivp``.

This is the paper's ode45 check (Fig. 2), independent of the harmonic balance. ``simulate``
integrates from rest under ``z(t) = Z0 cos(w t)``. ``steady_state`` finds the periodic steady state
and fits the complex amplitude of every DOF by least squares over whole periods; it reaches the
steady state in one of two ways:

- ``"shooting"`` (default): one period is integrated from rest together with the 2n free unit
  states, which gives the monodromy matrix ``Phi``; the periodic initial state solves
  ``(I - Phi) x* = x_forced(T)``, so no transient is waited for;
- ``"settle"``: the system starts from rest and is integrated until the slowest transient has
  decayed below ``tolerance`` (settling time from the slowest state-space eigenvalue).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from analytics.solvers.modal import fastest_rate, modes, state_matrix
from havmj.errors import HavmjError, check_number
from havmj.mechanism import Mechanism, SystemMatrices, as_system
from havmj.signals import TimeResponse, fit_harmonics, settling_time


def simulate(
    system: Mechanism | SystemMatrices,
    freq_hz: float,
    t_end: float,
    *,
    z0: float = 1.0,
    t_eval: np.ndarray | None = None,
    rtol: float = 1e-11,
    atol: float = 1e-14,
    method: str = "DOP853",
) -> TimeResponse:
    """Integrate from rest under ``z(t) = z0 cos(2 pi f t)`` (m) up to ``t_end`` (s)."""
    s = as_system(system)
    if s.M.ndim != 2:
        raise HavmjError("time simulation: one design at a time (no batch axes)")
    freq_hz = check_number(freq_hz, "frequency", "Hz")
    n = s.n_dof
    w = 2 * np.pi * freq_hz
    A, u = _forcing(s, freq_hz)

    def rhs(t, x):
        return A @ x + z0 * u(t)

    x = _integrate(rhs, t_end, np.zeros(2 * n), t_eval, rtol, atol * abs(z0), method, freq_hz)
    return TimeResponse(x.t, x.y[:n].T, z0 * np.cos(w * x.t), s.dofs)


def _integrate(rhs, t_end, x0, t_eval, rtol, atol, method, freq_hz, t0=0.0):
    sol = solve_ivp(rhs, (t0, t_end), x0, method=method, t_eval=t_eval, rtol=rtol, atol=atol)
    if not sol.success:
        raise HavmjError(f"solve_ivp failed at {freq_hz} Hz: {sol.message}")
    return sol


def _forcing(s: SystemMatrices, freq_hz: float):
    n = s.n_dof
    A = state_matrix(s)
    Minv = np.linalg.inv(s.M)
    w = 2 * np.pi * freq_hz
    bk = np.concatenate([np.zeros(n), Minv @ s.kb])
    bc = np.concatenate([np.zeros(n), Minv @ s.cb])
    return A, lambda t: bk * np.cos(w * t) - bc * w * np.sin(w * t)


def steady_state(
    system: Mechanism | SystemMatrices,
    freq_hz: float,
    *,
    method: str = "shooting",
    tolerance: float = 1e-9,
    periods: int | None = None,
    samples_per_period: int = 32,
    rtol: float = 1e-11,
    atol: float = 1e-14,
) -> np.ndarray:
    """Steady-state complex amplitudes per unit base amplitude from time integration, shape ``(n,)``.

    ``method`` is ``"shooting"`` or ``"settle"`` (see the module docstring); ``tolerance`` is the
    settle method's remaining transient, ``ln(1/tolerance) / sigma_min`` s of settling with
    ``sigma_min`` the slowest decay rate (1/s). The fit covers ``periods`` whole periods sampled
    ``samples_per_period`` times each (default: one for ``"shooting"``, whose orbit is periodic, so
    more periods fit the same amplitudes, to 1e-12, at that many times the cost; four for ``"settle"``).
    """
    s = as_system(system)
    freq_hz = check_number(freq_hz, "frequency", "Hz")
    if periods is None:
        periods = 1 if method == "shooting" else 4
    period = 1.0 / freq_hz
    n2 = 2 * s.n_dof
    A, u = _forcing(s, freq_hz)
    if method == "shooting":
        # One call integrates the forced state from rest and the 2n free unit states together.
        def rhs(t, x):
            X = x.reshape(n2, n2 + 1)
            dX = A @ X
            dX[:, 0] += u(t)
            return dX.ravel()

        X0 = np.hstack([np.zeros((n2, 1)), np.eye(n2)])
        sol = _integrate(rhs, period, X0.ravel(), [period], rtol, atol, "DOP853", freq_hz)
        XT = sol.y[:, -1].reshape(n2, n2 + 1)
        x_star = np.linalg.solve(np.eye(n2) - XT[:, 1:], XT[:, 0])
        t_start = 0.0
    elif method == "settle":
        x_star = np.zeros(n2)
        t_settle = settling_time(modes(s).slowest_decay_rate, tolerance)
        t_start = np.ceil(t_settle / period) * period
    else:
        raise HavmjError(f"method: expected 'shooting' or 'settle', got {method!r}")
    t_fit = t_start + period * np.arange(periods * samples_per_period) / samples_per_period
    sol = _integrate(lambda t, x: A @ x + u(t), t_fit[-1], x_star, t_fit, rtol, atol, "DOP853", freq_hz)
    return fit_harmonics(sol.t, sol.y[: s.n_dof].T, freq_hz)[0]


# --- piecewise-linear mechanisms: stiffening and contacts that let go ----------------------------


@dataclass(frozen=True)
class PiecewiseOrbit:
    """Periodic steady state of a stiffening or contact mechanism by ``solve_ivp`` shooting
    (``piecewise_orbit``). ``coefficients`` ``(F, H + 1, n)`` complex m (``z_i(t) = Re sum_h Z[h, i]
    e^{i h w t}``, ``Z[0]`` the mean, static equilibrium included), ``static`` ``(n,)`` m,
    ``periodicity`` ``(F,)`` the final ``|phi_T(x) - x|`` over the motion's scale, ``iterations``
    Newton steps and ``events`` switchings (breakpoints, contact openings and closings) per period.
    Per contact link (``contacts`` its names): ``open_fraction`` ``(F, C)`` the fraction of each
    period it is open, from the event times, and ``margin`` ``(F, C)`` N the smallest force over a
    period that it would carry if it could pull (``s (k e + c e')`` plus its compressive
    stiffening; negative: open)."""

    freq_hz: np.ndarray
    base_amplitude: np.ndarray
    coefficients: np.ndarray
    static: np.ndarray
    periodicity: np.ndarray
    iterations: np.ndarray
    events: np.ndarray
    open_fraction: np.ndarray
    margin: np.ndarray
    contacts: tuple[str, ...]
    dofs: tuple[str, ...]

    @property
    def first_harmonic(self) -> np.ndarray:
        """``Z_1 / Z0`` per DOF (m/m), ``(F, n)``."""
        return self.coefficients[:, 1] / self.base_amplitude[:, None]


class _Piecewise:
    """The equations of motion of a mechanism with stiffening and contacts, about its static
    equilibrium, and the switching surfaces where the force law changes branch."""

    def __init__(self, mech: Mechanism, freq_hz: float, z0: float, rtol: float, offset: np.ndarray):
        s = mech.matrices()
        self.n = n = mech.n_dof
        self.Minv = 1.0 / np.diag(s.M)
        self.C, self.K, self.kb, self.cb = s.C, s.K, s.kb, s.cb
        self.st, self.ct = mech.stiffening(), mech.contacts()
        self.w, self.z0, self.T, self.rtol = 2 * np.pi * freq_hz, z0, 1.0 / freq_hz, rtol
        self.offset = offset
        self.F0 = mech.static_force() - self.K @ offset
        lo, hi = self.st.bounds
        # the force law's arrays once (acceleration runs thousands of times a period): the same
        # operations as ``Stiffening.force`` and ``Contacts.release``, in the same order
        self._law = (self.st.G.T, self.st.G, self.st.beta, np.asarray(self.st.k, float), lo, hi)
        # switch rows: g = a . [u, v] + p zb + q vb - level (u the motion about ``offset``)
        rows = []
        for b in range(self.st.n_branch):
            eb = float(self.st.G[b] @ offset)
            for level, kind in ((lo[b], "lo"), (hi[b], "hi")):
                if np.isfinite(level):
                    rows.append((np.concatenate([self.st.G[b], np.zeros(n)]), self.st.beta[b], 0.0,
                                 level - eb, kind, b))  # fmt: skip
        for j in range(self.ct.n_contact):
            k, c, G = self.ct.k[j], self.ct.c[j], self.ct.G[j]
            kv0 = k * float(G @ offset)
            rows.append((np.concatenate([k * G, c * G]), k * self.ct.beta[j], c * self.ct.beta[j], -kv0,
                         "contact", j))  # fmt: skip
        self.rows = rows

    def base(self, t: float) -> tuple[float, float, float]:
        c, s = math.cos(self.w * t), math.sin(self.w * t)
        return self.z0 * c, -self.z0 * self.w * s, -self.z0 * self.w**2 * c

    def acceleration(self, t: float, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        c, s = math.cos(self.w * t), math.sin(self.w * t)
        zb, vb = self.z0 * c, -self.z0 * self.w * s
        z = self.offset + u
        GT, G, beta, k, lo, hi = self._law
        eb = z @ GT + zb * beta  # Stiffening.elongation, branch_force and force written out
        fs = (k * (eb - np.minimum(np.maximum(eb, lo), hi))) @ G
        f = self.F0 + self.kb * zb + self.cb * vb - self.K @ u - self.C @ v - fs
        ct = self.ct
        if ct.n_contact:
            e = ct.G @ z + ct.beta * zb
            de = ct.G @ v + ct.beta * vb
            kv = ct.k * e + ct.c * de
            f = f - np.where(ct.sign * kv < 0, -kv, 0.0) @ ct.G  # Contacts.release
        return self.Minv * f

    def switches(self, t: float, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Value of every switching function and its time derivative at ``(t, y)``."""
        n = self.n
        zb, vb, ab = self.base(t)
        a = self.acceleration(t, y[:n], y[n:])
        dy = np.concatenate([y[n:], a])
        g = np.array([r[0] @ y + r[1] * zb + r[2] * vb - r[3] for r in self.rows])
        dg = np.array([r[0] @ dy + r[1] * vb + r[2] * ab for r in self.rows])
        return g, dg

    def sides(self, t: float, y: np.ndarray) -> np.ndarray:
        """The side (+1, -1) of each switching surface, on a surface the side the motion goes to."""
        g, dg = self.switches(t, y)
        scale = np.array([np.linalg.norm(r[0]) for r in self.rows]) * max(abs(self.z0), 1e-300)
        on = np.abs(g) <= 1e-11 * scale
        return np.where(on, np.where(dg < 0, -1.0, 1.0), np.where(g < 0, -1.0, 1.0))

    def jacobian(self, sides: np.ndarray) -> np.ndarray:
        """State matrix ``(2n, 2n)`` of the branch the sides select."""
        n = self.n
        Kt, Ct = self.K.copy(), self.C.copy()
        for r, side in zip(self.rows, sides, strict=True):
            kind, i = r[4], r[5]
            if kind in ("lo", "hi") and side == (-1.0 if kind == "lo" else 1.0):
                Kt += self.st.k[i] * np.outer(self.st.G[i], self.st.G[i])
            elif kind == "contact" and side == -self.ct.sign[i]:
                GG = np.outer(self.ct.G[i], self.ct.G[i])
                Kt -= self.ct.k[i] * GG
                Ct -= self.ct.c[i] * GG
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -self.Minv[:, None] * Kt
        A[n:, n:] = -self.Minv[:, None] * Ct
        return A

    def open_contacts(self, sides: np.ndarray) -> np.ndarray:
        """Which contacts are open on the branch ``sides``, ``(C,)``: the clamp acts and none of
        the link's stiffening branches pushes."""
        out = np.zeros(self.ct.n_contact, bool)
        pushing = set()
        for r, side in zip(self.rows, sides, strict=True):
            if r[4] == "contact":
                out[r[5]] = side == -self.ct.sign[r[5]]
            elif side == (-1.0 if r[4] == "lo" else 1.0):
                pushing.add(self.st.link[r[5]])
        return out & np.array([name not in pushing for name in self.ct.link], bool)

    def period(self, x0: np.ndarray, variational: bool = True, dense: bool = False):
        """``phi_T(x0)``, the monodromy matrix (if ``variational``), the dense pieces (if ``dense``),
        the number of switchings and the open time of each contact (s)."""
        n, m = self.n, 2 * self.n
        y = np.concatenate([x0, np.eye(m).ravel()]) if variational else x0.copy()
        t, pieces, count, h = 0.0, [], 0, None
        opened = np.zeros(self.ct.n_contact)
        atol = 1e-14 * max(abs(self.z0), 1e-300)
        while t < self.T * (1 - 1e-14):
            sd = self.sides(t, y[:m])
            A = self.jacobian(sd) if variational else None

            def rhs(tt, yy, A=A):
                out = np.empty_like(yy)
                out[:n] = yy[n:m]
                out[n:m] = self.acceleration(tt, yy[:n], yy[n:m])
                if A is not None:
                    out[m:] = (A @ yy[m:].reshape(m, m)).ravel()
                return out

            events = []
            for r, side in zip(self.rows, sd, strict=True):

                def g(tt, yy, r=r):
                    c, s = math.cos(self.w * tt), math.sin(self.w * tt)
                    return r[0] @ yy[:m] + r[1] * self.z0 * c - r[2] * self.z0 * self.w * s - r[3]

                g.terminal = True
                g.direction = -side
                events.append(g)
            sol = solve_ivp(
                rhs, (t, self.T), y, method="DOP853", rtol=self.rtol, atol=atol, events=events or None,
                dense_output=dense, first_step=None if h is None else min(h, self.T - t),
            )  # fmt: skip
            if not sol.success and sol.status != 1:
                raise HavmjError(f"solve_ivp failed at {self.w / (2 * np.pi):g} Hz: {sol.message}")
            steps = np.diff(sol.t[:-1] if sol.status == 1 else sol.t)
            if steps.size:
                h = float(steps[-1])
            if dense:
                pieces.append((sol.t[0], sol.t[-1], sol.sol))
            opened += self.open_contacts(sd) * (sol.t[-1] - t)
            if sol.status == 1:
                count += 1
                if count > 10_000:
                    raise HavmjError(
                        f"solve_ivp: switchings do not advance at {self.w / (2 * np.pi):g} Hz (chatter)"
                    )
            t, y = sol.t[-1], sol.y[:, -1].copy()
        Phi = y[m:].reshape(m, m) if variational else None
        return y[:m], Phi, pieces, count, opened

    def margin(self, t: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Force each contact would carry if it could pull, N, at times ``t`` ``(N,)`` and states
        ``y`` ``(N, 2n)`` (motion about the equilibrium): ``s (k e + c e')`` plus its compressive
        stiffening, ``(N, C)``."""
        n, ct = self.n, self.ct
        zb = self.z0 * np.cos(self.w * t)
        vb = -self.z0 * self.w * np.sin(self.w * t)
        z = self.offset + y[:, :n]
        e = z @ ct.G.T + np.multiply.outer(zb, ct.beta)
        de = y[:, n:] @ ct.G.T + np.multiply.outer(vb, ct.beta)
        out = ct.sign * ct.kelvin_voigt(e, de)
        if self.st.n_branch:
            fb = self.st.branch_force(self.st.elongation(z, zb))  # (N, B)
            for j, name in enumerate(ct.link):
                mine = [b for b, lk in enumerate(self.st.link) if lk == name]
                out[:, j] += ct.sign[j] * fb[:, mine].sum(axis=1)
        return out


def piecewise_orbit(
    mech: Mechanism,
    freq_hz: np.ndarray | list[float] | float,
    amplitude: float | np.ndarray = 1.0,
    harmonics: int = 5,
    *,
    samples: int = 512,
    rtol: float = 1e-11,
    max_iter: int = 40,
) -> PiecewiseOrbit:
    """Periodic steady state of a mechanism with stiffening and contact links under
    ``amplitude cos(2 pi f t)`` (m), by Newton shooting with ``solve_ivp`` (DOP853).

    Every switching of the force law is an event where the integration stops and restarts, so each
    segment is smooth: a breakpoint ``e = lo, hi`` of a stiffening branch, and for a contact its
    opening and closing, where ``k e + c e'`` changes sign (``havmj.mechanism.Link.contact``). The
    force is continuous across every switching, so the monodromy matrix comes from the variational
    equations with each segment's state matrix (no saltation). Newton starts from the tangent
    model's linear response and stops when the period map is periodic to ``1e-12`` of the motion.
    Harmonics ``0 .. H`` are the DFT of ``samples`` points of the converged period; a contact's open
    fraction is the time between its events.

    Parameters
    ----------
    mech : the mechanism.
    freq_hz : frequencies in Hz, ``(F,)``, each > 0.
    amplitude : base amplitude ``Z0`` in m, scalar or ``(F,)``.
    harmonics : highest harmonic returned.
    samples : samples of the converged period for the transform (> 2 harmonics).
    rtol : solve_ivp's relative tolerance.
    max_iter : Newton steps before giving up (one-line error).
    """
    from analytics.solvers.contact import periodic_minimum
    from analytics.solvers.hbm import check_frequencies, frequency_response
    from analytics.solvers.static import equilibrium
    from havmj.errors import check_integer
    from havmj.limits import (
        MAX_HARMONIC_SECONDS,
        MAX_HARMONICS,
        SHOOTING_PERIODS,
        check_time,
        solve_ivp_seconds,
    )

    f = check_frequencies(freq_hz, positive=True)
    z0 = np.broadcast_to(np.asarray(amplitude, dtype=float), f.shape).copy()
    for a in z0:
        check_number(float(a), "amplitude", "m")
    check_integer(harmonics, "harmonics", 0, high=MAX_HARMONICS)
    check_integer(samples, "samples (> 2 harmonics)", 2 * harmonics + 1)
    eq = equilibrium(mech)
    fastest = fastest_rate(eq.tangent)
    check_time(
        f"shooting (solve_ivp) of {mech.name!r}",
        solve_ivp_seconds(fastest, f, mech.n_dof, SHOOTING_PERIODS), MAX_HARMONIC_SECONDS,
        f"{f.size} frequencies of a {mech.n_dof}-DOF model", "use fewer frequencies",
    )  # fmt: skip
    n = mech.n_dof
    lin = frequency_response(eq.tangent, f).response * z0[:, None]
    nc = len(mech.contact_links)
    C = np.empty((f.size, harmonics + 1, n), complex)
    per, its, evs = np.empty(f.size), np.empty(f.size, int), np.empty(f.size, int)
    frac, marg = np.zeros((f.size, nc)), np.zeros((f.size, nc))
    for j, fr in enumerate(f):
        flow = _Piecewise(mech, float(fr), float(z0[j]), rtol, eq.z)
        w = flow.w
        x = np.concatenate([lin[j].real, (1j * w * lin[j]).real])
        scale = np.max(np.abs(np.concatenate([lin[j], 1j * w * lin[j]])))
        scale_v = np.concatenate([np.full(n, 1.0), np.full(n, 1.0 / w)])
        xT, Phi, _, count, _ = flow.period(x)
        r = xT - x
        err = np.max(np.abs(r * scale_v)) / scale
        it = 0
        while err >= 1e-12 and it < max_iter:
            it += 1
            dx = -np.linalg.solve(Phi - np.eye(2 * n), r)
            step = 1.0
            while True:  # damped: halve the step until the periodicity error falls
                trial = x + step * dx
                xT_t, Phi_t, _, count, _ = flow.period(trial)
                r_t = xT_t - trial
                err_t = np.max(np.abs(r_t * scale_v)) / scale
                if err_t < err or step < 1e-3:
                    break
                step /= 2
            x, r, Phi, err = trial, r_t, Phi_t, err_t
        if not err < 1e-9:
            raise HavmjError(
                f"shooting (solve_ivp) at {fr:g} Hz did not converge (periodicity error {err:.3g} after "
                f"{it} Newton steps)"
            )
        _, _, pieces, count, opened = flow.period(x, variational=False, dense=True)
        ts = flow.T * np.arange(samples) / samples
        y = np.empty((samples, 2 * n))
        for t_a, t_b, interp in pieces:
            sel = (ts >= t_a) & (ts <= t_b)
            if sel.any():
                y[sel] = interp(ts[sel])[: 2 * n].T
        Y = np.fft.rfft(y[:, :n], axis=0)[: harmonics + 1] / samples
        C[j, 0] = eq.z + Y[0].real
        C[j, 1:] = 2 * Y[1:]
        if nc:
            frac[j] = opened / flow.T
            marg[j] = periodic_minimum(flow.margin(ts, y), axis=0)
        per[j], its[j], evs[j] = err, it, count
    return PiecewiseOrbit(f, z0, C, eq.z, per, its, evs, frac, marg, mech.contact_links, mech.dofs)
