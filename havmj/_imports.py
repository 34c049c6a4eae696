"""How havmj's packages import: wing exports loaded on first use, and the old flat module paths.

``lazy_exports`` gives a wing ``__init__`` an explicit ``__all__`` whose names are imported from
their modules only when first used, so ``import havmj`` (and ``havmj --help``) does not load
MuJoCo, numba, dask, matplotlib or rerun; ``lazy_module`` gives a flat module its ``np`` (numpy)
imported on first use, so that ``import havmj``, ``havmj --help`` and ``havmj models`` do not load
numpy either. ``MOVED`` maps the module paths of havmj 0.1's flat
layout to their homes; importing one still works for this release and warns (``FutureWarning``).
"""

from __future__ import annotations

import importlib
import importlib.machinery
import sys
import types
import warnings
from collections.abc import Callable, Mapping, Sequence
from typing import Any


def lazy_exports(
    package: str, exports: Mapping[str, Sequence[str]]
) -> tuple[list[str], Callable[[str], Any], Callable[[], list[str]]]:
    """``(__all__, __getattr__, __dir__)`` for a package exporting ``{module: [name, ...]}``
    (module names relative to ``package``)."""
    home: dict[str, str] = {}
    for module, names in exports.items():
        for name in names:
            if name in home:
                raise ImportError(f"{package}: {name!r} is exported by both {home[name]} and {module}")
            home[name] = f"{package}.{module}"

    def __getattr__(name: str) -> Any:
        if name not in home:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(home[name]), name)
        setattr(sys.modules[package], name, value)
        return value

    def __dir__() -> list[str]:
        return sorted(set(home) | set(vars(sys.modules[package])))

    return list(home), __getattr__, __dir__


class _LazyModule(types.ModuleType):
    """Stands for module ``name`` in the globals of ``owner`` under ``alias`` until first used: the
    first attribute read imports the module and puts it there instead, so later reads are plain
    global look-ups of the real module."""

    def __init__(self, name: str, owner: str, alias: str) -> None:
        super().__init__(name, f"{name}, imported on first use by {owner}")
        self._where = (owner, alias)

    def __getattr__(self, attr: str) -> Any:
        module = importlib.import_module(self.__name__)
        owner, alias = self._where
        if owner in sys.modules and vars(sys.modules[owner]).get(alias) is self:
            setattr(sys.modules[owner], alias, module)
        return getattr(module, attr)


def lazy_module(name: str, owner: str, alias: str) -> types.ModuleType:
    """Module ``name`` for the globals of module ``owner`` (its ``__name__``), bound there as
    ``alias`` and imported on first attribute use: ``np = lazy_module("numpy", __name__, "np")``.
    Nothing is imported, nor put in ``sys.modules``, until then."""
    return _LazyModule(name, owner, alias)


#: The modules that split ``havmj.simulate`` (later ``havmj.mujoco.simulation``) by job.
SIMULATION = tuple(
    f"havmj.mujoco.{m}"
    for m in ("excitation", "simulator", "planning", "harmonics", "transient", "steady_state", "nonlinear")
)
#: Old module path -> the modules its public names now live in (looked up in this order).
MOVED: dict[str, tuple[str, ...]] = {
    "havmj.mjcf": ("havmj.mujoco.builder", "havmj.mujoco.format", "havmj.mujoco.reader"),
    "havmj.mjcf_read": ("havmj.mujoco.reader", "havmj.mujoco.format"),
    "havmj.mjcf_validate": ("havmj.mujoco.check",),
    "havmj.simulate": SIMULATION,
    "havmj.mujoco.simulation": SIMULATION,
    "havmj.validate": ("havmj.mujoco.validation",),
    "havmj.variants": ("havmj.mujoco.variants",),
    "havmj.sweep": ("havmj.record.sweep",),
    "havmj.rerun_mujoco": ("havmj.record.rerun_mujoco",),
    "havmj.population": ("havmj.design.population", "havmj.design.robust"),
    "havmj.figures": ("havmj.report.plots",),
    "havmj.pipeline": ("havmj.report.pipeline",),
    "havmj.errata": ("havmj.report.errata",),
    **{
        f"analytics.{m}": (f"analytics.solvers.{m}",)
        for m in ("hbm", "static", "time_domain", "fast_response", "kernel", "mhb", "shooting")
    },
    "analytics.modes": ("analytics.solvers.modal",),
    "analytics.optimize": ("analytics.glove.optimization",),
    **{f"analytics.{m}": (f"analytics.glove.{m}",) for m in ("bounds", "hands", "grip", "robust")},
    "analytics.iso": (
        "analytics.glove.iso_10819_2013",
        "analytics.glove.iso_5349_1_2001",
        "analytics.glove.iso_8041_1_2017",
        "analytics.glove.iec_61260_1_2014",
        "analytics.glove.iso_fast",
    ),
}


class _Moved(types.ModuleType):
    """An old module path: each attribute is read from the module(s) that now hold it."""

    def __init__(self, name: str, homes: tuple[str, ...]) -> None:
        super().__init__(name, f"Moved: use {homes[0]} (this path goes in the next release).")
        self._homes = homes

    def __getattr__(self, attr: str) -> Any:
        if attr.startswith("__"):
            raise AttributeError(attr)
        for home in self._homes:
            module = importlib.import_module(home)
            if hasattr(module, attr):
                return getattr(module, attr)
        raise AttributeError(f"module {self.__name__!r} has no attribute {attr!r}")


class _MovedFinder:
    """Finder and loader of the old module paths (the import protocol's ``find_spec``,
    ``create_module`` and ``exec_module``; not derived from ``importlib.abc``, whose import costs
    every ``havmj`` command some 10 ms)."""

    def find_spec(self, fullname: str, path: Any = None, target: Any = None) -> Any:
        if fullname not in MOVED:
            return None
        return importlib.machinery.ModuleSpec(fullname, self)

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        homes = MOVED[spec.name]
        warnings.warn(
            f"{spec.name} moved to {', '.join(homes)}; the old path goes in the next release",
            FutureWarning,
            stacklevel=2,
        )
        return _Moved(spec.name, homes)

    def exec_module(self, module: types.ModuleType) -> None:
        pass


def install_moved_finder() -> None:
    """Make the old module paths importable (once per process)."""
    if not any(isinstance(f, _MovedFinder) for f in sys.meta_path):
        sys.meta_path.append(_MovedFinder())
