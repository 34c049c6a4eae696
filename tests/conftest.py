"""Shared fixtures: the paper's models and parameter sets."""

from __future__ import annotations

import pytest

from havmj.hand_arm import PARAMETER_SETS, model


@pytest.fixture(scope="session")
def table1() -> dict[str, float]:
    return dict(PARAMETER_SETS["table1"])


@pytest.fixture(scope="session")
def bare():
    return model("bare")


@pytest.fixture(scope="session")
def gloved():
    return model("gloved")


@pytest.fixture(scope="session")
def gloved_optimum():
    return model("gloved", "paper-optimum")
