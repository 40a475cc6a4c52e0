"""The paper's two probes (Section 4.1); each call returns a fresh, validated scenario."""

from __future__ import annotations

from dataclasses import replace

from .scenario import Scenario, validate

CASES = ("long", "short")


def paper_long() -> Scenario:
    """Long flexible probe: l = 10 m, EJ = 1900 N m^2 (the default of every parameter)."""
    return validate(Scenario())


def paper_short() -> Scenario:
    """Short stiff probe: l = 5 m, EJ = 30680 N m^2."""
    return Scenario().with_values({"probe.length": 5.0, "probe.bending_stiffness": 30680.0})


def case(name: str) -> Scenario:
    if name == "long":
        return paper_long()
    if name == "short":
        return paper_short()
    raise ValueError(f"case must be one of {', '.join(CASES)}, not {name!r}")


def paper_case(scenario: Scenario) -> str | None:
    """The case whose preset ``scenario`` is, at any number of links (a numerical choice, not
    the paper's); None for any other scenario: only the paper's scenarios are compared with
    the paper's figures."""
    for name in CASES:
        preset = case(name)
        if scenario == replace(preset, probe=replace(preset.probe, links=scenario.probe.links)):
            return name
    return None


def probe_name(scenario: Scenario) -> str:
    """What the command line calls a run in JSON keys and file names: the paper's probe it has
    ("long", "short": its length, EJ and mass per length), else its length and EJ,
    ``l7m_EJ5000``; a probe with a profile, ``l10m_profile`` (its stations are in the provenance)."""
    p = scenario.probe
    if p.profile is not None:
        return f"l{p.length:g}m_profile"
    for name in CASES:
        q = case(name).probe
        if (p.length, p.bending_stiffness, p.mass_per_length) == (q.length, q.bending_stiffness, q.mass_per_length):
            return name
    return f"l{p.length:g}m_EJ{p.bending_stiffness:g}"


def probe_label(scenario: Scenario) -> str:
    """:func:`probe_name` in words: "long probe", or "probe l = 7 m, EJ = 5000 N m^2"."""
    name = probe_name(scenario)
    if name in CASES:
        return f"{name} probe"
    if scenario.probe.profile is not None:
        return f"probe l = {scenario.probe.length:g} m with a profile"
    return f"probe l = {scenario.probe.length:g} m, EJ = {scenario.probe.bending_stiffness:g} N m^2"
