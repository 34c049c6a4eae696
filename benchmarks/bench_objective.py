"""Objective evaluation of the glove optimisation: designs x frequencies per second.

Three ways to get the gloved palm and finger response of a population on the 0-500 Hz, 1 Hz grid,
timed in the same run on the same designs:

- plain baseline: one ``numpy.linalg.solve`` per design per frequency (a Python double loop);
- batched solve: ``analytics.hbm.frequency_response`` (one stacked ``np.linalg.solve``);
- havmj: ``GloveProblem.areas`` (batched assembly + eigendecomposition + pole-residue evaluation
  of zp, zf, relative transmissibility and trapezoid areas, i.e. the whole objective).

Then the wall time of the default optimisation (NSGA-II, pop 100, 200 generations, 1 Hz grid).
Targets: >= 100x the plain baseline, < 3 s for the default run.
"""

from __future__ import annotations

import time

import numpy as np

from analytics.hbm import frequency_grid, frequency_response
from analytics.optimize import GloveProblem, OptimizeSettings, optimize
from havmj.hand_arm import GLOVE_LOWER, GLOVE_UPPER, GLOVED, glove_parameters


def _best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def plain_baseline(system, f: np.ndarray, idx: list[int]) -> np.ndarray:
    """One ``np.linalg.solve`` per design per frequency; ``(N, F, K)`` complex."""
    n_designs = system.M.shape[0]
    out = np.empty((n_designs, f.size, len(idx)), complex)
    for i in range(n_designs):
        M, C, K, kb, cb = system.M[i], system.C[i], system.K[i], system.kb[i], system.cb[i]
        for j, fj in enumerate(f):
            w = 2 * np.pi * fj
            out[i, j] = np.linalg.solve(K - w * w * M + 1j * w * C, kb + 1j * w * cb)[idx]
    return out


def main() -> None:
    f = frequency_grid(0, 500, 1)
    rng = np.random.default_rng(0)
    X = GLOVE_LOWER + rng.random((100, 14)) * (GLOVE_UPPER - GLOVE_LOWER)
    problem = GloveProblem(f)
    system = GLOVED.matrices(glove_parameters(X))
    idx = [system.dofs.index("zp"), system.dofs.index("zf")]

    n_plain = 10  # the double loop is slow: time it on 10 designs
    sub = type(system)(
        *(a[:n_plain] for a in (system.M, system.C, system.K, system.kb, system.cb)), system.dofs
    )
    problem.areas(X)  # warm-up
    # Interleaved, best of each: a load spike from another process hits both sides alike.
    t_plain = t_batched = t_fast = np.inf
    for _ in range(3):
        t_plain = min(t_plain, _best(lambda: plain_baseline(sub, f, idx), 1))
        t_batched = min(t_batched, _best(lambda: frequency_response(system, f), 1))
        t_fast = min(t_fast, _best(lambda: problem.areas(X), 5))

    rate_plain = n_plain * f.size / t_plain
    rate_batched = len(X) * f.size / t_batched
    rate_fast = len(X) * f.size / t_fast
    print(f"designs x frequencies per second ({f.size} frequencies, 6-DOF gloved model):")
    print(f"  plain, one np.linalg.solve per design per frequency: {rate_plain:12.4g} /s")
    print(f"  batched np.linalg.solve (analytics.hbm):             {rate_batched:12.4g} /s")
    print(f"  havmj objective (pole-residue, areas included):      {rate_fast:12.4g} /s")
    print(f"  speed ratio havmj / plain:   {rate_fast / rate_plain:8.1f}x (target >= 100x)")
    print(f"  speed ratio havmj / batched: {rate_fast / rate_batched:8.1f}x")

    optimize(OptimizeSettings(pop=20, gens=2))  # imports and first-call costs out of the timing
    walls = [optimize().wall_time_s for _ in range(3)]
    print(
        f"default optimisation (nsga2, pop 100, 200 generations, 20000 evaluations, 1 Hz grid): "
        f"best {min(walls):.2f} s, median {float(np.median(walls)):.2f} s of 3 (target < 3 s)"
    )


if __name__ == "__main__":
    main()
