"""The model floor, the only code that touches generated/: the chain model (docking and
retraction configurations), the driven retraction model, the boundary problem's functions,
the linearised chain and its modes, the latch, the nozzle's wall, and the compiled-code cache."""

from .cache import cache_dir
from .chain import PlanarModel, chain_model
from .driven import RETRACTION_CONFIGURATIONS, RetractionModel, retraction_model, scenario_retraction_model
from .latch import latched_state
from .linear import chain_modes, linearised, mode_state, retraction_parameters, slow_part, straight_state
from .nozzle import check_start, max_offset, nozzle_wall, wall_radius

__all__ = ["cache_dir", "PlanarModel", "chain_model", "RETRACTION_CONFIGURATIONS", "RetractionModel",
           "retraction_model", "scenario_retraction_model", "latched_state", "chain_modes", "linearised", "mode_state", "retraction_parameters", "slow_part",
           "straight_state", "check_start", "max_offset", "nozzle_wall", "wall_radius"]
