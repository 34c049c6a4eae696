"""Response curves through folds and the sweeps (analytics.solvers.branches) against a slow stepped
sine sweep integrated by hand (the equation written out, LSODA's ``odeint``), and the nonlinear frf
schema."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import odeint

from analytics.solvers.branches import stable_steady_state, trace_branch, turning_points
from havmj.errors import HavmjError
from havmj.mechanism import Body, Link, Mechanism
from havmj.report.plots import RESPONSE_CURVE_FILE

m, k, kb, c, x1, k1, Z0 = 1.0, 1000.0, 200.0, 4.0, 1e-3, 3000.0, 2e-3


def hardening() -> Mechanism:
    """A light-damped hardening oscillator with a fold (upper branch up to 8.5 Hz, lower from 6.5 Hz):
    the shipped illustrative example that ``havmj figures`` draws (``havmj/data/hardening_example.toml``),
    checked here to be the oscillator that ``slow_sweep`` integrates by hand."""
    mech = Mechanism.load(RESPONSE_CURVE_FILE)
    links = (Link("s", "a", "ground", k, 0.0, ((x1, k1),)), Link("b", "a", "base", kb, c))
    assert mech.bodies == (Body("a", m),) and mech.links == links and not mech.forces
    return mech


def slow_sweep(freqs: np.ndarray, seconds: float = 1.5) -> np.ndarray:
    """Hand-coded stepped sine: at each frequency in turn integrate ``seconds`` (rounded to whole
    periods) from where the last one ended, then fit the first harmonic of one more period. The
    integrator is LSODA (``odeint``, compiled; none of the solvers under test uses it), as accurate
    as DOP853 at these tolerances (agreement 5e-7 of the amplitude) and ten times quicker."""
    y = np.zeros(2)
    out = []
    for f in freqs:
        w, T = 2 * np.pi * f, 1.0 / f

        def rhs(s, t, w=w):
            z, v = s
            zb, vb = Z0 * math.cos(w * t), -Z0 * w * math.sin(w * t)
            extra = k1 * (z - x1) if z > x1 else (k1 * (z + x1) if z < -x1 else 0.0)
            return (v, (-k * z - extra - kb * (z - zb) - c * (v - vb)) / m)

        n = math.ceil(seconds / T)
        # restart the phase: the state carries over, the excitation starts at t = 0 again, as a
        # stepped sine does (the response then has a small transient, which the settling removes)
        ts = n * T + T * np.arange(64) / 64
        sol = odeint(rhs, y, np.concatenate([[0.0], ts]), rtol=1e-8, atol=1e-12, mxstep=100_000)
        y = sol[-1]
        out.append(abs(2 * np.fft.rfft(sol[1:, 0])[1] / 64) / Z0)
    return np.array(out)


@pytest.fixture(scope="module")
def curve():
    return trace_branch(hardening(), 5.0, 12.0, Z0, 3)


def test_branch_passes_both_folds_with_its_unstable_part(curve):
    """The arclength curve goes forward, back through the unstable middle branch and forward again;
    the middle part is unstable (a real multiplier > 1: fold), the ends stable."""
    f = curve.freq_hz
    folds = np.flatnonzero(curve.jumps)
    assert folds.size == 2
    hi, lo = f[folds]
    assert 8.0 < hi < 9.0 and 6.0 < lo < 7.0
    # away from the folds (the kinks of the law make stability flicker within a few points of them)
    mid = slice(folds[0] + 15, folds[1] - 15)
    assert not np.any(curve.stable[mid]) and set(curve.bifurcation[mid]) == {"fold"}
    assert np.all(curve.stable[: folds[0] - 15]) and np.all(curve.stable[folds[1] + 15 :])
    assert np.all(curve.residual < 1e-8)
    assert list(curve.branch[[0, -1]]) == [0, 2]


def test_sweeps_jump_where_a_slow_sweep_jumps(curve):
    """Up and down sweeps jump at the folds, where a slow stepped sine sweep (hand-coded
    odeint) jumps, within 2%; between them the two sweeps are on different stable branches that
    the curve connects through its unstable part."""
    f = np.round(np.arange(5.0, 10.01, 0.1), 10)
    up = stable_steady_state(hardening(), f, Z0, 3, sweep="up")
    down = stable_steady_state(hardening(), f, Z0, 3, sweep="down")
    assert up.jumps.sum() == 1 and down.jumps.sum() == 1 and up.stable.all() and down.stable.all()
    ref_up = slow_sweep(f)
    ref_down = slow_sweep(f[::-1])[::-1]
    j_ref_up = f[int(np.argmax(np.diff(ref_up) < -0.3)) + 1]
    j_ref_down = f[int(np.argmax(np.diff(ref_down) < -0.2))]
    j_up, j_down = f[up.jumps][0], f[down.jumps][0]
    assert j_up == pytest.approx(j_ref_up, rel=0.02) and j_down == pytest.approx(j_ref_down, rel=0.02)
    folds = curve.freq_hz[curve.jumps]
    assert folds[0] == pytest.approx(j_up, rel=0.02) and folds[1] == pytest.approx(j_down, rel=0.02)
    # the amplitudes too, but for two steps after a jump: the stepped sine is still settling there
    # (slowly, near a fold)
    # and for the first step, which starts from rest
    settled_up = (np.abs(f - j_up - 0.05) > 0.1) & (f > f[0])
    settled_down = (np.abs(f - j_down + 0.05) > 0.1) & (f < f[-1])
    np.testing.assert_allclose(np.abs(up.first_harmonic[settled_up, 0]), ref_up[settled_up], rtol=2e-2)
    np.testing.assert_allclose(
        np.abs(down.first_harmonic[settled_down, 0]), ref_down[settled_down], rtol=2e-2
    )
    between = (f > j_down + 0.15) & (f < j_up - 0.15)
    a_up, a_down = np.abs(up.first_harmonic[between, 0]), np.abs(down.first_harmonic[between, 0])
    assert np.all(a_up > 1.3 * a_down)
    # the unstable branch lies between the two stable ones there
    mid = curve.freq_hz[~curve.stable]
    assert mid.min() < f[between].min() and mid.max() > f[between].max()


def test_turning_points_ignore_wiggles():
    w = np.array([0.0, 1, 2, 3, 3.0001, 2.9999, 3.0002, 2.5, 2, 1.5, 2, 3, 4])
    assert list(np.flatnonzero(turning_points(w, 0.01))) == [6, 9]


def test_bad_sweep():
    with pytest.raises(HavmjError, match="sweep"):
        stable_steady_state(hardening(), [5.0], Z0, 3, sweep="sideways")
