"""Cross-validation: MuJoCo's steady state against the exact harmonic balance (and solve_ivp).

For every DOF ``i`` and frequency ``f`` the error is the relative error of the complex amplitude,
``|Z_mujoco - Z_hbm| / |Z_hbm|``, which bounds both the magnitude and the phase error. A mechanism
passes when the largest error is within ``tolerance`` (default 1e-4); with ``solve_ivp=True`` the
independent ``scipy`` integration (``analytics.time_domain.steady_state``) must pass too.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from analytics.hbm import frequency_grid, frequency_response
from analytics.time_domain import steady_state as ivp_steady_state
from havmj.errors import HavmjError, check_integer, check_number
from havmj.mechanism import Mechanism
from havmj.simulate import steady_state

#: Default largest relative error of the complex amplitude, for every DOF and frequency.
TOLERANCE = 1e-4

#: The default validation grid ``(fmin, fmax, df)`` in Hz: the paper's band, one multisine run.
DEFAULT_GRID_HZ = (5.0, 500.0, 5.0)
#: ``DEFAULT_GRID_HZ`` as frequencies, Hz, shape ``(100,)``.
DEFAULT_FREQS_HZ = frequency_grid(*DEFAULT_GRID_HZ)


def relative_error(z: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``|z - reference| / |reference|`` elementwise (complex amplitudes of the same shape)."""
    return np.abs(z - reference) / np.abs(reference)


@dataclass(frozen=True)
class Validation:
    """Result of ``validate``. Arrays have shape ``(F, n)`` (frequency, DOF); amplitudes are complex,
    per unit base amplitude (m/m); ``*_error`` are relative errors against ``hbm``."""

    model: str
    freq_hz: np.ndarray
    dofs: tuple[str, ...]
    mujoco: np.ndarray
    hbm: np.ndarray
    mujoco_error: np.ndarray
    tolerance: float
    solve_ivp: np.ndarray | None = None
    solve_ivp_error: np.ndarray | None = None
    timestep: float = 0.0
    settling_time: float = 0.0
    steps: int = 0
    runs: int = 0
    mujoco_seconds: float = 0.0
    solve_ivp_seconds: float = 0.0
    integrator: str = "RK4"

    @property
    def max_rel_error(self) -> float:
        """Largest MuJoCo-vs-HBM relative error over every DOF and frequency."""
        return float(np.max(self.mujoco_error))

    @property
    def passed(self) -> bool:
        ok = self.max_rel_error <= self.tolerance
        if self.solve_ivp_error is not None:
            ok = ok and float(np.max(self.solve_ivp_error)) <= self.tolerance
        return bool(ok)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form: ``model, freq_hz, dofs, max_rel_error, per_dof, tolerance, passed`` (MuJoCo
        vs HBM), plus the simulation settings and, if run, ``solve_ivp`` with its own errors."""
        out: dict[str, Any] = {
            "model": self.model,
            "freq_hz": self.freq_hz,
            "dofs": list(self.dofs),
            "max_rel_error": self.max_rel_error,
            "per_dof": {d: self.mujoco_error[:, i] for i, d in enumerate(self.dofs)},
            "tolerance": self.tolerance,
            "passed": self.passed,
            "mujoco": {
                "integrator": self.integrator,
                "timestep_s": self.timestep,
                "settling_time_s": self.settling_time,
                "steps": self.steps,
                "runs": self.runs,
                "wall_time_s": self.mujoco_seconds,
            },
        }
        if self.solve_ivp_error is not None:
            out["solve_ivp"] = {
                "max_rel_error": float(np.max(self.solve_ivp_error)),
                "per_dof": {d: self.solve_ivp_error[:, i] for i, d in enumerate(self.dofs)},
                "wall_time_s": self.solve_ivp_seconds,
            }
        return out

    def table(self) -> str:
        """A text table: per frequency, the relative error of every DOF (MuJoCo vs HBM)."""
        head = f"{'freq_hz':>9}  " + "  ".join(f"{d:>9}" for d in self.dofs) + f"  {'max':>9}"
        if self.solve_ivp_error is not None:
            head += f"  {'ivp_max':>9}"
        lines = [
            f"model {self.model}: relative error |Z_mujoco - Z_hbm| / |Z_hbm| per DOF "
            f"({self.integrator}, dt = {self.timestep:g} s, settling {self.settling_time:.3g} s, "
            f"{self.steps} steps)",
            head,
        ]
        for j, f in enumerate(self.freq_hz):
            row = f"{f:9.4g}  " + "  ".join(f"{e:9.2e}" for e in self.mujoco_error[j])
            row += f"  {self.mujoco_error[j].max():9.2e}"
            if self.solve_ivp_error is not None:
                row += f"  {self.solve_ivp_error[j].max():9.2e}"
            lines.append(row)
        verdict = "PASSED" if self.passed else "FAILED"
        lines.append(f"max relative error {self.max_rel_error:.3e} (tolerance {self.tolerance:g}): {verdict}")
        if self.solve_ivp_error is not None:
            lines.append(f"solve_ivp max relative error {float(np.max(self.solve_ivp_error)):.3e}")
        return "\n".join(lines) + "\n"


def validate(
    mech: Mechanism,
    freq_hz: np.ndarray | list[float] | float,
    *,
    tolerance: float = TOLERANCE,
    solve_ivp: bool = False,
    method: str = "multisine",
    timestep: float | None = None,
    progress: Callable[[str, int, int], None] | None = None,
) -> Validation:
    """Compare MuJoCo (and optionally solve_ivp) with HBM for every DOF at ``freq_hz`` (Hz, > 0).

    ``method`` and ``timestep`` are passed to ``havmj.simulate.steady_state``; ``progress`` is
    called as ``progress(stage, done, total)`` with stage ``"mujoco"`` or ``"solve_ivp"``.
    """
    check_number(tolerance, "tolerance", "(relative)")

    def tick(stage):
        return None if progress is None else (lambda done, total: progress(stage, done, total))

    ss = steady_state(mech, freq_hz, method=method, timestep=timestep, progress=tick("mujoco"))
    hbm = frequency_response(mech, ss.freq_hz).response
    ivp = ivp_err = None
    ivp_seconds = 0.0
    if solve_ivp:
        t0 = time.perf_counter()
        rows = []
        for j, f in enumerate(ss.freq_hz):
            rows.append(ivp_steady_state(mech, float(f)))
            if progress is not None:
                progress("solve_ivp", j + 1, ss.freq_hz.size)
        ivp = np.array(rows)
        ivp_err = relative_error(ivp, hbm)
        ivp_seconds = time.perf_counter() - t0
    return Validation(
        mech.name,
        ss.freq_hz,
        mech.dofs,
        ss.response,
        hbm,
        relative_error(ss.response, hbm),
        float(tolerance),
        ivp,
        ivp_err,
        ss.timestep,
        ss.settling_time,
        ss.steps,
        ss.runs,
        ss.wall_time,
        ivp_seconds,
    )


def validate_one(item: Mechanism | str | Path, freq_hz: np.ndarray | list[float], **kwargs: Any) -> Any:
    """``validate`` for a mechanism (a ``Validation``); for an MJCF file path, the file as it stands,
    with its own time step, integrator and control history (a ``FileValidation``, see
    ``havmj.mjcf_validate.validate_as_is``)."""
    if isinstance(item, Mechanism):
        return validate(item, freq_hz, **kwargs)
    from havmj.mjcf_validate import validate_as_is

    return validate_as_is(item, freq_hz, **kwargs)


def validate_many(
    mechs: Sequence[Mechanism | str | Path],
    freq_hz: np.ndarray | list[float],
    *,
    workers: int = 1,
    **kwargs: Any,
) -> list[Any]:
    """``validate`` for many mechanisms (e.g. every design of a Pareto front), in input order; an
    item that is a path is an MJCF file, validated as it stands (``validate_one``: a
    ``FileValidation`` instead of a ``Validation``).

    With ``workers > 1`` the mechanisms are spread over that many processes with dask (each MuJoCo
    run is single-threaded, so processes, not threads, scale). ``kwargs`` go to ``validate``
    (no ``progress``: it does not cross processes).
    """
    check_integer(workers, "workers", 1)
    if "progress" in kwargs:
        raise HavmjError("validate_many: progress callbacks are not supported")
    if workers == 1 or len(mechs) < 2:
        return [validate_one(m, freq_hz, **kwargs) for m in mechs]
    import dask

    tasks = [dask.delayed(validate_one)(m, freq_hz, **kwargs) for m in mechs]
    return list(dask.compute(*tasks, scheduler="processes", num_workers=min(workers, len(mechs))))
