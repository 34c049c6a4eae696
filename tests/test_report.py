"""``havmj figures`` and ``havmj report`` end to end: real pictures, a complete report."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser

import pytest

from havmj.cli import main

FIGURES = (
    "fig2_time_response",
    "fig3_palm_transmissibility",
    "fig4_parametric_study",
    "fig5_relative_transmissibility",
    "pareto_front",
    "validation_error",
)


@pytest.fixture(scope="module")
def figures_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("figures")
    assert main(["figures", "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def report_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    assert main(["report", "--out", str(out)]) == 0
    return out


@pytest.mark.parametrize("name", FIGURES)
def test_figures_are_real_pictures(figures_dir, name, assert_real_png):
    assert_real_png(figures_dir / f"{name}.png")
    assert "<svg" in (figures_dir / f"{name}.svg").read_text()


class _Collect(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags: list[str] = []
        self.images: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        if tag == "img":
            self.images.append(dict(attrs)["src"])

    def handle_data(self, data):
        self.text.append(data)


def test_report_is_complete_and_self_contained(report_dir):
    html = (report_dir / "report.html").read_text()
    parser = _Collect()
    parser.feed(html)
    text = " ".join(parser.text)
    assert html.startswith("<!DOCTYPE html>") and html.rstrip().endswith("</html>")
    assert len(parser.images) == len(FIGURES)
    assert all(src.startswith("data:image/png;base64,") for src in parser.images)
    for needle in (
        "Models",
        "Natural frequencies",
        "50.80",
        "Validation: MuJoCo vs harmonic balance vs solve_ivp",
        "Pareto optimisation of the glove",
        "paper's reported optimum",
        "453.75",
        "147.13",
        "Errata adopted",
        "Rayleigh dissipation",
        "N s/m",
    ):
        assert needle in text, needle
    assert "FAIL" not in text and text.count("pass") >= 6


def test_report_numbers_match_the_optimisation_summary(report_dir):
    summary = json.loads((report_dir / "optimize" / "summary.json").read_text())
    html = (report_dir / "report.html").read_text()
    n = summary["n_dominating_paper_optimum"]
    assert n > 0
    assert re.search(rf"dominating the paper&#x27;s optimum</td><td>{n}</td>", html)
    solve_ivp = re.findall(r"<td>(\d\.\d\de-\d\d)</td><td>1e-04</td>", html)
    assert solve_ivp  # the solve_ivp column is filled for the sparse validation
