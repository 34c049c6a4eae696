"""``havmj optimize``: Pareto optimisation of the 14 glove parameters (paper Eqs. 22-24)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

from analytics.optimize import (
    ALGORITHMS,
    BOUNDS_HELP,
    OBJECTIVES,
    TABLE1_GLOVE,
    OptimizeResult,
    Progress,
    check_settings,
    load_bounds,
    optimize,
    paper_bounds,
    recheck,
)
from havmj.cli import common
from havmj.errors import HavmjError
from havmj.figures import plot_pareto
from havmj.hand_arm import GLOVE_PARAMETERS, GLOVED, PAPER_OPTIMUM, parameters, unit

DESCRIPTION = (
    """\
Find the Pareto front of the 14 glove parameters {mg1..mg6 (kg), k4..k7 (N/m), c4..c7 (N s/m)}
minimising the areas (Hz) under the palm (zp) and finger (zf) relative transmissibility curves
over FMIN..FMAX Hz, on Table 1's hand (or the hand of --params), with pymoo. Writes into --out:
  pareto.csv    one row per non-dominated design: the 14 parameters (SI units in the header),
                area_palm and area_finger (Hz)
  summary.json  settings, seed, wall time, evaluations, hypervolume and its reference point (Hz),
                the areas of the paper's optimum and of Table 1's glove, how many front designs
                dominate the paper's optimum, the extreme and knee designs, and a re-check of the
                front (plain-solver areas, the knee's natural frequencies and peaks)
  pareto.png    the front with the paper's optimum, Table 1's glove and the knee marked
Same seed, same front. Progress goes to stderr.

"""
    + BOUNDS_HELP
)

#: Column header of each glove parameter in ``pareto.csv``.
UNIT_TAGS = {"kg": "kg", "N/m": "N_per_m", "N s/m": "N_s_per_m"}


def column(name: str) -> str:
    """``pareto.csv`` header of a glove parameter, e.g. ``k4_N_per_m``."""
    return f"{name}_{UNIT_TAGS[unit(name)]}"


def register(sub) -> None:
    p = sub.add_parser(
        "optimize",
        help="Pareto optimisation of the glove (areas under the relative palm and finger curves, Hz)",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.set_defaults(run=run_optimize)
    common.add_params(p)
    p.add_argument("--algorithm", choices=ALGORITHMS, default="nsga2", help="pymoo algorithm (default nsga2)")
    p.add_argument("--pop", type=int, default=100, help="population size (default 100)")
    p.add_argument("--gens", type=int, default=200, help="number of generations (default 200)")
    p.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    p.add_argument("--fmin", type=float, default=0.0, help="first frequency of the grid, Hz (default 0)")
    p.add_argument("--fmax", type=float, default=500.0, help="last frequency of the grid, Hz (default 500)")
    p.add_argument("--df", type=float, default=1.0, help="grid step, Hz (default 1)")
    p.add_argument(
        "--bounds", metavar="FILE", default=None, help="TOML bounds file (format below; default: the paper's)"
    )
    p.add_argument(
        "--out", metavar="DIR", default="out/optimize", help="output folder (default out/optimize)"
    )
    p.add_argument(
        "--validate-knee",
        action="store_true",
        help="also simulate the knee design in MuJoCo (havmj.validate) at its peak frequencies and at "
        "100 Hz and FMAX, and record the errors against the exact solution in summary.json",
    )
    p.add_argument(
        "--validate-front",
        action="store_true",
        help="simulate every front design in MuJoCo at 5-500 Hz (step 5 Hz) against the exact solution; "
        "writes front_validation.csv and its summary into summary.json",
    )
    p.add_argument("--workers", type=int, default=2, help="processes for --validate-front (dask; default 2)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress display")


def run_optimize(args: argparse.Namespace) -> int:
    bounds = load_bounds(args.bounds) if args.bounds is not None else paper_bounds()
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise HavmjError(f"--out {args.out!r}: cannot create: {exc.strerror or exc}") from None
    result = run_with_progress(
        quiet=args.quiet,
        pop=args.pop,
        gens=args.gens,
        seed=args.seed,
        fmin=args.fmin,
        fmax=args.fmax,
        df=args.df,
        bounds=bounds,
        algorithm=args.algorithm,
        hand=parameters(args.params),
    )
    write_outputs(
        result,
        out,
        validate_knee=args.validate_knee,
        validate_front=args.validate_front,
        workers=args.workers,
        hand=args.params or "table1",
    )
    if not args.quiet:
        print(
            f"{len(result.F)} designs on the front, {result.n_dominating} dominate the paper's optimum "
            f"({result.paper_optimum_F[0]:.2f}, {result.paper_optimum_F[1]:.2f}) Hz; hypervolume "
            f"{result.hypervolume:.1f} Hz^2; {result.n_evals} evaluations in {result.wall_time_s:.2f} s",
            file=sys.stderr,
        )
        print(f"wrote {out / 'pareto.csv'}, {out / 'summary.json'}, {out / 'pareto.png'}", file=sys.stderr)
    return 0


def write_outputs(
    result: OptimizeResult,
    out: Path,
    *,
    validate_knee: bool = False,
    validate_front: bool = False,
    workers: int = 2,
    hand: str = "table1",
) -> dict[str, Any]:
    """Write ``pareto.csv``, ``summary.json`` and ``pareto.png`` (and ``front_validation.csv``) into
    ``out``; returns the summary."""
    check = recheck(result)
    validation = _validate_knee(result, check) if validate_knee else None
    summary = summarize(result, check, validation, hand)
    if validate_front:
        summary["front_validation"] = _validate_front(result, out / "front_validation.csv", workers)
    _write(out / "pareto.csv", pareto_csv(result))
    _write(out / "summary.json", common.to_json(summary))
    try:
        plot_pareto(result).savefig(out / "pareto.png", dpi=120)
    except OSError as exc:
        raise HavmjError(f"--out: cannot write {str(out / 'pareto.png')!r}: {exc.strerror or exc}") from None
    return summary


def run_with_progress(quiet: bool = False, **kwargs: Any) -> OptimizeResult:
    """``analytics.optimize.optimize(**kwargs)`` with a rich progress bar on stderr."""
    check_settings(
        *(kwargs.get(k, d) for k, d in (("pop", 100), ("gens", 200), ("seed", 1))),
        *(kwargs.get(k, d) for k, d in (("fmin", 0.0), ("fmax", 500.0), ("df", 1.0))),
        kwargs.get("algorithm", "nsga2"),
    )
    if quiet:
        return optimize(**kwargs)
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn
    from rich.progress import Progress as Bar

    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("{task.fields[status]}"),
    )
    with Bar(*columns, console=Console(stderr=True), transient=False) as bar:
        task = bar.add_task(
            f"optimize ({kwargs.get('algorithm', 'nsga2')})", total=kwargs.get("gens", 200), status=""
        )

        def report(p: Progress) -> None:
            status = (
                f"evals {p.n_evals}  best palm {p.best[0]:.1f} Hz  best finger {p.best[1]:.1f} Hz  "
                f"HV {p.hypervolume:.0f} Hz^2"
            )
            bar.update(task, completed=p.generation, status=status)

        return optimize(**kwargs, progress=report)


def _design(result: OptimizeResult, row: int) -> dict[str, Any]:
    return {
        "row": row,
        "params": result.design(row),
        "area_palm": result.F[row, 0],
        "area_finger": result.F[row, 1],
    }


def summarize(
    result: OptimizeResult,
    check: dict[str, Any],
    validation: dict[str, Any] | None = None,
    hand: str = "table1",
) -> dict[str, Any]:
    """The ``summary.json`` content (areas in Hz, hypervolume in Hz^2, parameters in SI units)."""
    f = result.freq_hz
    knee = {**_design(result, result.knee), **{k: v for k, v in check["knee"].items() if k != "row"}}
    return {
        "units": {
            "area": "Hz (integral of relative transmissibility over frequency)",
            "hypervolume": "Hz^2",
            "params": {p: unit(p) for p in GLOVE_PARAMETERS},
        },
        "settings": {
            "algorithm": result.algorithm,
            "pop": result.pop,
            "gens": result.gens,
            "seed": result.seed,
            "fmin_hz": f[0],
            "fmax_hz": f[-1],
            "df_hz": f[1] - f[0],
            "n_freq": f.size,
            "bounds_source": result.bounds.source,
            "bounds": result.bounds.to_dict(),
            "hand": hand,
        },
        "seed": result.seed,
        "wall_time_s": result.wall_time_s,
        "n_evals": result.n_evals,
        "n_fallback_plain_solve": result.n_fallback,
        "objectives": list(OBJECTIVES),
        "hypervolume": {
            "value": result.hypervolume,
            "ref_point": result.ref_point,
            "ref_point_meaning": "areas of a glove with relative transmissibility 1 at every frequency",
        },
        "n_front": len(result.F),
        "paper_optimum": {
            "area_palm": result.paper_optimum_F[0],
            "area_finger": result.paper_optimum_F[1],
            "params": dict(zip(GLOVE_PARAMETERS, PAPER_OPTIMUM.tolist(), strict=True)),
        },
        "table1_glove": {
            "area_palm": result.table1_F[0],
            "area_finger": result.table1_F[1],
            "params": dict(zip(GLOVE_PARAMETERS, TABLE1_GLOVE.tolist(), strict=True)),
            "note": "outside the optimisation bounds (ERRATA point 6)",
        },
        "n_dominating_paper_optimum": result.n_dominating,
        "dominating_rows": np.flatnonzero(result.dominating),
        "extremes": {name: _design(result, row) for name, row in result.extremes.items()},
        "knee": knee,
        "recheck": {"max_rel_area_error_vs_plain_solve": check["max_rel_area_error"]},
        "knee_validation": validation,
    }


def pareto_csv(result: OptimizeResult) -> str:
    """``pareto.csv``: the 14 parameters (SI units in the header) and the two areas (Hz) per design."""
    header = [column(p) for p in GLOVE_PARAMETERS] + list(OBJECTIVES)
    cols = [result.X[:, i] for i in range(len(GLOVE_PARAMETERS))] + [result.F[:, 0], result.F[:, 1]]
    return common.to_csv(header, cols)


def _validate_knee(result: OptimizeResult, check: dict[str, Any]) -> dict[str, Any]:
    """MuJoCo validation of the knee design (``havmj.validate``) at its peak frequencies, 100 Hz, FMAX."""
    try:
        from havmj.validate import validate
    except ImportError as exc:
        raise HavmjError(f"--validate-knee: havmj.validate is not available ({exc})") from None
    knee = check["knee"]
    f = result.freq_hz
    freqs = {knee["palm_peak_freq_hz"], knee["finger_peak_freq_hz"], 100.0, float(f[-1])}
    freqs = sorted(x for x in freqs if 0 < x <= f[-1])
    mech = GLOVED.mechanism(result.parameters(result.knee), name="gloved-knee")
    return validate(mech, freqs).to_dict()


#: Frequencies (Hz) of --validate-front: one multisine MuJoCo run per design.
FRONT_VALIDATION_HZ = np.arange(5.0, 500.0 + 1e-9, 5.0)


def _validate_front(result: OptimizeResult, path: Path, workers: int) -> dict[str, Any]:
    """MuJoCo vs exact HBM for every front design, over ``workers`` processes; writes ``path``."""
    import time

    from havmj.validate import TOLERANCE, validate_many

    t0 = time.perf_counter()
    mechs = [GLOVED.mechanism(result.parameters(i), name=f"gloved-front-{i}") for i in range(len(result.F))]
    checks = validate_many(mechs, FRONT_VALIDATION_HZ, workers=workers)
    errors = np.array([v.max_rel_error for v in checks])
    f = FRONT_VALIDATION_HZ
    _write(
        path,
        common.to_csv(
            ["row", "area_palm", "area_finger", "max_rel_error"],
            [np.arange(len(errors)), result.F[:, 0], result.F[:, 1], errors],
        ),
    )
    return {
        "n_designs": len(errors),
        "freq_hz": [float(f[0]), float(f[-1])],
        "max_rel_error": float(errors.max()),
        "tolerance": TOLERANCE,
        "all_passed": bool(np.all(errors <= TOLERANCE)),
        "workers": workers,
        "wall_time_s": time.perf_counter() - t0,
    }


def _write(path: Path, text: str) -> None:
    try:
        path.write_text(text)
    except OSError as exc:
        raise HavmjError(f"--out: cannot write {str(path)!r}: {exc.strerror or exc}") from None
