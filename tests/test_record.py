"""``havmj record``: write rerun recordings, read them back with rerun's own reader, compare with the
simulation and the exact HBM; bad CLI input."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
import rerun as rr
from rerun.chunk import RrdReader

from analytics.hbm import frequency_response, relative_transmissibility
from analytics.time_domain import simulate as reference_simulate
from havmj import record as R
from havmj.cli import main
from havmj.mechanism import LAYOUT_SPACING, Body, Link, Mechanism


class Readback:
    """Every component of an .rrd, by entity: static values and time-sorted temporal columns."""

    def __init__(self, path: Path) -> None:
        reader = RrdReader(path)
        self.blueprints = reader.blueprints()
        self.static: dict[str, dict[str, list]] = defaultdict(dict)
        temporal: dict[str, dict[str, list]] = defaultdict(lambda: defaultdict(list))
        self.chunks: dict[str, int] = defaultdict(int)
        for chunk in reader.store().stream():
            path_ = chunk.entity_path
            batch = chunk.to_record_batch()
            if chunk.is_static:
                for name in batch.schema.names:
                    if ":" in name:
                        self.static[path_][name] = batch.column(name).to_pylist()[-1]
                continue
            self.chunks[path_] += 1
            for name in batch.schema.names:
                if name == R.TIMELINE:
                    ns = batch.column(name).cast(pa.int64()).to_numpy()
                    temporal[path_]["t"].append(ns / 1e9)
                elif ":" in name:
                    temporal[path_][name].extend(batch.column(name).to_pylist())
        self.temporal = {}
        for path_, cols in temporal.items():
            t = np.concatenate(cols.pop("t"))
            order = np.argsort(t, kind="stable")
            self.temporal[path_] = {"t": t[order], **{k: [v[i] for i in order] for k, v in cols.items()}}

    @property
    def entities(self) -> set[str]:
        return set(self.static) | set(self.temporal)

    def scalars(self, path: str) -> tuple[np.ndarray, np.ndarray]:
        cols = self.temporal[path]
        return cols["t"], np.array([v[0] for v in cols["Scalars:scalars"]])

    def centers(self, path: str) -> np.ndarray:
        """Box centers, shape (T, boxes, 3)."""
        return np.array(self.temporal[path]["Boxes3D:centers"])


def write(tmp_path: Path, mech: Mechanism, freq: float, **kw) -> tuple[R.Recorded, Readback]:
    path = tmp_path / "rec.rrd"
    rec = rr.RecordingStream("havmj-test")
    rec.save(path)
    done = R.record(rec, mech, freq, **kw)
    rec.flush()
    rec.disconnect()
    return done, Readback(path)


@pytest.fixture(scope="module")
def compared(tmp_path_factory, gloved, bare):
    return write(tmp_path_factory.mktemp("rrd"), gloved, 60.0, duration=0.3, amplitude=2e-5, compare=bare)


def test_entities_of_a_compared_recording(compared, gloved, bare):
    _, rb = compared
    for prefix, m in (("/", gloved), ("/bare/", bare)):
        for d in (*m.dofs, "base"):
            assert f"{prefix}motion/{d}" in rb.temporal
        for d in m.dofs:
            assert f"{prefix}scene/bodies/{d}" in rb.temporal
            assert f"{prefix}frf/{d}" in rb.static and f"{prefix}frf/{d}/drive" in rb.static
        for link in m.links:
            for part, present in (("spring", link.stiffness > 0), ("damper", link.damping > 0)):
                assert (f"{prefix}scene/links/{link.name}/{part}" in rb.temporal) == present
        assert f"{prefix}scene/anchors/ground" in rb.temporal and f"{prefix}scene/anchors/base" in rb.temporal
    assert {"/relative/palm", "/relative/finger", "/info"} <= rb.entities
    # the gloved model has no k5 = c5 = 0 link, so nothing may be drawn for it
    assert not any("/k5/" in e for e in rb.entities)
    assert len(rb.blueprints) == 1


def test_time_points_and_values_equal_the_simulation(compared, gloved):
    done, rb = compared
    r = done.response
    assert len(r.t) == 0.3 * 1200 + 1  # default rate: 20 samples per period at 60 Hz
    for d in r.dofs:
        t, z = rb.scalars(f"/motion/{d}")
        assert len(t) == len(r.t)
        assert rb.chunks[f"/motion/{d}"] == 1  # one bulk send_columns, not one chunk per sample
        np.testing.assert_allclose(t, r.t, atol=1e-9)  # ns resolution of the duration timeline
        np.testing.assert_array_equal(z, r.dof(d))
    t, zb = rb.scalars("/motion/base")
    np.testing.assert_allclose(
        zb, 2e-5 * np.cos(2 * np.pi * 60.0 * np.arange(len(t)) / 1200.0), rtol=0, atol=1e-15
    )
    # and the logged motion is the hand's: an independent solver (solve_ivp) at the logged times
    ref = reference_simulate(gloved, 60.0, float(r.t[-1]), z0=2e-5, t_eval=r.t)
    for d in ("zp", "zf", "zH"):
        z = rb.scalars(f"/motion/{d}")[1]
        assert np.abs(z - ref.dof(d)).max() < 1e-5 * np.abs(ref.dof(d)).max()
    bare_t, _ = rb.scalars("/bare/motion/zp")
    np.testing.assert_allclose(bare_t, t, atol=2e-9)  # the two MuJoCo models step differently
    np.testing.assert_array_equal(rb.scalars("/bare/motion/zp")[1], done.compare.dof("zp"))


def test_scene_boxes_move_with_scaled_displacement(compared, gloved):
    done, rb = compared
    rest = R.layout(gloved)
    assert rest["zH"].tolist() == [0.0, 0.0, 0.0] and rest["z0"][0] == pytest.approx(-0.30)
    for d in gloved.dofs:
        c = rb.centers(f"/scene/bodies/{d}")[:, 0]
        expected = rest[d] + done.scale * done.response.dof(d)[:, None] * [0, 0, 1]
        np.testing.assert_allclose(c, expected, atol=1e-7)  # float32 storage
    # the base anchor moves with the base, the ground anchor does not
    base = rb.centers("/scene/anchors/base")[:, 0, 2]
    np.testing.assert_allclose(
        base - base[0], done.scale * (done.response.zb - done.response.zb[0]), atol=1e-7
    )
    assert np.ptp(rb.centers("/scene/anchors/ground"), axis=0).max() == 0
    # the largest scaled motion (bodies of both hands, base) is drawn at most TARGET_DISPLAY, and
    # at least TARGET_DISPLAY / 2.5 (the widest step of the 1-2-5 series)
    peak = done.scale * max(np.abs(r.z).max() for r in (done.response, done.compare))
    peak = max(peak, done.scale * np.abs(done.response.zb).max())
    assert R.TARGET_DISPLAY / 2.5 <= peak <= R.TARGET_DISPLAY
    # a spring's ends sit on the bodies it joins: k3 joins zp (a) and ztp (b)
    strips = np.array(rb.temporal["/scene/links/k3/spring"]["LineStrips3D:strips"])  # (T, 1, K, 3)
    zp, ztp = rb.centers("/scene/bodies/zp")[:, 0], rb.centers("/scene/bodies/ztp")[:, 0]
    offset = 0.007 * R._perpendicular(rest["zp"], rest["ztp"])
    np.testing.assert_allclose(strips[:, 0, 0], zp + offset, atol=1e-6)
    np.testing.assert_allclose(strips[:, 0, -1], ztp + offset, atol=1e-6)


def test_scale_is_logged_as_text(compared):
    done, rb = compared
    text = rb.static["/info"]["TextDocument:text"][0]
    assert f"displacements drawn x {done.scale:g}" in text
    assert "60 Hz" in text and "2e-05 m" in text


def test_frf_and_relative_transmissibility_match_hbm(compared, gloved, bare):
    done, rb = compared
    f = done.frf_hz
    assert f[0] == 1.0 and f[-1] == R.FRF_MAX_HZ
    H = frequency_response(gloved, f)
    for d in gloved.dofs:
        bars = rb.static[f"/frf/{d}"]
        np.testing.assert_allclose(_tensor(bars["BarChart:values"]), np.abs(H.dof(d)), rtol=1e-12)
        np.testing.assert_allclose(_tensor(bars["BarChart:abscissa"]), f)
        drive = rb.static[f"/frf/{d}/drive"]
        assert _tensor(drive["BarChart:abscissa"]).tolist() == [60.0]
        np.testing.assert_allclose(
            _tensor(drive["BarChart:values"]), np.abs(frequency_response(gloved, [60.0]).dof(d)), rtol=1e-12
        )
    rel = relative_transmissibility(gloved, bare, f)
    np.testing.assert_allclose(_tensor(rb.static["/relative/palm"]["BarChart:values"]), rel.relative_palm)
    np.testing.assert_allclose(_tensor(rb.static["/relative/finger"]["BarChart:values"]), rel.relative_finger)


def _tensor(value: list[dict]) -> np.ndarray:
    """The numbers of a one-instance rerun TensorData component read back with ``to_pylist``."""
    (tensor,) = value
    return np.asarray(tensor["buffer"], float)


def test_mechanism_without_positions_is_laid_out_in_a_row(tmp_path):
    mech = Mechanism(
        "chain",
        (Body("a", 1.0), Body("b", 0.5), Body("c", 0.2, (0.0, 0.3, 0.1))),
        (Link("ka", "a", "base", 1e4, 5.0), Link("kab", "a", "b", 2e4, 0.0), Link("kbc", "b", "c", 0.0, 3.0)),
    )
    rest = R.layout(mech)
    assert rest["c"].tolist() == [0.0, 0.3, 0.1]
    np.testing.assert_allclose(rest["a"], [LAYOUT_SPACING, 0, 0])
    np.testing.assert_allclose(rest["b"], [2 * LAYOUT_SPACING, 0, 0])
    done, rb = write(tmp_path, mech, 20.0, duration=0.1, amplitude=1e-4, scale=10.0)
    assert done.scale == 10.0
    for d in mech.dofs:
        np.testing.assert_allclose(
            rb.centers(f"/scene/bodies/{d}")[:, 0],
            rest[d] + 10.0 * done.response.dof(d)[:, None] * [0, 0, 1],
            atol=1e-7,
        )
    assert "/scene/links/kab/spring" in rb.temporal and "/scene/links/kab/damper" not in rb.temporal
    assert "/scene/links/kbc/damper" in rb.temporal and "/scene/links/kbc/spring" not in rb.temporal
    assert "/scene/anchors/ground" not in rb.entities
    none = Mechanism(
        "none",
        (Body("p", 1.0), Body("q", 1.0)),
        (Link("k", "p", "ground", 1.0, 1.0), Link("kq", "p", "q", 1.0, 0.0)),
    )
    xs = [R.layout(none)[d][0] for d in none.dofs]
    assert xs == pytest.approx([-LAYOUT_SPACING / 2, LAYOUT_SPACING / 2])


@pytest.mark.parametrize(
    ("peak", "scale"), [(1e-5, 1000.0), (3e-5, 500.0), (7.5e-6, 2000.0), (1.5e-5, 1000.0), (0.1, 0.1)]
)
def test_nice_scale(peak, scale):
    assert R.nice_scale(peak) == pytest.approx(scale)


def test_cli_writes_a_recording(tmp_path, capsys):
    out = tmp_path / "sub" / "g.rrd"
    code = main(
        [
            "record",
            "gloved",
            "--freq",
            "40",
            "--duration",
            "0.1",
            "--rate",
            "500",
            "--compare",
            "bare",
            "--scale",
            "200",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    assert "51 samples" in capsys.readouterr().err
    rb = Readback(out)
    t, _ = rb.scalars("/motion/zf")
    assert len(t) == 51 and t[-1] == pytest.approx(0.1)
    assert "displacements drawn x 200" in rb.static["/info"]["TextDocument:text"][0]
    assert "/bare/motion/zf" in rb.temporal


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["bare", "--freq", "-5"], "--freq: must be a finite number > 0"),
        (["bare", "--freq", "nan"], "--freq: must be a finite number > 0"),
        (["bare", "--freq", "inf"], "--freq: must be a finite number > 0"),
        (["bare", "--freq", "10", "--duration", "0"], "--duration: must be a finite number > 0"),
        (["bare", "--freq", "10", "--amplitude=-1e-5"], "--amplitude: must be a finite number > 0"),
        (["bare", "--freq", "10", "--amplitude", "nan"], "--amplitude: must be a finite number > 0"),
        (["bare", "--freq", "10", "--scale", "0"], "--scale: must be a finite number > 0"),
        (["bare", "--freq", "100", "--rate", "150"], "--rate: 150.0 Hz is below twice"),
        (["bare", "--freq", "10", "--compare", "bare"], "--compare bare: needs MODEL 'gloved'"),
        (["nosuch", "--freq", "10"], "neither a built-in model"),
        (["gloved", "--freq", "10", "--params", "nosuch"], "unknown parameter set"),
        (["bare", "--freq", "10", "--duration", "1e6", "--rate", "1000"], "at most 5,000,000"),
    ],
)
def test_cli_bad_input(tmp_path, capsys, args, message):
    out = tmp_path / "x.rrd"
    code = main(["record", *args, "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("havmj record: error: ") and err.count("\n") == 1
    assert message in err
    assert not out.exists()


def test_cli_compare_with_a_mechanism_file(tmp_path, capsys, bare):
    path = tmp_path / "m.toml"
    bare.save(path)
    code = main(["record", str(path), "--freq", "10", "--compare", "bare", "--out", str(tmp_path / "x.rrd")])
    assert code == 2 and "needs MODEL 'gloved'" in capsys.readouterr().err


@pytest.mark.parametrize(
    "args",
    [
        ["bare", "--out", "x.rrd"],  # no --freq
        ["bare", "--freq", "10"],  # neither --out nor --spawn
        ["bare", "--freq", "10", "--out", "x.rrd", "--spawn"],
        ["bare", "--freq", "ten", "--out", "x.rrd"],
        ["gloved", "--freq", "10", "--compare", "gloved", "--out", "x.rrd"],
    ],
)
def test_cli_usage_errors(capsys, args):
    with pytest.raises(SystemExit) as exc:
        main(["record", *args])
    assert exc.value.code == 2
    assert "error:" in capsys.readouterr().err


def test_cli_out_must_be_rrd(tmp_path, capsys):
    code = main(["record", "bare", "--freq", "10", "--out", str(tmp_path / "x.txt")])
    assert code == 2 and "--out: expected a .rrd file name" in capsys.readouterr().err


def test_cli_spawn_without_a_display_is_a_one_line_error(monkeypatch, capsys):
    monkeypatch.setattr("sys.platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    code = main(["record", "bare", "--freq", "10", "--spawn"])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--spawn: no display" in err
