"""``havmj optimize``: Pareto optimisation of the 14 glove parameters (paper Eqs. 22-24)."""

from __future__ import annotations

import argparse
import sys

from analytics.optimize import ALGORITHMS, BOUNDS_HELP, DEFAULTS, OptimizeSettings, load_bounds
from havmj import outputs
from havmj.cli import common, progress

DESCRIPTION = (
    """\
Find the Pareto front of the 14 glove parameters {mg1..mg6 (kg), k4..k7 (N/m), c4..c7 (N s/m)}
minimising the areas (Hz) under the palm (zp) and finger (zf) relative transmissibility curves
over FMIN..FMAX Hz, on Table 1's hand (or the hand of --params), with pymoo. Writes into --out:
  pareto.csv    one row per non-dominated design: the 14 parameters (SI unit in each column
                name, e.g. k4_N_per_m) and area_palm_Hz, area_finger_Hz
  summary.json  settings, seed, wall time, evaluations, hypervolume and its reference point (Hz),
                the areas of the paper's optimum and of Table 1's glove, how many front designs
                dominate the paper's optimum, the extreme and knee designs, and a re-check of the
                front (plain-solver areas, the knee's natural frequencies and peaks)
  pareto.png    the front with the paper's optimum, Table 1's glove and the knee marked
The files are replaced together only when the run succeeds. Same seed, same front. Progress goes
to stderr.

"""
    + BOUNDS_HELP
)


def register(sub) -> None:
    p = sub.add_parser(
        "optimize",
        help="Pareto optimisation of the glove (areas under the relative palm and finger curves, Hz)",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.set_defaults(run=run_optimize)
    common.add_params(p)
    d = DEFAULTS
    p.add_argument(
        "--algorithm", choices=ALGORITHMS, default=d.algorithm, help=f"pymoo algorithm ({d.algorithm})"
    )
    p.add_argument("--pop", type=int, default=d.pop, help=f"population size ({d.pop})")
    p.add_argument("--gens", type=int, default=d.gens, help=f"number of generations ({d.gens})")
    p.add_argument("--seed", type=int, default=d.seed, help=f"random seed ({d.seed})")
    p.add_argument("--fmin", type=float, default=d.fmin, help=f"first frequency of the grid, Hz ({d.fmin:g})")
    p.add_argument("--fmax", type=float, default=d.fmax, help=f"last frequency of the grid, Hz ({d.fmax:g})")
    p.add_argument("--df", type=float, default=d.df, help=f"grid step, Hz ({d.df:g})")
    p.add_argument(
        "--bounds", metavar="FILE", default=None, help="TOML bounds file (format below; default: the paper's)"
    )
    p.add_argument("--out", metavar="DIR", default="out/optimize", help="output folder (out/optimize)")
    p.add_argument(
        "--validate-knee",
        action="store_true",
        help="also simulate the knee design in MuJoCo at its peak frequencies and at 100 Hz and FMAX, "
        "and record the errors against the exact solution in summary.json",
    )
    p.add_argument(
        "--validate-front",
        action="store_true",
        help="simulate every front design in MuJoCo at 5-500 Hz (step 5 Hz) against the exact solution; "
        "writes front_validation.csv and its summary into summary.json",
    )
    p.add_argument("--workers", type=int, default=2, help="processes for --validate-front (2)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress display")


def run_optimize(args: argparse.Namespace) -> int:
    from havmj import design

    settings = OptimizeSettings(args.pop, args.gens, args.seed, args.fmin, args.fmax, args.df, args.algorithm)
    settings.check()
    bounds = load_bounds(args.bounds) if args.bounds is not None else None
    outputs.check_folder(args.out)
    with progress.bar(f"optimize ({settings.algorithm})", settings.gens, quiet=args.quiet) as update:
        run = design.run(
            settings,
            bounds=bounds,
            params=args.params,
            validate_knee_design=args.validate_knee,
            validate_front_designs=args.validate_front,
            workers=args.workers,
            progress=lambda p: update(
                p.generation,
                f"evals {p.n_evals}  best palm {p.best[0]:.1f} Hz  best finger {p.best[1]:.1f} Hz  "
                f"HV {p.hypervolume:.0f} Hz^2",
            ),
        )
    written = design.write_outputs(run, args.out)
    r = run.result
    if not args.quiet:
        print(
            f"{len(r.F)} designs on the front, {r.n_dominating} dominate the paper's optimum "
            f"({r.paper_optimum_F[0]:.2f}, {r.paper_optimum_F[1]:.2f}) Hz; hypervolume "
            f"{r.hypervolume:.1f} Hz^2; {r.n_evals} evaluations in {r.wall_time_s:.2f} s",
            file=sys.stderr,
        )
        print(f"wrote {', '.join(str(p) for p in written)}", file=sys.stderr)
    return 0
