"""Short texts the figures share about a scenario."""

from __future__ import annotations

from ..params import Scenario


def bending_stiffness(scenario: Scenario) -> str:
    """The probe's EJ for a title: ``EJ = 1900 N m²``, or with a profile the range over its
    stations, ``EJ = 800–3300 N m² (profile)``."""
    profile = scenario.probe.profile
    if profile is None:
        return f"EJ = {scenario.probe.bending_stiffness:g} N m²"
    return f"EJ = {min(profile.bending_stiffness):g}–{max(profile.bending_stiffness):g} N m² (profile)"
