"""The ``havmj`` command line. Each command lives in a module of this package with a
``register(subparsers)`` function. ``main`` turns every ``HavmjError`` into a one-line message and
exit code 2; exit code 1 is a failed check (validation beyond its tolerance), 130 an interrupt
(Ctrl-C), 141 a closed stdout, and 3 a defect in havmj (one line; ``HAVMJ_DEBUG=1`` shows the
traceback)."""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import traceback
from pathlib import Path

from havmj.errors import HavmjError

#: Command modules, in the order ``havmj --help`` lists them.
COMMAND_MODULES = (
    "havmj.cli.analytic",
    "havmj.cli.iso",
    "havmj.cli.mujoco",
    "havmj.cli.optimize",
    "havmj.cli.population",
    "havmj.cli.record",
    "havmj.cli.report",
)

DESCRIPTION = """\
havmj: hand-arm vibration models with and without an anti-vibration glove, solved exactly by
harmonic balance and simulated in MuJoCo. Units are SI everywhere: masses in kg, stiffness in N/m,
damping in N s/m, displacements in m, time in s; frequencies are given and printed in Hz.
"""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="havmj", description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--version", action="version", version=f"havmj {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


def _version() -> str:
    from havmj import __version__

    return __version__


def flag_names(parser: argparse.ArgumentParser, command: str) -> dict[str, str]:
    """``{dest: option}`` of a command's options, e.g. ``{"pop": "--pop", "model": "MODEL"}``."""
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    out = {}
    for action in sub.choices[command]._actions:
        if action.option_strings:
            out[action.dest] = max(action.option_strings, key=len)
        elif action.dest != "help":
            out[action.dest] = action.metavar or action.dest.upper()
    return out


def as_flags(message: str, flags: dict[str, str]) -> str:
    """A library message that starts with a parameter name (``pop: ...``) restated with the flag the
    user typed (``--pop: ...``); other messages unchanged."""
    head, sep, rest = message.partition(":")
    name = head.split(" ")[0]
    if sep and name in flags:
        return flags[name] + head[len(name) :] + sep + rest
    return message


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``havmj`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        code = args.run(args)
    except HavmjError as exc:
        message = as_flags(str(exc), flag_names(parser, args.command))
        print(f"havmj {args.command}: error: {message}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("havmj: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader of stdout went away (``havmj models | head -1``): stop quietly, like other
        # Unix tools, with the status of a process ended by SIGPIPE.
        _detach_stdout()
        return 141
    except Exception as exc:  # a defect in havmj, not bad input: one line, the traceback on request
        if os.environ.get("HAVMJ_DEBUG"):
            raise
        where = traceback.extract_tb(exc.__traceback__)[-1]
        print(
            f"havmj {args.command}: internal error: {type(exc).__name__}: {' '.join(str(exc).split())} "
            f"(at {Path(where.filename).name}:{where.lineno}; HAVMJ_DEBUG=1 shows the traceback; "
            "please report it)",
            file=sys.stderr,
        )
        return 3
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        _detach_stdout()
        return 141
    return int(code or 0)


def _detach_stdout() -> None:
    """Point stdout at /dev/null so that Python's exit-time flush does not fail again."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())


if __name__ == "__main__":
    sys.exit(main())
