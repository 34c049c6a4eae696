"""Start-up time of the ``havmj`` command line against a bare interpreter (issue 21 item 5).

Target: ``havmj --help``, ``havmj models`` and a refusal of bad input that needs no computation
answer in under ``TARGET_S`` = 0.3 s on the 2-core project machine. They load no numpy (nor MuJoCo,
numba, dask, matplotlib, rerun: ``tests/cli/test_startup.py`` checks ``sys.modules``); a command
imports those when it runs, after its checks. Each command is started ``REPEATS`` times as a fresh
process, interleaved with the baseline ``python -c pass`` and with ``python -c "import numpy"``
(what every start paid before, for comparison), so that a change of load hits all alike; the median
wall time of each is printed, with its ratio to the baseline measured in the same run and the
margin to the target. The machine may be shared: compare the ratios, and read the absolute times
with the load average printed beside them.

Two rounds: with bytecode caches, as an installed havmj runs (``PYTHONPYCACHEPREFIX`` a temporary
folder, written by one warm-up run of each command, so the source tree stays clean), and as this
process's environment starts them (with ``PYTHONDONTWRITEBYTECODE=1``, as on the project machine,
every start compiles havmj's modules from source).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time

REPEATS = 11
TARGET_S = 0.3
BASELINE = "python -c pass"
COMMANDS = {
    BASELINE: [sys.executable, "-c", "pass"],
    'python -c "import numpy"': [sys.executable, "-c", "import numpy"],
    "havmj --help": [sys.executable, "-m", "havmj", "--help"],
    "havmj models": [sys.executable, "-m", "havmj", "models"],
    "havmj frf gloved --fmax -1 (refused)": [sys.executable, "-m", "havmj", "frf", "gloved", "--fmax", "-1"],
    "havmj frf nosuch (refused)": [sys.executable, "-m", "havmj", "frf", "nosuch"],
    "havmj optimize --help": [sys.executable, "-m", "havmj", "optimize", "--help"],
    "havmj optimize --pop 0 (refused)": [sys.executable, "-m", "havmj", "optimize", "--pop", "0"],
    "havmj population --n 0 (refused)": [sys.executable, "-m", "havmj", "population", "--n", "0"],
    "havmj iso10819 --level nan (refused)": [sys.executable, "-m", "havmj", "iso10819", "--level", "nan"],
    "havmj exposure --hours -1 (refused)": [
        sys.executable, "-m", "havmj", "exposure", "--tool", "grinder-illustrative", "--hours", "-1",
    ],
    "havmj fit --data missing.csv (refused)": [
        sys.executable, "-m", "havmj", "fit", "gloved", "--data", "missing.csv", "--free", "k2",
    ],
    "havmj validate missing.xml (refused)": [sys.executable, "-m", "havmj", "validate", "missing.xml"],
    "havmj record --sweep bad (refused)": [
        sys.executable, "-m", "havmj", "record", "gloved", "--sweep", "bad", "--out", "never-written.rrd",
    ],
}  # fmt: skip
#: The commands the target applies to.
TARGETED = tuple(name for name in COMMANDS if name.startswith("havmj"))


def _wall(argv: list[str], env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False, env=env)
    return time.perf_counter() - t0


def _round(title: str, env: dict[str, str]) -> None:
    times: dict[str, list[float]] = {name: [] for name in COMMANDS}
    load_before = os.getloadavg()[0]
    for _ in range(REPEATS):  # interleaved, so that a load change hits every command alike
        for name, argv in COMMANDS.items():
            times[name].append(_wall(argv, env))
    load_after = os.getloadavg()[0]
    median = {name: statistics.median(t) for name, t in times.items()}
    base = median[BASELINE]
    print(
        f"CLI start-up {title}: median of {REPEATS} fresh processes (s), ratio to '{BASELINE}' measured "
        f"in the same run; target {TARGET_S:g} s (load average {load_before:.1f} -> {load_after:.1f} on "
        f"{os.cpu_count()} cores)"
    )
    for name, seconds in median.items():
        verdict = ""
        if name in TARGETED:
            verdict = "  within target" if seconds < TARGET_S else f"  ABOVE the {TARGET_S:g} s target"
        best = min(times[name])
        print(f"  {name:44s} {seconds:7.3f} s  x{seconds / base:5.1f}  (best {best:.3f} s){verdict}")
    above_base = max(median[n] for n in TARGETED) - base
    print(f"  slowest targeted command: {above_base:.3f} s above '{BASELINE}'")


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="havmj-bench-pycache-") as cache:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = cache
        for argv in COMMANDS.values():  # the warm-up run writes the bytecode caches
            _wall(argv, env)
        _round("with bytecode caches (as installed)", env)
    if os.environ.get("PYTHONDONTWRITEBYTECODE"):
        _round("without bytecode caches (PYTHONDONTWRITEBYTECODE set here)", dict(os.environ))


if __name__ == "__main__":
    main()
