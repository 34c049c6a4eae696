"""The dask.distributed engine: a real scheduler and two workers started as separate processes on
127.0.0.1, a job run through the address equal to the serial run, Ctrl-C ending a long job
promptly, and no process left behind."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import psutil
import pytest
from processes import ROOT, all_processes, dask_cli, free_port, stop_all, wait_for_workers

from analytics.glove.hands import HAND_PARAMETERS, glove_on_hands
from havmj.engine import Engine, chunk_size, run
from havmj.errors import HavmjError
from havmj.hand_arm import PAPER_OPTIMUM, TABLE1, model
from havmj.mujoco.validation import validate, validate_many


def rows(m) -> np.ndarray:
    return np.stack([m.area_palm, m.area_finger, m.peak_palm, m.peak_finger, m.peak_freq_palm_hz], axis=-1)


def test_scheduler_and_two_workers_on_localhost_equal_the_serial_run():
    """`dask scheduler` and two `dask worker` processes (random free ports, no dashboard, one
    thread each): MuJoCo validations and a 3000-hand population run through the address give the
    serial results exactly, in input order; afterwards every process is gone."""
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    scheduler = dask_cli("scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")
    procs = [scheduler]
    try:
        for _ in range(2):
            worker = ("worker", address, "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1")
            procs.append(dask_cli(*worker))
        wait_for_workers(address, 2)
        started = all_processes(procs)
        assert len(started) >= 5  # scheduler, two nannies, two worker processes

        mechs = [model("bare"), model("gloved", "paper-optimum")]
        f = [20.0, 240.0]
        seen = []
        remote = validate_many(mechs, f, scheduler=address, progress=lambda d, t: seen.append(d))
        assert [v.model for v in remote] == [m.name for m in mechs] and seen[-1] == len(mechs)
        for v, m in zip(remote, mechs, strict=True):
            # to round-off: BLAS kernels may block their sums by thread count and batch size
            np.testing.assert_allclose(v.mujoco, validate(m, f, method="transient").mujoco, rtol=1e-12)

        rng = np.random.default_rng(5)
        n = 3000
        person = [p for p in HAND_PARAMETERS if p not in ("mH", "ks", "cs")]
        hands = {p: TABLE1[p] * rng.lognormal(0.0, 0.15, n) for p in person}
        gloves = np.stack([PAPER_OPTIMUM, PAPER_OPTIMUM * 1.2])
        with Engine(address) as engine:
            assert engine.n_workers == 2
            parts = engine.map_slices(
                glove_on_hands, {"hands": _HandRows(hands)}, item_seconds=2e-4, static={"gloves": gloves}
            )
        assert len(parts) > 2  # the work was really split
        from distributed import Client

        with Client(address) as client:  # a caller's own client (e.g. dask-gateway's) is left open
            with Engine(client) as engine:
                assert engine.map(abs, [-3, 4, -5], chunk=1) == [3, 4, 5]
            assert client.status == "running"
        joined = np.concatenate([rows(m) for m in parts], axis=1)
        np.testing.assert_allclose(joined, rows(glove_on_hands(hands, gloves)), rtol=1e-12)
    finally:
        alive = stop_all(procs)  # scheduler, nannies and their worker processes at once (fastest)
    assert alive == []
    assert all(p.poll() is not None for p in procs)


class _HandRows:
    """A dict of equal-length arrays that slices row-wise (for ``Engine.map_slices``)."""

    def __init__(self, arrays: dict[str, np.ndarray]) -> None:
        self.arrays = arrays

    def __len__(self) -> int:
        return len(next(iter(self.arrays.values())))

    def __getitem__(self, s: slice) -> dict[str, np.ndarray]:
        return {k: v[s] for k, v in self.arrays.items()}


# The job starts with Python's own SIGINT handler, as under a terminal: a suite launched in the
# background by a shell without job control inherits SIGINT ignored, and Python keeps that.
LONG_JOB = """
import signal, sys, time
signal.signal(signal.SIGINT, signal.default_int_handler)
from havmj.engine import Engine

def tick(done, total):
    if done == 1:
        print("started", flush=True)

try:
    with Engine(workers=2) as engine:
        engine.map(time.sleep, [0.25] * 4000, chunk=1, progress=tick)
except KeyboardInterrupt:
    print("interrupted", file=sys.stderr)
    sys.exit(130)
"""


def test_ctrl_c_ends_a_long_job_promptly_and_leaves_no_process():
    """SIGINT to the whole process group (what a terminal's Ctrl-C does) while a local cluster
    runs a long job: exit 130 within a few seconds, and every worker process is gone."""
    with subprocess.Popen(
        [sys.executable, "-c", LONG_JOB],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
        start_new_session=True,
    ) as proc:
        try:
            line = proc.stdout.readline()
            assert line.strip() == "started", proc.stderr.read()
            children = psutil.Process(proc.pid).children(recursive=True)
            assert len(children) >= 2  # the two worker processes (and multiprocessing's tracker)
            t0 = time.monotonic()
            os.killpg(proc.pid, signal.SIGINT)
            try:
                code = proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                pytest.fail(f"no exit 30 s after SIGINT; stderr: {proc.stderr.read()[-2000:]}")
            elapsed = time.monotonic() - t0
            err = proc.stderr.read()
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
    assert code == 130 and elapsed < 10, (code, elapsed)
    assert "interrupted" in err
    _, alive = psutil.wait_procs(children, timeout=5)
    assert alive == []


def test_a_scheduler_that_dies_mid_job_is_one_line_not_a_defect(caplog):
    """The scheduler is killed while its worker runs a job: the caller gets one ``HavmjError``
    naming the address (the CLI's exit 2), within seconds, no traceback is logged (the client's
    cancelled reconnection logs one), and no process is left."""
    import logging
    import threading

    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    procs = [dask_cli("scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")]
    try:
        procs.append(dask_cli("worker", address, "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1"))
        wait_for_workers(address, 1)
        started = threading.Event()

        def tick(done, total):
            started.set()

        threading.Thread(target=lambda: started.wait(60) and procs[0].kill(), daemon=True).start()
        t0 = time.monotonic()
        with pytest.raises(HavmjError, match=f"lost the connection to {address}"), Engine(address) as engine:
            engine.map(time.sleep, [0.05] * 2000, chunk=1, progress=tick)
        assert time.monotonic() - t0 < 30
        assert not [
            r for r in caplog.records if r.levelno >= logging.ERROR and r.name.startswith("distributed")
        ]
    finally:
        alive = stop_all(procs)
    assert alive == []


def test_chunk_size_rule():
    assert chunk_size(100_000, 2, 1e-4) == 3000  # 0.3 s of work per task
    assert chunk_size(10_000, 2, 1e-4) == 1250  # ... but at least 4 tasks per worker
    assert chunk_size(100, 2, 1.0) == 1
    assert chunk_size(0, 2, 1.0) == 1


def test_serial_run_and_bad_settings():
    seen = []
    assert run(abs, [-1, 2, -3], workers=1, progress=lambda d, t: seen.append((d, t))) == [1, 2, 3]
    assert seen == [(1, 3), (2, 3), (3, 3)]
    with pytest.raises(HavmjError, match="workers"):
        Engine(workers=0)
    with pytest.raises(HavmjError, match="scheduler"):
        Engine("localhost")
    with pytest.raises(HavmjError, match="cannot connect"):
        Engine(f"tcp://127.0.0.1:{free_port()}", connect_timeout=0.3).start()


class _InterruptedInDel:
    """An object whose finaliser raises KeyboardInterrupt, as a Ctrl-C landing in a ``__del__`` of
    dask's objects does: Python reports it to ``sys.unraisablehook`` instead of raising it."""

    def __del__(self):
        raise KeyboardInterrupt


def test_an_interrupt_lost_in_a_finaliser_still_ends_the_job():
    """A KeyboardInterrupt where Python ignores exceptions (a finaliser, during the job, in the main
    thread) ends the job at the next point that can raise, instead of being lost while the job
    runs on; the hook is removed again afterwards."""
    hook = sys.unraisablehook
    seen = []

    def tick(done, total):
        seen.append(done)
        if done == 3:
            _InterruptedInDel()  # collected at once: its KeyboardInterrupt is unraisable

    with Engine(workers=2) as engine, pytest.raises(KeyboardInterrupt):
        engine.map(time.sleep, [0.02] * 400, chunk=1, progress=tick)
    assert 3 <= max(seen) < 400
    assert sys.unraisablehook is hook
