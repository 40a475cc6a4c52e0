"""The ground floor: the scenario's vocabulary (frozen dataclasses with units and ranges), its
validation, TOML scenario files, and the paper's presets."""

from . import presets
from .scenario import (SECTIONS, Contact, Debris, Initial, Nozzle, ParameterError, Probe, Scenario, Tug,
                       iter_parameters, load_scenario, parse_assignment, range_text, read_scenario_file, spec,
                       validate)

__all__ = ["presets", "SECTIONS", "Contact", "Debris", "Initial", "Nozzle", "ParameterError", "Probe", "Scenario",
           "Tug", "iter_parameters", "load_scenario", "parse_assignment", "range_text",
           "read_scenario_file", "spec", "validate"]
