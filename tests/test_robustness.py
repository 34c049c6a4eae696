"""Bad input and faults, command by command (issue 11): every case gets one line on stderr with no
traceback, the promised exit code (2 bad input, 1 a failed check, 130 an interrupt), and every
file that existed before the run is byte-for-byte unchanged afterwards.

Each case is ``(id, argv, code, needle)``; ``argv`` may use ``{tmp}`` for the test's folder and
``{good}`` for a valid mechanism file there. Before the run the folder holds ``keep.csv``,
``keep.rrd``, ``keep.xml``, ``outdir/`` (with files) and whatever the case's files need; the test
points every output option at one of them.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from havmj.cli import main
from havmj.hand_arm import model

ROOT = Path(__file__).resolve().parents[1]

#: Files each case may refer to, written before it runs.
FILES = {
    "good.toml": model("bare").to_toml(),
    "keep.csv": "sentinel,csv\n1,2\n",
    "keep.rrd": "not really a recording, but it must survive\n",
    "keep.xml": "<mujoco/>\n",
    "outdir/pareto.csv": "old front\n",
    "outdir/summary.json": '{"old": true}\n',
    "binary.toml": b"\x00\xff\xfe\x89PNG\r\n\x1a\n",
    "latin1.toml": 'name = "caf\xe9"\n'.encode("latin-1"),
    "array_name.toml": 'name = ["a", "b"]\n[[body]]\nname = "a"\nmass = 1.0\n',
    "array_end.toml": (
        'name = "m"\n[[body]]\nname = "a"\nmass = 1.0\n'
        '[[link]]\nname = "k"\nfrom = ["a"]\nto = "base"\nstiffness = 1.0\n'
    ),
    "main_name.toml": model("bare").to_toml().replace('name = "bare"', 'name = "main"', 1),
    "visual_name.toml": model("bare").to_toml().replace('name = "bare"', 'name = "visual"', 1),
    "newline_name.toml": model("bare").to_toml().replace('name = "bare"', 'name = "a\\nb"', 1),
    "comma_name.toml": model("bare").to_toml().replace('name = "bare"', 'name = "a,b"', 1),
    "dashes_name.toml": model("bare").to_toml().replace('name = "bare"', 'name = "a--b"', 1),
    "xml_name.toml": model("bare").to_toml().replace('name = "bare"', 'name = "<a&b>"', 1),
    "tiny_mass.toml": model("bare").to_toml().replace("mass = 6.015", "mass = 1e-300", 1),
    "huge_mass.toml": model("bare").to_toml().replace("mass = 6.015", "mass = 1e300", 1),
    "no_base.toml": "ks = 0.0\ncs = 0.0\n",
    "zero_m0.toml": "m0 = 0.0\n",
    "huge_bounds.toml": "k4 = [1e300, 1e300]\n",
    "folder.toml/x": "",
}

CASES = [
    # class 1: outputs that exist are never clobbered by a failing run
    ("frf-bad-model-keeps-output", ["frf", "nosuch", "-o", "{tmp}/keep.csv"], 2, "nosuch"),
    ("frf-bad-grid-keeps-output", ["frf", "bare", "--df", "0", "-o", "{tmp}/keep.csv"], 2, "--df"),
    (
        "mjcf-bad-timestep-keeps-output",
        ["mjcf", "bare", "--timestep", "-1", "-o", "{tmp}/keep.xml"],
        2,
        "timestep",
    ),
    (
        "optimize-bad-bounds-keeps-folder",
        ["optimize", "-q", "--bounds", "{tmp}/huge_bounds.toml", "--out", "{tmp}/outdir"],
        2,
        "above havmj's limit",
    ),
    ("record-bad-freq-keeps-rrd", ["record", "bare", "--freq", "-5", "--out", "{tmp}/keep.rrd"], 2, "--freq"),
    # class 2/3: wrong answers are errors, not numbers
    ("unsorted-area", ["transmissibility", "--freqs", "500,1"], 2, "strictly increasing"),
    ("no-excitation", ["transmissibility", "--params", "{tmp}/no_base.toml"], 2, "base"),
    ("zero-mass-param", ["frf", "bare", "--params", "{tmp}/zero_m0.toml"], 2, "m0 = 0.0 kg"),
    ("tiny-mass", ["modes", "{tmp}/tiny_mass.toml"], 2, "below havmj's limit"),
    ("huge-mass", ["modes", "{tmp}/huge_mass.toml"], 2, "above havmj's limit"),
    ("freqs-nan", ["frf", "bare", "--freqs", "nan"], 2, "--freqs"),
    # class 4: files that are not what they claim
    ("binary-file", ["modes", "{tmp}/binary.toml"], 2, "not UTF-8"),
    ("latin1-file", ["frf", "bare", "--params", "{tmp}/latin1.toml"], 2, "not UTF-8"),
    ("array-as-name", ["modes", "{tmp}/array_name.toml"], 2, "'name'"),
    ("array-as-link-end", ["modes", "{tmp}/array_end.toml"], 2, "'from' must be a body name"),
    ("output-is-a-folder", ["frf", "bare", "-o", "{tmp}/outdir"], 2, "is a folder"),
    ("input-is-a-folder", ["modes", "{tmp}/folder.toml"], 2, "folder.toml"),
    # class 7: names that would break CSV, XML comments or JSON are refused
    ("name-main", ["mjcf", "{tmp}/main_name.toml"], 2, "reserved"),
    ("name-visual", ["mjcf", "{tmp}/visual_name.toml"], 2, "reserved"),
    ("name-newline", ["mjcf", "{tmp}/newline_name.toml"], 2, "safe in MJCF"),
    ("name-comma", ["frf", "{tmp}/comma_name.toml"], 2, "safe in MJCF"),
    ("name-dashes", ["mjcf", "{tmp}/dashes_name.toml"], 2, "no '--'"),
    ("name-xml", ["mjcf", "{tmp}/xml_name.toml"], 2, "safe in MJCF"),
]


def _prepare(tmp: Path) -> dict[Path, bytes]:
    for rel, content in FILES.items():
        path = tmp / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if rel.endswith("/x"):
            continue
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
    return {p: p.read_bytes() for p in tmp.rglob("*") if p.is_file()}


@pytest.mark.parametrize(("argv", "code", "needle"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_is_one_line_and_changes_no_file(tmp_path, capsys, argv, code, needle):
    before = _prepare(tmp_path)
    args = [a.format(tmp=tmp_path) for a in argv]
    assert main(args) == code
    out, err = capsys.readouterr()
    assert out == ""
    assert err.count("\n") == 1 and err.startswith(f"havmj {args[0]}: error: "), err
    assert "Traceback" not in err and needle in err, err
    after = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    assert after == before  # nothing changed, nothing added (no temporary file left)


def test_a_closed_stdout_ends_quietly():
    proc = subprocess.run(
        f"{sys.executable} -m havmj models | head -1", shell=True, capture_output=True, text=True, cwd=ROOT
    )
    assert proc.stdout.startswith("Built-in models") and proc.stderr == ""


def test_mujoco_writes_no_log_file_and_prints_nothing(tmp_path):
    """A model MuJoCo refuses, and a simulation that blows up: havmj's one line only."""
    bad = tmp_path / "stiff.toml"
    bad.write_text(
        'name = "stiff"\n[[body]]\nname = "a"\nmass = 1e-9\n'
        '[[link]]\nname = "k"\nfrom = "a"\nto = "base"\nstiffness = 1e12\ndamping = 0.0\n'
    )
    proc = subprocess.run(
        [sys.executable, "-m", "havmj", "validate", str(bad), "--freqs", "10", "--timestep", "1e-3"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert proc.returncode in (1, 2) and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and "WARNING" not in proc.stderr
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


def test_a_defect_is_one_line_with_exit_3(monkeypatch, capsys):
    import havmj.cli.analytic

    def broken(system):
        raise ZeroDivisionError("simulated defect")

    monkeypatch.setattr(havmj.cli.analytic, "modes", broken)
    assert main(["modes", "bare"]) == 3
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error: ZeroDivisionError: simulated defect" in err
