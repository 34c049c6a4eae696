"""How grip force and vibration level change a stiffening glove's ISO 10819 values.

Model-based estimates, with the ILLUSTRATIVE glove law (``havmj/data/glove_stiffening.toml``, not
measured): they show what a stiffening material does in this model, not what a real glove does.

**Reading (``/work/shared/iso/READINGS.md``).** The laboratory holds the handle vibration; the
glove's band transmissibility is palm adapter over handle, which in the gloved model is
``T(f) = |Z_tp / Z_H|``, here of the first harmonics of the nonlinear steady state
(``analytics.mhb``). The handle is held at a sinusoidal acceleration amplitude ``level`` (m/s²,
peak of the first harmonic) at every frequency: a stepped sine, where the standard uses a random
spectrum, so the level of the nonlinear model is this reading's and a model-based choice. A band
value is ``TR_b = sqrt( int_band T^2 df / (f_hi - f_lo) )`` (Gauss-Legendre nodes in each band);
``TR_M`` is the mean of the bands 25-200 Hz, ``TR_H`` of 200-1250 Hz (the 200 Hz band counts in
both); the paper's models were fitted up to 500 Hz, so TR_H is extrapolation. Beside them, the
paper's relative transmissibility (Eq. 21: palm ``zp`` and fingers ``zf``, base-referenced,
gloved over bare, the bare hand linear) as the same band-rms mean over 25-200 Hz.

**Contact.** The glove carries the grip and push in compression (``analytics.static.preload``);
where the vibration's dynamic force in a contact link (spring, stiffening and damper) exceeds its
static compression, the link would go into tension: the hand would leave the handle, which the
model (whose law is the same in tension) does not represent. ``contact_margin`` is the smallest
compressive force over a period; ``loss_of_contact`` finds the lowest level at which it reaches 0.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from analytics.hbm import frequency_response
from analytics.mhb import HarmonicResponse, Target, multi_harmonic_balance
from analytics.static import contact_links, preload
from havmj.errors import HavmjError, check_integer, check_number
from havmj.hand_arm import glove_stiffening, load_glove_law, model
from havmj.mechanism import Mechanism

# --- ISO 10819 bands ------------------------------------------------------------------------------
# A SMALL STAND-IN, TO BE REPLACED by ``analytics.iso`` (the ISO 10819 module being written on the
# ``iso`` branch) once it is on main: the same bands and means as READINGS.md, nothing more.

#: Band numbers of ISO 10819's one-third-octave bands, centres ``10^(n/10)`` Hz, 25 ... 1250 Hz.
BAND_NUMBERS = np.arange(14, 32)
#: Band centres in Hz, ``(18,)``, and edges ``centre * 10^(-+1/20)``.
BAND_CENTRES = 10.0 ** (BAND_NUMBERS / 10)
BAND_LO, BAND_HI = BAND_CENTRES * 10 ** (-1 / 20), BAND_CENTRES * 10 ** (1 / 20)
#: Bands of TR_M (25-200 Hz) and TR_H (200-1250 Hz) as masks over ``BAND_CENTRES``.
M_BANDS = (BAND_NUMBERS >= 14) & (BAND_NUMBERS <= 23)
H_BANDS = (BAND_NUMBERS >= 23) & (BAND_NUMBERS <= 31)
#: ISO 10819's criteria for an anti-vibration glove.
TR_M_MAX, TR_H_MAX = 0.90, 0.60
#: Gauss-Legendre nodes per band (converged to 1e-9 on the paper's models, tested).
NODES_PER_BAND = 6


def band_nodes(nodes_per_band: int = NODES_PER_BAND) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature over the 18 bands: frequencies ``(18 q,)`` Hz, band by band, and weights
    ``(18, q)`` that turn samples into band means (each row sums to 1)."""
    q = check_integer(nodes_per_band, "nodes_per_band", 1)
    x, w = np.polynomial.legendre.leggauss(q)
    f = BAND_LO[:, None] + (BAND_HI - BAND_LO)[:, None] * (x + 1) / 2
    return f.ravel(), np.tile(w / 2, (BAND_CENTRES.size, 1))


def band_rms(curve: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Band rms values ``sqrt(mean over the band of curve^2)``, ``(..., 18)``, from samples at
    ``band_nodes`` (``curve`` ``(..., 18 q)``)."""
    c = np.asarray(curve).reshape(*np.shape(curve)[:-1], *weights.shape)
    return np.sqrt(np.sum(c**2 * weights, axis=-1))


# --- one operating point ------------------------------------------------------------------------


def handle_amplitude(freq_hz: np.ndarray, level: float) -> np.ndarray:
    """Displacement amplitude in m of a sine of acceleration amplitude ``level`` m/s²."""
    return level / (2 * np.pi * np.asarray(freq_hz, float)) ** 2


def contact_margin(response: HarmonicResponse) -> tuple[np.ndarray, tuple[str, ...]]:
    """Smallest compressive force in N over a period of every contact link (spring, stiffening and
    damper; ``analytics.static.Contact``), ``(F, C)``, and the links' names. Negative: the link
    would be in tension, the hand off the handle."""
    mech = response.mechanism
    contacts = contact_links(mech)
    _, z, v = response.waveform()
    G, _ = mech.incidence()
    names = [link.name for link in mech.links]
    out = np.empty((response.freq_hz.size, len(contacts)))
    for c_i, c in enumerate(contacts):
        i = names.index(c.link)
        link = mech.links[i]
        e, de = z @ G[i], v @ G[i]
        out[:, c_i] = np.min(c.sign * (link.spring_force(e) + link.damping * de), axis=1)
    return out, tuple(c.link for c in contacts)


@dataclass(frozen=True)
class LevelResult:
    """ISO 10819 values of one preloaded glove at one handle level (model-based estimates).

    ``freq_hz`` ``(18 q,)`` the band nodes; ``transmissibility`` ``|Z_tp / Z_H|`` there;
    ``bands`` ``(18,)`` band values; ``tr_m``, ``tr_h``; ``relative_palm``, ``relative_finger``
    the paper's relative transmissibility at the nodes; ``margin`` ``(18 q, C)`` the contact
    links' smallest compressive force in N; ``response`` the multi-harmonic balance.
    """

    level: float
    freq_hz: np.ndarray
    transmissibility: np.ndarray
    bands: np.ndarray
    tr_m: float
    tr_h: float
    relative_palm: np.ndarray
    relative_finger: np.ndarray
    rel_palm_m: float
    rel_finger_m: float
    margin: np.ndarray
    contacts: tuple[str, ...]
    response: HarmonicResponse

    @property
    def contact_lost(self) -> bool:
        """True if a contact link goes into tension at some band node."""
        return bool(np.min(self.margin) < 0)


def iso_at_level(
    mech: Mechanism,
    bare: Mechanism,
    level: float,
    *,
    harmonics: int = 5,
    nodes_per_band: int = NODES_PER_BAND,
    start: HarmonicResponse | None = None,
) -> LevelResult:
    """TR per band, TR_M, TR_H, relative transmissibility and contact margin of the (preloaded,
    stiffening) gloved ``mech`` with the handle held at acceleration amplitude ``level`` m/s².

    ``bare`` is the bare-hand model of the relative transmissibility (linear). ``start`` is a
    solution at another level on the same nodes, used as the predictor (a sweep in level).
    """
    level = check_number(level, "level", "m/s^2")
    f, weights = band_nodes(nodes_per_band)
    handle = mech.dof_of("handle")
    r = multi_harmonic_balance(
        mech,
        f,
        1e-3,
        harmonics,
        method="batched",
        target=Target(handle, handle_amplitude(f, level)),
        start=start,
    )
    T = np.abs(r.role("palm_tissue")[:, 1] / r.role("handle")[:, 1])
    bands = band_rms(T, weights)
    B = frequency_response(bare, f)
    rel_p = np.abs(r.role("palm")[:, 1]) / r.base_amplitude / np.abs(B.role("palm"))
    rel_f = np.abs(r.role("fingers")[:, 1]) / r.base_amplitude / np.abs(B.role("fingers"))
    margin, names = contact_margin(r)
    return LevelResult(
        level,
        f,
        T,
        bands,
        float(bands[M_BANDS].mean()),
        float(bands[H_BANDS].mean()),
        rel_p,
        rel_f,
        float(band_rms(rel_p, weights)[M_BANDS].mean()),
        float(band_rms(rel_f, weights)[M_BANDS].mean()),
        margin,
        names,
        r,
    )


@dataclass(frozen=True)
class ContactLoss:
    """The lowest handle level (m/s², first-harmonic acceleration amplitude) at which a contact link
    goes into tension, at ``freq_hz`` in link ``link``; ``linear_estimate`` is the tangent model's
    prediction (static compression over the dynamic force per unit level)."""

    level: float
    freq_hz: float
    link: str
    linear_estimate: float


def loss_of_contact(
    mech: Mechanism,
    *,
    harmonics: int = 5,
    nodes_per_band: int = NODES_PER_BAND,
    candidates: int = 3,
    rtol: float = 1e-4,
) -> ContactLoss:
    """The lowest handle level over the ISO band nodes at which the preloaded ``mech`` loses
    contact: the tangent model ranks the nodes, then the ``candidates`` lowest are bisected with
    the multi-harmonic balance on the contact margin (to ``rtol`` relative in level)."""
    from analytics.static import equilibrium

    f, _ = band_nodes(nodes_per_band)
    eq = equilibrium(mech)
    contacts = contact_links(mech)
    if not contacts:
        raise HavmjError(f"mechanism {mech.name!r}: no contact links to the handle")
    names = [link.name for link in mech.links]
    tangent = eq.tangent
    H = frequency_response(tangent, f)
    G, _ = mech.incidence()
    w = 2 * np.pi * f
    handle = mech.index(mech.dof_of("handle"))
    per_level = []  # dynamic contact force amplitude per unit handle level, N per m/s^2
    static = []
    for c in contacts:
        i = names.index(c.link)
        k, cd = tangent.link(c.link).stiffness, mech.links[i].damping
        dyn = (k + 1j * w * cd) * (H.response @ G[i]) / np.abs(H.response[:, handle]) / w**2
        per_level.append(np.abs(dyn))
        static.append(c.sign * eq.link_force[i])
    per_level, static = np.array(per_level), np.array(static)
    if np.any(static <= 0):
        raise HavmjError(f"mechanism {mech.name!r}: a contact link is not compressed at rest (no preload)")
    estimate = static[:, None] / per_level  # (C, F)
    order = np.argsort(estimate.min(axis=0))[: check_integer(candidates, "candidates", 1)]
    best = None
    for j in order:
        lin = float(estimate[:, j].min())

        def margin(level, j=j):
            r = multi_harmonic_balance(
                mech, [f[j]], 1e-3, harmonics, target=Target(mech.dofs[handle], handle_amplitude(f[j], level))
            )
            m, _ = contact_margin(r)
            return float(m.min()), int(np.argmin(m[0]))

        lo, hi = 0.5 * lin, 2.0 * lin
        while margin(lo)[0] < 0:
            lo /= 2
        while margin(hi)[0] > 0:
            hi *= 2
        while hi - lo > rtol * hi:
            mid = np.sqrt(lo * hi)
            if margin(mid)[0] > 0:
                lo = mid
            else:
                hi = mid
        link = contacts[margin(hi)[1]].link
        if best is None or hi < best.level:
            best = ContactLoss(float(hi), float(f[j]), link, lin)
    return best


# --- the study: gloves x grip x level ----------------------------------------------------------


@dataclass(frozen=True)
class GripStudy:
    """ISO 10819 values of gloves under grip forces and handle levels (model-based estimates with
    the illustrative glove law). Arrays ``(glove, grip, level)``: ``tr_m``, ``tr_h``,
    ``rel_palm_m``, ``rel_finger_m`` (the paper's relative transmissibility, band-rms mean
    25-200 Hz), ``contact_lost``; ``(glove,)``: ``linear_tr_m``, ``linear_tr_h`` (the paper's
    linear glove, no law, no preload); ``loss`` per ``(glove, grip)`` the lowest level at which
    contact is lost. ``bands`` ``(glove, grip, level, 18)``."""

    gloves: tuple[str, ...]
    grips: np.ndarray
    push: float
    levels: np.ndarray
    tr_m: np.ndarray
    tr_h: np.ndarray
    rel_palm_m: np.ndarray
    rel_finger_m: np.ndarray
    contact_lost: np.ndarray
    bands: np.ndarray
    linear_tr_m: np.ndarray
    linear_tr_h: np.ndarray
    loss: tuple[tuple[ContactLoss, ...], ...]
    law: str
    harmonics: int
    notes: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "estimate": "model-based estimate with an ILLUSTRATIVE (not measured) glove stiffening law",
            "law": self.law,
            "gloves": list(self.gloves),
            "grip_N": self.grips,
            "push_N": self.push,
            "handle_level_m_s2": self.levels,
            "harmonics": self.harmonics,
            "criteria": {"tr_m_max": TR_M_MAX, "tr_h_max": TR_H_MAX},
            "notes": list(self.notes),
        }
        for g, name in enumerate(self.gloves):
            out[name] = {
                "linear": {"tr_m": float(self.linear_tr_m[g]), "tr_h": float(self.linear_tr_h[g])},
                "tr_m": self.tr_m[g],
                "tr_h": self.tr_h[g],
                "relative_palm_25_200": self.rel_palm_m[g],
                "relative_finger_25_200": self.rel_finger_m[g],
                "contact_lost": self.contact_lost[g],
                "loss_of_contact": [
                    {
                        "grip_N": float(self.grips[i]),
                        "level_m_s2": c.level,
                        "freq_hz": c.freq_hz,
                        "link": c.link,
                    }
                    for i, c in enumerate(self.loss[g])
                ],
            }
        return out

    def table(self) -> str:
        lines = [
            f"ISO 10819 TR_M / TR_H of the gloved model with the illustrative stiffening law ({self.law}), "
            f"push {self.push:g} N; model-based estimates, TR_H extrapolated above 500 Hz; "
            "* = a contact link in tension (hand off the handle)",
        ]
        for g, name in enumerate(self.gloves):
            lin = f"TR_M {self.linear_tr_m[g]:.3f}, TR_H {self.linear_tr_h[g]:.3f}"
            lines.append(f"{name}: linear (no law, no preload) {lin}")
            head = f"  {'grip N':>7}  " + "  ".join(f"{lv:>12g}" for lv in self.levels) + "   contact lost at"
            lines.append(head + "   (handle level m/s^2: TR_M/TR_H)")
            for i, grip in enumerate(self.grips):
                star = np.where(self.contact_lost[g, i], "*", " ")
                cells = [
                    f"{self.tr_m[g, i, a]:.3f}/{self.tr_h[g, i, a]:.3f}{star[a]}"
                    for a in range(self.levels.size)
                ]
                c = self.loss[g][i]
                lines.append(
                    f"  {grip:7g}  " + "  ".join(f"{x:>12s}" for x in cells)
                    + f"   {c.level:.3g} m/s^2 ({c.link}, {c.freq_hz:.1f} Hz)"
                )  # fmt: skip
        lines += list(self.notes)
        return "\n".join(lines) + "\n"


def grip_study(
    gloves: Sequence[str] = ("table1", "paper-optimum"),
    grips: Sequence[float] = (15.0, 30.0, 50.0, 80.0),
    levels: Sequence[float] = (1.0, 10.0, 30.0, 60.0),
    *,
    push: float = 50.0,
    law: str | None = None,
    harmonics: int = 5,
    nodes_per_band: int = NODES_PER_BAND,
) -> GripStudy:
    """TR_M, TR_H, relative transmissibility and loss of contact of the gloved model (parameter
    sets ``gloves``) with a stiffening law (default: the illustrative one, NOT measured) under
    each grip (N, with ``push`` N) and handle level (m/s², ascending)."""
    lv = np.array(sorted(check_number(x, "level", "m/s^2") for x in levels))
    gr = np.array([check_number(x, "grip", "N") for x in grips])
    glove_law = load_glove_law(law)
    shape = (len(gloves), gr.size, lv.size)
    tr_m, tr_h, rp, rf = (np.empty(shape) for _ in range(4))
    lost = np.zeros(shape, bool)
    bands = np.empty((*shape, BAND_CENTRES.size))
    lin_m, lin_h = np.empty(len(gloves)), np.empty(len(gloves))
    losses = []
    f, weights = band_nodes(nodes_per_band)
    for g, params in enumerate(gloves):
        gloved, bare = model("gloved", params), model("bare", params)
        H = frequency_response(gloved, f)
        lin = band_rms(np.abs(H.role("palm_tissue") / H.role("handle")), weights)
        lin_m[g], lin_h[g] = lin[M_BANDS].mean(), lin[H_BANDS].mean()
        law_mech = glove_stiffening(gloved, glove_law)
        row = []
        for i, grip in enumerate(gr):
            mech = preload(law_mech, grip, push).mechanism
            prev = None
            for a, level in enumerate(lv):
                res = iso_at_level(
                    mech, bare, level, harmonics=harmonics, nodes_per_band=nodes_per_band, start=prev
                )
                prev = res.response
                tr_m[g, i, a], tr_h[g, i, a] = res.tr_m, res.tr_h
                rp[g, i, a], rf[g, i, a] = res.rel_palm_m, res.rel_finger_m
                lost[g, i, a] = res.contact_lost
                bands[g, i, a] = res.bands
            row.append(loss_of_contact(mech, harmonics=harmonics, nodes_per_band=nodes_per_band))
        losses.append(tuple(row))
    notes = (
        "Relative transmissibility: the paper's Eq. 21 (zp, zf over the bare hand, base-referenced), "
        "band-rms mean over 25-200 Hz; TR is handle-referenced |Z_tp/Z_H| (READINGS.md).",
        "Levels are the handle's first-harmonic acceleration amplitude of a stepped sine at each "
        "frequency; beyond the loss of contact the model (whose law also pulls in tension) is not valid.",
    )
    return GripStudy(
        tuple(gloves), gr, float(push), lv, tr_m, tr_h, rp, rf, lost, bands, lin_m, lin_h, tuple(losses),
        glove_law.source, int(harmonics), notes,
    )  # fmt: skip
