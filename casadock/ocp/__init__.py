"""The retraction OCP: collocation, the objective's terms, the transcription, the IPOPT solve."""

from .collocation import SCHEMES, collocation, output_fractions
from .objective import OBJECTIVE, FinalVibration, JerkEffort, Term, VibrationIntegral
from .solve import EVALUATIONS, HESSIANS, WARM_START, ControlOptions, Solution, optimise, replan

__all__ = ["OBJECTIVE", "FinalVibration", "JerkEffort", "Term", "VibrationIntegral", "SCHEMES", "collocation", "output_fractions", "EVALUATIONS", "HESSIANS", "ControlOptions", "Solution",
           "optimise", "replan", "WARM_START"]
