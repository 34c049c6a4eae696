"""The batched kernels of the multi-harmonic balance and its stability against their plain forms:
the AFT Jacobian's ``P diag(k) E`` from the Fourier coefficients of ``k`` (``_Problem.gram``)
against the direct sum over the samples, and the sampled monodromy of many orbits at once
(``sampled_monodromies``) against one orbit at a time."""

from __future__ import annotations

import numpy as np
import pytest

from analytics.glove.grip import handle_amplitude
from analytics.solvers.branches import sampled_monodromies, sampled_monodromy, to_real
from analytics.solvers.mhb import Target, _Problem, multi_harmonic_balance
from analytics.solvers.static import preload
from havmj.hand_arm import glove_stiffening, load_glove_law, model


@pytest.mark.parametrize(("H", "N"), [(5, 512), (3, 7), (10, 64), (1, 3)])
def test_gram_is_the_direct_transform(H, N):
    """``P diag(k) E`` and ``P diag(k) D`` by the product formulas equal the sums over the samples
    to round-off, also with so few samples that harmonics up to 2H alias (N = 7 for H = 3)."""
    prob = _Problem(model("gloved"), H, N)
    k = np.random.default_rng(1).normal(size=(4, N, 3))
    direct = (prob.P[None, None] * np.swapaxes(k, 1, 2)[:, :, None, :]) @ prob.E
    direct_d = (prob.P[None, None] * np.swapaxes(k, 1, 2)[:, :, None, :]) @ prob.D
    assert np.abs(prob.gram(k) - direct).max() < 1e-14 * np.abs(direct).max()
    assert np.abs(prob.gram(k) @ prob.Dm - direct_d).max() < 1e-14 * H * np.abs(direct).max()


def test_batched_monodromies_equal_one_orbit_at_a_time():
    """The grip model at 60 m/s^2 on 12 frequencies (contacts open on some): the multipliers of
    all orbits at once equal those one at a time to round-off."""
    law = load_glove_law(None)
    mech = preload(glove_stiffening(model("gloved", "paper-optimum"), law), 30.0, 50.0).mechanism
    f = np.geomspace(20.0, 1000.0, 12)
    target = Target(mech.dof_of("handle"), handle_amplitude(f, 60.0))
    r = multi_harmonic_balance(mech, f, 1e-3, 5, method="batched", target=target)
    prob = _Problem(mech, 5, r.samples)
    X = np.stack([to_real(c) for c in r.coefficients])
    w = 2 * np.pi * f
    batch = sampled_monodromies(prob, X, w, r.base_amplitude)
    for j in range(f.size):
        one = sampled_monodromy(prob, X[j], float(w[j]), float(r.base_amplitude[j]))
        assert np.sort_complex(batch[j]) == pytest.approx(np.sort_complex(one), abs=1e-12)
