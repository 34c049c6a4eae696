"""``havmj fit`` on synthetic CSV files: a run that recovers the hand that made the data, its
outputs (fitted TOML that other commands take, fit.json, subjects.csv for ``havmj population``),
and one-line refusals of bad input naming the file, line and field."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from analytics.solvers.fit import LOCATIONS, Request, parametrise
from analytics.solvers.measured import spectra_csv, synthetic_curves
from havmj.cli import main
from havmj.design.fitting import MEASUREMENTS_DIR, example_hand
from havmj.design.population import PERSON_PARAMETERS, read_subjects
from havmj.hand_arm import TABLE1, parameters

FREE = "k2,c2,k3,c3,mf"
FREQ = np.geomspace(10.0, 500.0, 40)


def _data(path, noise=0.0, **change):
    truth = {**TABLE1, **change}
    par = parametrise("bare", list(change), truth)
    curves = synthetic_curves(
        par, par.start, FREQ, [Request("impedance", loc) for loc in LOCATIONS], noise=noise
    )
    path.write_text(spectra_csv(curves, ["SYNTHETIC: made by havmj for a test"]))
    return truth


def test_fit_recovers_the_hand_and_writes_outputs_others_read(tmp_path, capsys):
    data = tmp_path / "dpmi.csv"
    truth = _data(data, k2=2.3e5, c2=140.0, k3=5.0e4, c3=110.0, mf=0.11)
    status = main(
        ["fit", "bare", "--data", str(data), "--free", FREE, "-o", str(tmp_path / "fitted.toml"),
         "--out", str(tmp_path / "out"), "-q", "--format", "json"]
    )  # fmt: skip
    assert status == 0
    out = json.loads(capsys.readouterr().out)
    assert out["synthetic_data"] is True
    (subject,) = out["subjects"]
    for p in subject["parameters"]:
        assert p["determined"] and p["value"] == pytest.approx(truth[p["name"]], rel=1e-6)
    fitted = parameters(str(tmp_path / "fitted.toml"))
    for name in FREE.split(","):
        assert fitted[name] == pytest.approx(truth[name], rel=1e-6)
    assert "SYNTHETIC" in (tmp_path / "fitted.toml").read_text()
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["fit.json", "fit.png", "fitted.toml"]
    assert main(["modes", "bare", "--params", str(tmp_path / "fitted.toml")]) == 0


def test_fit_table_says_what_is_not_determined(tmp_path, capsys):
    data = tmp_path / "dpmi.csv"
    _data(data, noise=0.01, k2=2.3e5, c2=140.0)
    assert main(["fit", "bare", "--data", str(data), "--free", "k2,c2,mH,ks", "-q"]) == 0
    out = capsys.readouterr().out
    assert "mH             kg" in out and "not determined by these data" in out
    assert out.count("not determined") == 2
    line = next(s for s in out.splitlines() if s.strip().startswith("mH"))
    assert re.fullmatch(r"\s*mH\s+kg\s+3 not determined by these data \(.*\)", line), line  # start only


def test_several_subjects_give_a_population(tmp_path, capsys):
    data = MEASUREMENTS_DIR / "apparent_mass_subjects_synthetic.csv"
    status = main(
        ["fit", "bare", "--data", str(data), "--free", ",".join(PERSON_PARAMETERS),
         "--out", str(tmp_path / "out"), "-q"]
    )  # fmt: skip
    assert status == 0
    out = capsys.readouterr().out
    assert "SYNTHETIC" in out
    pop = read_subjects(tmp_path / "out" / "subjects.csv")
    assert pop.hands.values.shape[0] == 5
    names = {p.name for p in (tmp_path / "out").iterdir()}
    assert names == {*(f"fitted-S{k}.toml" for k in range(1, 6)), "fit.json", "fit.png", "subjects.csv"}
    # the subjects' fitted hands are close to the ones that made the data (2 % noise)
    fitted = json.loads((tmp_path / "out" / "fit.json").read_text())
    for k, s in enumerate(fitted["subjects"]):
        hand = example_hand(11 + k, (0.8, 1.25))
        for p in s["parameters"]:
            if not p["determined"]:
                assert p["value"] is None and p["name"] in ("m0", "k0", "kw", "c0"), p  # the arm, below 10 Hz
                continue
            assert p["low95"] * 0.97 <= hand[p["name"]] <= p["high95"] * 1.03, (s["subject"], p["name"])


BAD = [
    (
        "unknown-column",
        "freq_hz,quantity,location,re,im,extra\n10,impedance,total,1,1,0\n",
        "unknown column 'extra'",
    ),
    (
        "bad-number",
        "freq_hz,quantity,location,re,im\n10,impedance,total,1,abc\n",
        "line 2: im: expected a number",
    ),
    (
        "bad-quantity",
        "freq_hz,quantity,location,re,im\n10,force,total,1,1\n",
        "line 2: quantity: expected one of",
    ),
    ("zero-freq", "freq_hz,quantity,location,re,im\n0,impedance,total,1,1\n", "line 2: freq_hz: must be > 0"),
    (
        "neg-magnitude",
        "freq_hz,quantity,location,magnitude\n10,impedance,total,-1\n",
        "line 2: magnitude: must be > 0",
    ),
    ("no-value", "freq_hz,quantity,location,weight\n10,impedance,total,1\n", "needs the columns re,im"),
    (
        "short-row",
        "freq_hz,quantity,location,re,im\n10,impedance,total,1\n",
        "line 2: expected 5 fields, got 4",
    ),
    (
        "duplicate",
        "freq_hz,quantity,location,re,im\n10,impedance,total,1,1\n10,impedance,total,2,1\n",
        "lines 2 and 3: impedance total at 10.0 Hz twice",
    ),
    (
        "bad-location",
        "freq_hz,quantity,location,re,im\n10,impedance,zp,1,1\n",
        "line 2: location: expected one of",
    ),
    (
        "neg-weight",
        "freq_hz,quantity,location,re,im,weight\n10,impedance,total,1,1,-2\n",
        "line 2: weight: must be >= 0",
    ),
    ("empty", "# only a comment\n", "no header row"),
]


@pytest.mark.parametrize(("text", "needle"), [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_data_is_one_line_naming_file_line_and_field(tmp_path, capsys, text, needle):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    status = main(["fit", "bare", "--data", str(path), "--free", "k2", "-q"])
    assert status == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and "Traceback" not in err, err
    assert "bad.csv" in err and needle in err, err


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["--free", "k4"], "'k4' is not a parameter of the bare model"),
        (["--free", "k2", "--starts", "0"], "starts: must be an integer >= 1"),
        (["--free", "k2", "--fmin", "600"], "no frequency within --fmin..--fmax"),
        (["--free", "k2", "--params", "nope"], "unknown parameter set"),
    ],
)
def test_bad_options_are_refused(tmp_path, capsys, argv, needle):
    data = tmp_path / "dpmi.csv"
    _data(data, k2=2.3e5)
    status = main(["fit", "bare", "--data", str(data), *argv, "-q"])
    assert status == 2
    _, err = capsys.readouterr()
    assert err.count("\n") == 1 and needle in err, err


def test_a_fitted_glove_feeds_population(tmp_path, capsys):
    data = MEASUREMENTS_DIR / "glove_palm_transmissibility_synthetic.csv"
    out = tmp_path / "out"
    assert main(["fit", "gloved", "--data", str(data), "--free", "mg4,k7,c7", "--out", str(out), "-q"]) == 0
    assert "ISO 10819 for the fitted glove: TR_M 0.98" in capsys.readouterr().out
    assert {p.name for p in out.iterdir()} == {"fit.json", "fit.png", "fitted.toml", "glove.toml"}
    status = main(
        ["population", "--glove", str(out / "glove.toml"), "--n", "50", "--out", str(tmp_path / "p"), "-q"]
    )
    assert status == 0


def test_fit_run_is_a_typed_result_the_cli_prints(tmp_path, capsys):
    """``FitRun`` has the jobs' interface: ``to_dict()`` (what ``--format json`` prints and fit.json
    holds), ``columns()`` (subjects.csv's) and ``table()``; the CLI prints them unchanged."""
    from havmj import outputs
    from havmj.design import fitting

    data = tmp_path / "dpmi.csv"
    _data(data, k2=2.3e5, c2=140.0)
    run = fitting.execute(fitting.plan("bare", [data], ["k2", "c2"]))
    assert run.to_dict() == run.summary()
    header, cols = run.columns()
    assert header[0] == "subject" and len(header) == 1 + len(PERSON_PARAMETERS)
    assert len(cols) == len(header) and all(len(c) == 1 for c in cols)
    assert run.subjects_csv() == outputs.to_csv(header, cols)
    assert main(["fit", "bare", "--data", str(data), "--free", "k2,c2", "-q", "--format", "json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    want = json.loads(outputs.to_json(run.to_dict()))
    printed.pop("seconds"), want.pop("seconds")
    assert printed == want
    assert main(["fit", "bare", "--data", str(data), "--free", "k2,c2", "-q"]) == 0
    assert capsys.readouterr().out == run.table()
