"""Fast frequency response of chosen DOFs for a batch of designs, by pole-residue expansion.

The plain solver (:func:`analytics.hbm.frequency_response`) solves ``(K - w^2 M + i w C) Z = kb + i w cb``
once per design and frequency. Here each design is decomposed once and then evaluated at every
frequency in closed form, which is what makes the Pareto search fast.

Method. With ``x = [z, z']`` and ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` (``analytics.modes.state_matrix``),
the steady state obeys ``(sI - A) x = (b0 + s b1) Z0`` with ``b0 = [0; M^-1 kb]``, ``b1 = [0; M^-1 cb]``.
Since the top block of ``b1`` is zero, ``s (sI-A)^-1 b1 = b1 + A (sI-A)^-1 b1`` and the displacement of
DOF ``i`` is

    Z_i(s) / Z0 = e_i (sI-A)^-1 b0 + e_{n+i} (sI-A)^-1 b1 = sum_k r_ik / (s - lambda_k),

a strictly proper rational function of ``s = i w`` whose poles ``lambda_k`` are the eigenvalues of
``A = V diag(lambda) V^-1`` and whose residues are ``r_ik = V[i,k] (V^-1 b0)_k + V[n+i,k] (V^-1 b1)_k``.
The poles of a real system come in conjugate pairs (LAPACK's ``geev`` returns them adjacently), and
any real poles are paired with each other, so the ``2n`` terms merge into ``n`` real second-order
sections

    Z_i(i w) / Z0 = sum_j (b_ij + i w a_ij) / (q_j - w^2 + i p_j w),

with ``p = -(l1 + l2)``, ``q = l1 l2``, ``a = r1 + r2``, ``b = -(r1 l2 + r2 l1)`` (all real). The cost per
design and frequency is ``n`` real reciprocals and one small real matrix product
(:func:`evaluate_sections`), with no Python loop over designs or frequencies.

Safety. Every design is re-solved by the plain solver at two check frequencies; a design whose
modal answer differs there by more than ``CHECK_RTOL`` (an ill-conditioned eigenvector basis, a
near-defective pole) is recomputed with the plain batched solve over the whole grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from analytics.hbm import check_frequencies, frequency_response
from analytics.modes import state_matrix
from havmj.errors import HavmjError
from havmj.mechanism import SystemMatrices

#: Relative mismatch with the plain solve, at the check frequencies, above which a design falls
#: back to the plain batched solve.
CHECK_RTOL = 1e-9


@dataclass(frozen=True)
class Sections:
    """Real second-order sections of ``Z_i / Z0`` for a batch of designs.

    Shapes: ``p, q`` are ``(..., J)`` (1/s and 1/s^2), ``a, b`` are ``(..., K, J)`` (1/s and 1/s^2
    per unit base amplitude) for ``K`` output DOFs and ``J = n`` sections. ``ok`` ``(...)`` is False
    where the poles could not be paired (then the plain solve must be used).
    """

    p: np.ndarray
    q: np.ndarray
    a: np.ndarray
    b: np.ndarray
    ok: np.ndarray


def sections(system: SystemMatrices, outputs: tuple[int, ...]) -> Sections:
    """Pole-residue expansion of the displacements ``outputs`` (DOF indices) of a batch of systems.

    ``system`` has matrices ``(..., n, n)``; the result has ``J = n`` sections per design.
    """
    n = system.n_dof
    idx = np.asarray(outputs, dtype=int)
    A = state_matrix(system)
    forcing = np.stack([system.kb, system.cb], axis=-1)  # (..., n, 2)
    B = np.zeros((*A.shape[:-1], 2))
    B[..., n:, :] = np.linalg.solve(system.M, forcing)
    lam, V = np.linalg.eig(A)
    lam = lam.astype(complex)
    W = np.linalg.solve(V, B.astype(complex))  # (..., 2n, 2): V^-1 [b0, b1]
    R = V[..., idx, :] * W[..., None, :, 0] + V[..., n + idx, :] * W[..., None, :, 1]  # (..., K, 2n)

    # Complex poles first (each followed by its conjugate, as geev returns them), real poles after.
    order = np.argsort(lam.imag == 0, axis=-1, kind="stable")
    lam = np.take_along_axis(lam, order, axis=-1)
    R = np.take_along_axis(R, order[..., None, :], axis=-1)
    l1, l2 = lam[..., 0::2], lam[..., 1::2]
    r1, r2 = R[..., 0::2], R[..., 1::2]
    real1, real2 = l1.imag == 0, l2.imag == 0
    paired = (real1 & real2) | (~real1 & ~real2 & (l2 == np.conj(l1)))
    ok = np.all(paired, axis=-1)
    p = -(l1 + l2).real
    q = (l1 * l2).real
    a = (r1 + r2).real
    b = -(r1 * l2[..., None, :] + r2 * l1[..., None, :]).real
    return Sections(p, q, a, b, ok)


def _section_sums(sec: Sections, omega: np.ndarray) -> np.ndarray:
    """``m`` ``(..., 4K, F)``: the sums over sections of ``[b q, a p - b, a q - b p, a] / g``."""
    w2 = omega * omega
    g = (sec.p * sec.p - 2 * sec.q)[..., :, None] + w2  # (..., J, F), Horner in w2
    g *= w2
    g += (sec.q * sec.q)[..., :, None]
    np.reciprocal(g, out=g)
    p, q = sec.p[..., None, :], sec.q[..., None, :]
    coef = np.concatenate([sec.b * q, sec.a * p - sec.b, sec.a * q - sec.b * p, sec.a], axis=-2)
    return coef @ g


def evaluate_sections(sec: Sections, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Real and imaginary parts of ``Z_i / Z0`` at angular frequencies ``omega`` (rad/s, ``(F,)``).

    Returns two arrays of shape ``(..., K, F)``. With ``w2 = w^2`` each section is
    ``(b + i w a) / (q - w2 + i p w) = [b q + w2 (a p - b) + i w (a q - b p - w2 a)] / g`` where
    ``g = |q - w2 + i p w|^2 = w2^2 + (p^2 - 2 q) w2 + q^2``: one real reciprocal per section and
    frequency, then one real matrix product sums the sections of every output.
    """
    omega = np.asarray(omega, dtype=float)
    w2 = omega * omega
    m = _section_sums(sec, omega)
    k = sec.a.shape[-2]
    re = m[..., :k, :] + w2 * m[..., k : 2 * k, :]
    im = omega * (m[..., 2 * k : 3 * k, :] - w2 * m[..., 3 * k :, :])
    return re, im


def evaluate_magnitude(sec: Sections, omega: np.ndarray) -> np.ndarray:
    """``|Z_i| / Z0`` at ``omega`` (rad/s, ``(F,)``), shape ``(..., K, F)``; the in-place form of
    ``np.abs(re + 1j im)`` from :func:`evaluate_sections`."""
    omega = np.asarray(omega, dtype=float)
    w2 = omega * omega
    m = _section_sums(sec, omega)
    k = sec.a.shape[-2]
    re, c2, c3, c4 = (m[..., i * k : (i + 1) * k, :] for i in range(4))
    c2 *= w2
    re += c2  # b q + w2 (a p - b)
    c4 *= w2
    c3 -= c4  # (a q - b p) - w2 a, times w below
    re *= re
    c3 *= c3
    c3 *= w2
    re += c3
    return np.sqrt(re, out=re)


def _check_points(f: np.ndarray) -> np.ndarray:
    """Indices of two grid frequencies at which every modal answer is compared with the plain solve."""
    return np.unique(np.array([len(f) // 3, len(f) - 1]))


def _modal(system: SystemMatrices, f: np.ndarray, dofs: tuple[str, ...]):
    """Flattened system, output indices, sections and the mask of designs that need the plain solve."""
    missing = [d for d in dofs if d not in system.dofs]
    if missing:
        raise HavmjError(f"unknown DOF {missing[0]!r} (model has {', '.join(system.dofs)})")
    idx = [system.dofs.index(d) for d in dofs]
    flat = _flatten(system)
    sec = sections(flat, tuple(idx))
    fc = f[_check_points(f)]
    re, im = evaluate_sections(sec, 2 * np.pi * fc)
    modal = np.swapaxes(re + 1j * im, -1, -2)  # (N, 2, K)
    exact = frequency_response(flat, fc).response[..., idx]
    err = np.abs(modal - exact) / np.maximum(np.abs(exact), np.finfo(float).tiny)
    bad = ~sec.ok | ~np.all(err <= CHECK_RTOL, axis=(-1, -2))
    return flat, idx, sec, bad


def _plain(flat: SystemMatrices, bad: np.ndarray, f: np.ndarray, idx: list[int]) -> np.ndarray:
    sub = SystemMatrices(*(x[bad] for x in (flat.M, flat.C, flat.K, flat.kb, flat.cb)), flat.dofs, flat.roles)
    return np.swapaxes(frequency_response(sub, f).response[..., idx], -1, -2)  # (B, K, F)


@dataclass(frozen=True)
class OutputResponse:
    """Complex ``Z_i / Z0`` (m/m) of the chosen DOFs: ``response`` ``(..., F, K)``, the layout of
    ``analytics.hbm.FrequencyResponse``; ``n_fallback`` designs were recomputed by the plain solve."""

    freq_hz: np.ndarray
    response: np.ndarray
    dofs: tuple[str, ...]
    n_fallback: int

    def __iter__(self):
        return iter((self.freq_hz, self.response))


def output_response(
    system: SystemMatrices, freq_hz: np.ndarray | list[float] | float, dofs: tuple[str, ...]
) -> OutputResponse:
    """Steady-state complex amplitudes of ``dofs`` per unit base amplitude, by pole-residue expansion.

    Parameters
    ----------
    system : system matrices with optional leading design axes, ``(..., n, n)``; ``system.dofs``
        names the DOFs.
    freq_hz : frequencies in Hz, ``(F,)``.
    dofs : names of the ``K`` output DOFs.

    Returns
    -------
    OutputResponse with ``response`` of shape ``(..., F, K)``, equal to
    ``analytics.hbm.frequency_response(system, freq_hz).dof(d)`` for each ``d`` to rounding error.
    """
    f = check_frequencies(freq_hz)
    flat, idx, sec, bad = _modal(system, f, tuple(dofs))
    re, im = evaluate_sections(sec, 2 * np.pi * f)
    Z = re + 1j * im  # (N, K, F)
    if bad.any():
        Z[bad] = _plain(flat, bad, f, idx)
    Z = np.swapaxes(Z, -1, -2).reshape(*system.M.shape[:-2], len(f), len(idx))
    return OutputResponse(f, Z, tuple(dofs), int(bad.sum()))


def output_magnitude(
    system: SystemMatrices, freq_hz: np.ndarray | list[float] | float, dofs: tuple[str, ...]
) -> tuple[np.ndarray, int]:
    """Transmissibility ``|Z_i| / Z0`` (m/m) of ``dofs``, shape ``(..., K, F)`` (outputs before
    frequencies, ready to integrate over the last axis), and how many designs fell back to the plain
    solve. The hot path of the glove optimisation."""
    f = check_frequencies(freq_hz)
    flat, idx, sec, bad = _modal(system, f, tuple(dofs))
    mag = evaluate_magnitude(sec, 2 * np.pi * f)
    if bad.any():
        mag[bad] = np.abs(_plain(flat, bad, f, idx))
    return mag.reshape(*system.M.shape[:-2], len(idx), len(f)), int(bad.sum())


def _flatten(system: SystemMatrices) -> SystemMatrices:
    n = system.n_dof
    return SystemMatrices(
        system.M.reshape(-1, n, n),
        system.C.reshape(-1, n, n),
        system.K.reshape(-1, n, n),
        system.kb.reshape(-1, n),
        system.cb.reshape(-1, n),
        system.dofs,
        system.roles,
    )
