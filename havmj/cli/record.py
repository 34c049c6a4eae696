"""``havmj record``: simulate a model and log the motion to the rerun viewer or an .rrd file."""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import time
from pathlib import Path

from havmj.cli import common
from havmj.errors import HavmjError
from havmj.hand_arm import model


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None


def register(sub) -> None:
    p = common.add_command(
        sub,
        "record",
        "simulate MODEL under base excitation and log it to rerun: 3D scene (bodies, springs, dampers), "
        "displacements of every DOF (m) over time (s), FRF (|Z|/Z0 over Hz) and a viewer layout",
        run_record,
    )
    common.add_model(p)
    p.add_argument("--freq", type=_number, required=True, metavar="HZ", help="driving frequency, Hz")
    p.add_argument("--duration", type=_number, default=2.0, metavar="S", help="simulated time from rest, s")
    p.add_argument(
        "--amplitude",
        type=_number,
        default=1e-5,
        metavar="M",
        help="base displacement amplitude Z0 in z(t) = Z0 cos(2 pi f t), m",
    )
    p.add_argument(
        "--rate",
        type=_number,
        default=None,
        metavar="HZ",
        help="logging (sample) rate, Hz; None: 1000 Hz, or 20 samples per period if that is more",
    )
    p.add_argument(
        "--scale",
        type=_number,
        default=None,
        metavar="X",
        help="displacement magnification in the 3D scene; None: the 1-2-5 value drawing the "
        "largest motion as 6-15 mm",
    )
    p.add_argument(
        "--compare",
        choices=("bare",),
        default=None,
        help="with MODEL 'gloved': also simulate the bare hand below it and log the relative "
        "transmissibility gloved/bare",
    )
    sink = p.add_mutually_exclusive_group(required=True)
    sink.add_argument(
        "--out", metavar="FILE.rrd", default=None, help="write a recording; open it with 'rerun FILE.rrd'"
    )
    sink.add_argument("--spawn", action="store_true", help="open the rerun viewer and stream to it")


def viewer_executable() -> str | None:
    """The ``rerun`` viewer: on PATH, else next to this Python (an unactivated virtualenv)."""
    found = shutil.which("rerun")
    if found is None:
        candidate = Path(sys.executable).parent / "rerun"
        found = str(candidate) if candidate.exists() else None
    return found


def _check(args: argparse.Namespace) -> None:
    from havmj.record import check_inputs

    check_inputs(args.freq, args.duration, args.amplitude, args.rate, args.scale)
    if args.compare is not None and args.model != "gloved":
        raise HavmjError(f"--compare {args.compare}: needs MODEL 'gloved', got {args.model!r}")
    if args.out is not None and Path(args.out).suffix != ".rrd":
        raise HavmjError(f"--out: expected a .rrd file name, got {args.out!r}")


def run_record(args: argparse.Namespace) -> int:
    import rerun as rr

    from havmj.record import APPLICATION_ID, record

    _check(args)
    mech = common.mechanism(args)
    compare = model(args.compare, args.params) if args.compare is not None else None
    rec = rr.RecordingStream(APPLICATION_ID)
    if args.out is not None:
        out = Path(args.out)
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            rec.save(out)
        except (OSError, RuntimeError) as exc:
            raise HavmjError(f"--out {args.out!r}: cannot write: {exc}") from None
    else:
        if sys.platform.startswith("linux") and not (
            os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
        ):
            raise HavmjError(
                "--spawn: no display (DISPLAY and WAYLAND_DISPLAY unset); write --out FILE.rrd instead"
            )
        try:
            rr.spawn(recording=rec, executable_path=viewer_executable())
        except RuntimeError as exc:
            raise HavmjError(f"--spawn: cannot start the rerun viewer: {str(exc).splitlines()[0]}") from None
    sink = "--out" if args.out is not None else "--spawn"
    start = time.perf_counter()
    done = record(
        rec,
        mech,
        args.freq,
        duration=args.duration,
        amplitude=args.amplitude,
        rate_hz=args.rate,
        scale=args.scale,
        compare=compare,
    )
    try:
        rec.flush()
    except RuntimeError as exc:
        raise HavmjError(f"{sink}: the recording was not delivered: {str(exc).splitlines()[0]}") from None
    finally:
        rec.disconnect()
    where = f"wrote {args.out}" if args.out is not None else "sent to the rerun viewer"
    print(
        f"{where}: {mech.name}{' vs ' + compare.name if compare else ''} at {args.freq:g} Hz, "
        f"{len(done.response.t)} samples over {done.response.t[-1]:g} s, displacement x {done.scale:g} "
        f"({time.perf_counter() - start:.2f} s)",
        file=sys.stderr,
    )
    return 0
