"""Glove applications that know the paper's hand: parameter bounds, the hand population, the ISO standards
read from the model, the Pareto optimisation, the robust problem and the grip study.

Modules, in import order (each imports only those above it, and only lower wings):

- ``options``: the defaults, choices and cheap checks the parsers need, in plain Python (no numpy);
- ``bounds``: box bounds on the 14 glove parameters of the optimisation;
- ``iec_61260_1_2014``: one-third-octave bands (IEC 61260-1:2014);
- ``iso_8041_1_2017``: the hand-arm frequency weighting W_h (ISO 8041-1:2017);
- ``iso_10819_2013``: glove transmissibility TR_M, TR_H and the verdict (ISO 10819:2013);
- ``iso_5349_1_2001``: tool spectra and daily exposure A(8) (ISO 5349-1:2001);
- ``iso_fast``: ISO 10819 and ISO 5349-1 figures of a batch of designs for the optimiser;
- ``hands``: one or many gloves on many hands;
- ``robust``: the robust glove design problem;
- ``optimization``: the bi-objective Pareto optimisation of the 14 glove parameters;
- ``grip``: how grip force and vibration level change a stiffening glove's ISO 10819 values and
  its ISO 5349-1 exposure (the stable orbit of a slow upward sweep, contacts that let go).
"""

from havmj._imports import lazy_exports

_EXPORTS = {
    "options": ["OptimizeOptions", "OPTIMIZE_DEFAULTS"],
    "bounds": ["Bounds", "paper_bounds", "bounds_from_dict", "load_bounds"],
    "iec_61260_1_2014": ["FITTED_UP_TO_HZ", "NOMINAL_HZ", "Bands", "band_number", "bands", "span_mask"],
    "iso_8041_1_2017": ["w_h_polynomials", "w_h"],
    "iso_10819_2013": [
        "ISO10819_BANDS",
        "TR_M_BANDS",
        "TR_H_BANDS",
        "CRITERIA",
        "NODES_PER_BAND",
        "BAND_RTOL",
        "MODEL_CAVEAT",
        "EXTRAPOLATION_CAVEAT",
        "passes_tr_m",
        "passes_tr_h",
        "passes_iso10819",
        "BandQuadrature",
        "band_quadrature",
        "converged_band_rms",
        "fast_band_transmissibility",
        "Iso10819",
        "iso10819",
        "band_transmissibility",
        "glove_iso10819",
    ],
    "iso_5349_1_2001": [
        "TOOL_BANDS",
        "EU_ACTION_VALUE",
        "EU_LIMIT_VALUE",
        "ONE_AXIS_NOTE",
        "tools_dir",
        "builtin_tools",
        "ToolSpectrum",
        "read_tool_spectrum",
        "tool_spectrum",
        "check_hours",
        "Exposure",
        "WORKING_DAY_HOURS",
        "hours_text",
        "weighted_exposure",
        "exposure",
        "tool_exposure",
    ],
    "iso_fast": ["FastIso", "band_sum"],
    "hands": ["GloveMetrics", "hand_arrays", "glove_on_hands"],
    "robust": ["RobustGloveProblem", "pair_areas", "plain_robust_areas"],
    "optimization": [
        "objective_unit",
        "hypervolume_unit",
        "objective_label",
        "parse_objectives",
        "objective_tools",
        "OptimizeSettings",
        "GloveProblem",
        "operators",
        "check_front",
        "dominates",
        "non_dominated",
        "hypervolume",
        "knee_index",
        "Progress",
        "OptimizeResult",
        "optimize",
        "plain_areas",
        "KneeCheck",
        "plain_objectives",
        "FrontIso",
        "front_iso10819",
        "Recheck",
        "result_objectives",
        "recheck",
    ],
    "grip": [
        "handle_amplitude",
        "contact_margin",
        "NonlinearIso10819",
        "iso_at_level",
        "iso10819_preloaded",
        "ContactLoss",
        "loss_of_contact",
        "GripStudy",
        "grip_study",
        "ORBIT_READ",
        "stable_orbits",
        "orbit_samples",
        "EXPOSURE_APPROXIMATION",
        "NonlinearBands",
        "band_transmissibility_at_levels",
        "NonlinearExposure",
        "tool_exposure_preloaded",
    ],
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
