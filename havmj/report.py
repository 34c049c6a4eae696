"""A single self-contained HTML report: models, modes, validation, figures, optimisation, errata.

The report only formats what it is given (figure files, validation and optimisation summaries as
written by ``havmj validate --format json`` and ``havmj optimize``); it computes only the cheap
analytic tables itself. Images are embedded as data URIs, so the one file can be mailed around.
"""

from __future__ import annotations

import base64
import datetime as dt
import html
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from analytics.modes import modes
from havmj import __version__
from havmj.errata import ERRATA
from havmj.hand_arm import (
    GLOVE_PARAMETERS,
    PARAMETER_SETS,
    PARAMETER_SOURCES,
    TABLE1,
    model,
    unit,
)
from havmj.mechanism import Mechanism

TITLE = "havmj report: anti-vibration glove models, validation and optimisation"
PAPER = "On the modeling and optimization of anti-vibration gloves for hand-arm vibration control"

CSS = """
body { font-family: system-ui, sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em;
       color: #222; line-height: 1.45; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
table { border-collapse: collapse; margin: .8em 0; font-size: .9em; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: right; }
th { background: #f3f3f3; } td.l, th.l { text-align: left; }
.pass { color: #176f2c; font-weight: bold; } .fail { color: #b00020; font-weight: bold; }
figure { margin: 1.2em 0; } figure img { max-width: 100%; border: 1px solid #eee; }
figcaption { font-size: .9em; color: #555; }
.row { display: flex; gap: 1.5em; align-items: flex-start; flex-wrap: wrap; }
.wide { overflow-x: auto; }
td code { overflow-wrap: anywhere; }
.summary li { margin: .2em 0; }
"""


def _e(x: Any) -> str:
    return html.escape(str(x))


def _num(x: Any, fmt: str = ".4g") -> str:
    try:
        return format(float(x), fmt)
    except (TypeError, ValueError):
        return _e(x)


def table(header: Sequence[str], rows: Sequence[Sequence[Any]], left: int = 1) -> str:
    """An HTML table; the first ``left`` columns are left-aligned."""

    def cells(tag: str, values: Sequence[Any]) -> str:
        return "".join(f"<{tag}{' class=l' if i < left else ''}>{v}</{tag}>" for i, v in enumerate(values))

    body = "".join(f"<tr>{cells('td', r)}</tr>" for r in rows)
    return f"<table><tr>{cells('th', header)}</tr>{body}</table>"


def model_section(mech: Mechanism) -> str:
    bodies = table(
        ["DOF", "mass (kg)"], [[f"<code>{b.name}</code>", _num(b.mass, ".5g")] for b in mech.bodies]
    )
    links = table(
        ["link", "from", "to", "stiffness (N/m)", "damping (N s/m)"],
        [
            [f"<code>{k.name}</code>", _e(k.a), _e(k.b), _num(k.stiffness, ".6g"), _num(k.damping, ".4g")]
            for k in mech.links
        ],
        left=3,
    )
    head = f"<h3>{_e(mech.name)}: {mech.n_dof} DOF</h3><p>{_e(mech.source)}</p>"
    return f"{head}<div class=row>{bodies}{links}</div>"


def parameter_table() -> str:
    rows = []
    optimum = PARAMETER_SETS["paper-optimum"]
    for name, value in TABLE1.items():
        source = "Table 1"
        if name in ("mg2", "mg4", "mg6", "k7", "c7"):
            source = "rule (ERRATA 5)"
        rows.append(
            [
                f"<code>{name}</code>",
                _e(unit(name)),
                _num(value, ".6g"),
                _num(optimum[name], ".6g") if name in GLOVE_PARAMETERS else "",
                source,
            ]
        )
    return table(["parameter", "unit", "table1", "paper-optimum", "source"], rows, left=2)


def modes_table(models: Mapping[str, Mechanism]) -> str:
    rows = []
    for label, mech in models.items():
        m = modes(mech)
        rows.append(
            [
                _e(label),
                ", ".join(_num(f, ".2f") for f in m.freq_hz),
                ", ".join(_num(z, ".3f") for z in m.damping_ratio),
            ]
        )
    return table(["model", "natural frequencies (Hz)", "damping ratios (-)"], rows, left=3)


def validation_table(results: Sequence[Mapping[str, Any]]) -> str:
    rows = []
    for r in results:
        ok = bool(r.get("passed"))
        f = np.asarray(r.get("freq_hz", [np.nan]), dtype=float)
        rows.append(
            [
                _e(r.get("model", "?")),
                f"{f.size} ({_num(f.min(), 'g')}-{_num(f.max(), 'g')} Hz)",
                _num(r.get("max_rel_error"), ".2e"),
                _num(r["solve_ivp"]["max_rel_error"], ".2e") if r.get("solve_ivp") else "-",
                _num(r.get("tolerance"), ".0e"),
                f"<span class={'pass' if ok else 'fail'}>{'pass' if ok else 'FAIL'}</span>",
            ]
        )
    return table(
        ["model", "frequencies", "MuJoCo vs HBM", "solve_ivp vs HBM", "tolerance", "result"],
        rows,
        left=2,
    )


def optimisation_section(summary: Mapping[str, Any]) -> str:
    """``havmj optimize``'s ``summary.json``: settings, the front's facts and the designs compared."""
    parts = []
    settings = {k: v for k, v in summary.get("settings", {}).items() if k != "bounds"}
    if settings:
        parts.append(
            "<p>Settings: "
            + ", ".join(f"{_e(k)} = <code>{_e(v)}</code>" for k, v in settings.items())
            + "</p>"
        )
    hv = summary.get("hypervolume") or {}
    facts = [
        ("wall time (s)", summary.get("wall_time_s")),
        ("evaluations", summary.get("n_evals")),
        ("designs on the front", summary.get("n_front")),
        (f"hypervolume (Hz^2, reference point {hv.get('ref_point')} Hz)", hv.get("value")),
        ("front designs dominating the paper's optimum", summary.get("n_dominating_paper_optimum")),
    ]
    front = summary.get("front_validation")
    if front:
        facts += [
            ("front designs validated in MuJoCo (5-500 Hz)", front.get("n_designs")),
            ("worst MuJoCo-vs-HBM relative error over the front", front.get("max_rel_error")),
        ]
    parts.append(table(["quantity", "value"], [[_e(k), _num(v, ".6g")] for k, v in facts if v is not None]))
    extremes = summary.get("extremes") or {}
    designs = {
        label: d
        for label, d in (
            ("paper's reported optimum", summary.get("paper_optimum")),
            ("Table 1 glove (outside the bounds)", summary.get("table1_glove")),
            ("knee of havmj's front", summary.get("knee")),
            ("front extreme: best palm", extremes.get("best_palm")),
            ("front extreme: best finger", extremes.get("best_finger")),
        )
        if isinstance(d, Mapping)
    }
    if designs:
        rows = [
            [_e(name), *(_num(d.get(key), ".2f") for d in designs.values())]
            for name, key in (("area palm (Hz)", "area_palm"), ("area finger (Hz)", "area_finger"))
        ]
        rows += [
            [
                f"<code>{p}</code> ({_e(unit(p))})",
                *(_num((d.get("params") or {}).get(p), ".4g") for d in designs.values()),
            ]
            for p in GLOVE_PARAMETERS
        ]
        parts.append(f"<div class=wide>{table(['', *map(_e, designs)], rows)}</div>")
    knee = summary.get("knee") or {}
    if "natural_freq_hz" in knee:
        peaks = [
            f"{part} {_num(knee.get(f'{key}_peak_relative_transmissibility'), '.3f')} at "
            f"{_num(knee.get(f'{key}_peak_freq_hz'), 'g')} Hz"
            for part, key in (("palm", "palm"), ("fingers", "finger"))
        ]
        parts.append(
            "<p>Knee design re-checked: natural frequencies "
            + ", ".join(_num(f, ".1f") for f in knee["natural_freq_hz"])
            + " Hz; peak relative transmissibility "
            + ", ".join(peaks)
            + ".</p>"
        )
    return "".join(parts)


def summary_list(
    validation: Sequence[Mapping[str, Any]] | None, optimisation: Mapping[str, Any] | None
) -> str:
    """The headline numbers, each with the section that backs it."""
    items = []
    if validation:
        worst = max(float(r["max_rel_error"]) for r in validation)
        ivp = [float(r["solve_ivp"]["max_rel_error"]) for r in validation if r.get("solve_ivp")]
        ok = all(r.get("passed") for r in validation)
        items.append(
            f"MuJoCo agrees with the exact harmonic balance to <b>{worst:.1e}</b> relative error of the "
            "complex amplitude (every DOF, every model, 1-500 Hz)"
            + (f"; solve_ivp to <b>{max(ivp):.1e}</b>" if ivp else "")
            + f": <span class={'pass' if ok else 'fail'}>{'all pass' if ok else 'FAILURES'}</span>."
        )
    if optimisation:
        po = optimisation.get("paper_optimum") or {}
        items.append(
            f"The Pareto front holds {_e(optimisation.get('n_front'))} gloves, "
            f"<b>{_e(optimisation.get('n_dominating_paper_optimum'))}</b> of which dominate the paper's "
            f"reported optimum (areas {_num(po.get('area_palm'), '.2f')} Hz palm, "
            f"{_num(po.get('area_finger'), '.2f')} Hz fingers); found in "
            f"{_num(optimisation.get('wall_time_s'), '.1f')} s."
        )
    f = modes(model("gloved", "paper-optimum")).freq_hz
    near = f[np.argmin(np.abs(f - 50.8))]
    items.append(
        f"The paper's optimum glove has a natural frequency at <b>{near:.2f} Hz</b> "
        "(the paper: 50.80 Hz, where its relative transmissibility peaks)."
    )
    return "<ul class=summary>" + "".join(f"<li>{i}</li>" for i in items) + "</ul>"


def figure_html(path: Path, caption: str) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode()
    return (
        f'<figure><img alt="{_e(caption)}" src="data:image/png;base64,{data}">'
        f"<figcaption>{_e(caption)}</figcaption></figure>"
    )


def write_report(
    out_dir: str | Path,
    *,
    figures: Mapping[str, tuple[Path, str]] | None = None,
    validation: Sequence[Mapping[str, Any]] | None = None,
    optimisation: Mapping[str, Any] | None = None,
    extra_models: Mapping[str, Mechanism] | None = None,
    name: str = "report.html",
) -> Path:
    """Write ``out_dir/report.html``.

    ``figures`` maps a key to ``(png path, caption)``; ``validation`` is a list of
    ``havmj validate --format json`` results; ``optimisation`` is ``havmj optimize``'s
    ``summary.json``; ``extra_models`` adds models (e.g. the knee design) to the tables.
    """
    models = {
        "bare (table1)": model("bare"),
        "gloved (table1)": model("gloved"),
        "gloved (paper-optimum)": model("gloved", "paper-optimum"),
        **(extra_models or {}),
    }
    sections = [
        f"<h1>{_e(TITLE)}</h1>",
        f"<p>havmj {_e(__version__)}, generated {dt.datetime.now().isoformat(timespec='seconds')}. "
        f"Implements <em>{_e(PAPER)}</em>. SI units throughout: kg, N/m, N s/m, m, s; frequencies "
        "in Hz.</p>",
        "<h2>Summary</h2>",
        summary_list(validation, optimisation),
        "<h2>Models</h2>",
        "<p>Lumped hand-arm models, one slide DOF along z per body; links are springs and dampers in "
        "parallel. The base moves as z(t) = Z0 cos(2 pi f t) and drives the handle through ks, cs.</p>",
        *(model_section(m) for m in models.values()),
        "<h3>Parameters</h3>",
        "<p>" + "; ".join(f"<code>{_e(k)}</code>: {_e(v)}" for k, v in PARAMETER_SOURCES.items()) + ".</p>",
        parameter_table(),
        "<h2>Natural frequencies</h2>",
        "<p>|lambda| / 2 pi and -Re(lambda) / |lambda| of the state-space eigenvalues.</p>",
        modes_table(models),
    ]
    if validation:
        sections += [
            "<h2>Validation: MuJoCo vs harmonic balance vs solve_ivp</h2>",
            "<p>Largest relative error of the complex steady-state amplitude over every DOF and "
            "frequency.</p>",
            validation_table(validation),
        ]
    if optimisation:
        sections += ["<h2>Pareto optimisation of the glove</h2>", optimisation_section(optimisation)]
    if figures:
        sections.append("<h2>Figures</h2>")
        sections += [figure_html(p, c) for p, c in figures.values() if Path(p).exists()]
    sections += [
        "<h2>Errata adopted</h2>",
        table(
            ["#", "point", "reading", "where"],
            [[str(i + 1), _e(t), _e(r), f"<code>{_e(w)}</code>"] for i, (t, r, w) in enumerate(ERRATA)],
            left=4,
        ),
    ]
    doc = (
        f"<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>{_e(TITLE)}</title>"
        f"<style>{CSS}</style></head><body>{''.join(sections)}</body></html>\n"
    )
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / name
    path.write_text(doc)
    return path
