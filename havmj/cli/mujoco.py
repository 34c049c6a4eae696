"""``havmj mjcf | validate``: the MuJoCo side (generated MJCF, simulation cross-checked with HBM)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from havmj.cli import common
from havmj.errors import HavmjError
from havmj.hand_arm import MODELS, provenance


def register(sub) -> None:
    p = common.add_command(
        sub,
        "mjcf",
        "write the MuJoCo MJCF model of a mechanism (SI units, RK4, base excitation by actuators)",
        run_mjcf,
        description="Write the MuJoCo MJCF model of MODEL to -o FILE (or stdout), or with --all DIR "
        "every built-in model file and its scene.xml (what `make models` runs).",
    )
    p.add_argument(
        "model", metavar="MODEL", nargs="?", default=None,
        help="'bare' (4 DOF), 'gloved' (6 DOF) or the path of a mechanism TOML file",
    )  # fmt: skip
    common.add_params(p)
    p.add_argument(
        "--timestep", type=float, default=None, help="RK4 time step in s (default: from the modes)"
    )
    p.add_argument("-o", "--output", metavar="FILE", default=None, help="write to FILE instead of stdout")
    p.add_argument("--all", metavar="DIR", default=None, help="write every built-in model and scene into DIR")

    p = common.add_command(
        sub,
        "validate",
        "compare MuJoCo's steady-state complex amplitudes with the exact HBM solution for every DOF; "
        "exit 1 when the relative error exceeds the tolerance",
        run_validate,
    )
    common.add_model(p)
    common.add_grid(p, fmin=5.0, fmax=500.0, df=5.0)
    p.add_argument("--tolerance", type=float, default=1e-4, help="largest relative error |dZ|/|Z| allowed")
    p.add_argument(
        "--method", choices=("multisine", "sine"), default="multisine",
        help="one multisine run for all frequencies, or one single-sine run per frequency",
    )  # fmt: skip
    p.add_argument(
        "--timestep", type=float, default=None, help="RK4 time step in s (default: from the modes)"
    )
    p.add_argument("--solve-ivp", action="store_true", help="also compare scipy solve_ivp with HBM (slower)")
    common.add_output(p, ("table", "json"))


def run_mjcf(args: argparse.Namespace) -> int:
    from havmj import mjcf

    if args.all is not None:
        if args.model is not None or args.output is not None or args.params is not None:
            raise HavmjError("--all DIR writes every built-in model; give no MODEL, --params or -o with it")
        for path in mjcf.write_all(args.all):
            print(f"wrote {path}", file=sys.stderr)
        return 0
    if args.model is None:
        raise HavmjError("MODEL: give a model (bare, gloved or a mechanism TOML file) or --all DIR")
    mech = common.mechanism(args)
    source = provenance(args.params) if args.model in MODELS else f"mechanism file {Path(args.model).name}"
    common.emit(mjcf.to_xml(mech, timestep=args.timestep, provenance=source), args.output)
    return 0


def run_validate(args: argparse.Namespace) -> int:
    from havmj.validate import validate

    mech = common.mechanism(args)
    freqs = common.frequencies(args)
    with _progress() as progress:
        result = validate(
            mech,
            freqs,
            tolerance=args.tolerance,
            solve_ivp=args.solve_ivp,
            method=args.method,
            timestep=args.timestep,
            progress=progress,
        )
    text = common.to_json(result.to_dict()) if args.format == "json" else result.table()
    common.emit(text, args.output)
    return 0 if result.passed else 1


class _progress:
    """A rich progress bar on stderr (only when stderr is a terminal)."""

    def __enter__(self):
        from rich.console import Console
        from rich.progress import Progress

        console = Console(stderr=True)
        self._bar = Progress(console=console, transient=True, disable=not console.is_terminal)
        self._bar.__enter__()
        self._tasks: dict[str, int] = {}
        return self

    def __call__(self, stage: str, done: int, total: int) -> None:
        if stage not in self._tasks:
            label = "MuJoCo runs" if stage == "mujoco" else "solve_ivp frequencies"
            self._tasks[stage] = self._bar.add_task(label, total=total)
        self._bar.update(self._tasks[stage], completed=done)

    def __exit__(self, *exc):
        return self._bar.__exit__(*exc)
