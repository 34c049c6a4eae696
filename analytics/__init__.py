"""Exact analytic solutions on a havmj mechanism.

- ``analytics.hbm``: harmonic-balance steady-state frequency response, transmissibility, relative
  transmissibility and the two areas of the paper's optimisation;
- ``analytics.modes``: natural frequencies and damping ratios from the state-space eigenvalues;
- ``analytics.time_domain``: a ``scipy.integrate.solve_ivp`` reference (the paper's ode45 check).

Frequencies are in Hz at every interface; angular frequencies are internal.
"""

from analytics.hbm import (
    FrequencyResponse,
    Transmissibility,
    area,
    frequency_grid,
    frequency_response,
    relative_transmissibility,
    transmissibility,
)
from analytics.modes import Modes, modes, natural_frequencies

__all__ = [
    "FrequencyResponse",
    "Modes",
    "Transmissibility",
    "area",
    "frequency_grid",
    "frequency_response",
    "modes",
    "natural_frequencies",
    "relative_transmissibility",
    "transmissibility",
]
