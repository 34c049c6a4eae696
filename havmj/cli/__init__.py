"""The ``havmj`` command line. Each command lives in a module of this package with a
``register(subparsers)`` function; ``main`` turns every ``HavmjError`` into a one-line message and
exit code 2."""

from __future__ import annotations

import argparse
import importlib
import sys

from havmj.errors import HavmjError

#: Command modules, in the order ``havmj --help`` lists them.
COMMAND_MODULES = (
    "havmj.cli.analytic",
    "havmj.cli.mujoco",
    "havmj.cli.optimize",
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
    return int(code or 0)


if __name__ == "__main__":
    sys.exit(main())
