"""A refusal is one line even when the command had already drawn its progress bar (found by a
hostile pass: ``optimize --validate-front --workers 0`` printed the bar, then the error)."""

from __future__ import annotations


def test_a_refusal_inside_the_progress_bar_leaves_no_bar(cli, tmp_path):
    code, out, err = cli(
        "optimize", "--pop", "4", "--gens", "1", "--validate-front", "--workers", "0", "--out", str(tmp_path)
    )
    assert code == 2 and out == ""
    assert err == "havmj optimize: error: --workers: must be an integer >= 1, got 0\n"
