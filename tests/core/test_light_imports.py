"""The flat modules load no numpy until used (issue 21 item 5), and their numpy-free checks agree
with the numpy ones they stand in front of: the same values accepted, the same one-line errors."""

from __future__ import annotations

import sys
import types

import numpy as np
import pytest

from analytics.solvers import hbm
from havmj import hand_arm
from havmj._imports import lazy_module
from havmj.errors import HavmjError, check_integer
from havmj.limits import check_frequency_list, check_grid_spec


def test_lazy_module_imports_on_first_use_and_rebinds_itself(monkeypatch):
    owner = types.ModuleType("havmj_test_owner")
    monkeypatch.setitem(sys.modules, owner.__name__, owner)
    monkeypatch.delitem(sys.modules, "colorsys", raising=False)
    owner.cs = lazy_module("colorsys", owner.__name__, "cs")
    assert "colorsys" not in sys.modules
    assert owner.cs.rgb_to_hsv(1.0, 0.0, 0.0) == (0.0, 1.0, 1.0)
    assert owner.cs is sys.modules["colorsys"]


@pytest.mark.parametrize("value", [3, np.int64(3), np.uint8(3), np.int32(0)])
def test_check_integer_takes_python_and_numpy_integers(value):
    assert check_integer(value, "n") == int(value) and type(check_integer(value, "n")) is int


@pytest.mark.parametrize("value", [True, np.bool_(True), 3.0, np.float64(3.0), "3", np.array(3), None])
def test_check_integer_refuses_what_is_not_an_integer(value):
    with pytest.raises(HavmjError, match="n: must be an integer >= 0"):
        check_integer(value, "n")


def _outcome(f, *args, **kwargs):
    try:
        return "ok", f(*args, **kwargs)
    except HavmjError as exc:
        return "error", str(exc)


GRIDS = [
    (0.0, 500.0, 1.0),
    (5.0, 500.0, 5.0),
    (0.0, 10.0, 3.0),
    (0.1, 0.3, 0.1),
    (-1.0, 10.0, 1.0),
    (0.0, -1.0, 1.0),
    (10.0, 5.0, 1.0),
    (0.0, 2e6, 1.0),
    (0.0, 10.0, 0.0),
    (0.0, 10.0, 11.0),
    (0.0, 1e6, 1e-3),
    (0.0, float("nan"), 1.0),
    (np.float64(0.0), np.int64(20), np.float32(0.5)),
    (0.0, "10", 1.0),
]


@pytest.mark.parametrize(("fmin", "fmax", "df"), GRIDS)
def test_the_grid_check_and_the_grid_agree(fmin, fmax, df):
    kind, spec = _outcome(check_grid_spec, fmin, fmax, df)
    grid_kind, grid = _outcome(hbm.frequency_grid, fmin, fmax, df)
    assert kind == grid_kind
    if kind == "ok":
        assert spec[3] == grid.size and grid[0] == spec[0] and grid[-1] <= spec[1] + 1e-9 * spec[2]
    else:
        assert spec == grid


def test_a_subnormal_step_is_refused_not_an_overflow():
    with pytest.raises(HavmjError, match="df: 5e-324 Hz gives inf frequencies"):
        hbm.frequency_grid(0.0, 1.0, 5e-324)


LISTS = [[10.0, 20.0], [0.0], [1.0, -2.0, -3.0], [1.0, float("nan")], [float("inf")], [2e6, 1.0], [5.0, 0.0]]


@pytest.mark.parametrize("values", LISTS)
@pytest.mark.parametrize("positive", [False, True])
def test_the_list_check_and_the_array_check_agree(values, positive):
    kind, plain = _outcome(check_frequency_list, values, "--freqs", positive)
    array_kind, array = _outcome(hbm.check_frequencies, values, where="--freqs", positive=positive)
    assert kind == array_kind
    if kind == "ok":
        assert plain == array.tolist()
    else:
        assert plain == array


def test_the_glove_arrays_are_made_once_from_the_tables():
    for name, values in hand_arm._GLOVE_ARRAYS.items():
        a = getattr(hand_arm, name)
        assert a.dtype == float and a.shape == (14,) and a.tolist() == [float(v) for v in values]
        assert getattr(hand_arm, name) is a
    optimum = hand_arm.PARAMETER_SETS["paper-optimum"]
    assert [optimum[p] for p in hand_arm.GLOVE_PARAMETERS] == hand_arm.PAPER_OPTIMUM.tolist()
    assert all(type(optimum[p]) is float for p in hand_arm.GLOVE_PARAMETERS)
    with pytest.raises(AttributeError, match="no attribute 'GLOVE_MIDDLE'"):
        hand_arm.GLOVE_MIDDLE  # noqa: B018


@pytest.mark.parametrize(
    "change", [{}, {"mH": 0.0, "mtf": 0.0, "mtp": 0.0}, {"m0": 1e-12}, {"mg5": 0.0, "mg6": 0.0, "mH": 0.0}]
)
def test_the_body_mass_check_says_the_same_for_numbers_and_arrays(change):
    numbers = {**hand_arm.TABLE1, **change}
    arrays = {name: np.asarray(v) for name, v in numbers.items()}
    assert _outcome(hand_arm.check_body_masses, numbers) == _outcome(hand_arm.check_body_masses, arrays)
