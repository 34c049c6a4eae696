"""``havmj figures | report | demo``: the paper's figures, the HTML report and the one-command demo."""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from havmj.cli import common
from havmj.errors import HavmjError


def register(sub) -> None:
    p = common.add_command(
        sub,
        "figures",
        "render the paper's Figs. 2-5, the Pareto front and the MuJoCo-vs-HBM error (PNG and SVG)",
        run_figures,
    )
    p.add_argument("--out", metavar="DIR", default="out/figures", help="output folder")
    p.add_argument("--dpi", type=float, default=110, help="resolution of the PNG files, dots per inch")
    p.add_argument("--no-svg", action="store_true", help="write PNG files only")
    p = common.add_command(
        sub,
        "report",
        "write a self-contained HTML report: models, parameters (SI units), natural frequencies (Hz), "
        "validation table, figures, Pareto front vs the paper's optimum, errata",
        run_report,
    )
    p.add_argument(
        "--out", metavar="DIR", default="out", help="output folder (report.html, figures/, optimize/)"
    )
    p = common.add_command(
        sub,
        "demo",
        "the main job: generate the MJCF models, validate them against the exact solution, optimise "
        "the glove, record the vibrating hand for rerun, render the figures and write the report",
        run_demo,
    )
    p.add_argument("--out", metavar="DIR", default="out", help="output folder")


class _Steps:
    """Numbered progress lines on stderr (rich), with the time each step took."""

    def __init__(self) -> None:
        from rich.console import Console

        self.console = Console(stderr=True, highlight=False)
        self.n = 0
        self.t = time.perf_counter()
        self.start = self.t

    def __call__(self, what: str) -> None:
        now = time.perf_counter()
        self.n += 1
        self.console.print(f"[dim]{now - self.start:6.1f} s[/dim]  [bold]{self.n:2d}[/bold]  {what}")
        self.t = now


def _folder(path: str) -> Path:
    out = Path(path)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise HavmjError(f"--out {path!r}: cannot create: {exc.strerror or exc}") from None
    return out


def _analyse(step, *, optimise_into: Path):
    from havmj import pipeline

    results = pipeline.Results()
    pipeline.run_validations(pipeline.builtin_models(), results, step)
    pipeline.run_optimisation(optimise_into, results, step, quiet=True)
    return results


def run_figures(args: argparse.Namespace) -> int:
    from havmj import pipeline

    if not 0 < args.dpi <= 1000:
        raise HavmjError(f"--dpi: must be in (0, 1000] dots per inch, got {args.dpi!r}")
    out = _folder(args.out)
    step = _Steps()
    with tempfile.TemporaryDirectory() as scratch:
        results = _analyse(step, optimise_into=Path(scratch))
    made = pipeline.render_figures(out, results, step, dpi=args.dpi, svg=not args.no_svg)
    print(f"wrote {len(made)} figures into {out}", file=sys.stderr)
    return 0


def run_report(args: argparse.Namespace) -> int:
    from havmj import pipeline

    out = _folder(args.out)
    step = _Steps()
    results = _analyse(step, optimise_into=out / "optimize")
    made = pipeline.render_figures(out / "figures", results, step)
    path = pipeline.write_report(out, results, made)
    print(f"wrote {path}", file=sys.stderr)
    return 0


def run_demo(args: argparse.Namespace) -> int:
    from havmj import mjcf, pipeline
    from havmj.cli import main

    out = _folder(args.out)
    step = _Steps()
    step("generate the MJCF models (MjSpec) into mjcf/")
    written = mjcf.write_all(out / "mjcf")
    results = pipeline.Results()
    pipeline.run_validations(pipeline.builtin_models(), results, step)
    pipeline.run_optimisation(out / "optimize", results, step, validate_front=True)
    step("record the gloved and the bare hand at 60 Hz for rerun")
    rrd = out / "hand.rrd"
    code = main(
        ["record", "gloved", "--freq", "60", "--duration", "1", "--compare", "bare", "--out", str(rrd)]
    )
    if code:
        raise HavmjError(f"record: failed with exit code {code}")
    made = pipeline.render_figures(out / "figures", results, step)
    report = pipeline.write_report(out, results, made)

    s = results.summary or {}
    worst = max(v.max_rel_error for v in results.dense + results.sparse)
    ivp = max(float(v.solve_ivp_error.max()) for v in results.sparse)
    front = s.get("front_validation") or {}
    passed = all(v.passed for v in results.dense + results.sparse) and bool(front.get("all_passed"))
    lines = [
        "",
        f"havmj demo done in {time.perf_counter() - step.start:.1f} s. Results in {out}/:",
        f"  mjcf/           {len(written)} MuJoCo files "
        f"(view: python -m mujoco.viewer --mjcf {out}/mjcf/scene.xml)",
        f"  validation      MuJoCo vs exact HBM, worst relative error {worst:.2e} "
        f"(solve_ivp {ivp:.2e}), tolerance 1e-4: {'PASSED' if passed else 'FAILED'}",
        f"  optimize/       Pareto front of {s.get('n_front')} gloves; {s.get('n_dominating_paper_optimum')} "
        "dominate the paper's optimum (pareto.csv, summary.json, pareto.png)",
        "                  every front design in MuJoCo: worst relative error "
        f"{front.get('max_rel_error', 0):.2e} (front_validation.csv): "
        f"{'PASSED' if front.get('all_passed') else 'FAILED'}",
        f"  hand.rrd        rerun recording (open: rerun {rrd})",
        f"  figures/        {len(made)} figures, PNG and SVG",
        f"  report.html     everything above in one page ({report})",
    ]
    print("\n".join(lines))
    return 0 if passed else 1
