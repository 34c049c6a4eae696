"""The exact harmonic-balance solver against independent computations: time integration, an
energy balance, limit cases, the static solution and the paper's reported natural frequency."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st

from analytics.solvers.hbm import frequency_grid, frequency_response, relative_transmissibility
from analytics.solvers.modal import modes, natural_frequencies
from analytics.solvers.time_domain import steady_state
from havmj.hand_arm import GLOVE_PARAMETERS, model
from havmj.mechanism import Body, Link, Mechanism

FREQS = [1.0, 7.0, 50.8, 120.0, 333.0, 500.0]


def rel_err(a, b):
    return np.abs(a - b) / np.abs(b)


@pytest.mark.parametrize("name", ["bare", "gloved"])
@pytest.mark.parametrize("params", ["table1", "paper-optimum"])
def test_hbm_matches_solve_ivp_from_rest(name, params):
    """Paper Fig. 2's check: the time integration's steady state equals HBM to 1e-6 (every DOF)."""
    mech = model(name, params)
    H = frequency_response(mech, FREQS).response
    for j, f in enumerate(FREQS):
        Z = steady_state(mech, f)
        assert rel_err(Z, H[j]).max() < 1e-6, (name, params, f)


@pytest.mark.parametrize("f", [4.0, 40.0])
def test_settled_integration_agrees_too(gloved, f):
    """The plain 'integrate until the transient has gone' route, at frequencies where every DOF moves."""
    Z = steady_state(gloved, f, method="settle", tolerance=1e-10)
    assert rel_err(Z, frequency_response(gloved, f).response[0]).max() < 1e-6


def average_powers(mech: Mechanism, f: float):
    """Average power put in by the base and dissipated by the dampers, per unit Z0^2 (W per m^2)."""
    w = 2 * np.pi * f
    Z = frequency_response(mech, f).response[0]
    G, beta = mech.incidence()
    k = np.array([link.stiffness for link in mech.links])
    c = np.array([link.damping for link in mech.links])
    E = G @ Z + beta  # complex elongation of every link
    dissipated = 0.5 * np.sum(c * w**2 * np.abs(E) ** 2)
    base_force = beta * (k + 1j * w * c) * E
    supplied = 0.5 * np.real(np.sum(base_force * np.conj(1j * w)))
    return supplied, dissipated


@pytest.mark.parametrize("name", ["bare", "gloved"])
@pytest.mark.parametrize("f", [0.5, 6.0, 50.8, 250.0, 500.0])
def test_energy_balance(name, f):
    supplied, dissipated = average_powers(model(name, "paper-optimum"), f)
    assert dissipated > 0
    assert supplied == pytest.approx(dissipated, rel=1e-9)


@st.composite
def random_mechanisms(draw):
    n = draw(st.integers(1, 5))
    bodies = [Body(f"b{i}", draw(st.floats(0.01, 10.0))) for i in range(n)]
    names = [b.name for b in bodies]
    links = []
    for i in range(n):  # each body anchored through a chain to base
        other = "base" if i == 0 else names[i - 1]
        k, c = draw(st.floats(1.0, 1e6)), draw(st.floats(0.1, 200.0))
        links.append(Link(f"l{i}", names[i], other, k, c))
    for j in range(draw(st.integers(0, 4))):
        a = draw(st.sampled_from(names))
        b = draw(st.sampled_from([*names, "ground", "base"]))
        if a != b:
            k = draw(st.just(0.0) | st.floats(1e-3, 1e5))  # a spring, or none (havmj.limits)
            links.append(Link(f"x{j}", a, b, k, draw(st.floats(0.1, 100.0))))
    return Mechanism("random", tuple(bodies), tuple(links))


@settings(max_examples=40, deadline=None)
@given(random_mechanisms(), st.floats(0.1, 500.0))
def test_energy_balance_holds_for_any_mechanism(mech, f):
    """Supplied = dissipated, to round-off of the power flowing through the base links: the
    supplied power is a difference of terms of size ``w |k + i w c| |Z|``, which cancel almost
    exactly when a stiff base link barely stretches, so rounding of ``Z`` (eps |Z|) is amplified
    there and a plain relative bound is too tight."""
    supplied, dissipated = average_powers(mech, f)
    w = 2 * np.pi * f
    Z = frequency_response(mech, f).response[0]
    G, beta = mech.incidence()
    k = np.array([link.stiffness for link in mech.links])
    c = np.array([link.damping for link in mech.links])
    gross = 0.5 * w * np.sum(np.abs(beta * (k + 1j * w * c)) * (np.abs(G) @ np.abs(Z) + 1))
    assert abs(supplied - dissipated) <= 1e-7 * dissipated + 16 * np.finfo(float).eps * gross


def test_massless_decoupled_rigid_glove_changes_nothing(table1):
    """A glove with no mass, no k4/c4/k5/c5 and very stiff k6, k7 is no glove: T_rel = 1."""
    glove = dict.fromkeys(GLOVE_PARAMETERS, 0.0)
    glove.update(k6=1e12, k7=1e12, c6=10.0, c7=10.0)
    f = frequency_grid(0.0, 500.0, 5.0)
    t = relative_transmissibility(model("gloved", {**table1, **glove}), model("bare"), f)
    np.testing.assert_allclose(t.relative_palm, 1.0, atol=1e-6)
    np.testing.assert_allclose(t.relative_finger, 1.0, atol=1e-6)


@pytest.mark.parametrize("name", ["bare", "gloved"])
def test_static_response_solves_K_z_equals_kb(name):
    s = model(name).matrices()
    Z0 = frequency_response(s, 0.0).response[0]
    np.testing.assert_allclose(Z0.imag, 0.0, atol=1e-15)
    np.testing.assert_allclose(Z0.real, scipy.linalg.solve(s.K, s.kb), rtol=1e-12)


def test_static_chain_by_hand():
    """Two springs in series from base to ground: z = k1 / (k1 + k2) at 0 Hz."""
    mech = Mechanism(
        "chain", (Body("a", 1.0),), (Link("k1", "a", "base", 300.0, 1.0), Link("k2", "a", "ground", 100.0, 0))
    )
    assert frequency_response(mech, 0.0).response[0, 0].real == pytest.approx(0.75, rel=1e-14)


def test_single_dof_closed_form():
    """Base-excited 1-DOF: Z/Z0 = (k + i w c) / (k - w^2 m + i w c)."""
    m, k, c = 2.0, 5e4, 30.0
    mech = Mechanism("sdof", (Body("a", m),), (Link("s", "a", "base", k, c),))
    f = np.array([0.0, 3.0, np.sqrt(k / m) / (2 * np.pi), 400.0])
    w = 2 * np.pi * f
    want = (k + 1j * w * c) / (k - w**2 * m + 1j * w * c)
    np.testing.assert_allclose(frequency_response(mech, f).response[:, 0], want, rtol=1e-13)
    md = modes(mech)
    assert md.freq_hz[0] == pytest.approx(np.sqrt(k / m) / (2 * np.pi), rel=1e-12)
    assert md.damping_ratio[0] == pytest.approx(c / (2 * np.sqrt(k * m)), rel=1e-12)


@pytest.mark.parametrize("name", ["bare", "gloved"])
def test_undamped_modes_match_generalised_eigenproblem(name):
    s = model(name).matrices()
    undamped = dataclasses.replace(s, C=0 * s.C, cb=0 * s.cb)
    want = np.sqrt(scipy.linalg.eigh(s.K, s.M, eigvals_only=True)) / (2 * np.pi)
    np.testing.assert_allclose(natural_frequencies(undamped), np.sort(want), rtol=1e-10)
    np.testing.assert_allclose(modes(undamped).damping_ratio, 0.0, atol=1e-10)


@pytest.mark.parametrize(
    ("name", "params"), [("bare", "table1"), ("gloved", "table1"), ("gloved", "paper-optimum")]
)
def test_mode_shapes_solve_the_quadratic_eigenproblem(name, params):
    """Each damped mode shape satisfies (lambda^2 M + lambda C + K) v = 0, is scaled to a largest
    component of exactly 1, and Re(v e^{lambda t}) is the free motion from its own initial state
    (matrix exponential of the state matrix, an independent solution)."""
    s = model(name, params).matrices()
    md = modes(s)
    assert md.shapes.shape == (s.n_dof, s.n_dof)
    for lam, v in zip(md.eigenvalues, md.shapes, strict=True):
        residual = (lam**2 * s.M + lam * s.C + s.K) @ v
        scale = np.linalg.norm(lam**2 * s.M) + np.linalg.norm(lam * s.C) + np.linalg.norm(s.K)
        assert np.linalg.norm(residual) < 1e-12 * scale * np.linalg.norm(v)
        assert np.max(np.abs(v)) == 1.0 and v[np.argmax(np.abs(v))] == 1.0
    A = np.block(
        [[np.zeros_like(s.M), np.eye(s.n_dof)], [-np.linalg.solve(s.M, s.K), -np.linalg.solve(s.M, s.C)]]
    )
    for k, (lam, v) in enumerate(zip(md.eigenvalues, md.shapes, strict=True)):
        x0 = np.concatenate([v, lam * v]).real
        t = np.linspace(0, 2 / md.freq_hz[k], 7)
        free = np.array([(scipy.linalg.expm(A * ti) @ x0)[: s.n_dof] for ti in t])
        np.testing.assert_allclose(md.motion(k, t, decay=True), free, atol=1e-9)
        # without decay one damped period repeats exactly
        period = 1 / md.damped_freq_hz[k]
        np.testing.assert_allclose(md.motion(k, t + period), md.motion(k, t), atol=1e-9)


def test_undamped_mode_shapes_are_the_real_eigenvectors():
    s = model("gloved").matrices()
    undamped = dataclasses.replace(s, C=0 * s.C, cb=0 * s.cb)
    md = modes(undamped)
    _, phi = scipy.linalg.eigh(s.K, s.M)
    for k in range(s.n_dof):
        np.testing.assert_allclose(md.shapes[k].imag, 0.0, atol=1e-9)
        want = phi[:, k] / phi[np.argmax(np.abs(phi[:, k])), k]
        np.testing.assert_allclose(md.shapes[k].real, want, atol=1e-9)


def test_paper_optimum_has_a_mode_at_50_80_hz(gloved_optimum):
    f = natural_frequencies(gloved_optimum)
    assert np.min(np.abs(f - 50.80)) <= 0.01


def test_batched_designs_equal_one_at_a_time(table1):
    from havmj.hand_arm import GLOVE_LOWER, GLOVE_UPPER, GLOVED, glove_parameters

    x = GLOVE_LOWER + np.random.default_rng(1).random((4, 14)) * (GLOVE_UPPER - GLOVE_LOWER)
    f = np.array([0.0, 10.0, 99.0, 480.0])
    batch = frequency_response(GLOVED.matrices(glove_parameters(x)), f)
    assert batch.response.shape == (4, 4, 6)
    for i in range(4):
        one = frequency_response(
            GLOVED.mechanism({**table1, **dict(zip(GLOVE_PARAMETERS, x[i], strict=True))}), f
        )
        np.testing.assert_allclose(batch.response[i], one.response, rtol=1e-12)


@pytest.mark.parametrize("params", ["table1", "paper-optimum"])
def test_area_grid_is_fine_enough(params):
    """ERRATA 8: halving the 1 Hz step changes each area by less than 1e-4 relative."""
    coarse = relative_transmissibility(model("gloved", params), model("bare"), frequency_grid(0, 500, 1.0))
    fine = relative_transmissibility(model("gloved", params), model("bare"), frequency_grid(0, 500, 0.5))
    assert abs(coarse.area_palm / fine.area_palm - 1) < 1e-4
    assert abs(coarse.area_finger / fine.area_finger - 1) < 1e-4


def _without_cs_forcing(mech):
    s = mech.matrices()
    return dataclasses.replace(s, cb=0 * s.cb)


def test_base_forcing_typo_cancels_only_when_both_models_share_it():
    """ERRATA 1: the forcing ks z + cs z' is a common factor ks + i w cs of both responses, so the
    relative transmissibility is the same with Eq. (10f)'s typo (no cs z') applied to both models;
    the absolute transmissibility is not, nor the ratio with the typo in one model only."""
    f = np.array([5.0, 50.0, 300.0])
    g, b = model("gloved"), model("bare")
    right = relative_transmissibility(g, b, f)
    both = relative_transmissibility(_without_cs_forcing(g), _without_cs_forcing(b), f)
    one = relative_transmissibility(_without_cs_forcing(g), b, f)
    np.testing.assert_allclose(both.relative_palm, right.relative_palm, rtol=1e-12)
    np.testing.assert_allclose(both.relative_finger, right.relative_finger, rtol=1e-12)
    assert np.all(np.abs(both.bare_palm / right.bare_palm - 1) > 1e-3)
    assert np.all(np.abs(one.relative_palm / right.relative_palm - 1) > 1e-3)


def test_frequency_response_unpacks_and_names_dofs(bare):
    f, Z = frequency_response(bare, [1.0, 2.0])
    assert f.shape == (2,) and Z.shape == (2, 4)
    np.testing.assert_array_equal(frequency_response(bare, [1.0, 2.0]).dof("zp"), Z[:, 2])
