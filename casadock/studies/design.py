"""The design study: a family of probe profiles of one mass and one length, and what each does
to the tug at docking and to the probe's first elastic frequency (docs/design_study.md).

**The family.** Every member is a round tube of one material and one wall thickness t whose
outer diameter D varies along the probe. For a thin wall, I = pi D^3 t / 8 and A = pi D t, so

    EJ = EJ0 (D/D0)^3,   mu = mu0 (D/D0),   i.e. mu = mu0 (EJ/EJ0)^(1/3),

with EJ0, mu0 the uniform probe's (the scenario's ``probe.bending_stiffness`` and
``probe.mass_per_length``, D0 its diameter). A member gives the shape e(s) of EJ along the probe
(s = distance from the tip, e = 1 at the tip); its diameter follows as D = c D0 e^(1/3), where
the one factor c is fixed by the total mass mu0 L (the uniform probe's):

    c = L / int e^(1/3) ds,   mu = c mu0 e^(1/3),   EJ = c^3 EJ0 e,

the integral taken over the profile's stations with mu linear between them, as the profile
interpolates it, so that the member's mass is mu0 L exactly. Members:

* **taper, ratio r**: EJ linear from the tip to the root, root-to-tip ratio r (e = 1 + (r - 1) s/L),
  at :data:`TAPER_PIECES` + 1 equally spaced stations (EJ exactly linear; mu the tube's at the
  stations, linear between them);
* **step at s_k, ratio r**: a telescopic probe of two uniform sections, the tip section for
  s < s_k and the root section, r times as stiff, beyond (a step: two stations at s_k; r < 1
  a root section softer than the tip's);
* **uniform**: r = 1, the scenario's own uniform probe (no profile: its results are today's).

**Per member** (:class:`DesignPoint`): the planar docking (casadock.simulate.simulate_docking,
as ``casadock dock``), the peak bending stress at the root and at every joint of the chain
relative to the uniform probe's section (the same tube: the section modulus W ~ D^2 t ~
EJ^(2/3)), and the first elastic frequency of the continuum with its tip bodies
(casadock.analyse.profile_modes) at the full length L and at L/2: the deployed part nearest
the tip, half-way through a retraction, the stowed part riding with the tug (the frozen
retraction problem, casadock.analyse.modes.frozen_scenario), the debris latched with its centre
``nozzle.throat_distance`` beyond the tip and the tug's ``tug.probe_offset`` behind the root,
as in the docking scenario. With ``retraction`` (``casadock design --retraction``), also the
vibration energy E_vib(T) at the end of the constant-rate retraction from the member's latched
state, L -> L/2 in :data:`RETRACTION_DURATION` (casadock.studies.latched.constant_rate_retraction,
as ``casadock retract --strategy constant``; the profiled retraction chain of
derivation/profiled_retraction.py): the member's own docking to the
docking instant, latched, reeled in with the retraction stage's structural damping.

**The answer** (:func:`best_per_objective`, :func:`pareto_front`): the best member of each
objective (:data:`OBJECTIVES`) and its gain over the uniform member in percent, and the
members no other beats in both the peak bending stress along the probe and the filtered peak
tug angular acceleration of the first contact phase (:data:`FRONT`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model.damping import damping_ratio
from ..model.links import link_properties
from ..parallel import run_points
from ..params import ParameterError, Scenario
from ..params.profile import profile_from_tables

#: the taper's stations: this many equal pieces from the tip to the root
TAPER_PIECES = 10
#: the range of a root-to-tip stiffness ratio [1]
RATIO_RANGE = (0.01, 100.0)

#: (result key, "min" or "max", unit, words) of each objective the study ranks the members by
OBJECTIVES = (
    ("peak_tug_angular_acceleration_deg_s2", "min", "deg/s^2", "peak tug angular acceleration"),
    ("peak_tug_angular_acceleration_filtered_deg_s2", "min", "deg/s^2", "peak tug angular acceleration, filtered"),
    ("peak_first_phase_filtered_deg_s2", "min", "deg/s^2",
     "peak tug angular acceleration, filtered, of the first contact phase"),
    ("peak_root_bending_moment_N_m", "min", "N m", "peak root bending moment"),
    ("peak_root_stress_as_uniform_moment_N_m", "min", "N m", "peak root bending stress (as a moment on the uniform section)"),
    ("peak_stress_as_uniform_moment_N_m", "min", "N m",
     "peak bending stress along the probe (at its joints, as a moment on the uniform section)"),
    ("first_frequency_full_length_Hz", "max", "Hz", "first elastic frequency at the full length"),
    ("first_frequency_half_length_Hz", "max", "Hz", "first elastic frequency at half the length"),
)
#: the two objectives of the Pareto front (both minimised) and of the figure's axes: what the
#: tug's attitude control feels (the first contact phase's filtered peak: the one that converges
#: with the number of links, docs/docking.md), and what sizes the probe's section
FRONT = ("peak_first_phase_filtered_deg_s2", "peak_stress_as_uniform_moment_N_m")

#: the retraction's objective (with ``--retraction``): (key, sense, unit, words) as OBJECTIVES'
RETRACTION_OBJECTIVE = ("constant_rate_final_vibration_energy_J", "min", "J",
                        "vibration energy at the end of the constant-rate retraction, E_vib(T)")
#: the retraction's duration [s] (from L to L/2: casadock retract's default manoeuvre for L = 10 m)
RETRACTION_DURATION = 60.0
#: its output points per control interval (casadock retract's default --samples: the output grid
#: steers CVODES' steps, so the same grid gives retract's figures)
RETRACTION_SAMPLES = 10


def objectives(retraction: bool) -> tuple[tuple[str, str, str, str], ...]:
    """The objectives the study ranks by: :data:`OBJECTIVES`, and E_vib(T) with ``retraction``."""
    return OBJECTIVES + ((RETRACTION_OBJECTIVE,) if retraction else ())


def not_computed(retraction: bool) -> dict[str, str]:
    """What the study leaves out, and why."""
    if retraction:
        return {}
    return {RETRACTION_OBJECTIVE[0]: "not asked for (casadock design --retraction adds the constant-rate "
            "retraction of every member, about a minute each at n = 10)"}


@dataclass(frozen=True)
class Member:
    """One profile of the family: its name, kind ("uniform", "taper", "step"), root-to-tip
    stiffness ratio [1], step station [m from the tip] (None but for a step) and scenario."""

    name: str
    kind: str
    ratio: float
    step_m: float | None
    scenario: Scenario


def _check_ratio(flag: str, r) -> float:
    lo, hi = RATIO_RANGE
    if isinstance(r, bool) or not isinstance(r, (int, float)) or not math.isfinite(r) or not lo <= r <= hi:
        raise ParameterError(f"{flag} = {r!r} is out of range: a root-to-tip stiffness ratio must be >= {lo:g} "
                             f"and <= {hi:g}")
    return float(r)


def _tube_member(base: Scenario, stations: tuple[float, ...], shape: tuple[float, ...]) -> Scenario:
    """``base`` with the profile of EJ shape ``shape`` at ``stations`` (module docstring: the thin
    tube of fixed wall, scaled to the uniform probe's mass)."""
    p = base.probe
    diameter = [e ** (1 / 3) for e in shape]  # D/(c D0)
    integral = sum((stations[k + 1] - stations[k]) * (diameter[k] + diameter[k + 1]) / 2
                   for k in range(len(stations) - 1))  # exact: mu is linear between stations
    c = p.length / integral
    table = {"distance_from_tip": list(stations),
             "bending_stiffness": [c**3 * p.bending_stiffness * e for e in shape],
             "mass_per_length": [c * p.mass_per_length * d for d in diameter]}
    profile = profile_from_tables(table, source="casadock design: a thin tube of fixed wall scaled to the "
                                  f"uniform probe's mass ({p.mass_per_length * p.length:g} kg)")
    return base.with_values({"probe.profile": profile})


def taper(base: Scenario, ratio: float) -> Scenario:
    """``base``'s probe tapered linearly in EJ, ``ratio`` = EJ(root)/EJ(tip), of its mass."""
    L = base.probe.length
    stations = tuple(L * k / TAPER_PIECES for k in range(TAPER_PIECES + 1))
    return _tube_member(base, stations, tuple(1 + (ratio - 1) * s / L for s in stations))


def step(base: Scenario, station: float, ratio: float) -> Scenario:
    """``base``'s probe as two uniform sections, the root one ``ratio`` times as stiff beyond
    ``station`` [m from the tip], of its mass."""
    L = base.probe.length
    return _tube_member(base, (0.0, station, station, L), (1.0, 1.0, ratio, ratio))


def _distinct(flag: str, values) -> None:
    if len(set(values)) != len(values):
        raise ParameterError(f"{flag}: a value appears twice in the list")


def family(base: Scenario, ratios, steps, step_ratios) -> list[Member]:
    """The uniform probe first, then a taper per ratio of ``ratios`` (r = 1 is the uniform
    one), then a step at each station of ``steps`` [m from the tip] with each ratio of
    ``step_ratios``. ParameterError for a ``base`` with a profile, a ratio outside
    :data:`RATIO_RANGE`, a step ratio of 1, a station outside (0, L), or a value given twice."""
    if base.probe.profile is not None:
        raise ParameterError("probe.profile is given: casadock design makes the profiles itself, from the "
                             "uniform probe's length, mass and stiffness; give a scenario without [probe.profile]")
    if damping_ratio(base, "docking") != 0:
        raise ParameterError(f"probe.damping_ratio = {base.probe.damping_ratio:g} is out of range for casadock "
                             "design: must be 0 (the stress along the probe is read from its joints' springs and "
                             "dampers; damp it with probe.joint_damping)")
    L = base.probe.length
    ratios = [_check_ratio("--ratios", r) for r in ratios]
    _distinct("--ratios", ratios)
    step_ratios = [_check_ratio("--step-ratios", r) for r in step_ratios] if steps else []
    if 1.0 in step_ratios:
        raise ParameterError("--step-ratios: a step of ratio 1 is the uniform probe; give ratios != 1 "
                             f"(>= {RATIO_RANGE[0]:g} and <= {RATIO_RANGE[1]:g})")
    _distinct("--step-ratios", step_ratios)
    for s in steps:
        if isinstance(s, bool) or not isinstance(s, (int, float)) or not math.isfinite(s) or not 0 < s < L:
            raise ParameterError(f"--steps = {s!r} m is out of range: a step's distance from the tip must be "
                                 f"> 0 m and < probe.length = {L:g} m")
    _distinct("--steps", steps)
    members = [Member("uniform", "uniform", 1.0, None, base)]
    members += [Member(f"taper_r{r:g}", "taper", r, None, taper(base, r)) for r in ratios if r != 1]
    members += [Member(f"step_s{s:g}m_r{r:g}", "step", r, float(s), step(base, float(s), r))
                for r in step_ratios for s in steps]
    return members


def total_mass(scenario: Scenario) -> float:
    """The probe's mass [kg]: mu L, or the profile's int mu ds over [0, L] (exact, mu linear)."""
    p = scenario.probe
    if p.profile is None:
        return p.mass_per_length * p.length
    return sum((s1 - s0) * (v0 + v1) / 2 for s0, s1, v0, v1 in p.profile.pieces("mass_per_length", 0.0, p.length))


def _stiffness_at(scenario: Scenario, s: float) -> float:
    """EJ [N m^2] at ``s`` [m from the tip]; at a step, the softer (thinner) side's."""
    p = scenario.probe
    if p.profile is None:
        return p.bending_stiffness
    return min(p.profile.at("bending_stiffness", s, side) for side in ("tip", "root"))


def root_section_modulus_ratio(scenario: Scenario, reference_stiffness: float) -> float:
    """W/W0 [1]: the section modulus at the probe's root over the uniform probe's, for the thin
    tube of fixed wall (W = I/(D/2) ~ D^2 t, D ~ EJ^(1/3)): (EJ_root/EJ0)^(2/3)."""
    return (_stiffness_at(scenario, scenario.probe.length) / reference_stiffness) ** (2 / 3)


def joint_moments(result) -> np.ndarray:
    """(N, n) [N m]: the bending moment of each joint j (0 the root, between the tug and link 1)
    over the docking, from the chain's springs and dampers (casadock.model.links, D/h each):
    M_j = k_j (phi_j - phi_(j-1)) + d_j (phi_j' - phi_(j-1)'), phi_0 = theta_tug (the angles are
    absolute). The structural damping's share is not in it (design refuses a damping ratio)."""
    sc = result.scenario
    n, nq = sc.probe.links, len(result.coordinates)
    idx = [result.coordinates.index(name) for name in ["theta_tug"] + [f"phi_{k}" for k in range(1, n + 1)]]
    angles, rates = result.x[:, idx], result.x[:, [nq + i for i in idx]]
    links = link_properties(sc, sc.probe.length, n)
    damper = sc.probe.joint_damping / links.length
    return links.joint_stiffness * np.diff(angles, axis=1) + damper * np.diff(rates, axis=1)


def peak_stress_along(result, reference_stiffness: float) -> tuple[float, float]:
    """The largest bending stress at the chain's joints over the docking, as the moment that
    would stress the uniform probe's section (EJ0 = ``reference_stiffness``) as much,
    max |M_j| (EJ0/EJ(s_j))^(2/3) [N m] (at a step, the thinner side), and the joint's distance
    from the tip s_j = L - j h [m]."""
    sc = result.scenario
    L, n = sc.probe.length, sc.probe.links
    stations = L - L / n * np.arange(n)
    modulus = np.array([(_stiffness_at(sc, s) / reference_stiffness) ** (2 / 3) for s in stations])
    stress = np.abs(joint_moments(result)).max(axis=0) / modulus
    j = int(np.argmax(stress))
    return float(stress[j]), float(stations[j])


@dataclass(frozen=True)
class DesignPoint:
    """One member's figures: its planar docking's summary (``casadock dock --json``'s, under
    ``docking``), its objectives (:data:`OBJECTIVES`) and its mass. The root's peak bending
    stress sigma = M/W is given as the moment that would stress the uniform probe's root section
    (of EJ0 = ``reference_stiffness`` [N m^2]) as much: M W0/W [N m]."""

    options: object  # casadock.simulate.SimulationOptions
    reference_stiffness: float
    retraction: bool = False  # also E_vib(T) of the constant-rate retraction (module docstring)

    def __call__(self, scenario: Scenario) -> dict:
        from ..analyse.modes import frozen_scenario
        from ..analyse.profile_modes import natural_frequencies
        from ..simulate import simulate_docking

        result = simulate_docking(scenario, self.options)
        summary = result.summary.to_json()
        stress, where = peak_stress_along(result, self.reference_stiffness)
        L = scenario.probe.length
        full, half = (float(natural_frequencies(frozen_scenario(scenario, length), length, 1)[0]) / (2 * math.pi)
                      for length in (L, L / 2))
        modulus = root_section_modulus_ratio(scenario, self.reference_stiffness)
        moment = summary["peak_root_bending_moment_N_m"]
        out = {}
        if self.retraction and summary["docked"]:
            out = _retraction(scenario)
        return out | {"total_mass_kg": total_mass(scenario), "docked": summary["docked"],
                "peak_tug_angular_acceleration_deg_s2": summary["peak_tug_angular_acceleration_deg_s2"],
                "peak_tug_angular_acceleration_filtered_deg_s2": summary["peak_tug_angular_acceleration_filtered_deg_s2"],
                "peak_first_phase_filtered_deg_s2": summary["peak_first_phase_filtered_deg_s2"],
                "peak_root_bending_moment_N_m": moment, "root_section_modulus_ratio": modulus,
                "peak_root_stress_as_uniform_moment_N_m": moment / modulus,
                "peak_stress_as_uniform_moment_N_m": stress, "peak_stress_from_tip_m": where,
                "first_frequency_full_length_Hz": full, "first_frequency_half_length_Hz": half,
                "docking": summary}


def _retraction(scenario: Scenario) -> dict:
    """E_vib(T) [J] of the constant-rate retraction L -> L/2 from the latched state, its energy
    balance's error [J] and the peak mid-probe acceleration [m/s^2] (module docstring)."""
    from ..drive import Manoeuvre, check_manoeuvre
    from ..ocp import ControlProblem, output_fractions
    from .latched import constant_rate_retraction

    L = scenario.probe.length
    manoeuvre = Manoeuvre(L, L / 2, RETRACTION_DURATION)
    check_manoeuvre(scenario, manoeuvre)
    problem = ControlProblem()  # casadock retract's output grid: its samples and collocation points
    *_, run = constant_rate_retraction(scenario, manoeuvre, fractions=output_fractions(
        problem.degree, problem.scheme, RETRACTION_SAMPLES))
    s = run.summary
    return {RETRACTION_OBJECTIVE[0]: s.final_vibration_energy_J,
            "constant_rate_peak_mid_acceleration_m_s2": s.peak_mid_acceleration_m_s2,
            "constant_rate_energy_balance_error_J": s.energy_balance_error_J}


def run_design(members: list[Member], options, workers: int = 1, backend: str = "local",
               scheduler: str | None = None, progress=None, retraction: bool = False) -> list[dict]:
    """:class:`DesignPoint` of every member on the executor (casadock.parallel.run_points: the
    members' order whatever the workers; a member that fails numerically has ``failure``)."""
    uniform = next(m for m in members if m.kind == "uniform").scenario
    return run_points(DesignPoint(options, uniform.probe.bending_stiffness, retraction), [m.scenario for m in members],
                      workers, backend, scheduler, progress)


def _ranked(results: list[dict]) -> list[int]:
    """The indices of the members that docked and did not fail: the ones the answer ranks."""
    return [i for i, r in enumerate(results) if "failure" not in r and r["docked"]]


def pareto_front(results: list[dict]) -> list[int]:
    """The indices of the ranked members that no other ranked member beats in both objectives
    of :data:`FRONT` (lower or equal in both, lower in one), in order of the first objective."""
    a, b = FRONT
    ranked = _ranked(results)
    front = [i for i in ranked
             if not any(results[j][a] <= results[i][a] and results[j][b] <= results[i][b]
                        and (results[j][a] < results[i][a] or results[j][b] < results[i][b]) for j in ranked)]
    return sorted(front, key=lambda i: (results[i][a], i))


def best_per_objective(members: list[Member], results: list[dict]) -> list[dict]:
    """For each objective: the best ranked member (the first of a tie), its value, the uniform
    member's, and the gain over it in percent (positive: better; (u - b)/u for a figure
    minimised, (b - u)/u maximised)."""
    ranked = _ranked(results)
    uniform = next(i for i, m in enumerate(members) if m.kind == "uniform")
    out = []
    retraction = any(RETRACTION_OBJECTIVE[0] in results[i] for i in ranked)
    for key, sense, unit, words in objectives(retraction):
        if not ranked:
            break
        pick = min if sense == "min" else max
        best = pick(ranked, key=lambda i: (results[i][key], i) if sense == "min" else (results[i][key], -i))
        row = {"objective": key, "sense": sense, "unit": unit, "words": words, "best": members[best].name,
               "value": results[best][key], "uniform": None, "gain_over_uniform_percent": None}
        if uniform in ranked:
            u, b = results[uniform][key], results[best][key]
            row["uniform"] = u
            row["gain_over_uniform_percent"] = 100 * ((u - b) if sense == "min" else (b - u)) / u
        out.append(row)
    return out


def better(gain: float) -> str:
    """A gain over the uniform probe [%] in words: "12.3 % better" or "4.5 % worse"."""
    return f"{gain:.1f} % better" if gain >= 0 else f"{-gain:.1f} % worse"
