"""The response-curve recording (havmj.record.curve): read back from the .rrd, every point of the
traced curve is in one stable or unstable piece, on the ``freq`` timeline, with its first harmonic;
the sweeps with their jumps and period-2 orbits; and ``havmj frf --branches --rrd``."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import replace

import numpy as np
import pytest
from rerun.chunk import RrdReader

from analytics.solvers.branches import stable_steady_state, trace_branch
from havmj import record as R
from havmj.errors import HavmjError
from havmj.mechanism import Mechanism
from havmj.report.plots import RESPONSE_CURVE_FILE

Z0, H = 2e-3, 3


def read(path) -> tuple[set[str], dict[str, tuple[np.ndarray, np.ndarray]]]:
    """Static entities, and per temporal entity its ``freq`` sequence (mHz) and scalars."""
    static, cols = set(), defaultdict(lambda: ([], []))
    for chunk in RrdReader(path).store().stream():
        if chunk.is_static:
            static.add(str(chunk.entity_path))
            continue
        b = chunk.to_record_batch()
        seq, val = cols[str(chunk.entity_path)]
        seq += b.column(R.FREQ_TIMELINE).to_pylist()
        val += [v[0] for v in b.column("Scalars:scalars").to_pylist()]
    out = {}
    for k, (s, v) in cols.items():
        order = np.argsort(s, kind="stable")
        out[k] = (np.asarray(s)[order], np.asarray(v)[order])
    return static, out


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    mech = Mechanism.load(RESPONSE_CURVE_FILE)
    branch = trace_branch(mech, 5.0, 11.0, Z0, H, points=100)
    f = np.arange(5.0, 11.01, 0.25)
    sweeps = {d: stable_steady_state(mech, f, Z0, H, sweep=d, points=100) for d in ("up", "down")}
    # two period-2 marks on the downward sweep, to see them logged (the example has none)
    sweeps["down"] = replace(sweeps["down"], period=np.where(np.isin(f, (9.0, 10.0)), 2, 1))
    path = tmp_path_factory.mktemp("curve") / "curve.rrd"
    done = R.write_recording(path, lambda rec: R.record_response_curve(rec, branch, sweeps))
    return branch, sweeps, done, read(path)


def test_curve_pieces_hold_every_point_once(recorded):
    branch, _, done, (static, series) = recorded
    stable = {k: v for k, v in series.items() if k.startswith("/response_curve/a/stable/")}
    unstable = {k: v for k, v in series.items() if k.startswith("/response_curve/a/unstable/")}
    assert sum(s.size for s, _ in stable.values()) == int(branch.stable.sum())
    assert sum(s.size for s, _ in unstable.values()) == int((~branch.stable).sum())
    # the two stable branches and the middle one (cut at the folds too, where it turns back)
    assert len(stable) >= 2 and len(unstable) >= 1 and len(done.pieces) == len(stable) + len(unstable)
    ends = [b for _, b, _ in done.pieces]
    assert [a for a, _, _ in done.pieces] == [0, *ends[:-1]] and ends[-1] == branch.freq_hz.size
    for a, b, ok in done.pieces:
        assert np.all(branch.stable[a:b] == ok)
    want = sorted(zip(np.round(branch.freq_hz * 1000).astype(int), np.abs(branch.first_harmonic[:, 0]),
                      strict=True))  # fmt: skip
    got = sorted((int(s), float(v)) for part in (stable, unstable) for ss, vv in part.values()
                 for s, v in zip(ss, vv, strict=True))  # fmt: skip
    assert [g[0] for g in got] == [w[0] for w in want]
    np.testing.assert_allclose([g[1] for g in got], [w[1] for w in want], rtol=1e-15)
    u_seq = np.concatenate([s for s, _ in unstable.values()])
    folds = np.round(branch.freq_hz[branch.jumps] * 1000)
    assert folds.min() - 60 <= u_seq.min() and u_seq.max() <= folds.max() + 60  # mHz
    assert {k: v.size for k, (v, _) in series.items()} == {f"/{k}": n for k, n in done.rows.items()}
    assert "/info" in static and {f"/response_curve/a/{p}" for p in ("stable/1", "unstable/1")} <= static


def test_sweeps_jumps_and_period_two(recorded):
    _, sweeps, _, (_, series) = recorded
    for name, r in sweeps.items():
        seq, val = series[f"/response_curve/a/sweep_{name}"]
        np.testing.assert_array_equal(seq, np.round(np.sort(r.freq_hz) * 1000))
        np.testing.assert_allclose(val, np.abs(r.first_harmonic[np.argsort(r.freq_hz), 0]), rtol=1e-15)
        jseq, _ = series[f"/response_curve/a/sweep_{name}/jumps"]
        assert jseq.size == r.jumps.sum() == 1
    p_seq, _ = series["/response_curve/a/sweep_down/period_2"]
    assert list(p_seq) == [9000, 10000] and "/response_curve/a/sweep_up/period_2" not in series


def test_pieces_of_a_curve():
    stable = np.array([1, 1, 1, 1, 0, 0, 0, 1, 1], bool)
    fold = np.array([0, 1, 0, 0, 0, 0, 0, 0, 0], bool)
    assert R.curve_pieces(stable, fold) == [(0, 2, True), (2, 4, True), (4, 7, False), (7, 9, True)]
    # a lone point past a fold, as the kinks of the law leave it, joins the piece before it
    assert R.curve_pieces(stable, np.roll(fold, 1)) == [(0, 4, True), (4, 7, False), (7, 9, True)]


def test_bad_input(tmp_path):
    with pytest.raises(HavmjError, match="trace_branch"):
        R.write_recording(tmp_path / "x.rrd", lambda rec: R.record_response_curve(rec, "curve"))
    assert not list(tmp_path.iterdir())


def test_frf_branches_rrd(cli, tmp_path):
    out = tmp_path / "c.rrd"
    code, _, err = cli("frf", str(RESPONSE_CURVE_FILE), "--amplitude", "2e-3", "--harmonics", "3",
                       "--fmin", "5", "--fmax", "11", "--df", "0.5", "--branches", "--rrd", str(out),
                       "-o", str(tmp_path / "c.csv"))  # fmt: skip
    assert code == 0 and "response curve recorded" in err
    _, series = read(out)
    assert {"/response_curve/a/sweep_up/jumps", "/response_curve/a/sweep_down/jumps"} <= set(series)
    assert series["/response_curve/a/sweep_up"][0].size == 13
    bad = str(tmp_path / "x.rrd")
    code, _, err = cli("frf", str(RESPONSE_CURVE_FILE), "--amplitude", "2e-3", "--rrd", bad)
    assert code == 2 and "--rrd: only with --branches" in err and len(err.strip().splitlines()) == 1
