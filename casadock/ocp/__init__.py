"""The retraction OCP: collocation, the objective's terms, the problem and its solver's settings,
the transcription, the IPOPT solve."""

from .collocation import SCHEMES, collocation, output_fractions
from .objective import OBJECTIVE, FinalVibration, JerkEffort, Term, VibrationIntegral
from .settings import HESSIANS, ControlProblem, SolverOptions
from .solve import EVALUATIONS, WARM_START, Solution, optimise, predict, replan

__all__ = ["OBJECTIVE", "FinalVibration", "JerkEffort", "Term", "VibrationIntegral", "SCHEMES", "collocation",
           "output_fractions", "EVALUATIONS", "HESSIANS", "ControlProblem", "SolverOptions", "Solution", "optimise",
           "predict", "replan", "WARM_START"]
