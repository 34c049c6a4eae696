"""Log a simulated hand-arm motion to a rerun recording: 3D scene, time series, FRF and a blueprint.

Every body of the mechanism is a box and every link a spring (zigzag) and/or a damper (dashpot)
drawn as line strips between the bodies it joins, or down to a ``ground`` or ``base`` anchor. All
DOFs move along z, so the scene spreads the bodies along x (like a mode-shape plot) and draws each
at ``rest position + scale * z(t)``; ``scale`` (dimensionless, logged as text) makes micrometre
motions visible. Rest positions come from each body's ``position = [x, y, z]`` (m) in the mechanism
file; bodies without one are placed in a row along x (``layout``).

Entities (``P`` is ``""`` for the recorded model and ``"bare/"`` for the ``compare`` model):

- ``P motion/<dof>`` and ``P motion/base``: displacement in m, ``rr.Scalars`` sent in bulk with
  ``send_columns`` on the duration timeline ``time`` (s of simulated time);
- ``P scene/bodies/<dof>``, ``P scene/links/<link>/{spring,damper}``, ``P scene/anchors/{ground,base}``:
  the 3D scene on the same timeline;
- ``P frf/<dof>``: exact HBM transmissibility ``|Z|/Z0`` (m/m) against frequency in Hz (a static
  ``rr.BarChart`` with abscissa, so it shows on any timeline), ``P frf/<dof>/drive``: its value at
  the driving frequency;
- ``relative/palm`` and ``relative/finger`` (with ``compare``): gloved / bare transmissibility;
- ``info``: a markdown text with the model, excitation and the displacement scale.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from analytics.hbm import FINGER, PALM, frequency_grid, frequency_response, relative_transmissibility
from havmj import outputs
from havmj.errors import HavmjError, check_number
from havmj.mechanism import BASE, GROUND, Body, Mechanism
from havmj.signals import TimeResponse

#: rerun application id of havmj recordings (viewer blueprints are remembered per id).
APPLICATION_ID = "havmj"
#: Name of the duration timeline, in s of simulated time.
TIMELINE = "time"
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
    if duration * rate > 5_000_000:
        raise HavmjError(f"--duration x --rate: {duration * rate:.0f} samples; at most 5,000,000")
    if scale is not None:
        scale = check_positive("--scale", scale, "(dimensionless)")
    return freq_hz, duration, amplitude, rate, scale


@dataclass(frozen=True)
class Recorded:
    """What ``record`` logged: the motions (m, s), the displacement scale and the FRF grid (Hz)."""

    response: TimeResponse
    compare: TimeResponse | None
    scale: float
    freq_hz: float
    frf_hz: np.ndarray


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
    """
    freq_hz, duration, amplitude, rate, scale = check_inputs(freq_hz, duration, amplitude, rate_hz, scale)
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
    for prefix, m, r in models:
        log_motion(rec, m, r, prefix=prefix)
        log_scene(rec, m, r, scale, prefix=prefix)
        log_frf(rec, m, f, freq_hz, prefix=prefix)
    if compare is not None:
        rec.log("bare/scene", rr.Transform3D(translation=COMPARE_OFFSET), static=True)
        log_relative(rec, mech, compare, f, freq_hz)
    rec.log(
        "info",
        rr.TextDocument(
            describe(mech, compare, freq_hz, duration, amplitude, rate, scale),
            media_type=rr.MediaType.MARKDOWN,
        ),
        static=True,
    )
    rec.send_blueprint(blueprint(mech, compare, freq_hz, scale))
    return Recorded(response, other, scale, freq_hz, f)


def _time(t: np.ndarray) -> list[rr.TimeColumn]:
    return [rr.TimeColumn(TIMELINE, duration=np.asarray(t, float))]


def log_motion(rec: rr.RecordingStream, mech: Mechanism, r: TimeResponse, *, prefix: str = "") -> None:
    """Every DOF and the base motion as ``rr.Scalars`` in m, one ``send_columns`` call each."""
    index = _time(r.t)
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
    rec: rr.RecordingStream, mech: Mechanism, r: TimeResponse, scale: float, *, prefix: str = ""
) -> None:
    """Boxes at ``rest + scale * z(t)`` and links as line strips, sent in bulk on ``time``."""
    rest = layout(mech)
    sizes = half_sizes(mech, rest)
    index = _time(r.t)
    up = np.array([0.0, 0.0, 1.0])
    # (T, 3) scene trajectory of every body and anchor
    track = {d: rest[d] + scale * r.dof(d)[:, None] * up for d in mech.dofs}
    anchors = _anchor_points(mech, rest)
    moving = {GROUND: np.zeros_like(r.zb), BASE: r.zb}
    for kind, points in anchors.items():
        for body, point in points:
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
        ends = []
        for end, other in ((link.a, link.b), (link.b, link.a)):
            ends.append(track[(end, other)] if end in (GROUND, BASE) else track[end])
        a, b = ends
        perp = _perpendicular(a[0], b[0])
        both = link.stiffness > 0 and link.damping > 0
        if link.stiffness > 0:
            strips = spring(a, b, perp, offset=0.007 if both else 0.0)
            rec.log(
                f"{prefix}scene/links/{link.name}/spring",
                rr.LineStrips3D.from_fields(colors=[_SPRING_COLOR], radii=[0.0012]),
                static=True,
            )
            rec.send_columns(
                f"{prefix}scene/links/{link.name}/spring",
                indexes=index,
                columns=rr.LineStrips3D.columns(strips=np.asarray(strips, np.float32)),
            )
        if link.damping > 0:
            strips = damper(a, b, perp, offset=-0.007 if both else 0.0)  # (T, 3, K, 3)
            rec.log(
                f"{prefix}scene/links/{link.name}/damper",
                rr.LineStrips3D.from_fields(colors=[_DAMPER_COLOR], radii=[0.0012]),
                static=True,
            )
            cols = rr.LineStrips3D.columns(
                strips=np.asarray(strips.reshape(-1, *strips.shape[2:]), np.float32)
            )
            rec.send_columns(
                f"{prefix}scene/links/{link.name}/damper",
                indexes=index,
                columns=cols.partition(np.full(len(r.t), strips.shape[1])),
            )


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
) -> str:
    """The markdown text logged as ``info``."""
    lines = [
        f"# havmj: {mech.name}" + (f" vs {compare.name}" if compare is not None else ""),
        "",
        f"- base motion: {amplitude:g} m x cos(2 pi {freq_hz:g} Hz t), from rest",
        f"- simulated: {duration:g} s, logged at {rate:g} Hz on the timeline `{TIMELINE}` (s)",
        f"- **3D scene: displacements drawn x {scale:g}** (1 um of motion = {scale * 1e-3:g} mm on screen); "
        "bodies move along z and are spread along x for display",
        "- springs blue, dampers orange; anchors: ground dark grey, base red (moves with the base)",
        f"- FRF: exact harmonic balance |Z|/Z0 (m/m) over Hz; red bar = driving frequency {freq_hz:g} Hz",
    ]
    if compare is not None:
        lines.append(
            f"- lower hand: {compare.name} (offset {COMPARE_OFFSET[2]:g} m in z); relative "
            f"transmissibility = {mech.name} / {compare.name} of palm ({mech.dof_of(PALM)}) and "
            f"fingers ({mech.dof_of(FINGER)})"
        )
    lines.append(f"- model: {mech.source or mech.name}")
    return "\n".join(lines) + "\n"


def _eye(mech: Mechanism, compare: Mechanism | None) -> rrb.EyeControls3D:
    """A camera in front (-y) of the scene, looking at the middle of the laid-out bodies."""
    rest = np.stack([p for m in (mech, compare) if m is not None for p in layout(m).values()])
    low, high = rest.min(axis=0), rest.max(axis=0)
    low[2] -= ANCHOR_DROP + (-COMPARE_OFFSET[2] if compare is not None else 0.0)
    centre = (low + high) / 2
    size = max(high[0] - low[0], 1.6 * (high[2] - low[2])) + 0.1
    return rrb.EyeControls3D(
        position=[centre[0], centre[1] - 1.1 * size, centre[2] + 0.1 * size],
        look_target=centre.tolist(),
        eye_up=[0.0, 0.0, 1.0],
    )


def blueprint(mech: Mechanism, compare: Mechanism | None, freq_hz: float, scale: float) -> rrb.Blueprint:
    """Layout: 3D scene and info on the left; time series and FRF tabs on the right."""
    period = 1.0 / freq_hz
    window = rr.TimeRange(
        start=rrb.TimeRangeBoundary.cursor_relative(seconds=-8 * period),
        end=rrb.TimeRangeBoundary.cursor_relative(seconds=2 * period),
    )
    contents = ["+ /scene/**"] + (["+ /bare/scene/**"] if compare is not None else [])
    scene = rrb.Spatial3DView(
        origin="/",
        contents=contents,
        name=f"3D scene (displacement x {scale:g})",
        eye_controls=_eye(mech, compare),
        line_grid=rrb.LineGrid3D(visible=False),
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
            rrb.Vertical(scene, rrb.TextDocumentView(origin="/info", name="info"), row_shares=[3, 1]),
            rrb.Vertical(*series, rrb.Tabs(*tabs), row_shares=[1] * len(series) + [len(series)]),
            column_shares=[1, 1],
        ),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
    )


def record_file(path: str | Path, mech: Mechanism, freq_hz: float, **kwargs) -> Recorded:
    """``record`` into an ``.rrd`` file: written to a temporary file beside ``path`` and renamed
    into place only when the recording is complete (``kwargs`` go to ``record``)."""
    with outputs.output_file(path, "recording") as tmp:
        rec = rr.RecordingStream(APPLICATION_ID)
        try:
            rec.save(tmp)
            done = record(rec, mech, freq_hz, **kwargs)
            rec.flush()
        except RuntimeError as exc:
            raise HavmjError(f"recording {str(path)!r}: cannot write: {str(exc).splitlines()[0]}") from None
        finally:
            rec.disconnect()
    return done
