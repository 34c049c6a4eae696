"""Recording speed: ``havmj record`` end to end at its defaults (target: under about 2 s), a 2 s
simulation at 1 kHz, and bulk ``send_columns`` against per-sample ``rr.log``.

Run with ``python -m benchmarks record``. Times are wall-clock seconds on this machine; the end-to-end
runs are separate processes (Python start-up and imports included), the best of a few each, beside
the start-up of a Python that only imports havmj's command line (the plain baseline).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import rerun as rr

from havmj import record as R
from havmj.hand_arm import model


def _stream(folder: Path, name: str) -> rr.RecordingStream:
    rec = rr.RecordingStream("havmj-bench")
    rec.save(folder / f"{name}.rrd")
    return rec


def _close(rec: rr.RecordingStream) -> None:
    rec.flush()
    rec.disconnect()


def per_sample_of(r):
    """A logger of the same time series as ``record.log_motion``, one ``rr.log`` per sample and DOF."""
    return lambda rec: per_sample(rec, r)


def per_sample(rec: rr.RecordingStream, r) -> None:
    """The time series of ``r`` logged one ``rr.log`` call per sample and DOF."""
    columns = [(f"motion/{d}", r.dof(d)) for d in r.dofs] + [("motion/base", r.zb)]
    for i, t in enumerate(r.t):
        rec.set_time(R.TIMELINE, duration=float(t))
        for path, values in columns:
            rec.log(path, rr.Scalars(float(values[i])))


#: End-to-end target for ``havmj record`` at its defaults (s).
TARGET_S = 2.0


def _wall(argv: list[str]) -> float:
    """Wall time (s) of running ``argv`` as a new process; it must succeed."""
    t0 = time.perf_counter()
    subprocess.run(argv, check=True, capture_output=True)
    return time.perf_counter() - t0


def end_to_end(folder: Path, rounds: int = 5) -> None:
    """``havmj record gloved --freq 60 --out x.rrd`` (defaults: 2 s, both views) and its variants,
    each as a fresh process, against Pythons that only import havmj's CLI or its recording module
    (rerun, MuJoCo, numpy). The runs are interleaved over ``rounds`` rounds and the best of each
    kept, so that load from other jobs on the machine hits every variant alike."""
    py = sys.executable
    out = folder / "e2e.rrd"
    record = [py, "-m", "havmj", "record", "gloved"]
    runs = {
        "import havmj.cli (baseline)": [py, "-c", "import havmj.cli"],
        "import havmj.record.drive (baseline: rerun, mujoco)": [py, "-c", "import havmj.record.drive"],
        "havmj record gloved --freq 60 (defaults: --view both)": [*record, "--freq", "60", "--out", str(out)],
        "  --view diagram (no hand view)": [
            *record, "--freq", "60", "--view", "diagram", "--out", str(out)
        ],
        "  --view hand": [*record, "--freq", "60", "--view", "hand", "--out", str(out)],
        "  --compare bare": [*record, "--freq", "60", "--compare", "bare", "--out", str(out)],
        "havmj record gloved --modes": [*record, "--modes", "--out", str(out)],
    }  # fmt: skip
    best = dict.fromkeys(runs, float("inf"))
    sizes = {}
    for _ in range(rounds):
        for name, argv in runs.items():
            best[name] = min(best[name], _wall(argv))
            if "--out" in argv:
                sizes[name] = out.stat().st_size / 1e6
    base = best["import havmj.record.drive (baseline: rerun, mujoco)"]
    for name, wall in best.items():
        extra = f", {sizes[name]:.1f} MB, {wall / base:.1f}x the import baseline" if name in sizes else ""
        if "defaults" in name:
            extra += f" (target < {TARGET_S:g} s: {'met' if wall < TARGET_S else 'NOT met'})"
        print(f"{name}: {wall:.2f} s{extra}")


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        end_to_end(Path(tmp))
    mech = model("gloved")
    freq, duration, rate = 100.0, 2.0, 1000.0
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        t0 = time.perf_counter()
        rec = _stream(folder, "full")
        done = R.record(rec, mech, freq, duration=duration, rate_hz=rate)
        _close(rec)
        total = time.perf_counter() - t0
        t0 = time.perf_counter()
        r = R.simulate(mech, freq, duration, 1e-5, rate)
        sim = time.perf_counter() - t0
        print(
            f"record gloved {freq:g} Hz, {duration:g} s at {rate:g} Hz ({len(done.response.t)} samples, "
            f"{mech.n_dof} DOF): {total:.3f} s total, of which simulation {sim:.3f} s, "
            f"logging {total - sim:.3f} s; file {(folder / 'full.rrd').stat().st_size / 1e6:.1f} MB"
        )
        timings = {}
        for name, log in (("bulk", lambda rec: R.log_motion(rec, mech, r)), ("per-sample", per_sample_of(r))):
            rec = _stream(folder, name)
            t0 = time.perf_counter()
            log(rec)
            _close(rec)
            timings[name] = time.perf_counter() - t0
        n = len(r.t) * (len(r.dofs) + 1)
        print(
            f"time series only ({n} scalars): send_columns {timings['bulk'] * 1e3:.1f} ms, "
            f"per-sample rr.log {timings['per-sample'] * 1e3:.1f} ms, "
            f"ratio per-sample / bulk = {timings['per-sample'] / timings['bulk']:.0f}x"
        )


if __name__ == "__main__":
    main()
