"""Time responses and steady-state amplitude fitting, shared by every time-domain solver.

Convention (as in ``analytics.hbm``): a DOF in steady state moves as ``Re(Z e^{i w t})``, so a fit
of ``a cos(w t) + b sin(w t)`` gives ``Z = a - i b``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from havmj.errors import HavmjError


@dataclass(frozen=True)
class TimeResponse:
    """A simulated motion: DOF displacements ``z`` of shape ``(T, n)`` in m at times ``t`` (s,
    shape ``(T,)``), with the base motion ``zb`` of shape ``(T,)`` in m."""

    t: np.ndarray
    z: np.ndarray
    zb: np.ndarray
    dofs: tuple[str, ...]

    def dof(self, name: str) -> np.ndarray:
        """Displacement of one DOF in m, shape ``(T,)``."""
        if name not in self.dofs:
            raise HavmjError(f"unknown DOF {name!r} (has {', '.join(self.dofs)})")
        return self.z[:, self.dofs.index(name)]


def fit_harmonics(t: np.ndarray, y: np.ndarray, freq_hz: np.ndarray | float) -> np.ndarray:
    """Least-squares complex amplitudes of ``y`` at the given frequencies.

    Parameters
    ----------
    t : sample times in s, shape ``(T,)``.
    y : samples, shape ``(T, ...)``.
    freq_hz : frequencies in Hz, shape ``(F,)``; each > 0.

    Returns
    -------
    Complex amplitudes of shape ``(F, ...)``, with ``y(t) ~ sum_j Re(Z_j e^{i w_j t})``.
    """
    t = np.asarray(t, dtype=float)
    f = np.array(freq_hz, dtype=float, ndmin=1)
    if np.any(f <= 0):
        raise HavmjError(f"fit: frequencies must be > 0 Hz, got {f[f <= 0][0]!r}")
    phase = 2 * np.pi * t[:, None] * f[None, :]
    basis = np.concatenate([np.cos(phase), np.sin(phase)], axis=1)
    y = np.asarray(y, dtype=float)
    coef, *_ = np.linalg.lstsq(basis, y.reshape(len(t), -1), rcond=None)
    n = len(f)
    Z = coef[:n] - 1j * coef[n:]
    return Z.reshape((n, *y.shape[1:]))


def settling_time(decay_rate: float, tolerance: float = 1e-9) -> float:
    """Time in s for a transient decaying as ``exp(-decay_rate t)`` to fall below ``tolerance``."""
    if not decay_rate > 0:
        raise HavmjError(f"settling time: the slowest mode must decay (rate > 0 1/s), got {decay_rate!r}")
    return float(np.log(1 / tolerance) / decay_rate)
