"""``havmj demo`` (what ``make demo`` runs) end to end: every output is there and usable."""

from __future__ import annotations

import json

import mujoco
import numpy as np
from rerun.chunk import RrdReader

from havmj.cli import main


def test_demo_writes_every_output(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert "PASSED" in printed and "FAILED" not in printed and str(tmp_path) in printed

    for name in ("bare", "gloved", "gloved-paper-optimum"):
        m = mujoco.MjModel.from_xml_path(str(tmp_path / "mjcf" / f"{name}.xml"))
        assert m.njnt == (4 if name == "bare" else 6)
    scene = mujoco.MjModel.from_xml_path(str(tmp_path / "mjcf" / "scene.xml"))
    assert scene.njnt == 6

    summary = json.loads((tmp_path / "optimize" / "summary.json").read_text())
    assert summary["n_dominating_paper_optimum"] > 0
    assert summary["front_validation"]["all_passed"]
    rows = np.loadtxt(tmp_path / "optimize" / "front_validation.csv", delimiter=",", skiprows=1)
    assert len(rows) == summary["n_front"] and rows[:, 3].max() < 1e-4

    entities = {str(c.entity_path) for c in RrdReader(tmp_path / "hand.rrd").store().stream()}
    assert {"/motion/zp", "/bare/motion/zp", "/motion/base"} <= entities

    assert len(list((tmp_path / "figures").glob("*.png"))) == 6
    assert "Errata adopted" in (tmp_path / "report.html").read_text()
