"""ISO 10819 glove transmissibility, the ISO 8041-1 W_h weighting and ISO 5349-1 daily exposure,
from the model.

Every number this module returns is a **model-based estimate** computed from a lumped hand-arm
model (the paper's), not a laboratory measurement and not a certification: ISO 10819 prescribes
tests on people. The readings adopted (``READINGS.md``, quoted in the README):

- **Bands.** One-third-octave bands, base 10: band ``n`` has the exact centre ``10^(n/10)`` Hz and
  edges ``centre * 10^(-1/20)`` and ``centre * 10^(+1/20)``. ISO 10819 uses the 18 bands 25-1250 Hz
  (``n = 14..31``, ``ISO10819_BANDS``); tool spectra use 6.3-1250 Hz (``n = 8..31``,
  ``TOOL_BANDS``), the range of W_h.
- **Transmissibility at the palm.** The laboratory holds the handle acceleration to a spectrum and
  measures with a palm adapter on the skin side of the glove. In the gloved model that point is the
  body with role ``palm_tissue`` (``ztp``: palm tissue plus the glove mass on it), so the
  transmissibility is handle-referenced, ``T(f) = |Z_tp / Z_H|`` (``handle`` role). Bare-handed the
  tissue rides on the handle (ERRATA point 3), so the laboratory's bare-hand correction is exactly 1.
- **Band value.** The rms ratio under a flat handle-acceleration spectrum across the band,
  ``TR_b = sqrt( ∫_band T(f)^2 df / (f_hi - f_lo) )``, by Gauss-Legendre quadrature inside each
  band; the nodes are doubled until halving them changes no band value by more than ``BAND_RTOL``.
- **Criteria.** ``TR_M`` is the mean of the 10 band values 25-200 Hz and ``TR_H`` that of the 9 band
  values 200-1250 Hz (the 200 Hz band counts in both); an anti-vibration glove needs
  ``TR_M <= 0.90`` and ``TR_H <= 0.60``.
- **Extrapolation.** The paper's models were fitted to data up to 500 Hz: the bands 630-1250 Hz
  (4 of TR_H's 9 bands) are extrapolation (``EXTRAPOLATION_CAVEAT``).
- **Beside it**, not part of ISO 10819: the finger counterpart ``|Z_tf / Z_H|`` (``finger_tissue``
  role) and the paper's relative transmissibility (base-referenced, gloved over bare, roles
  ``palm`` and ``fingers``), band-rms'd the same way.
- **Exposure.** ``W_h`` (:func:`w_h`), the weighted acceleration ``a_hw = sqrt(sum (W_i a_i)^2)``,
  the weighted glove transmissibility ``TR_w``, ``A(8) = a_hv sqrt(T / 8 h)`` and the hours to reach
  the EU exposure action value (2.5 m/s^2) and limit value (5 m/s^2) of Directive 2002/44/EC. havmj
  models one axis, so the vibration total value ``a_hv`` is the one-axis ``a_hw`` of the model's axis.

Units: Hz, m/s^2 (rms), hours for exposure times; transmissibilities are ratios (-).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from analytics.fast_response import output_magnitude
from analytics.hbm import check_batches, check_frequencies, frequency_response
from havmj import outputs
from havmj.errors import HavmjError, check_integer, check_number, check_path
from havmj.hand_arm import BARE, GLOVED, parameters
from havmj.limits import MAX_TOOL_ACCEL_M_S2, TOOL_A_HW_MIN_M_S2
from havmj.mechanism import Mechanism, SystemMatrices, as_system, read_csv_text, role_dof

MODEL_CAVEAT = (
    "Model-based estimate from the paper's lumped hand-arm model, not a laboratory measurement "
    "or a certification (ISO 10819 and ISO 5349 prescribe measurements)."
)
EXTRAPOLATION_CAVEAT = (
    "Above 500 Hz the model is extrapolated: the paper's models were fitted to data up to 500 Hz, "
    "so the bands 630-1250 Hz (4 of TR_H's 9) are extrapolation."
)
ONE_AXIS_NOTE = "havmj models one axis: the vibration total value a_hv is that axis's a_hw."

# --- bands ----------------------------------------------------------------------------------------
#: Nominal labels (Hz) of the one-third-octave bands havmj knows, by band number ``n`` (exact
#: centre ``10^(n/10)`` Hz): 6.3 Hz (n = 8) to 1250 Hz (n = 31).
NOMINAL_HZ: dict[int, float] = {
    8: 6.3, 9: 8.0, 10: 10.0, 11: 12.5, 12: 16.0, 13: 20.0, 14: 25.0, 15: 31.5, 16: 40.0,
    17: 50.0, 18: 63.0, 19: 80.0, 20: 100.0, 21: 125.0, 22: 160.0, 23: 200.0, 24: 250.0,
    25: 315.0, 26: 400.0, 27: 500.0, 28: 630.0, 29: 800.0, 30: 1000.0, 31: 1250.0,
}  # fmt: skip


@dataclass(frozen=True)
class Bands:
    """One-third-octave bands (base 10), in ascending order; band ``n`` has the exact centre
    ``10^(n/10)`` Hz and the edges ``centre * 10^(∓1/20)`` Hz. Every array has shape ``(B,)``."""

    number: tuple[int, ...]

    def __len__(self) -> int:
        return len(self.number)

    @property
    def nominal_hz(self) -> np.ndarray:
        """Nominal labels (Hz): 25, 31.5, 40, ..."""
        return np.array([NOMINAL_HZ[n] for n in self.number], float)

    @property
    def center_hz(self) -> np.ndarray:
        """Exact centres ``10^(n/10)`` Hz."""
        return 10.0 ** (np.array(self.number, float) / 10)

    @property
    def lower_hz(self) -> np.ndarray:
        return self.center_hz * 10.0 ** (-1 / 20)

    @property
    def upper_hz(self) -> np.ndarray:
        return self.center_hz * 10.0 ** (1 / 20)

    @property
    def width_hz(self) -> np.ndarray:
        return self.upper_hz - self.lower_hz

    @property
    def extrapolated(self) -> np.ndarray:
        """Bands above the paper's fitted range (nominal centre > 500 Hz), boolean ``(B,)``."""
        return self.nominal_hz > FITTED_UP_TO_HZ


def band_number(nominal_hz: float) -> int | None:
    """Band number of a nominal label (e.g. ``31.5`` -> 15), or ``None`` if it is not one."""
    nominal_hz = check_number(nominal_hz, "band: nominal_hz", "Hz", positive=False)
    for n, label in NOMINAL_HZ.items():
        if abs(nominal_hz - label) <= 1e-9 * label:
            return n
    return None


def bands(first_hz: float, last_hz: float) -> Bands:
    """The bands with nominal centres ``first_hz .. last_hz`` (nominal labels, Hz)."""
    lo, hi = band_number(first_hz), band_number(last_hz)
    if lo is None or hi is None or lo > hi:
        raise HavmjError(
            f"bands: {first_hz!r}-{last_hz!r} Hz is not a range of nominal one-third-octave centres"
        )
    return Bands(tuple(range(lo, hi + 1)))


#: The paper fitted its models to data up to this frequency (Hz); above it they are extrapolated.
FITTED_UP_TO_HZ = 500.0
#: The 18 ISO 10819 bands, 25-1250 Hz.
ISO10819_BANDS = bands(25.0, 1250.0)
#: The bands of a tool spectrum (and of W_h), 6.3-1250 Hz.
TOOL_BANDS = bands(6.3, 1250.0)
#: TR_M averages the bands 25-200 Hz (10), TR_H the bands 200-1250 Hz (9); 200 Hz is in both.
TR_M_BANDS, TR_H_BANDS = (25.0, 200.0), (200.0, 1250.0)
#: ISO 10819:2013 criteria for an anti-vibration glove: TR_M <= 0.90 and TR_H <= 0.60.
CRITERIA = {"tr_m": 0.90, "tr_h": 0.60}


def _mask(b: Bands, span: tuple[float, float]) -> np.ndarray:
    f = b.nominal_hz
    return (f >= span[0]) & (f <= span[1])


# --- band integration -----------------------------------------------------------------------------
#: Gauss-Legendre nodes per band to start from (each further doubling is checked).
NODES_PER_BAND = 16
#: A band value is converged when halving the nodes changes it by at most this (relative).
BAND_RTOL = 1e-8
#: At most this many nodes per band before giving up.
MAX_NODES_PER_BAND = 1024
#: The most nodes per band any quadrature may have (the Gauss-Legendre nodes' memory grows as n^2).
MAX_QUADRATURE_NODES = 4096


@dataclass(frozen=True)
class BandQuadrature:
    """Gauss-Legendre nodes inside each band: ``freq_hz`` ``(B * n,)`` band after band, and
    ``weights`` ``(n,)`` summing to 1, so that the band mean of ``g`` is ``g[band] @ weights``."""

    bands: Bands
    nodes_per_band: int
    freq_hz: np.ndarray
    weights: np.ndarray

    def rms(self, ratio: np.ndarray) -> np.ndarray:
        """Band rms ``sqrt(∫_band ratio^2 df / (f_hi - f_lo))``: ``ratio`` ``(..., B * n)`` on
        ``freq_hz`` -> ``(..., B)``."""
        r = np.asarray(ratio, float)
        r = r.reshape(*r.shape[:-1], len(self.bands), self.nodes_per_band)
        return np.sqrt((r * r) @ self.weights)


def band_quadrature(b: Bands = ISO10819_BANDS, nodes_per_band: int = NODES_PER_BAND) -> BandQuadrature:
    """Gauss-Legendre quadrature with ``nodes_per_band`` nodes in each band of ``b``."""
    n = check_integer(nodes_per_band, "nodes_per_band", 1, MAX_QUADRATURE_NODES)
    x, w = np.polynomial.legendre.leggauss(n)
    mid = (b.lower_hz + b.upper_hz) / 2
    half = b.width_hz / 2
    return BandQuadrature(b, n, (mid[:, None] + half[:, None] * x).ravel(), w / 2)


def converged_band_rms(
    curves: Callable[[np.ndarray], np.ndarray],
    b: Bands,
    nodes_per_band: int = NODES_PER_BAND,
    *,
    rtol: float = BAND_RTOL,
    max_nodes: int = MAX_NODES_PER_BAND,
) -> tuple[np.ndarray, int, float]:
    """Band rms of ``curves(freq_hz)`` (a ratio of shape ``(..., F)`` at ``freq_hz`` ``(F,)``),
    converged: nodes are doubled from ``nodes_per_band`` until halving them changes no band value
    by more than ``rtol`` (at most ``max_nodes`` per band).

    Returns the band values ``(..., B)``, the nodes per band used and the largest relative change
    at the last halving (an estimate of the error of the half-node rule, so a bound for the result).
    """
    n = max(check_integer(nodes_per_band, "nodes_per_band", 1, max_nodes), 2)
    coarse = band_quadrature(b, n // 2)
    prev = coarse.rms(curves(coarse.freq_hz))
    while True:
        q = band_quadrature(b, n)
        cur = q.rms(curves(q.freq_hz))
        if not np.all(np.isfinite(cur)):
            raise HavmjError("band transmissibility: a value is not finite (a singular or undamped model?)")
        change = float(np.max(np.abs(cur - prev) / np.maximum(np.abs(cur), np.finfo(float).tiny)))
        if change <= rtol:
            return cur, n, change
        if 2 * n > max_nodes:
            raise HavmjError(
                f"band transmissibility: not converged with {n} nodes per band (change {change:.1e} > "
                f"{rtol:g}); the model has a resonance too sharp to integrate"
            )
        prev, n = cur, 2 * n


# --- the model's transmissibilities ---------------------------------------------------------------
#: Roles the ISO 10819 reading needs in the gloved model, and in the bare model for the paper's view.
GLOVED_ROLES = ("palm_tissue", "finger_tissue", "handle", "palm", "fingers")
BARE_ROLES = ("palm", "fingers")


def _check_roles(system: SystemMatrices, roles: tuple[str, ...], which: str) -> None:
    for role in roles:
        role_dof(system.roles, role, f"ISO 10819 reading, {which} model")


def _model_curves(gloved: SystemMatrices, bare: SystemMatrices | None) -> Callable[[np.ndarray], np.ndarray]:
    """``f -> (..., C, F)``: ``|Z_tp/Z_H|``, ``|Z_tf/Z_H|`` and, with ``bare``, the relative palm and
    finger transmissibility, by the plain batched solve (``analytics.hbm``)."""

    def curves(f: np.ndarray) -> np.ndarray:
        g = frequency_response(gloved, f)
        handle = g.role("handle")
        out = [np.abs(g.role("palm_tissue") / handle), np.abs(g.role("finger_tissue") / handle)]
        if bare is not None:
            b = frequency_response(bare, f)
            out += [np.abs(g.role(r)) / np.abs(b.role(r)) for r in BARE_ROLES]
        return np.stack(np.broadcast_arrays(*out), axis=-2)

    return curves


def fast_band_transmissibility(gloved: SystemMatrices, quadrature: BandQuadrature) -> tuple[np.ndarray, int]:
    """``TR_b`` ``(..., B)`` of a batch of gloved designs on a fixed quadrature, on the optimiser's
    fast path: ``analytics.fast_response.output_magnitude`` of the ``palm_tissue`` and ``handle``
    bodies, ``|Z_tp / Z_H| = |Z_tp| / |Z_H|``; and how many designs fell back to the plain solve.
    No Python loop over designs or frequencies. A model-based estimate (see the module docstring)."""
    _check_roles(gloved, ("palm_tissue", "handle"), "gloved")
    dofs = (gloved.dof_of("palm_tissue"), gloved.dof_of("handle"))
    mag, n_fallback = output_magnitude(gloved, quadrature.freq_hz, dofs)  # (..., 2, F)
    return quadrature.rms(mag[..., 0, :] / mag[..., 1, :]), n_fallback


@dataclass(frozen=True)
class Iso10819:
    """ISO 10819 band transmissibility of a batch of gloved designs, from the model.

    A model-based estimate, not a certification; above 500 Hz the model is extrapolated.

    Shapes: band arrays are ``(..., 18)`` over ``bands`` (25-1250 Hz), summaries ``(...)``.

    - ``tr``: ``TR_b``, band rms of ``|Z_tp / Z_H|`` (skin side of the palm glove over the handle),
      the ISO 10819 reading;
    - ``tr_finger``: the same for ``|Z_tf / Z_H|``; **not part of ISO 10819**;
    - ``relative_palm``, ``relative_finger``: the paper's relative transmissibility (palm and finger
      bone, base-referenced, gloved over bare), band-rms'd the same way;
    - ``nodes_per_band``, ``quadrature_change``: the Gauss-Legendre nodes used in each band and the
      largest relative change of any band value when they were halved.
    """

    bands: Bands
    tr: np.ndarray
    tr_finger: np.ndarray
    relative_palm: np.ndarray
    relative_finger: np.ndarray
    nodes_per_band: int
    quadrature_change: float
    label: str = ""

    @property
    def tr_m(self) -> np.ndarray:
        """Mean of the band values 25-200 Hz (10 bands), ``(...)``."""
        return self.tr[..., _mask(self.bands, TR_M_BANDS)].mean(axis=-1)

    @property
    def tr_h(self) -> np.ndarray:
        """Mean of the band values 200-1250 Hz (9 bands; above 500 Hz extrapolated), ``(...)``."""
        return self.tr[..., _mask(self.bands, TR_H_BANDS)].mean(axis=-1)

    @property
    def tr_h_fitted(self) -> np.ndarray:
        """Mean of the band values 200-500 Hz only (5 bands, the paper's fitted range), ``(...)``: a
        sensitivity check on the extrapolation, not an ISO 10819 quantity."""
        return self.tr[..., _mask(self.bands, (TR_H_BANDS[0], FITTED_UP_TO_HZ))].mean(axis=-1)

    @property
    def passes_m(self) -> np.ndarray:
        return self.tr_m <= CRITERIA["tr_m"]

    @property
    def passes_h(self) -> np.ndarray:
        return self.tr_h <= CRITERIA["tr_h"]

    @property
    def passes(self) -> np.ndarray:
        """Both criteria met (model-based estimate), ``(...)`` bool."""
        return self.passes_m & self.passes_h

    def to_dict(self) -> dict[str, Any]:
        """The JSON form: ``{"params", "bands_hz", "center_hz", "tr", "tr_m", "tr_h", "criteria",
        "passes", "tr_finger", "relative": {"palm", "finger"}}`` (nested lists for a batch)."""
        return {
            "params": self.label,
            "bands_hz": self.bands.nominal_hz,
            "center_hz": self.bands.center_hz,
            "tr": self.tr,
            "tr_m": self.tr_m,
            "tr_h": self.tr_h,
            "criteria": dict(CRITERIA),
            "passes": self.passes,
            "tr_finger": self.tr_finger,
            "relative": {"palm": self.relative_palm, "finger": self.relative_finger},
        }

    def to_csv(self) -> str:
        """One row per band (one design): nominal and exact centre, edges (Hz), the four band values
        (-) and whether the band is extrapolated (above 500 Hz)."""
        self._single("to_csv")
        b = self.bands
        header = [
            "band_hz",
            "center_hz",
            "lower_hz",
            "upper_hz",
            "tr",
            "tr_finger_not_iso10819",
            "relative_palm",
            "relative_finger",
            "extrapolated_above_500_hz",
        ]
        cols = [b.nominal_hz, b.center_hz, b.lower_hz, b.upper_hz, self.tr, self.tr_finger]
        cols += [self.relative_palm, self.relative_finger, b.extrapolated]
        return outputs.to_csv(header, cols)

    def verdict(self) -> str:
        """One line: TR_M, TR_H and the verdict against both criteria (one design)."""
        self._single("verdict")

        def word(ok: bool) -> str:
            return "meets" if ok else "fails"

        m, h = float(self.tr_m), float(self.tr_h)
        overall = "meets both ISO 10819 criteria" if bool(self.passes) else "does not meet ISO 10819"
        return (
            f"TR_M = {m:.3f} ({word(m <= CRITERIA['tr_m'])} <= {CRITERIA['tr_m']:.2f}), "
            f"TR_H = {h:.3f} ({word(h <= CRITERIA['tr_h'])} <= {CRITERIA['tr_h']:.2f}, extrapolated "
            f"above 500 Hz): {overall} (model-based estimate)"
        )

    def to_table(self) -> str:
        """A plain-text table with the caveats, the band values and the verdict (one design)."""
        self._single("to_table")
        b = self.bands
        lines = [
            f"ISO 10819 glove transmissibility from the model, parameters: {self.label}",
            MODEL_CAVEAT,
            "TR = band rms of |Z_tp/Z_H| (skin side of the palm glove over the handle), ISO 10819 reading.",
            "TR finger = |Z_tf/Z_H|, not part of ISO 10819. Relative = the paper's gloved/bare "
            "transmissibility of palm and finger bone (base-referenced).",
            f"{'band_hz':>8} {'center_hz':>10} {'TR':>7} {'TR finger':>10} {'rel palm':>9} "
            f"{'rel finger':>10}",
        ]
        for i in range(len(b)):
            mark = " *" if b.extrapolated[i] else ""
            lines.append(
                f"{b.nominal_hz[i]:8g} {b.center_hz[i]:10.3f} {self.tr[i]:7.3f} {self.tr_finger[i]:10.3f} "
                f"{self.relative_palm[i]:9.3f} {self.relative_finger[i]:10.3f}{mark}"
            )
        lines += [
            f"* {EXTRAPOLATION_CAVEAT}",
            self.verdict(),
            f"Without the extrapolated bands, the mean over 200-500 Hz (not an ISO 10819 quantity) is "
            f"{float(self.tr_h_fitted):.3f}.",
            f"(Gauss-Legendre, {self.nodes_per_band} nodes per band; halving them changes a band value "
            f"by at most {self.quadrature_change:.1e})",
        ]
        return "\n".join(lines) + "\n"

    def _single(self, what: str) -> None:
        if np.ndim(self.tr) != 1:
            raise HavmjError(
                f"Iso10819.{what}: one design only, got a batch of shape {np.shape(self.tr)[:-1]}"
            )


def iso10819(
    gloved: Mechanism | SystemMatrices,
    bare: Mechanism | SystemMatrices,
    *,
    nodes_per_band: int = NODES_PER_BAND,
    label: str = "",
) -> Iso10819:
    """ISO 10819 band transmissibility of a batch of gloved designs (model-based estimate).

    Parameters
    ----------
    gloved : gloved model, or system matrices with leading design axes ``(..., n, n)`` (e.g.
        ``GLOVED.matrices(glove_parameters(X))``); needs bodies with the roles ``palm_tissue``,
        ``finger_tissue``, ``handle``, ``palm`` and ``fingers``.
    bare : the bare hand (roles ``palm``, ``fingers``), unbatched or with the same design axes.
    nodes_per_band : Gauss-Legendre nodes per band to start from (doubled until converged).
    label : what the designs are (e.g. the parameter set), carried into ``to_dict``.

    Returns
    -------
    Iso10819 with band arrays ``(..., 18)``.
    """
    g, b = as_system(gloved), as_system(bare)
    check_batches(g, b)
    _check_roles(g, GLOVED_ROLES, "gloved")
    _check_roles(b, BARE_ROLES, "bare")
    values, n, change = converged_band_rms(_model_curves(g, b), ISO10819_BANDS, nodes_per_band)
    return Iso10819(
        ISO10819_BANDS,
        *(values[..., i, :] for i in range(4)),
        nodes_per_band=n,
        quadrature_change=change,
        label=label,
    )


def band_transmissibility(
    gloved: Mechanism | SystemMatrices, b: Bands = ISO10819_BANDS, nodes_per_band: int = NODES_PER_BAND
) -> np.ndarray:
    """Converged ``TR_b`` ``(..., B)``, band rms of ``|Z_tp / Z_H|``, in any bands (e.g. a tool's,
    6.3-1250 Hz; ISO 10819 has no values below 25 Hz, the model does). A model-based estimate."""
    g = as_system(gloved)
    if not isinstance(b, Bands):
        raise HavmjError(f"bands: expected a Bands (e.g. analytics.iso.bands(25, 1250)), got {b!r:.60}")
    _check_roles(g, ("palm_tissue", "handle"), "gloved")
    values, _, _ = converged_band_rms(lambda f: _model_curves(g, None)(f)[..., 0, :], b, nodes_per_band)
    return values


def glove_iso10819(params: str | Path | Mapping[str, float] | None = None) -> Iso10819:
    """:func:`iso10819` of the built-in gloved model on a parameter set (a set name, a TOML file
    of overrides on table1, or a mapping; default table1), with its bare hand."""
    p = parameters(params)
    label = "table1" if params is None else (str(params) if not isinstance(params, Mapping) else "custom")
    return iso10819(GLOVED.matrices(p), BARE.matrices(p), label=label)


# --- W_h ------------------------------------------------------------------------------------------
#: ISO 8041-1 W_h: band-limiting corner frequencies f1, f2 (Hz) and Q1 = Q2, the weighting's
#: f3 = f4 (Hz) and Q4.
WH_F1, WH_F2, WH_Q12 = 10**0.8, 10**3.1, 1 / math.sqrt(2)
WH_F3 = WH_F4 = 100 / (2 * math.pi)
WH_Q4 = 0.64


def w_h_polynomials() -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator of ``W_h(s) = H_h(s) H_t(s)`` in powers of ``s`` (rad/s), highest
    first: ``H_h = s^2 w2^2 / ((s^2 + w1 s/Q1 + w1^2)(s^2 + w2 s/Q2 + w2^2))``,
    ``H_t = (s + w3) w4^2 / ((s^2 + w4 s/Q4 + w4^2) w3)``, ``w_i = 2 pi f_i``."""
    w1, w2, w3, w4 = (2 * math.pi * f for f in (WH_F1, WH_F2, WH_F3, WH_F4))
    num = np.polymul([w2**2, 0.0, 0.0], [w4**2 / w3, w4**2])
    den = np.polymul(
        np.polymul([1.0, w1 / WH_Q12, w1**2], [1.0, w2 / WH_Q12, w2**2]), [1.0, w4 / WH_Q4, w4**2]
    )
    return num, den


def w_h(freq_hz: np.ndarray | float) -> np.ndarray:
    """``|W_h|`` (-), the ISO 8041-1 frequency weighting for hand-transmitted vibration, at
    ``freq_hz`` (Hz, any shape; the result has the same shape)."""
    import scipy.signal  # only here: it is slow to import, and the CLI starts without it

    f = np.asarray(freq_hz)
    if f.size:
        f = check_frequencies(f.ravel(), where="w_h: freq_hz").reshape(f.shape)
    f = f.astype(float)
    num, den = w_h_polynomials()
    _, h = scipy.signal.freqs(num, den, worN=2 * np.pi * f.ravel())
    return np.abs(h).reshape(f.shape)


# --- tool spectra ---------------------------------------------------------------------------------
#: EU Directive 2002/44/EC daily exposure A(8): action value and limit value, m/s^2.
EU_ACTION_VALUE, EU_LIMIT_VALUE = 2.5, 5.0
#: Header of a tool spectrum CSV file.
TOOL_COLUMNS = ("band_hz", "accel_m_s2")


def tools_dir() -> Path:
    """The folder of the built-in example spectra (``havmj/data/tools``, installed with havmj)."""
    return Path(str(resources.files("havmj") / "data" / "tools"))


def builtin_tools() -> dict[str, Path]:
    """The built-in example spectra by name (file stem). They are illustrative shapes, not
    measurements (``havmj/data/tools/README.md``)."""
    return {p.stem: p for p in sorted(tools_dir().glob("*.csv"))}


@dataclass(frozen=True)
class ToolSpectrum:
    """A tool's one-third-octave handle acceleration on the model's axis: ``accel_m_s2`` ``(B,)``
    rms m/s^2 in ``bands`` (a subset of 6.3-1250 Hz, ascending). ``illustrative`` marks havmj's
    built-in example shapes, which are not measurements."""

    name: str
    bands: Bands
    accel_m_s2: np.ndarray
    source: str = ""
    illustrative: bool = False


def read_tool_spectrum(path: str | Path, name: str | None = None, illustrative: bool = False) -> ToolSpectrum:
    """Read a CSV file ``band_hz,accel_m_s2`` (one header row; nominal one-third-octave centres
    6.3-1250 Hz, any subset, each once; rms m/s^2, finite and >= 0, not all 0). Any problem is a
    one-line ``HavmjError`` naming the file, the line and the value."""
    p = check_path(path, "tool file")
    where = f"tool file {str(p)!r}"
    text = read_csv_text(p, where)
    reader = csv.reader(io.StringIO(text))
    rows: list[tuple[int, list[str]]] = []
    try:
        for row in reader:
            if any(cell.strip() for cell in row):
                rows.append((reader.line_num, [cell.strip() for cell in row]))
    except csv.Error as exc:
        raise HavmjError(f"{where}: malformed CSV at line {reader.line_num}: {exc}") from None
    expected = ",".join(TOOL_COLUMNS)
    if not rows:
        raise HavmjError(f"{where}: empty; expected a header row '{expected}' and one row per band")
    if tuple(rows[0][1]) != TOOL_COLUMNS:
        raise HavmjError(
            f"{where}: line {rows[0][0]}: header must be '{expected}', got {','.join(rows[0][1])!r}"
        )
    if len(rows) == 1:
        raise HavmjError(f"{where}: empty spectrum (a header row but no bands)")
    found: dict[int, float] = {}
    for line, row in rows[1:]:
        at = f"{where}: line {line}"
        if len(row) != 2:
            raise HavmjError(f"{at}: expected 2 fields ({expected}), got {len(row)}: {','.join(row)!r}")
        band = _float(row[0], f"{at}: band_hz", "Hz")
        n = band_number(band) if math.isfinite(band) else None
        if n is None:
            raise HavmjError(
                f"{at}: band_hz {row[0]!r} is not a nominal one-third-octave centre from 6.3 to 1250 Hz "
                f"({', '.join(f'{v:g}' for v in NOMINAL_HZ.values())})"
            )
        if n in found:
            raise HavmjError(f"{at}: band_hz {row[0]!r} appears twice")
        found[n] = check_number(
            _float(row[1], f"{at}: accel_m_s2", "m/s^2"), f"{at}: accel_m_s2", "m/s^2", positive=False,
            high=MAX_TOOL_ACCEL_M_S2,
        )  # fmt: skip
    numbers = tuple(sorted(found))
    accel = np.array([found[n] for n in numbers])
    if not np.any(accel > 0):
        raise HavmjError(f"{where}: every acceleration is 0 m/s^2; nothing to weight")
    weighted = w_h(Bands(numbers).center_hz) * accel
    a_hw = float(np.max(weighted) * np.sqrt(np.sum((weighted / np.max(weighted)) ** 2)))
    if not a_hw >= TOOL_A_HW_MIN_M_S2:
        raise HavmjError(
            f"{where}: the W_h-weighted acceleration a_hw = {a_hw:.3g} m/s^2 is below havmj's limit of "
            f"{TOOL_A_HW_MIN_M_S2:g} m/s^2 (no vibration to speak of)"
        )
    return ToolSpectrum(name or p.stem, Bands(numbers), accel, str(p), illustrative)


def _float(text: str, where: str, unit: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise HavmjError(f"{where}: expected a number in {unit}, got {text!r}") from None


def tool_spectrum(tool: str | Path) -> ToolSpectrum:
    """A built-in example spectrum by name (see :func:`builtin_tools`), or a CSV file."""
    known = builtin_tools()
    if not isinstance(tool, (str, Path)):
        raise HavmjError(f"tool: expected a built-in tool name or a CSV path, got {tool!r:.60}")
    if str(tool) in known:
        return read_tool_spectrum(known[str(tool)], str(tool), illustrative=True)
    p = Path(tool)
    if p.exists() or p.suffix.lower() == ".csv":
        return read_tool_spectrum(p, str(tool))
    raise HavmjError(
        f"tool: unknown tool {str(tool)!r} (built-in illustrative spectra: {', '.join(known)}; "
        "or a CSV file band_hz,accel_m_s2)"
    )


# --- exposure -------------------------------------------------------------------------------------
def check_hours(hours: object) -> float:
    """Daily exposure time in hours: a finite number > 0 and <= 24 (a string is parsed)."""
    value = _float(hours.strip(), "hours", "h") if isinstance(hours, str) else hours
    try:
        h = check_number(value, "hours", "h", positive=True)
    except HavmjError:
        raise HavmjError(f"hours: must be a finite number > 0 h, got {hours!r}") from None
    if h > 24:
        raise HavmjError(f"hours: a daily exposure time must be <= 24 h, got {hours!r}")
    return h


@dataclass(frozen=True)
class Exposure:
    """W_h-weighted acceleration and daily exposure of a tool, without and with the glove.

    A model-based estimate (the glove's effect comes from the model; above 500 Hz extrapolated).
    ``tr`` ``(..., B)`` is the model's band transmissibility ``TR_b`` in the spectrum's bands (bands
    below 25 Hz, where ISO 10819 has no values, take the model's value); ``w_h`` ``(B,)`` the
    weighting at the exact band centres. Without-glove values are floats; with-glove values and
    ``tr_w`` have shape ``(...)``. Accelerations in m/s^2 (rms), times in hours.
    """

    tool: str
    hours: float
    bands: Bands
    accel_m_s2: np.ndarray
    w_h: np.ndarray
    tr: np.ndarray
    illustrative: bool = False

    @property
    def a_hw_without(self) -> float:
        """``sqrt(sum (W_i a_i)^2)``, m/s^2."""
        return float(np.sqrt(np.sum((self.w_h * self.accel_m_s2) ** 2)))

    @property
    def a_hw_with(self) -> np.ndarray:
        """``sqrt(sum (W_i TR_i a_i)^2) = TR_w a_hw``, m/s^2, ``(...)``."""
        return np.sqrt(np.sum((self.w_h * self.tr * self.accel_m_s2) ** 2, axis=-1))

    @property
    def tr_w(self) -> np.ndarray:
        """Weighted glove transmissibility ``a_hw_with / a_hw_without`` (-), ``(...)``."""
        return self.a_hw_with / self.a_hw_without

    def a8(self, a_hw):
        """``A(8) = a_hw sqrt(hours / 8 h)``, m/s^2 (one axis: ``a_hv = a_hw``)."""
        return a_hw * math.sqrt(self.hours / 8.0)

    @staticmethod
    def hours_to(value: float, a_hw):
        """Hours for ``A(8)`` to reach ``value`` (m/s^2): ``8 h (value / a_hw)^2``."""
        return 8.0 * (value / np.asarray(a_hw)) ** 2

    def to_dict(self) -> dict[str, Any]:
        """The JSON form ``{"tool", "hours", "tr_w", "a_hw", "a8", "hours_to_eav", "hours_to_elv"}``,
        each of the last four ``{"without_glove", "with_glove"}``."""
        a0, a1 = self.a_hw_without, self.a_hw_with

        def pair(fn) -> dict[str, Any]:
            return {"without_glove": fn(a0), "with_glove": fn(a1)}

        return {
            "tool": self.tool,
            "hours": self.hours,
            "tr_w": self.tr_w,
            "a_hw": pair(lambda a: a),
            "a8": pair(self.a8),
            "hours_to_eav": pair(lambda a: self.hours_to(EU_ACTION_VALUE, a)),
            "hours_to_elv": pair(lambda a: self.hours_to(EU_LIMIT_VALUE, a)),
        }

    def to_table(self) -> str:
        """Plain text: caveats, the spectrum with W_h and TR per band, and the exposure (one design)."""
        if np.ndim(self.tr) != 1:
            raise HavmjError("Exposure.to_table: one design only")
        d = self.to_dict()
        kind = " (illustrative shape, not a measurement)" if self.illustrative else ""
        lines = [
            f"Hand-arm vibration exposure, tool {self.tool}{kind}, {self.hours:g} h per day",
            MODEL_CAVEAT,
            f"{ONE_AXIS_NOTE} TR below 25 Hz is the model's own value (ISO 10819 has none there).",
            f"{'band_hz':>8} {'accel_m_s2':>11} {'W_h':>8} {'TR':>7}",
        ]
        for i in range(len(self.bands)):
            mark = " *" if self.bands.extrapolated[i] else ""
            lines.append(
                f"{self.bands.nominal_hz[i]:8g} {self.accel_m_s2[i]:11.4g} {self.w_h[i]:8.4f} "
                f"{self.tr[i]:7.3f}{mark}"
            )
        if self.bands.extrapolated.any():
            lines.append(f"* {EXTRAPOLATION_CAVEAT}")
        lines.append(f"{'':24} {'without glove':>14} {'with glove':>12}")
        rows = (
            ("a_hw (m/s^2)", "a_hw"),
            (f"A(8) for {self.hours:g} h (m/s^2)", "a8"),
            (f"hours to EAV {EU_ACTION_VALUE:g} m/s^2", "hours_to_eav"),
            (f"hours to ELV {EU_LIMIT_VALUE:g} m/s^2", "hours_to_elv"),
        )
        for label, key in rows:
            lines.append(f"{label:24} {d[key]['without_glove']:14.3f} {float(d[key]['with_glove']):12.3f}")
        lines.append(f"weighted glove transmissibility TR_w = {float(self.tr_w):.3f}")
        return "\n".join(lines) + "\n"


def weighted_exposure(spectrum: ToolSpectrum, tr: np.ndarray, hours: float) -> Exposure:
    """:class:`Exposure` of ``spectrum`` for band transmissibilities ``tr`` ``(..., B)`` in the
    spectrum's bands and ``hours`` per day (h, > 0)."""
    _check_spectrum(spectrum)
    tr = np.asarray(tr)
    if tr.dtype.kind not in "iuf" or not np.all(np.isfinite(tr)) or np.any(tr < 0):
        raise HavmjError(f"tr: band transmissibilities must be finite real numbers >= 0, got {tr!r:.60}")
    tr = tr.astype(float)
    if tr.shape[-1:] != (len(spectrum.bands),):
        raise HavmjError(f"tr: expected last axis of length {len(spectrum.bands)}, got shape {tr.shape}")
    w = w_h(spectrum.bands.center_hz)
    return Exposure(
        spectrum.name, check_hours(hours), spectrum.bands, spectrum.accel_m_s2, w, tr, spectrum.illustrative
    )


def exposure(
    gloved: Mechanism | SystemMatrices,
    spectrum: ToolSpectrum,
    hours: float,
    *,
    nodes_per_band: int = NODES_PER_BAND,
) -> Exposure:
    """Exposure to ``spectrum`` for ``hours`` per day, without and with the glove of ``gloved``
    (a batch of designs, ``(..., n, n)``): the model's converged ``TR_b`` in the spectrum's bands."""
    h = check_hours(hours)
    _check_spectrum(spectrum)
    return weighted_exposure(spectrum, band_transmissibility(gloved, spectrum.bands, nodes_per_band), h)


def _check_spectrum(spectrum: object) -> None:
    if not isinstance(spectrum, ToolSpectrum):
        raise HavmjError(
            f"spectrum: expected a ToolSpectrum (tool_spectrum(name or CSV path)), got {spectrum!r:.60}"
        )


def tool_exposure(
    tool: str | Path, hours: float | str, params: str | Path | Mapping[str, float] | None = None
) -> Exposure:
    """:func:`exposure` for a built-in tool name or a CSV file, on a parameter set's gloved model."""
    h = check_hours(hours)
    spectrum = tool_spectrum(tool)
    return exposure(GLOVED.matrices(parameters(params)), spectrum, h)


# --- the optimiser's fast path ----------------------------------------------------------------------
class FastIso:
    """ISO 10819 and exposure figures of a batch of gloved designs for the optimiser, on the fast
    path (:func:`fast_band_transmissibility`: pole-residue magnitudes at fixed Gauss-Legendre nodes,
    ``NODES_PER_BAND`` per band, no Python loop over designs or frequencies). Model-based estimates.

    Parameters
    ----------
    tools : tool spectra whose with-glove ``A(8)`` is wanted, by name; with any, the bands are the
        tool bands 6.3-1250 Hz (the ISO 10819 bands are a subset), else the 18 ISO 10819 bands.
    nodes_per_band : Gauss-Legendre nodes per band (fixed: the optimiser's grid).
    """

    def __init__(self, tools: Mapping[str, ToolSpectrum] | None = None, nodes_per_band: int = NODES_PER_BAND):
        self.tools = dict(tools or {})
        b = TOOL_BANDS if self.tools else ISO10819_BANDS
        self.quadrature = band_quadrature(b, nodes_per_band)
        self._m = _mask(b, TR_M_BANDS)
        self._h = _mask(b, TR_H_BANDS)
        #: per tool: indices of its bands in ``b`` and ``(W_i a_i)^2`` (m^2/s^4) there.
        self._tool = {
            name: (
                np.array([b.number.index(n) for n in s.bands.number]),
                (w_h(s.bands.center_hz) * s.accel_m_s2) ** 2,
            )
            for name, s in self.tools.items()
        }

    @property
    def bands(self) -> Bands:
        return self.quadrature.bands

    def band_tr(self, gloved: SystemMatrices) -> tuple[np.ndarray, int]:
        """``TR_b`` ``(..., B)`` over ``bands`` and the number of plain-solve fallbacks."""
        return fast_band_transmissibility(gloved, self.quadrature)

    def tr_m(self, tr: np.ndarray) -> np.ndarray:
        """``TR_M`` ``(...)`` from band values ``(..., B)``."""
        return tr[..., self._m].mean(axis=-1)

    def tr_h(self, tr: np.ndarray) -> np.ndarray:
        """``TR_H`` ``(...)`` from band values ``(..., B)`` (above 500 Hz extrapolated)."""
        return tr[..., self._h].mean(axis=-1)

    def a8(self, tr: np.ndarray, tool: str) -> np.ndarray:
        """With-glove ``A(8)`` (m/s^2) of ``tool`` for an 8 h day, i.e. ``a_hw = sqrt(sum (W_i TR_i
        a_i)^2)`` (one axis), ``(...)`` from band values ``(..., B)``."""
        idx, wa2 = self._tool[tool]
        t = tr[..., idx]
        return np.sqrt((t * t) @ wa2)
