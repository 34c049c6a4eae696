"""The end-to-end job behind ``havmj figures``, ``havmj report`` and ``havmj demo``.

It only composes the spokes: MJCF generation (``havmj.mjcf``), cross-validation (``havmj.validate``),
the Pareto optimisation (``analytics.optimize``), the rerun recording (``havmj.record``), the figures
(``havmj.figures``) and the report (``havmj.report``). Each step reports to a ``Steps`` callback so
that the CLI can show progress.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from analytics.optimize import OptimizeResult
from havmj import figures as fig
from havmj.hand_arm import GLOVE_PARAMETERS, GLOVED, PARAMETER_SETS, TABLE1, model
from havmj.mechanism import Mechanism
from havmj.validate import Validation, validate

#: Dense MuJoCo validation grid (Hz) and the sparser one also checked with solve_ivp.
DENSE_HZ = np.arange(5.0, 500.0 + 1e-9, 5.0)
SPARSE_HZ = np.array([1.0, 4.5, 10.0, 50.8, 100.0, 200.0, 350.0, 500.0])

Step = Callable[[str], None]


def builtin_models() -> dict[str, Mechanism]:
    """The models every report shows: bare and gloved (table1) and the paper's optimum glove."""
    return {
        "bare": model("bare"),
        "gloved": model("gloved"),
        "gloved-paper-optimum": model("gloved", "paper-optimum"),
    }


@dataclass
class Results:
    """What the figures and the report are made of."""

    dense: list[Validation] = field(default_factory=list)
    sparse: list[Validation] = field(default_factory=list)
    optimisation: OptimizeResult | None = None
    summary: dict[str, Any] | None = None
    timings: dict[str, float] = field(default_factory=dict)

    def knee_glove(self) -> dict[str, float] | None:
        if self.optimisation is None:
            return None
        return self.optimisation.design(self.optimisation.knee)


def run_validations(models: dict[str, Mechanism], results: Results, step: Step) -> None:
    """MuJoCo vs HBM on ``DENSE_HZ`` and, with solve_ivp as well, on ``SPARSE_HZ``, for each model."""
    t0 = time.perf_counter()
    for name, mech in models.items():
        step(f"validate {name}: MuJoCo vs HBM at {DENSE_HZ.size} frequencies")
        results.dense.append(validate(mech, DENSE_HZ))
        step(f"validate {name}: MuJoCo and solve_ivp vs HBM at {SPARSE_HZ.size} frequencies")
        results.sparse.append(validate(mech, SPARSE_HZ, solve_ivp=True))
    results.timings["validation_s"] = time.perf_counter() - t0


def run_optimisation(
    out: Path, results: Results, step: Step, quiet: bool = False, validate_front: bool = False
) -> None:
    """The default optimisation, written as ``out/pareto.csv``, ``summary.json``, ``pareto.png``;
    with ``validate_front`` every front design is also checked in MuJoCo (two dask processes)."""
    from havmj.cli.optimize import run_with_progress, write_outputs

    step("optimise the glove (NSGA-II, pop 100, 200 generations, 1 Hz grid)")
    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    results.optimisation = run_with_progress(quiet=quiet)
    if validate_front:
        step(f"validate every front design in MuJoCo ({len(results.optimisation.F)} designs, 2 processes)")
    summary = write_outputs(results.optimisation, out, validate_front=validate_front, workers=2)
    results.summary = json.loads(json.dumps(summary, default=_jsonable))
    results.timings["optimisation_s"] = time.perf_counter() - t0


def _jsonable(x: Any) -> Any:
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(type(x))


def render_figures(
    out: Path, results: Results, step: Step, *, dpi: float = 110, svg: bool = True
) -> dict[str, tuple[Path, str]]:
    """Every figure as PNG (and SVG) in ``out``; returns ``{key: (png path, caption)}``."""
    made: dict[str, tuple[Path, str]] = {}

    def put(key: str, figure, caption: str) -> None:
        png, *_ = fig.save(figure, out, key, ("png", "svg") if svg else ("png",), dpi=dpi)
        made[key] = (png, caption)

    step("figure 2: time responses from rest (MuJoCo, solve_ivp, HBM)")
    put(
        "fig2_time_response",
        fig.plot_time_responses(fig.time_response_data([model("bare"), model("gloved")])),
        "Fig. 2: finger and palm motion from rest at 20 Hz without and with the Table 1 glove; MuJoCo "
        "and solve_ivp converge onto the harmonic-balance steady state.",
    )
    step("figure 3: palm transmissibility with and without gloves")
    put(
        "fig3_palm_transmissibility",
        fig.plot_curves(fig.palm_transmissibility_data(), "Palm transmissibility with and without a glove"),
        "Fig. 3: palm transmissibility |zp|/Z0 of the bare hand and with several gloves: nearly the "
        "same curve, as the paper observes.",
    )
    step("figure 4: parametric study of the relative palm transmissibility")
    put(
        "fig4_parametric_study",
        fig.plot_parametric_study(fig.parametric_study()),
        "Fig. 4: relative palm transmissibility, each glove parameter varied over its optimisation "
        "bounds around the Table 1 glove (mg2 = mg1, mg4 = mg3, mg6 = mg5, k7 = k6, c7 = c6).",
    )
    gloves = {
        "paper's optimum": {p: PARAMETER_SETS["paper-optimum"][p] for p in GLOVE_PARAMETERS},
        "Table 1 glove (Dong et al.)": {p: TABLE1[p] for p in GLOVE_PARAMETERS},
    }
    knee = results.knee_glove()
    if knee is not None:
        gloves = {"havmj knee design": knee, **gloves}
    step("figure 5: relative transmissibility of the optimum gloves")
    put(
        "fig5_relative_transmissibility",
        fig.plot_relative(fig.relative_data(gloves)),
        "Fig. 5: relative finger and palm transmissibility of the paper's optimum, the Table 1 glove"
        + (" and the knee of havmj's Pareto front" if knee is not None else "")
        + " (0-500 Hz, linear axis: the objectives are the areas under these curves).",
    )
    if results.optimisation is not None:
        step("figure: the Pareto front")
        put(
            "pareto_front",
            fig.plot_pareto(results.optimisation),
            "Pareto front of the two areas (Hz): front designs dominating the paper's optimum in green.",
        )
    if results.dense:
        step("figure: MuJoCo vs HBM error over frequency")
        put(
            "validation_error",
            fig.plot_validation_errors(results.dense),
            "Largest relative error of MuJoCo's complex amplitude against the exact harmonic balance, "
            "over every DOF, 5-500 Hz.",
        )
    return made


def write_report(out: Path, results: Results, figures: dict[str, tuple[Path, str]]) -> Path:
    from havmj.report import write_report as write

    extra = {}
    knee = results.knee_glove()
    if knee is not None:
        extra["gloved (havmj knee design)"] = GLOVED.mechanism({**TABLE1, **knee}, name="gloved-knee")
    validation = [v.to_dict() for v in results.dense + results.sparse]
    return write(
        out, figures=figures, validation=validation, optimisation=results.summary, extra_models=extra
    )
