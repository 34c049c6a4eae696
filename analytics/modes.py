"""Modal analysis from the state-space eigenvalues.

With ``x = [z, z']`` the free system is ``x' = A x``, ``A = [[0, I], [-M^-1 K, -M^-1 C]]``. Each
complex pair ``lambda`` gives a natural frequency ``|lambda| / 2 pi`` (Hz) and a damping ratio
``-Re(lambda) / |lambda|``; overdamped real eigenvalues are reported on their own with ratio >= 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from havmj.errors import HavmjError
from havmj.mechanism import Mechanism, SystemMatrices, as_system


def state_matrix(system: Mechanism | SystemMatrices) -> np.ndarray:
    """``A`` of shape ``(..., 2n, 2n)`` for the free system ``x' = A x``, ``x = [z, z']``."""
    s = as_system(system)
    n = s.n_dof
    Minv = np.linalg.inv(s.M)
    batch = s.M.shape[:-2]
    A = np.zeros((*batch, 2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -Minv @ s.K
    A[..., n:, n:] = -Minv @ s.C
    return A


@dataclass(frozen=True)
class Modes:
    """Modes sorted by natural frequency: ``freq_hz`` (Hz), ``damping_ratio`` (-), ``eigenvalues``
    (1/s, the one with ``Im >= 0`` of each pair)."""

    freq_hz: np.ndarray
    damping_ratio: np.ndarray
    eigenvalues: np.ndarray

    def __iter__(self):
        return iter((self.freq_hz, self.damping_ratio))

    @property
    def slowest_decay_rate(self) -> float:
        """Smallest ``-Re(lambda)`` in 1/s: it sets how long transients take to die out."""
        return float(np.min(-self.eigenvalues.real))


def modes(system: Mechanism | SystemMatrices) -> Modes:
    """Natural frequencies and damping ratios of one system (no batch axes)."""
    lam = np.linalg.eigvals(state_matrix(system))
    if not np.all(np.isfinite(lam)):
        raise HavmjError("modes: the eigenvalues are not finite (badly scaled element values)")
    keep = lam[lam.imag >= -1e-12 * np.maximum(1.0, np.abs(lam))]
    keep = keep[np.argsort(np.abs(keep), kind="stable")]
    mag = np.abs(keep)
    if np.any(mag == 0):
        raise HavmjError(
            "modes: a zero eigenvalue (a body free to drift: no stiffness path to ground or base)"
        )
    return Modes(mag / (2 * np.pi), -keep.real / mag, keep)


def natural_frequencies(system: Mechanism | SystemMatrices) -> np.ndarray:
    """Natural frequencies in Hz, ascending, shape ``(n_modes,)``."""
    return modes(system).freq_hz
