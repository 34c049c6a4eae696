"""What people read: plots (data in, figures out), the HTML report, the errata, and the jobs (``pipeline``)
that compute, write and draw.

Modules, in import order (each imports only those above it, and only lower wings):

- ``errata``: the readings havmj adopts where the paper disagrees with itself;
- ``plots``: the paper's figures and havmj's own, drawn from typed data (computing apart);
- ``html``: a single self-contained HTML report;
- ``pipeline``: the jobs behind ``havmj figures``, ``report``, ``demo`` (compute, write, draw).
"""

from havmj._imports import lazy_exports

_EXPORTS = {
    "errata": [],
    "plots": [
        "save",
        "Curves",
        "palm_transmissibility_data",
        "default_gloves",
        "plot_curves",
        "Sweep",
        "parametric_study",
        "plot_parametric_study",
        "relative_data",
        "plot_relative",
        "TimeResponses",
        "time_response_data",
        "plot_time_responses",
        "plot_validation_errors",
        "plot_pareto",
        "default_iso_gloves",
        "IsoBands",
        "iso10819_data",
        "plot_iso10819",
        "ExposureTable",
        "exposure_table_data",
        "plot_exposure_table",
        "grip_study_data",
        "plot_grip_study",
        "Histogram",
        "PopulationHistograms",
        "histogram_edges",
        "population_data",
        "plot_population",
        "FitPanel",
        "FitFigure",
        "fit_data",
        "plot_fit",
        "RobustVsNominal",
        "robust_comparison_data",
        "plot_robust_comparison",
        "Biodynamics",
        "biodynamics_data",
        "plot_biodynamics",
        "ResponseCurve",
        "response_curve_data",
        "response_curve_runs",
        "response_curve_example",
        "plot_response_curve",
    ],
    "html": [
        "table",
        "model_section",
        "parameter_table",
        "modes_table",
        "validation_table",
        "optimisation_section",
        "summary_list",
        "figure_html",
        "iso_section",
        "population_section",
        "robust_section",
        "biodynamics_section",
        "response_curve_section",
        "render",
    ],
    "pipeline": [
        "Analysis",
        "run_validations",
        "analyse",
        "render_figures",
        "write_report",
        "JobResult",
        "write_design",
        "write_population",
        "write_fit",
        "figures",
        "report",
        "demo",
        "demo_lines",
    ],
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
