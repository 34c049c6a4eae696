"""MJCF files that would make MuJoCo wait or allocate without bound: an ``<include>`` of a FIFO, a
device or a huge file, and sizes (``nsample``, ``<size memory>``...) far beyond what a run can
hold. Each is refused in one line naming the include or the attribute, before MuJoCo reads or
compiles it. The FIFO and device cases run in a subprocess with a timeout: before the fix they
hang (MuJoCo opens the FIFO and waits for a writer) or read until the memory is gone."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from havmj import limits
from havmj import mujoco as mjcf
from havmj.errors import HavmjError
from havmj.mujoco import reader

ROOT = Path(__file__).resolve().parents[2]
GLOVED_XML = ROOT / "models" / "mjcf" / "gloved.xml"
GLOVED = GLOVED_XML.read_text()


def _havmj(*argv: str, cwd: Path, timeout: float = 60.0) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run(
        [sys.executable, "-m", "havmj", *argv], cwd=cwd, env=env, capture_output=True, text=True,
        timeout=timeout, stdin=subprocess.DEVNULL,
    )  # fmt: skip


def _scene(folder: Path, include: str, name: str = "scene.xml") -> Path:
    path = folder / name
    path.write_text(f'<mujoco model="s">\n  <include file="{include}"/>\n</mujoco>\n')
    return path


@pytest.mark.parametrize("command", [("validate", "--freqs", "100"), ("frf", "--fmax", "5"), ("modes",)])
def test_an_included_fifo_is_refused_without_waiting(tmp_path, command):
    os.mkfifo(tmp_path / "pipe.xml")  # nobody ever writes to it
    scene = _scene(tmp_path, "pipe.xml")
    done = _havmj(command[0], str(scene), *command[1:], cwd=tmp_path)
    assert done.returncode == 2 and done.stdout == "", done.stderr
    assert done.stderr.count("\n") == 1 and "Traceback" not in done.stderr
    assert "<include file='pipe.xml'>" in done.stderr and str(tmp_path / "pipe.xml") in done.stderr
    assert "FIFO" in done.stderr


def test_an_included_device_is_refused_without_reading_it(tmp_path):
    scene = _scene(tmp_path, "/dev/zero", "SCENE.XML")
    code = f"from havmj.mujoco.reader import read\nread({str(scene)!r})"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 1
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("havmj.errors.HavmjError:") and "<include file='/dev/zero'>" in last
    assert "a character device, not a regular file" in last


def test_includes_are_bounded_together(tmp_path, monkeypatch):
    """Each include is under the limit, but the file and its includes together are over it."""
    monkeypatch.setattr(reader, "MAX_INPUT_BYTES", 2000)
    pad = "<!--" + "x" * 950 + "-->"
    (tmp_path / "a.xml").write_text(f'<mujoco>{pad}<include file="b.xml"/></mujoco>\n')
    (tmp_path / "b.xml").write_text(f"<mujoco>{pad}<option/></mujoco>\n")
    with pytest.raises(HavmjError, match=r"<include file='b.xml'>.*more than 2000 bytes") as err:
        mjcf.read(_scene(tmp_path, "a.xml"))
    assert str(tmp_path / "b.xml") in str(err.value)


def test_a_huge_include_is_refused_before_reading(tmp_path):
    big = tmp_path / "big.xml"
    with open(big, "wb") as fh:  # sparse: no disk used
        fh.truncate(limits.MAX_INPUT_BYTES + 1)
    with pytest.raises(HavmjError, match=rf"<include file='big.xml'>.*{limits.MAX_INPUT_BYTES + 1} bytes"):
        mjcf.read(_scene(tmp_path, "big.xml"))


def test_nested_includes_are_read_by_havmj_from_the_main_files_folder(tmp_path, monkeypatch):
    """MuJoCo resolves every include against the main file's folder; havmj hands it the bytes it
    read, so an upper-case FILE.XML (parsed from its text) finds them from any working folder."""
    body = GLOVED.split("<mujoco", 1)[1].split(">", 1)[1].rsplit("</mujoco>", 1)[0]
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "outer.xml").write_text('<mujoco>\n<include file="inner.xml"/>\n</mujoco>\n')
    (tmp_path / "inner.xml").write_text(f"<mujoco>{body}</mujoco>\n")
    scene = _scene(tmp_path, "sub/outer.xml", "SCENE.XML")
    monkeypatch.chdir("/")
    got, want = mjcf.read(scene), mjcf.read(GLOVED_XML)
    assert got.name == "s" and (got.bodies, got.links) == (want.bodies, want.links)


def test_a_missing_include_names_its_path(tmp_path):
    with pytest.raises(HavmjError, match=r"an <include> names a missing file 'no\.xml'") as err:
        mjcf.read(_scene(tmp_path, "no.xml"))
    assert str(tmp_path / "no.xml") in str(err.value) and "malformed" not in str(err.value)


def test_a_long_control_history_is_refused_before_compiling(tmp_path, cli):
    """``nsample="100000"`` made MuJoCo's state 400017 numbers per step; recorded over a run of
    36000 steps that asked for 108 GiB."""
    path = tmp_path / "history.xml"
    path.write_text(GLOVED.replace('nsample="8"', 'nsample="100000"', 1))
    code, out, err = cli("validate", str(path), "--freqs", "100")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert 'nsample="100000"' in err and f"more than {limits.MAX_HISTORY_SAMPLES} samples" in err
    path.write_text(GLOVED.replace('nsample="8"', f'nsample="{limits.MAX_HISTORY_SAMPLES}"'))
    assert mjcf.inspect(path).actuators[0].nsample == limits.MAX_HISTORY_SAMPLES


@pytest.mark.parametrize(
    ("size", "need"),
    [
        ('memory="1073741824"', 2**30),
        ('nuserdata="200000000"', 8 * 200_000_000),
        ('nuser_body="50000000"', None),  # x the file's bodies
    ],
)
def test_sizes_are_bounded_before_compiling(tmp_path, size, need):
    path = tmp_path / "sizes.xml"
    path.write_text(GLOVED.replace("<option ", f"<size {size}/>\n  <option ", 1))
    spec = reader.load_spec(path)
    if need is None:
        need = 8 * 50_000_000 * len(spec.bodies)
    assert reader.check_sizes(spec, "f", available=10**12) == pytest.approx(need)
    attribute, value = size.split("=")
    with pytest.raises(HavmjError, match=rf"^f: <size {attribute}={value}>: needs about .* lower <size"):
        reader.check_sizes(spec, "f", available=int(need))  # more than half of it


def test_what_a_run_records_is_bounded_before_it_runs(tmp_path, monkeypatch, cli):
    """The states MuJoCo records over a run (its control histories included) must fit in memory."""
    monkeypatch.setattr(limits, "available_memory", lambda: 10_000)
    code, out, err = cli("validate", str(GLOVED_XML), "--freqs", "100")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "state numbers: needs about" in err and "nsample" in err


@pytest.mark.parametrize("name", ["gloved.xml", "GLOVED.XML", "Gloved.Xml"])
def test_frf_and_modes_read_an_mjcf_file_in_any_case(tmp_path, cli, name):
    """One rule (``havmj.mechanism.is_mjcf_path``): a model file ending in .xml in any case is MJCF."""
    from havmj.hand_arm import resolve
    from havmj.mechanism import is_mjcf_path

    path = tmp_path / name
    path.write_text(GLOVED)
    assert is_mjcf_path(path) and not is_mjcf_path(tmp_path / "gloved.toml")
    for command in (("frf", "--fmax", "20"), ("modes",)):
        code, out, err = cli(command[0], str(path), *command[1:])
        assert code == 0, err
        assert (code, out) == cli(command[0], "gloved", *command[1:])[:2]
    code, out, err = cli("modes", str(path), "--params", "table1")
    assert code == 2 and "carries its own numbers" in err
    with pytest.raises(HavmjError, match="an MJCF file, not a mechanism TOML"):
        resolve(str(path))


@pytest.mark.parametrize(
    ("asset", "named"),
    [
        ('<mesh name="me" file="pipe.stl"/>', "mesh 'me' file 'pipe.stl'"),  # read when compiling
        ('<model name="other" file="pipe.stl"/>', "<model file='pipe.stl'>"),  # read when parsing
    ],
)
def test_an_asset_file_that_is_a_fifo_is_refused_without_waiting(tmp_path, asset, named):
    os.mkfifo(tmp_path / "pipe.stl")
    text = GLOVED.replace("<worldbody>", f"<asset>{asset}</asset>\n  <worldbody>", 1)
    (tmp_path / "m.xml").write_text(text)
    done = _havmj("validate", "m.xml", "--freqs", "100", cwd=tmp_path)
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    assert named in done.stderr and "FIFO" in done.stderr


@pytest.mark.parametrize(
    "argv",
    [
        ("validate", "gloved", "--freqs", "100", "--timestep", "1e308"),  # was exit 3 (ZeroDivisionError)
        ("mjcf", "gloved", "--timestep", "1e308"),  # wrote delay="0" (3 steps overflowed)
        ("validate", "FILE", "--freqs", "100"),  # <option timestep="1e308">: was exit 3
    ],
)
def test_a_time_step_beyond_the_limit_is_refused(tmp_path, cli, argv):
    path = tmp_path / "big.xml"
    path.write_text(re.sub(r'timestep="[^"]*"', 'timestep="1e308"', GLOVED, count=1))
    code, out, err = cli(*(str(path) if a == "FILE" else a for a in argv))
    assert code == 2 and out == "" and err.count("\n") == 1, err
    assert "1e+308" in err and f"limit of {limits.MAX_TIMESTEP_S:g} s" in err
