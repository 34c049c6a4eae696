"""The issue's 2-DOF chain with period doubling at 25 Hz, shared by ``tests/solvers/test_stability.py``
and ``tests/glove/test_grip_orbits.py``: the mechanism, its equations written out by hand, and one
long time integration of it (computed once per test run)."""

from __future__ import annotations

import math
from functools import cache

import numpy as np
from scipy.integrate import odeint

from havmj.mechanism import Body, Link, Mechanism, StaticForce

#: The chain's stiffening law of ``kb``: (threshold m, added stiffness N/m).
LAW = ((1e-4, 1.2e4), (3e-4, 3e4))


def chain(law=LAW, roles: tuple[str | None, str | None] = (None, None)) -> Mechanism:
    """a (1 kg) to the base (2e4 N/m, 12 N s/m), b (0.4 kg) to a through a stiffening link
    (6e3 N/m, 4 N s/m, ``law``), 1.5 N static force on b; ``roles`` of a and b."""
    links = (Link("ka", "a", "base", 2e4, 12.0), Link("kb", "b", "a", 6e3, 4.0, law))
    bodies = (Body("a", 1.0, role=roles[0]), Body("b", 0.4, role=roles[1]))
    return Mechanism("chain", bodies, links, (StaticForce("p", "b", 1.5),))


def deadband(e: float, laws) -> float:
    """Hand-coded stiffening force of elongation e (N): sum of k_i (|e| - x_i) sign(e) beyond x_i."""
    return sum(k * (abs(e) - x) * math.copysign(1.0, e) for x, k in laws if abs(e) > x)


def chain_rhs(Z0: float, freq: float):
    """The chain's equations of motion written out by hand (state a, b, va, vb; base Z0 cos wt)."""
    w = 2 * np.pi * freq

    def rhs(t, y):
        a, b, va, vb = y
        zb, vzb = Z0 * math.cos(w * t), -Z0 * w * math.sin(w * t)
        e, ve = b - a, vb - va
        fk = 6e3 * e + 4.0 * ve + deadband(e, LAW)  # pulls b toward a
        fa = -2e4 * (a - zb) - 12.0 * (va - vzb) + fk
        return [va, vb, fa / 1.0, (1.5 - fk) / 0.4]

    return rhs


def long_run(rhs, y0, freq: float, periods: int, window: int, samples: int = 512) -> np.ndarray:
    """Integrate ``periods`` excitation periods from ``y0`` (LSODA's ``odeint``, rtol 1e-10: compiled,
    and none of the solvers under test uses it; it agrees with DOP853 to 5e-8 here in a fifth of the
    time), then return the DFT of the next ``window`` periods: harmonics of ``w / window`` per
    position, ``(samples//2, n)``."""
    T = 1.0 / freq
    ts = periods * T + window * T * np.arange(samples) / samples
    y, info = odeint(
        rhs, y0, np.concatenate([[0.0], ts]), rtol=1e-10, atol=1e-14, tfirst=True, mxstep=1_000_000,
        full_output=True,
    )  # fmt: skip
    assert info["message"] == "Integration successful."
    n = len(y0) // 2
    Y = np.fft.rfft(y[1:, :n], axis=0) / samples
    Y[1:] *= 2
    return Y


@cache
def chain_long_run(Z0: float = 2e-4, freq: float = 25.0, periods: int = 150) -> np.ndarray:
    """``long_run`` of the chain from its static equilibrium at rest, window 2 periods (harmonics of
    w / 2, complex m, ``(256, 2)``): the motion it settles on, period 2 at 25 Hz and 2e-4 m."""
    from analytics.solvers.static import equilibrium

    static = equilibrium(chain()).z
    return long_run(chain_rhs(Z0, freq), [*static, 0.0, 0.0], freq, periods, 2)
