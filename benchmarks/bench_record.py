"""Recording speed: a 2 s simulation at 1 kHz, and bulk ``send_columns`` against per-sample ``rr.log``.

Run with ``python -m benchmarks record``. Times are wall-clock seconds on this machine.
"""

from __future__ import annotations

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


def main() -> None:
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
