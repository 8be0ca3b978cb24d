"""Evaluation of a simulated gait against experimental reference curves.

Gait cycles from heel strikes (`heel_strikes`), time normalisation (`normalise_cycles`),
variables in the reference convention (`extract_variables`), Pearson r and RMSE/SD
(`pearson_r`, `rmse_sd`), the whole score (`evaluate`) and the ExpTrack objective term
(`exptrack_cost`). Configured by `EvaluationConfig`, the scenario's ``evaluation:`` section.
"""

from gaitopt.evaluation.config import LEGS, EvaluationConfig
from gaitopt.evaluation.cycles import cycle_average, heel_strikes, normalise_cycles
from gaitopt.evaluation.metrics import (
    mean_available,
    peak_normalise,
    pearson_r,
    rmse_sd,
)
from gaitopt.evaluation.scoring import (
    EmgResult,
    Evaluation,
    VariableResult,
    evaluate,
    exptrack_cost,
    references,
)
from gaitopt.evaluation.variables import (
    CATEGORIES,
    EMG_ENVELOPES,
    EMG_ONOFF,
    MUSCLES,
    UNITS,
    VARIABLES,
    extract_variables,
    muscle_activations,
)

__all__ = [
    "CATEGORIES",
    "EMG_ENVELOPES",
    "EMG_ONOFF",
    "LEGS",
    "MUSCLES",
    "UNITS",
    "VARIABLES",
    "EmgResult",
    "Evaluation",
    "EvaluationConfig",
    "VariableResult",
    "cycle_average",
    "evaluate",
    "exptrack_cost",
    "extract_variables",
    "heel_strikes",
    "mean_available",
    "muscle_activations",
    "normalise_cycles",
    "peak_normalise",
    "pearson_r",
    "references",
    "rmse_sd",
]
