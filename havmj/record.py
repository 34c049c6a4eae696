"""Log a simulated hand-arm motion to a rerun recording: the hand, a diagram, time series, FRF.

Three recordings, all from MuJoCo simulations of the mechanism's MJCF model (``havmj.mjcf``):

- ``record``: the motion from rest under the base motion ``Z0 cos(2 pi f t)``;
- ``record_modes``: every natural mode as an animation of one damped period (``analytics.modes``);
- ``record_sweep``: a slow logarithmic sweep of the base (``havmj.sweep``), its envelope against
  the exact HBM magnitude.

Two 3D views (``view``): ``hand``, the MuJoCo model's own visual geoms (the hand gripping the
handle that ``python -m mujoco.viewer`` shows, logged by ``havmj.rerun_mujoco``), and ``diagram``,
one box per body and every link a spring (zigzag) and/or a damper (dashpot) drawn as line strips
between the bodies it joins, or down to a ``ground`` or ``base`` anchor. All DOFs move along z; the
diagram spreads the bodies along x (like a mode-shape plot). Both draw each body at ``rest position
+ scale * z(t)``: ``scale`` (dimensionless, logged as text) makes micrometre motions visible. Rest
positions come from each body's ``position = [x, y, z]`` (m) in the mechanism file; bodies
without one are placed in a row along x (``Mechanism.layout``).

Entities (``P`` is ``""`` for the recorded model and ``"bare/"`` for the ``compare`` model):

- ``P motion/<dof>`` and ``P motion/base``: displacement in m, ``rr.Scalars`` sent in bulk with
  ``send_columns`` on the duration timeline ``time`` (s of simulated time);
- ``P hand/<body>`` (a ``Transform3D`` per time) and ``P hand/<body>/<geom>`` (static primitives):
  the hand view;
- ``P scene/bodies/<dof>``, ``P scene/links/<link>/{spring,damper}``, ``P scene/anchors/{ground,base}``:
  the diagram on the same timeline;
- ``P frf/<dof>``: exact HBM transmissibility ``|Z|/Z0`` (m/m) against frequency in Hz (a static
  ``rr.BarChart`` with abscissa, so it shows on any timeline), ``P frf/<dof>/drive``: its value at
  the driving frequency;
- ``relative/palm`` and ``relative/finger`` (with ``compare``): gloved / bare transmissibility;
- ``modes/<k>`` (``record_modes``): mode ``k`` (from 1) with its frequency, damping ratio and label
  text as ``rr.AnyValues``; ``modes/<k>/hand/...`` its hand and ``modes/<k>/shape/<dof>`` each DOF's
  motion (relative to the largest), on the sequence timeline ``mode`` (frames of one period);
- ``sweep/<dof>/mujoco`` and ``sweep/<dof>/hbm``, ``sweep/drive`` (``record_sweep``): the envelope
  per drive cycle, the exact magnitude there (m/m) and the drive frequency (Hz), on ``time`` and on
  the drive-frequency timeline ``freq`` (a sequence in mHz), which the hand and the motion are on too;
- ``info``: a markdown text with the model, excitation and the displacement scale.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from analytics.hbm import FINGER, PALM, frequency_grid, frequency_response, relative_transmissibility
from analytics.modes import Modes, modes
from havmj import outputs, rerun_mujoco
from havmj.errors import HavmjError, check_number
from havmj.mechanism import BASE, GROUND, Body, Mechanism
from havmj.signals import TimeResponse
from havmj.sweep import (
    ENVELOPE_TOLERANCE,
    MIN_COMPARED_CYCLES,
    QUASI_STATIC_RATE,
    Sweep,
    minimum_duration,
    quasi_static_duration,
    run,
    start_time,
)

T = TypeVar("T")

#: rerun application id of havmj recordings (viewer blueprints are remembered per id).
APPLICATION_ID = "havmj"
#: Name of the duration timeline, in s of simulated time.
TIMELINE = rerun_mujoco.TIMELINE
#: The 3D views a recording can carry: the MuJoCo model's geoms, the spring/damper diagram, or both.
VIEWS = ("hand", "diagram", "both")
#: Sequence timeline of the mode animations: the frame within one damped period.
MODE_TIMELINE = "mode"
#: Frames per period of a mode animation.
MODE_FRAMES = 48
#: Sequence timeline of the sweep's instantaneous drive frequency, in mHz (rerun timelines are
#: integer sequences or times).
FREQ_TIMELINE = "freq"
#: Most samples a recording logs (duration x rate).
MAX_SAMPLES = 5_000_000
#: Anchors (ground, base) are drawn this far (m) below the body they hold.
ANCHOR_DROP = 0.08
#: The automatic scale draws the largest displacement as about this many metres.
TARGET_DISPLAY = 0.015
#: Vertical offset (m) of the ``compare`` hand below the recorded one.
COMPARE_OFFSET = (0.0, 0.0, -0.25)
#: Highest frequency (Hz) of the FRF curves unless the driving frequency needs more.
FRF_MAX_HZ = 500.0

#: Display label and colour (RGB) of a body by its role (``havmj.mechanism.ROLES``).
_ROLE_STYLE = {
    "arm": ("arm", (214, 170, 130)),
    "palm": ("palm", (235, 190, 150)),
    "fingers": ("fingers", (235, 190, 150)),
    "palm_tissue": ("tissue", (240, 130, 140)),
    "finger_tissue": ("tissue", (240, 130, 140)),
    "handle": ("handle", (150, 160, 175)),
}
#: Curve colour index of each role, so a DOF keeps its colour in every model.
_SERIES = {"arm": 0, "fingers": 1, "palm": 2, "handle": 3, "palm_tissue": 4, "finger_tissue": 5}
_PALETTE = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189), (140, 86, 75)]
_PALETTE_NAMES = ["blue", "orange", "green", "red", "purple", "brown"]
_SPRING_COLOR = (90, 140, 230)
_DAMPER_COLOR = (230, 140, 40)
_ANCHOR_COLORS = {GROUND: (60, 60, 60), BASE: (200, 40, 40)}
_DRIVE_COLOR = (220, 30, 30)
_BASE_SERIES_COLOR = (200, 200, 200)


def label(body: Body) -> str:
    """Display label of a body: its DOF name and, if it has a role, the role."""
    return f"{body.name} {_ROLE_STYLE[body.role][0]}" if body.role in _ROLE_STYLE else body.name


def color(body: Body, index: int) -> tuple[int, int, int]:
    """Display colour (RGB) of a body."""
    return _ROLE_STYLE[body.role][1] if body.role in _ROLE_STYLE else _PALETTE[index % len(_PALETTE)]


def series_color(body: Body, index: int) -> tuple[int, int, int]:
    """Colour of a body's curves: distinct per DOF, the same for a role in every model."""
    return _PALETTE[_SERIES.get(body.role, index) % len(_PALETTE)]


def colour_key(mech: Mechanism) -> str:
    """``"z0 blue, zf orange, ..."``: the curve colour of every DOF, in words."""
    return ", ".join(
        f"{b.name} {_PALETTE_NAMES[_SERIES.get(b.role, i) % len(_PALETTE)]}"
        for i, b in enumerate(mech.bodies)
    )


def layout(mech: Mechanism) -> dict[str, np.ndarray]:
    """Rest display position (x, y, z) in m of every body: ``Mechanism.layout``, the rule the MJCF
    visuals use too."""
    return {name: np.asarray(p, float) for name, p in mech.layout().items()}


def half_sizes(mech: Mechanism, rest: Mapping[str, np.ndarray]) -> np.ndarray:
    """Box half sizes (m), shape ``(n, 3)``: growing as the cube root of the mass, and in x at
    most 0.4 of the distance to the nearest other body so that neighbours do not overlap."""
    mass = np.array([b.mass for b in mech.bodies])
    h = np.clip(0.02 * np.cbrt(mass), 0.006, 0.03)
    pos = np.stack([rest[d] for d in mech.dofs])
    dist = np.linalg.norm(pos[:, None] - pos[None], axis=-1)
    np.fill_diagonal(dist, np.inf)
    hx = np.minimum(h, 0.4 * dist.min(axis=1))
    return np.stack([hx, h, h], axis=1)


def nice_scale(max_displacement: float, target: float = TARGET_DISPLAY) -> float:
    """A 1-2-5 scale factor that draws ``max_displacement`` (m) as at most about ``target`` m."""
    if not (math.isfinite(max_displacement) and max_displacement > 0):
        return 1.0
    raw = target / max_displacement
    decade = 10.0 ** math.floor(math.log10(raw))
    return max(m * decade for m in (1.0, 2.0, 5.0) if m * decade <= raw * (1 + 1e-12))


def check_positive(name: str, value: float, unit: str) -> float:
    """``value`` as a float, finite and > 0, else a one-line ``HavmjError`` naming ``name``."""
    return check_number(value, name, unit)


def sample_rate(freq_hz: float, rate_hz: float | None = None) -> float:
    """Logging rate in Hz: ``rate_hz``, or by default 1 kHz but at least 20 samples per period."""
    if rate_hz is None:
        return max(1000.0, 20.0 * freq_hz)
    rate = check_positive("--rate", rate_hz, "Hz")
    if rate < 2 * freq_hz:
        raise HavmjError(f"--rate: {rate!r} Hz is below twice the driving frequency ({freq_hz!r} Hz)")
    return rate


def simulate(
    mech: Mechanism, freq_hz: float, duration: float, amplitude: float, rate_hz: float
) -> TimeResponse:
    """The MuJoCo motion from rest under the base motion ``amplitude cos(2 pi f t)`` (m), sampled at
    ``rate_hz`` over ``[0, duration]`` s (``havmj.simulate``). The one call into a solver here."""
    from havmj.simulate import simulate as mujoco_simulate

    return mujoco_simulate(mech, freq_hz, duration, amplitude=amplitude, sample_rate=rate_hz)


def check_inputs(
    freq_hz: float, duration: float, amplitude: float, rate_hz: float | None, scale: float | None
) -> tuple[float, float, float, float, float | None]:
    """Validated ``(freq_hz, duration s, amplitude m, rate_hz, scale)``; the rate defaulted by
    ``sample_rate``. Bad values raise a one-line ``HavmjError`` named after the CLI option."""
    freq_hz = check_positive("--freq", freq_hz, "Hz")
    duration = check_positive("--duration", duration, "s")
    amplitude = check_positive("--amplitude", amplitude, "m")
    rate = sample_rate(freq_hz, rate_hz)
    check_samples(duration, rate)
    if scale is not None:
        scale = check_positive("--scale", scale, "(dimensionless)")
    return freq_hz, duration, amplitude, rate, scale


def check_samples(duration: float, rate: float) -> None:
    """Refuse, before any work, a recording of more than ``MAX_SAMPLES`` samples."""
    if duration * rate > MAX_SAMPLES:
        raise HavmjError(
            f"--duration x --rate: {duration * rate:.0f} samples; at most {MAX_SAMPLES:,} "
            "(shorten --duration or lower --rate)"
        )


def check_view(view: str) -> str:
    """``view`` if it is one of ``VIEWS``, else a one-line ``HavmjError``."""
    if view not in VIEWS:
        raise HavmjError(f"--view: expected one of {', '.join(VIEWS)}, got {view!r}")
    return view


def _views(view: str) -> tuple[bool, bool]:
    """(hand, diagram) for a ``view``."""
    check_view(view)
    return view in ("hand", "both"), view in ("diagram", "both")


@dataclass(frozen=True)
class Recorded:
    """What ``record`` logged: the motions (m, s), the displacement scale, the FRF grid (Hz), the
    view and the hand's logged geoms (``None`` without the hand view)."""

    response: TimeResponse
    compare: TimeResponse | None
    scale: float
    freq_hz: float
    frf_hz: np.ndarray
    view: str = "both"
    hand: rerun_mujoco.LoggedModel | None = None
    name: str = ""

    def summary(self) -> str:
        """One line: what was recorded."""
        r = self.response
        return (
            f"{self.name} at {self.freq_hz:g} Hz, {len(r.t)} samples over {r.t[-1]:g} s, "
            f"view {self.view}, displacement x {self.scale:g}"
        )


def record(
    rec: rr.RecordingStream,
    mech: Mechanism,
    freq_hz: float,
    *,
    duration: float = 2.0,
    amplitude: float = 1e-5,
    rate_hz: float | None = None,
    scale: float | None = None,
    compare: Mechanism | None = None,
    view: str = "both",
) -> Recorded:
    """Simulate ``mech`` (and ``compare``, e.g. the bare hand) and log everything to ``rec``.

    Parameters
    ----------
    rec : the recording stream to log to (its sink, file or viewer, is set by the caller).
    mech : the mechanism to simulate.
    freq_hz : driving frequency in Hz, > 0.
    duration : simulated time in s, > 0.
    amplitude : base displacement amplitude in m, > 0.
    rate_hz : logging (sampling) rate in Hz; default ``sample_rate(freq_hz)``.
    scale : displacement magnification of the 3D scene; default ``nice_scale`` of the largest motion.
    compare : a second mechanism drawn below the first and compared with it (relative
        transmissibility of ``zp`` and ``zf`` when both have them).
    view : ``"hand"`` (the MuJoCo model's geoms), ``"diagram"`` (springs and dampers) or ``"both"``.
    """
    freq_hz, duration, amplitude, rate, scale = check_inputs(freq_hz, duration, amplitude, rate_hz, scale)
    show_hand, show_diagram = _views(view)
    if compare is not None:
        for m in (mech, compare):
            m.dof_of(PALM), m.dof_of(FINGER)

    response = simulate(mech, freq_hz, duration, amplitude, rate)
    other = simulate(compare, freq_hz, duration, amplitude, rate) if compare is not None else None
    if scale is None:
        peak = max(float(np.abs(r.z).max()) for r in (response, other) if r is not None)
        scale = nice_scale(max(peak, amplitude))

    f = frequency_grid(1.0, max(FRF_MAX_HZ, math.ceil(1.5 * freq_hz)), 1.0)
    rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    models = [("", mech, response)] + ([("bare/", compare, other)] if compare is not None else [])
    hand = None
    for prefix, m, r in models:
        log_motion(rec, m, r, prefix=prefix)
        if show_hand:
            logged = log_hand(rec, m, r, scale, prefix=prefix)
            hand = hand or logged
        if show_diagram:
            log_scene(rec, m, r, scale, prefix=prefix)
        log_frf(rec, m, f, freq_hz, prefix=prefix)
    if compare is not None:
        for part in ("hand", "scene"):
            rec.log(f"bare/{part}", rr.Transform3D(translation=COMPARE_OFFSET), static=True)
        log_relative(rec, mech, compare, f, freq_hz)
    rec.log(
        "info",
        rr.TextDocument(
            describe(mech, compare, freq_hz, duration, amplitude, rate, scale, view),
            media_type=rr.MediaType.MARKDOWN,
        ),
        static=True,
    )
    rec.send_blueprint(blueprint(mech, compare, freq_hz, scale, view))
    name = mech.name + (f" vs {compare.name}" if compare is not None else "")
    return Recorded(response, other, scale, freq_hz, f, view, hand, name)


def _time(t: np.ndarray, indexes: Sequence[rr.TimeColumn] = ()) -> list[rr.TimeColumn]:
    return [rr.TimeColumn(TIMELINE, duration=np.asarray(t, float)), *indexes]


def hand_model(mech: Mechanism) -> mujoco.MjModel:
    """The compiled MuJoCo model of ``mech`` (``havmj.mjcf``): what the hand view draws."""
    from havmj.mjcf import build

    return build(mech).compile()


def joint_positions(model: mujoco.MjModel, mech: Mechanism, z: np.ndarray) -> np.ndarray:
    """``qpos`` of shape ``(T, nq)`` from DOF displacements ``z`` of shape ``(T, n)`` (m), matched
    by joint name (each DOF is the slide joint of its name)."""
    z = np.atleast_2d(np.asarray(z, float))
    q = np.tile(np.asarray(model.qpos0, float), (len(z), 1))
    for i, d in enumerate(mech.dofs):
        j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, d)
        q[:, model.jnt_qposadr[j]] = z[:, i]
    return q


def log_hand(
    rec: rr.RecordingStream,
    mech: Mechanism,
    r: TimeResponse,
    scale: float,
    *,
    prefix: str = "",
    indexes: Sequence[rr.TimeColumn] = (),
    model: mujoco.MjModel | None = None,
) -> rerun_mujoco.LoggedModel:
    """The hand view under ``P hand``: the MuJoCo model's visual geoms, each body at ``rest + scale
    * z(t)`` (``havmj.rerun_mujoco``), on ``time`` and the further ``indexes``."""
    model = hand_model(mech) if model is None else model
    root = f"{prefix}hand"
    logged = rerun_mujoco.log_model(rec, model, root=root)
    q = joint_positions(model, mech, r.z)
    rerun_mujoco.log_motion(rec, model, q, t=r.t, indexes=indexes, root=root, slide_scale=scale)
    return logged


def log_motion(
    rec: rr.RecordingStream,
    mech: Mechanism,
    r: TimeResponse,
    *,
    prefix: str = "",
    indexes: Sequence[rr.TimeColumn] = (),
) -> None:
    """Every DOF and the base motion as ``rr.Scalars`` in m, one ``send_columns`` call each, on
    ``time`` and the further ``indexes``."""
    index = _time(r.t, indexes)
    series = [
        *((b.name, r.dof(b.name), series_color(b, i)) for i, b in enumerate(mech.bodies)),
        (BASE, r.zb, _BASE_SERIES_COLOR),
    ]
    labels = {b.name: label(b) for b in mech.bodies} | {BASE: "base"}
    for name, values, rgb in series:
        path = f"{prefix}motion/{name}"
        title = f"{labels[name]} (m)"
        rec.log(path, rr.SeriesLines(names=title, colors=[rgb], widths=1.5), static=True)
        rec.send_columns(path, indexes=index, columns=rr.Scalars.columns(scalars=np.asarray(values, float)))


def _anchor_points(
    mech: Mechanism, rest: Mapping[str, np.ndarray]
) -> dict[str, list[tuple[str, np.ndarray]]]:
    """For each anchor kind, the (body, rest point in m) of every link to it."""
    out: dict[str, list[tuple[str, np.ndarray]]] = {GROUND: [], BASE: []}
    for link in mech.links:
        for end, other in ((link.a, link.b), (link.b, link.a)):
            if end in out:
                point = rest[other] - np.array([0.0, 0.0, ANCHOR_DROP])
                if not any(b == other for b, _ in out[end]):
                    out[end].append((other, point))
    return out


def log_scene(
    rec: rr.RecordingStream,
    mech: Mechanism,
    r: TimeResponse,
    scale: float,
    *,
    prefix: str = "",
    indexes: Sequence[rr.TimeColumn] = (),
) -> None:
    """The diagram: boxes at ``rest + scale * z(t)``, sent in bulk on ``time`` and the further
    ``indexes``; each link's spring and damper drawn once at rest (static line strips) below an
    entity whose ``Transform3D`` (``link_transform``) moves them with the link's ends."""
    rest = layout(mech)
    sizes = half_sizes(mech, rest)
    index = _time(r.t, indexes)
    up = np.array([0.0, 0.0, 1.0])
    # (T, 3) scene trajectory of every body and anchor
    track = {d: rest[d] + scale * r.dof(d)[:, None] * up for d in mech.dofs}
    anchors = _anchor_points(mech, rest)
    moving = {GROUND: np.zeros_like(r.zb), BASE: r.zb}
    anchor_rest = {(kind, body): point for kind, points in anchors.items() for body, point in points}
    for (kind, body), point in anchor_rest.items():
        track[(kind, body)] = point + scale * moving[kind][:, None] * up
    pos = np.stack([rest[d] for d in mech.dofs])
    gap = np.linalg.norm(pos[:, None] - pos[None], axis=-1) + np.diag(np.full(len(pos), np.inf))
    for i, body in enumerate(mech.bodies):
        d = body.name
        path = f"{prefix}scene/bodies/{d}"
        # the role only where there is room for it; the time series legend always has it
        text = label(body) if gap[i].min() >= 0.08 else d
        rec.log(
            path,
            rr.Boxes3D(half_sizes=[sizes[i]], colors=[color(body, i)], labels=[text], fill_mode="solid"),
            static=True,
        )
        rec.send_columns(path, indexes=index, columns=rr.Boxes3D.columns(centers=track[d]))
    for kind, points in anchors.items():
        if not points:
            continue
        path = f"{prefix}scene/anchors/{kind}"
        half = [[0.02, 0.02, 0.004]] * len(points)
        rec.log(
            path,
            rr.Boxes3D(
                half_sizes=half,
                colors=[_ANCHOR_COLORS[kind]] * len(points),
                labels=[kind] * len(points),
                fill_mode="solid",
            ),
            static=True,
        )
        centers = np.stack([track[(kind, b)] for b, _ in points], axis=1)  # (T, A, 3)
        rec.send_columns(
            path,
            indexes=index,
            columns=rr.Boxes3D.columns(centers=centers.reshape(-1, 3)).partition(
                np.full(len(r.t), len(points))
            ),
        )
    for link in mech.links:
        (a0, da), (b0, db) = (
            (anchor_rest[(end, other)], scale * moving[end])
            if end in (GROUND, BASE)
            else (rest[end], scale * r.dof(end))
            for end, other in ((link.a, link.b), (link.b, link.a))
        )
        path = f"{prefix}scene/links/{link.name}"
        matrix, shift = link_transform(a0, b0, da, db)
        rec.send_columns(
            path, indexes=index, columns=rr.Transform3D.columns(mat3x3=matrix, translation=shift)
        )
        perp = _perpendicular(a0, b0)
        both = link.stiffness > 0 and link.damping > 0
        ends = (a0[None], b0[None])
        if link.stiffness > 0:
            strip = spring(*ends, perp, offset=0.007 if both else 0.0)[0]
            rec.log(
                f"{path}/spring",
                rr.LineStrips3D([strip], colors=[_SPRING_COLOR], radii=[0.0012]),
                static=True,
            )
        if link.damping > 0:
            strips = damper(*ends, perp, offset=-0.007 if both else 0.0)[0]  # (3, 4, 3)
            rec.log(
                f"{path}/damper",
                rr.LineStrips3D(list(strips), colors=[_DAMPER_COLOR], radii=[0.0012]),
                static=True,
            )


def link_transform(
    a0: np.ndarray, b0: np.ndarray, da: np.ndarray, db: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The affine map ``p -> M p + c`` (per time) that moves a link drawn at rest between ``a0`` and
    ``b0`` (m) when its ends move by ``da``, ``db`` (m, shape ``(T,)``) along z: a point a fraction
    ``s`` of the way from ``a0`` to ``b0`` moves by ``da + s (db - da)``. Returns ``M`` of shape
    ``(T, 3, 3)`` and ``c`` of shape ``(T, 3)``, for one ``Transform3D`` per time instead of every
    point of the spring and damper."""
    d = np.asarray(b0, float) - np.asarray(a0, float)
    length2 = float(d @ d)
    u = d / length2 if length2 > 1e-24 else np.zeros(3)
    delta = np.asarray(db, float) - np.asarray(da, float)
    matrix = np.tile(np.eye(3), (len(delta), 1, 1))
    matrix[:, 2, :] += delta[:, None] * u
    shift = np.zeros((len(delta), 3))
    shift[:, 2] = np.asarray(da, float) - float(np.asarray(a0, float) @ u) * delta
    return matrix, shift


def _perpendicular(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Unit vector normal to ``b - a`` in the x-z plane (the plane the scene is viewed in)."""
    d = b - a
    n = np.cross(d, [0.0, 1.0, 0.0])
    norm = np.linalg.norm(n)
    return n / norm if norm > 1e-12 else np.array([1.0, 0.0, 0.0])


def spring(
    a: np.ndarray, b: np.ndarray, perp: np.ndarray, *, offset: float = 0.0, coils: int = 6
) -> np.ndarray:
    """Zigzag spring from ``a`` to ``b`` (each ``(T, 3)``, m): points of shape ``(T, K, 3)``."""
    s = np.concatenate([[0.0], np.linspace(0.2, 0.8, 2 * coils + 1), [1.0]])
    zig = np.zeros_like(s)
    zig[2:-2:2] = 0.005
    zig[3:-2:2] = -0.005
    return a[:, None] + s[None, :, None] * (b - a)[:, None] + (offset + zig)[None, :, None] * perp


def damper(a: np.ndarray, b: np.ndarray, perp: np.ndarray, *, offset: float = 0.0) -> np.ndarray:
    """Dashpot from ``a`` to ``b``: a rod with a piston from ``a``, a cup on ``b``. Shape
    ``(T, 3, 4, 3)``: three strips of four points per time."""
    w = 0.005

    def at(s: float, side: float) -> np.ndarray:
        return a + s * (b - a) + (offset + side) * perp

    rod = np.stack([at(0.0, 0), at(0.55, 0), at(0.55, 0.7 * w), at(0.55, -0.7 * w)], axis=1)
    cup = np.stack([at(0.45, w), at(0.7, w), at(0.7, -w), at(0.45, -w)], axis=1)
    stem = np.stack([at(0.7, 0), at(0.8, 0), at(0.9, 0), at(1.0, 0)], axis=1)
    return np.stack([rod, cup, stem], axis=1)


def _bars(
    rec: rr.RecordingStream, path: str, f: np.ndarray, y: np.ndarray, rgb, drive_hz: float, y_drive: float
) -> None:
    df = float(f[1] - f[0]) if len(f) > 1 else 1.0
    rec.log(path, rr.BarChart(np.asarray(y, float), abscissa=f, color=rgb, widths=[df]), static=True)
    width = max(df, (f[-1] - f[0]) / 150)
    rec.log(
        f"{path}/drive",
        rr.BarChart([float(y_drive)], abscissa=[drive_hz], color=_DRIVE_COLOR, widths=[width]),
        static=True,
    )


def log_frf(
    rec: rr.RecordingStream, mech: Mechanism, f: np.ndarray, drive_hz: float, *, prefix: str = ""
) -> None:
    """Exact transmissibility ``|Z|/Z0`` (m/m) of every DOF over ``f`` (Hz), driving frequency marked."""
    H = np.abs(frequency_response(mech, f).response)
    H0 = np.abs(frequency_response(mech, [drive_hz]).response[0])
    for i, body in enumerate(mech.bodies):
        _bars(rec, f"{prefix}frf/{body.name}", f, H[:, i], series_color(body, i), drive_hz, H0[i])


def log_relative(
    rec: rr.RecordingStream, gloved: Mechanism, bare: Mechanism, f: np.ndarray, drive_hz: float
) -> None:
    """Relative transmissibility gloved / bare of palm and fingers over ``f`` (Hz)."""
    t = relative_transmissibility(gloved, bare, f)
    t0 = relative_transmissibility(gloved, bare, [drive_hz])
    _bars(rec, "relative/palm", f, t.relative_palm, (44, 160, 44), drive_hz, t0.relative_palm[0])
    _bars(rec, "relative/finger", f, t.relative_finger, (148, 103, 189), drive_hz, t0.relative_finger[0])


def describe(
    mech: Mechanism,
    compare: Mechanism | None,
    freq_hz: float,
    duration: float,
    amplitude: float,
    rate: float,
    scale: float,
    view: str = "both",
) -> str:
    """The markdown text logged as ``info``."""
    show_hand, show_diagram = _views(view)
    lines = [
        f"## havmj: {mech.name}" + (f" vs {compare.name}" if compare is not None else ""),
        "",
        f"- base motion: {amplitude:g} m x cos(2 pi {freq_hz:g} Hz t), from rest",
        f"- simulated: {duration:g} s, logged at {rate:g} Hz on the timeline `{TIMELINE}` (s)",
        f"- **3D: displacements drawn x {scale:g}** (1 um of motion = {scale * 1e-3:g} mm on screen); "
        "all bodies move along z",
    ]
    if show_hand:
        lines.append(
            "- hand: the MuJoCo model's visual geoms (as in `python -m mujoco.viewer`); skin, tissue red"
            + (", glove padding teal and shell blue" if _has_glove(mech) else "")
            + ", handle metal"
        )
    if show_diagram:
        lines.append(
            "- diagram: bodies spread along x; springs blue, dampers orange; anchors: ground dark grey, "
            "base red (moves with the base)"
        )
    lines.append(
        f"- FRF: exact harmonic balance |Z|/Z0 (m/m) over Hz; red bar = driving frequency {freq_hz:g} Hz"
    )
    if compare is not None:
        lines.append(
            f"- lower hand: {compare.name} (offset {COMPARE_OFFSET[2]:g} m in z); relative "
            f"transmissibility = {mech.name} / {compare.name} of palm ({mech.dof_of(PALM)}) and "
            f"fingers ({mech.dof_of(FINGER)})"
        )
    lines.append(f"- model: {mech.source or mech.name}")
    return "\n".join(lines) + "\n"


def _has_glove(mech: Mechanism) -> bool:
    from havmj.mjcf import has_glove

    return has_glove(mech)


def _eye(mech: Mechanism, compare: Mechanism | None) -> rrb.EyeControls3D:
    """A camera in front (-y) of the diagram, looking at the middle of the laid-out bodies."""
    rest = np.stack([p for m in (mech, compare) if m is not None for p in layout(m).values()])
    low, high = rest.min(axis=0), rest.max(axis=0)
    low[2] -= ANCHOR_DROP + (-COMPARE_OFFSET[2] if compare is not None else 0.0)
    centre = (low + high) / 2
    size = max(high[0] - low[0], 1.6 * (high[2] - low[2])) + 0.1
    return rrb.EyeControls3D(
        position=[centre[0], centre[1] - 0.65 * size, centre[2] + 0.07 * size],
        look_target=centre.tolist(),
        eye_up=[0.0, 0.0, 1.0],
    )


def hand_bounds(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """Corners (m) of a box around the model's visible geoms at rest (bounding spheres)."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    keep = np.isin(model.geom_group, rerun_mujoco.VISIBLE_GROUPS) & (
        model.geom_type != mujoco.mjtGeom.mjGEOM_PLANE
    )
    r = model.geom_rbound[keep][:, None]
    return (data.geom_xpos[keep] - r).min(axis=0), (data.geom_xpos[keep] + r).max(axis=0)


def _hand_eye(
    models: Sequence[mujoco.MjModel],
    offsets: Sequence[Sequence[float]],
    *,
    distance: float = 0.65,
    direction: Sequence[float] = (0.35, -0.85, 0.4),
) -> rrb.EyeControls3D:
    """A camera in front of the hand(s) (by default a little to the right and above), looking at
    their middle from ``distance`` times the diagonal of their bounding box."""
    corners = []
    for model, offset in zip(models, offsets, strict=True):
        low, high = hand_bounds(model)
        corners += [low + offset, high + offset]
    low, high = np.min(corners, axis=0), np.max(corners, axis=0)
    centre = (low + high) / 2
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    return rrb.EyeControls3D(
        position=(centre + distance * float(np.linalg.norm(high - low)) * direction).tolist(),
        look_target=centre.tolist(),
        eye_up=[0.0, 0.0, 1.0],
    )


def _hand_view(
    mech: Mechanism, compare: Mechanism | None, scale: float, *, origin: str = "/", name: str | None = None
) -> rrb.Spatial3DView:
    models = [hand_model(mech)] + ([hand_model(compare)] if compare is not None else [])
    offsets = [(0.0, 0.0, 0.0), COMPARE_OFFSET][: len(models)]
    contents = ["+ /hand/**"] + (["+ /bare/hand/**"] if compare is not None else [])
    if origin != "/":
        contents = ["+ $origin/**"]
    return rrb.Spatial3DView(
        origin=origin,
        contents=contents,
        name=name or f"hand (MuJoCo model, displacement x {scale:g})",
        eye_controls=_hand_eye(models, offsets),
        line_grid=rrb.LineGrid3D(visible=False),
    )


def _diagram_view(mech: Mechanism, compare: Mechanism | None, scale: float) -> rrb.Spatial3DView:
    contents = ["+ /scene/**"] + (["+ /bare/scene/**"] if compare is not None else [])
    return rrb.Spatial3DView(
        origin="/",
        contents=contents,
        name=f"diagram (displacement x {scale:g})",
        eye_controls=_eye(mech, compare),
        line_grid=rrb.LineGrid3D(visible=False),
    )


def _left_column(
    mech: Mechanism, compare: Mechanism | None, scale: float, view: str, *, info: float = 3.0
) -> rrb.Vertical:
    """The 3D views of ``view`` above the info text (``info``: its row share, of 8 for the views)."""
    show_hand, show_diagram = _views(view)
    views, shares = [], []
    if show_hand:
        views.append(_hand_view(mech, compare, scale))
        shares.append(5)
    if show_diagram:
        views.append(_diagram_view(mech, compare, scale))
        shares.append(3 if show_hand else 6)
    views.append(rrb.TextDocumentView(origin="/info", name="info"))
    shares.append(info)
    return rrb.Vertical(*views, row_shares=shares)


def _panels(**time_panel) -> tuple:
    return (
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed", **time_panel),
    )


def blueprint(
    mech: Mechanism, compare: Mechanism | None, freq_hz: float, scale: float, view: str = "both"
) -> rrb.Blueprint:
    """Layout: the 3D views (hand above diagram) and info on the left; time series and FRF tabs on
    the right."""
    period = 1.0 / freq_hz
    window = rr.TimeRange(
        start=rrb.TimeRangeBoundary.cursor_relative(seconds=-8 * period),
        end=rrb.TimeRangeBoundary.cursor_relative(seconds=2 * period),
    )
    series = [
        rrb.TimeSeriesView(
            origin="/motion", name=f"{mech.name}: displacement (m)", axis_x=rrb.TimeAxis(view_range=window)
        )
    ]
    if compare is not None:
        series.append(
            rrb.TimeSeriesView(
                origin="/bare/motion",
                name=f"{compare.name}: displacement (m)",
                axis_x=rrb.TimeAxis(view_range=window),
            )
        )

    def frf_grid(prefix: str, m: Mechanism) -> rrb.Grid:
        return rrb.Grid(
            *(rrb.BarChartView(origin=f"/{prefix}frf/{d}", name=f"{d}: |Z|/Z0 vs Hz") for d in m.dofs),
            name=f"FRF {m.name}",
        )

    tabs = [frf_grid("", mech)]
    if compare is not None:
        tabs.append(frf_grid("bare/", compare))
        tabs.insert(
            0,
            rrb.Grid(
                rrb.BarChartView(
                    origin="/relative/palm", name=f"palm {mech.dof_of(PALM)}: {mech.name}/{compare.name}"
                ),
                rrb.BarChartView(
                    origin="/relative/finger",
                    name=f"fingers {mech.dof_of(FINGER)}: {mech.name}/{compare.name}",
                ),
                name="relative transmissibility",
            ),
        )
    return rrb.Blueprint(
        rrb.Horizontal(
            _left_column(mech, compare, scale, view),
            rrb.Vertical(*series, rrb.Tabs(*tabs), row_shares=[1] * len(series) + [len(series)]),
            column_shares=[1, 1],
        ),
        *_panels(),
    )


# ---------------------------------------------------------------------------------------------
# Modes


@dataclass(frozen=True)
class RecordedModes:
    """What ``record_modes`` logged: the modes (``analytics.modes``), the frames per period and the
    displayed amplitude (m) of each mode's largest component."""

    modes: Modes
    frames: int
    display: float
    name: str = ""

    def summary(self) -> str:
        f = self.modes.freq_hz
        return f"{self.name}: {len(f)} modes, {f.min():.2f}-{f.max():.2f} Hz, {self.frames} frames per period"


def mode_label(md: Modes, k: int) -> str:
    """``"mode 3: 50.80 Hz, damping ratio 0.202"`` for mode index ``k`` (from 0)."""
    return f"mode {k + 1}: {md.freq_hz[k]:.2f} Hz, damping ratio {md.damping_ratio[k]:.3f}"


def mode_motion(md: Modes, k: int, frames: int) -> np.ndarray:
    """One damped period of mode ``k`` in ``frames`` frames, ``Re(v e^{i w_d t})`` at ``t = j /
    (frames f_d)``, shape ``(frames, n)`` (largest amplitude 1). An overdamped mode (``f_d = 0``) has
    no period: its (real) shape is shown oscillating as ``Re(v) cos(2 pi j / frames)``."""
    phase = np.arange(frames) / frames
    fd = md.damped_freq_hz[k]
    if fd > 0:
        return md.motion(k, phase / fd)
    return np.cos(2 * np.pi * phase)[:, None] * md.shapes[k].real


def record_modes(
    rec: rr.RecordingStream,
    mech: Mechanism,
    *,
    frames: int = MODE_FRAMES,
    display: float = TARGET_DISPLAY,
) -> RecordedModes:
    """Log every natural mode of ``mech`` as an animation of one period on the hand view.

    Parameters
    ----------
    rec : the recording stream.
    mech : the mechanism.
    frames : frames per period (the sequence timeline ``mode``), >= 4.
    display : the drawn amplitude (m) of each mode's largest component (the shape is scaled to it;
        a mode shape has no amplitude of its own).

    The motion is the real part of the damped mode shape (the displacement part of the state-space
    eigenvector) turning at the damped frequency, ``Re(v e^{i w_d t})``: amplitudes and phases are
    the eigenvector's, and the decay ``e^{-zeta w_n t}`` is left out so that the period loops.
    """
    if isinstance(frames, bool) or not isinstance(frames, int) or frames < 4:
        raise HavmjError(f"frames: expected a whole number >= 4, got {frames!r}")
    display = check_number(display, "display", "m")
    md = modes(mech)
    model = hand_model(mech)
    rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    index = [rr.TimeColumn(MODE_TIMELINE, sequence=np.arange(frames))]
    for k in range(len(md.freq_hz)):
        root = f"modes/{k + 1}"
        text = mode_label(md, k)
        rec.log(
            root,
            rr.AnyValues(
                freq_hz=float(md.freq_hz[k]),
                damping_ratio=float(md.damping_ratio[k]),
                damped_freq_hz=float(md.damped_freq_hz[k]),
                label=text,
            ),
            static=True,
        )
        rerun_mujoco.log_model(rec, model, root=f"{root}/hand")
        z = mode_motion(md, k, frames)
        rerun_mujoco.log_motion(
            rec,
            model,
            joint_positions(model, mech, z),
            indexes=index,
            root=f"{root}/hand",
            slide_scale=display,
        )
        for i, body in enumerate(mech.bodies):
            path = f"{root}/shape/{body.name}"
            rec.log(
                path,
                rr.SeriesLines(names=label(body), colors=[series_color(body, i)], widths=1.5),
                static=True,
            )
            rec.send_columns(path, indexes=index, columns=rr.Scalars.columns(scalars=z[:, i]))
    text = describe_modes(mech, md, frames, display)
    rec.log("info", rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True)
    rec.send_blueprint(modes_blueprint(mech, md, model))
    return RecordedModes(md, frames, display, mech.name)


def describe_modes(mech: Mechanism, md: Modes, frames: int, display: float) -> str:
    """The markdown ``info`` of a modes recording: a table of the modes and their shapes."""
    head = "| mode | f_n (Hz) | damping ratio | f_d (Hz) | " + " | ".join(mech.dofs) + " |"
    rule = "|" + "---|" * (4 + mech.n_dof)
    rows = []
    for k in range(len(md.freq_hz)):
        cells = [f"{abs(v):.2f} at {math.degrees(np.angle(v)):+.0f} deg" for v in md.shapes[k]]
        rows.append(
            f"| {k + 1} | {md.freq_hz[k]:.2f} | {md.damping_ratio[k]:.3f} | {md.damped_freq_hz[k]:.2f} | "
            + " | ".join(cells)
            + " |"
        )
    return (
        "\n".join(
            [
                f"## havmj: natural modes of {mech.name}",
                "",
                f"- each mode is the damped shape v (state-space eigenvector, displacement part) moving as "
                f"Re(v e^(i w_d t)): one damped period in {frames} frames on the timeline `{MODE_TIMELINE}`, "
                "decay left out so that it loops",
                f"- the largest component is drawn with an amplitude of {display * 1e3:g} mm; the table "
                "gives each DOF's amplitude relative to it and its phase",
                f"- curves: {colour_key(mech)}",
                "",
                head,
                rule,
                *rows,
                "",
                f"- model: {mech.source or mech.name}",
            ]
        )
        + "\n"
    )


def modes_blueprint(mech: Mechanism, md: Modes, model: mujoco.MjModel) -> rrb.Blueprint:
    """Per mode, its hand seen from the side above the motion of every DOF over one period, in a
    grid above the info table; the ``mode`` timeline playing."""
    eye = _hand_eye([model], [(0.0, 0.0, 0.0)], distance=0.5, direction=(0.12, -1.0, 0.22))
    if "handle" in mech.roles:  # the modes move the layers around the handle: look at them
        target = np.asarray(mech.layout()[mech.roles["handle"]], float) - [0.0, 0.0, 0.02]
        side = np.array([0.12, -1.0, 0.22]) / np.linalg.norm([0.12, -1.0, 0.22])
        eye = rrb.EyeControls3D(
            kind=rrb.Eye3DKind.Orbital,
            position=(target + 0.2 * side).tolist(),
            look_target=target.tolist(),
            eye_up=[0.0, 0.0, 1.0],
        )
    views = [
        rrb.Vertical(
            rrb.Spatial3DView(
                origin=f"/modes/{k + 1}",
                contents=["+ $origin/hand/**"],
                name=mode_label(md, k),
                eye_controls=eye,
                line_grid=rrb.LineGrid3D(visible=False),
            ),
            rrb.TimeSeriesView(
                origin=f"/modes/{k + 1}/shape",
                name=f"mode {k + 1}: Re(v e^(i w_d t)) over one period (frames)",
                plot_legend=rrb.PlotLegend(visible=False),
            ),
            row_shares=[2, 1],
        )
        for k in range(len(md.freq_hz))
    ]
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Grid(*views, grid_columns=3 if len(views) > 4 else 2),
            rrb.TextDocumentView(origin="/info", name="info"),
            row_shares=[3, 1.2],
        ),
        *_panels(timeline=MODE_TIMELINE, play_state="playing", loop_mode="all", fps=24.0),
    )


# ---------------------------------------------------------------------------------------------
# Sweep


#: The motion of a sweep is logged at this many samples per drive cycle (``display_samples``).
DISPLAY_SAMPLES_PER_CYCLE = 20


@dataclass(frozen=True)
class RecordedSweep:
    """What ``record_sweep`` logged: the sweep (``havmj.sweep.Sweep``, simulated and fitted at
    ``rate_hz``), the motion as logged (``logged``, ``DISPLAY_SAMPLES_PER_CYCLE`` samples per drive
    cycle), the displacement scale and the view."""

    sweep: Sweep
    logged: TimeResponse
    scale: float
    rate_hz: float
    view: str
    name: str = ""

    def summary(self) -> str:
        sw = self.sweep
        ch, rate = sw.chirp, sw.rate
        verdict = (
            f"quasi-static (alpha {rate.worst:.2f} <= {QUASI_STATIC_RATE:g})"
            if rate.quasi_static
            else f"too fast for a quasi-static sweep (alpha {rate.worst:.2f} > {QUASI_STATIC_RATE:g}); "
            f"use --duration >= {ch.duration * rate.worst / QUASI_STATIC_RATE:.3g} s"
        )
        return (
            f"{self.name}: sweep {ch.fmin:g}-{ch.fmax:g} Hz over {ch.duration:g} s, "
            f"{len(self.logged.t)} samples logged; envelope vs exact |H|: largest error "
            f"{sw.max_error():.1%} after {sw.start:.2f} s; {verdict}"
        )


def display_samples(phase: np.ndarray, per_cycle: int = DISPLAY_SAMPLES_PER_CYCLE) -> np.ndarray:
    """Indices of the samples to log from a swept motion: the first sample in each 1/``per_cycle``
    of a drive cycle (``phase`` in rad, non-decreasing), and the last one. A log sweep spends most
    of its samples at its low frequencies, where a few per cycle suffice to draw it."""
    bins = np.floor(np.asarray(phase, float) * per_cycle / (2 * np.pi))
    keep = np.flatnonzero(np.r_[True, np.diff(bins) != 0])
    return np.union1d(keep, [len(bins) - 1])


def parse_sweep(text: str) -> tuple[float, float]:
    """``"FMIN:FMAX"`` (Hz) as two numbers, checked: finite, > 0 and FMIN < FMAX."""
    parts = str(text).split(":")
    try:
        fmin, fmax = (float(p) for p in parts)
    except ValueError:
        raise HavmjError(f"--sweep: expected FMIN:FMAX in Hz, e.g. 2:500, got {text!r}") from None
    return check_sweep(fmin, fmax)


def check_sweep(fmin: float, fmax: float) -> tuple[float, float]:
    """``(fmin, fmax)`` in Hz if both are finite, > 0 and ``fmin < fmax``; else a one-line error."""
    fmin = check_number(fmin, "--sweep FMIN", "Hz")
    fmax = check_number(fmax, "--sweep FMAX", "Hz")
    if not fmax > fmin:
        raise HavmjError(f"--sweep {fmin:g}:{fmax:g}: FMAX must be above FMIN (a rising sweep)")
    return fmin, fmax


def sweep_duration(mech: Mechanism, fmin: float, fmax: float) -> float:
    """The default sweep duration (s): the shortest quasi-static one (``havmj.sweep``), and at least
    ``minimum_duration``, rounded up to 0.1 s."""
    need = max(quasi_static_duration(mech, fmin, fmax), minimum_duration(mech, fmin, fmax))
    return math.ceil(need * 10 - 1e-9) / 10


def record_sweep(
    rec: rr.RecordingStream,
    mech: Mechanism,
    fmin: float,
    fmax: float,
    duration: float | None = None,
    *,
    amplitude: float = 1e-5,
    rate_hz: float | None = None,
    scale: float | None = None,
    view: str = "both",
) -> RecordedSweep:
    """Simulate a logarithmic sweep of the base from ``fmin`` to ``fmax`` Hz and log it.

    Parameters
    ----------
    rec : the recording stream.
    mech : the mechanism.
    fmin, fmax : first and last drive frequency in Hz, ``0 < fmin < fmax``.
    duration : sweep time in s; default ``sweep_duration`` (the shortest quasi-static sweep).
    amplitude : base amplitude in m.
    rate_hz : logging rate in Hz; default 1 kHz or 20 samples per period of ``fmax``.
    scale : displacement magnification of the 3D views; default ``nice_scale`` of the largest motion.
    view : ``"hand"``, ``"diagram"`` or ``"both"``.

    Logs the motion (hand, diagram, time series) on ``time`` and on the drive-frequency timeline
    ``freq`` (mHz), and per drive cycle the MuJoCo envelope ``|Z|/Z0`` beside the exact HBM
    magnitude (``sweep/<dof>/mujoco``, ``sweep/<dof>/hbm``).
    """
    fmin, fmax = check_sweep(fmin, fmax)
    if duration is None:
        duration = sweep_duration(mech, fmin, fmax)
    duration = check_positive("--duration", duration, "s")
    shortest = minimum_duration(mech, fmin, fmax)
    if duration < shortest:
        raise HavmjError(
            f"--duration {duration:g}: a {fmin:g}-{fmax:g} Hz sweep of {mech.name} needs at least "
            f"{shortest:.2g} s ({MIN_COMPARED_CYCLES} drive cycles after the {start_time(mech):.2f} s "
            "transient from rest)"
        )
    amplitude = check_positive("--amplitude", amplitude, "m")
    rate = sample_rate(fmax, rate_hz)
    check_samples(duration, rate)
    if scale is not None:
        scale = check_positive("--scale", scale, "(dimensionless)")
    show_hand, show_diagram = _views(view)

    sw = run(mech, fmin, fmax, duration, amplitude=amplitude, sample_rate=rate)
    if scale is None:
        scale = nice_scale(max(float(np.abs(sw.response.z).max()), amplitude))
    keep = display_samples(sw.chirp.phase(sw.response.t))
    r = TimeResponse(sw.response.t[keep], sw.response.z[keep], sw.response.zb[keep], sw.response.dofs)
    rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    freq = [_freq_column(sw.chirp.frequency(r.t))]
    log_motion(rec, mech, r, indexes=freq)
    if show_hand:
        log_hand(rec, mech, r, scale, indexes=freq)
    if show_diagram:
        log_scene(rec, mech, r, scale, indexes=freq)
    cycles = _time(sw.cycle_t, [_freq_column(sw.cycle_freq_hz)])
    for i, body in enumerate(mech.bodies):
        for part, values, rgb, width, name in (
            ("hbm", sw.exact[:, i], _EXACT_COLOR, 4.0, "exact HBM |H|"),
            ("mujoco", sw.envelope[:, i], series_color(body, i), 1.5, "MuJoCo envelope |Z|/Z0"),
        ):
            for root, unit, y in (("sweep", "m/m", values), ("sweep_db", "dB", 20 * np.log10(values))):
                path = f"{root}/{body.name}/{part}"
                rec.log(
                    path, rr.SeriesLines(names=f"{name} ({unit})", colors=[rgb], widths=width), static=True
                )
                rec.send_columns(path, indexes=cycles, columns=rr.Scalars.columns(scalars=y))
    rec.log("sweep/drive", rr.SeriesLines(names="drive frequency (Hz)", colors=[_DRIVE_COLOR]), static=True)
    drive = rr.Scalars.columns(scalars=sw.chirp.frequency(r.t))
    rec.send_columns("sweep/drive", indexes=_time(r.t, freq), columns=drive)
    text = describe_sweep(mech, sw, amplitude, rate, scale, QUASI_STATIC_RATE)
    rec.log("info", rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True)
    rec.send_blueprint(sweep_blueprint(mech, scale, view, sw.chirp.duration))
    return RecordedSweep(sw, r, scale, rate, view, mech.name)


_EXACT_COLOR = (200, 200, 200)


def _freq_column(freq_hz: np.ndarray) -> rr.TimeColumn:
    """The ``freq`` timeline: frequencies in Hz as a sequence of mHz."""
    return rr.TimeColumn(FREQ_TIMELINE, sequence=np.round(np.asarray(freq_hz, float) * 1000).astype(np.int64))


def describe_sweep(
    mech: Mechanism, sw: Sweep, amplitude: float, rate: float, scale: float, limit: float
) -> str:
    """The markdown ``info`` of a sweep recording: the sweep, the rate condition per crossed mode,
    and how closely the envelope follows the exact magnitude."""
    ch = sw.chirp
    err = sw.max_error()
    lines = [
        f"## havmj: {mech.name}, sweep {ch.fmin:g}-{ch.fmax:g} Hz",
        "",
        f"- base motion: {amplitude:g} m x cos(phi(t)), a logarithmic sweep f(t) = {ch.fmin:g} Hz x "
        f"({ch.fmax:g}/{ch.fmin:g})^(t/{ch.duration:g} s), from rest; simulated in MuJoCo, logged at "
        f"{rate:g} Hz",
        f"- timelines: `{TIMELINE}` (s; for a log sweep a logarithmic frequency axis) and "
        f"`{FREQ_TIMELINE}`, the drive frequency in **mHz** (a linear one)",
        "- envelope: |Z|/Z0 fitted over each drive cycle, in dB re 1 m/m (m/m in a tab); grey: the "
        "exact HBM |H| at the cycle's frequency",
        f"- 3D: displacements drawn x {scale:g}",
        "",
        f"Sweep-rate condition: alpha = (df/dt) / (zeta f_n)^2 <= {limit:g} at every crossed mode "
        f"(the envelope then lags |H| by about alpha / 2 pi, within {ENVELOPE_TOLERANCE:.0%}):",
        "",
        "| f_n (Hz) | zeta | crossed at t (s) | df/dt (Hz/s) | alpha |",
        "|---|---|---|---|---|",
        *(
            f"| {f:.2f} | {z:.3f} | {ch.time_at(f):.2f} | {r:.3g} | {a:.3f} |"
            for f, z, r, a in zip(
                sw.rate.freq_hz, sw.rate.damping_ratio, sw.rate.rate_hz_per_s, sw.rate.alpha, strict=True
            )
        ),
        "",
        f"- **{'quasi-static' if sw.rate.quasi_static else 'too fast for a quasi-static sweep'}** "
        f"(largest alpha {sw.rate.worst:.3f}); envelope vs exact after the first {sw.start:.2f} s: "
        f"largest error {err:.1%} ({', '.join(sw.compare_dofs)})",
        f"- model: {mech.source or mech.name}",
    ]
    return "\n".join(lines) + "\n"


def sweep_blueprint(mech: Mechanism, scale: float, view: str, duration: float) -> rrb.Blueprint:
    """Layout: the 3D views and info on the left; on the right the drive frequency, the envelope
    of palm and fingers over the exact magnitude in dB, and tabs with the other DOFs, the envelopes
    in m/m and the displacements. The ``time`` timeline is selected: for a log sweep its axis is
    a logarithmic frequency axis (``freq`` gives a linear one)."""
    whole = rrb.TimeAxis(
        view_range=rr.TimeRange(
            start=rrb.TimeRangeBoundary.absolute(seconds=0.0),
            end=rrb.TimeRangeBoundary.absolute(seconds=duration),
        )
    )
    first = [d for d in (mech.roles.get(PALM), mech.roles.get(FINGER)) if d is not None] or list(
        mech.dofs[:1]
    )
    rest = [d for d in mech.dofs if d not in first]

    def envelope(d: str, root: str, unit: str) -> rrb.TimeSeriesView:
        name = f"{label(mech.body(d))}: envelope over exact |H| ({unit})"
        return rrb.TimeSeriesView(origin=f"/{root}/{d}", name=name, axis_x=whole)

    tabs = []
    if rest:
        tabs.append(rrb.Grid(*(envelope(d, "sweep_db", "dB") for d in rest), name="other DOFs (dB)"))
    tabs.append(rrb.Grid(*(envelope(d, "sweep", "m/m") for d in mech.dofs), name="envelopes (m/m)"))
    tabs.append(rrb.TimeSeriesView(origin="/motion", name=f"{mech.name}: displacement (m)", axis_x=whole))
    drive = rrb.TimeSeriesView(origin="/sweep/drive", name="drive frequency (Hz)", axis_x=whole)
    right = [drive, *(envelope(d, "sweep_db", "dB") for d in first), rrb.Tabs(*tabs)]
    return rrb.Blueprint(
        rrb.Horizontal(
            _left_column(mech, None, scale, view, info=4.0),
            rrb.Vertical(*right, row_shares=[0.6] + [1.2] * len(first) + [1.2]),
            column_shares=[1, 1],
        ),
        *_panels(timeline=TIMELINE, play_state="following"),
    )


def write_recording(
    path: str | Path, log: Callable[[rr.RecordingStream], T], *, what: str = "recording"
) -> T:
    """Run ``log`` on a new recording stream saved to ``path`` (``.rrd``) and return its result. The
    stream is saved to a temporary file beside ``path`` (``havmj.outputs.output_file``) that is
    renamed into place only when the recording is complete and flushed: a failed or interrupted run
    leaves an existing file unchanged and no temporary file behind. ``path`` is checked first."""
    with outputs.output_file(path, what) as tmp:
        rec = rr.RecordingStream(APPLICATION_ID)
        try:
            rec.save(tmp)
            done = log(rec)
            rec.flush()
        except RuntimeError as exc:
            raise HavmjError(f"{what} {str(path)!r}: cannot write: {str(exc).splitlines()[0]}") from None
        finally:
            rec.disconnect()
    return done


def spawn_recording(log: Callable[[rr.RecordingStream], T], *, executable: str | None = None) -> T:
    """Run ``log`` on a recording stream sent to a new rerun viewer (``executable``, default the
    ``rerun`` on PATH) and return its result; an undelivered recording is a one-line error."""
    rec = rr.RecordingStream(APPLICATION_ID)
    try:
        rr.spawn(recording=rec, executable_path=executable)
    except RuntimeError as exc:
        raise HavmjError(f"--spawn: cannot start the rerun viewer: {str(exc).splitlines()[0]}") from None
    try:
        done = log(rec)
        rec.flush()
    except RuntimeError as exc:
        raise HavmjError(f"--spawn: the recording was not delivered: {str(exc).splitlines()[0]}") from None
    finally:
        rec.disconnect()
    return done


def record_file(path: str | Path, mech: Mechanism, freq_hz: float, **kwargs) -> Recorded:
    """``record`` into an ``.rrd`` file through ``write_recording`` (``kwargs`` go to ``record``)."""
    return write_recording(path, lambda rec: record(rec, mech, freq_hz, **kwargs))
