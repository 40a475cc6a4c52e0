"""Studies: compositions of the floors below (the latched start, the retraction study, Monte
Carlo). No study imports a sibling study; the latched start is the one shared composition."""

from .latched import STARTS, initial_state
from .retraction import STRATEGIES, TOLERANCE, RetractionStudy, retract
from .summary import RetractionStudySummary

__all__ = ["STARTS", "initial_state", "STRATEGIES", "TOLERANCE", "RetractionStudy", "RetractionStudySummary", "retract"]
