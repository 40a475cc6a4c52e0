"""``casadock design``: a family of one mass and one length (the thin tube's relation at every
station), its uniform member the uniform probe's docking, the same rows on one worker and on
two, the answer (the Pareto front and the best of each objective) on figures made by hand,
bad input, and the files of --out."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from casadock.analyse.modes import frequencies_along
from casadock.cli import main
from casadock.params import ParameterError, presets
from casadock.studies.design import best_per_objective, family, pareto_front, root_section_modulus_ratio

#: cheap dockings: 3 links (the profiled chain's committed module), up to just past first contact
CHEAP = ["--links", "3", "--time-limit", "0.14"]
TIMINGS = ("wall_s",)


def _mass(profile) -> float:
    """int mu ds of the stations' values, mu linear between them (the trapezoid, exact)."""
    s, mu = profile.distance_from_tip, profile.mass_per_length
    return sum((s[k + 1] - s[k]) * (mu[k] + mu[k + 1]) / 2 for k in range(len(s) - 1))


@pytest.mark.parametrize("values", [{}, {"probe.length": 8.0, "probe.mass_per_length": 2.5,
                                          "probe.bending_stiffness": 5000.0}])
def test_every_member_has_the_probes_mass_and_length_and_is_a_tube_of_one_wall(values):
    base = presets.paper_long().with_values(values) if values else presets.paper_long()
    L, mu0, EJ0 = base.probe.length, base.probe.mass_per_length, base.probe.bending_stiffness
    members = family(base, [0.25, 1, 2, 8], [L / 4, L / 2], [4.0])
    assert [m.name for m in members][:4] == ["uniform", "taper_r0.25", "taper_r2", "taper_r8"]
    assert members[0].scenario is base and members[0].scenario.probe.profile is None
    for m in members[1:]:
        p = m.scenario.probe.profile
        assert m.scenario.probe.length == L and p.distance_from_tip[0] == 0 and p.reach == L
        assert _mass(p) == pytest.approx(mu0 * L, rel=0, abs=1e-12)
        EJ, mu = p.bending_stiffness, p.mass_per_length
        assert EJ[-1] / EJ[0] == pytest.approx(m.ratio, rel=1e-12)
        # thin tube of a fixed wall: EJ ~ D^3, mu ~ D, the uniform probe's (EJ0, mu0) on the same curve
        for e, w in zip(EJ, mu):
            assert w / mu0 == pytest.approx((e / EJ0) ** (1 / 3), rel=1e-12)
    taper = members[2].scenario.probe.profile  # r = 2: EJ linear along the probe
    slopes = [(taper.bending_stiffness[k + 1] - taper.bending_stiffness[k]) for k in range(10)]
    assert max(slopes) == pytest.approx(min(slopes), rel=1e-9)
    step = members[4].scenario.probe.profile
    assert step.distance_from_tip == (0.0, L / 4, L / 4, L)
    assert step.bending_stiffness[2] / step.bending_stiffness[1] == pytest.approx(4.0, rel=1e-12)
    # the root's section modulus W ~ D^2 (fixed wall), D ~ mu: (mu_root/mu0)^2
    for m in members:
        mu_root = m.scenario.probe.profile.mass_per_length[-1] if m.scenario.probe.profile else mu0
        assert root_section_modulus_ratio(m.scenario, EJ0) == pytest.approx((mu_root / mu0) ** 2, rel=1e-12)


def _json(capsys, argv) -> dict:
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def _timeless(obj: dict) -> dict:
    return {k: v for k, v in obj.items() if k not in TIMINGS and k != "provenance"}


def _rows(obj: dict) -> list[dict]:
    return [{**r, "results": {**r["results"], "docking": _timeless(r["results"]["docking"])}} for r in obj["rows"]]


@pytest.mark.slow  # 2 s under load: two designs of two members, one docking
def test_uniform_member_is_the_uniform_docking_and_rows_are_the_same_on_two_workers(capsys, tmp_path):
    argv = ["design", *CHEAP, "--ratios", "1", "--steps", "5", "--step-ratios", "4", "--json"]
    one = _json(capsys, argv)
    two = _json(capsys, [*argv, "--workers", "2", "--out", str(tmp_path)])
    assert [r["name"] for r in one["rows"]] == ["uniform", "step_s5m_r4"]
    assert _rows(one) == _rows(two)
    dock = _json(capsys, ["dock", *CHEAP, "--json"])
    uniform = one["rows"][0]["results"]
    assert _timeless(uniform["docking"]) == _timeless(dock)
    for key in ("peak_tug_angular_acceleration_deg_s2", "peak_tug_angular_acceleration_filtered_deg_s2",
                "peak_first_phase_filtered_deg_s2", "peak_root_bending_moment_N_m"):
        assert uniform[key] == dock[key]
    assert all(r["results"]["total_mass_kg"] == pytest.approx(10.0, abs=1e-12) for r in one["rows"])
    # its frequencies: the uniform determinant's (casadock.analyse.modes) of the frozen problem at L/2 and L
    _, omega = frequencies_along(presets.paper_long(), 5.0, 10.0, count=1, samples=2)
    assert uniform["first_frequency_half_length_Hz"] == pytest.approx(omega[0, 0] / (2 * math.pi), rel=1e-9)
    assert uniform["first_frequency_full_length_Hz"] == pytest.approx(omega[1, 0] / (2 * math.pi), rel=1e-9)
    assert "constant_rate_final_vibration_energy_J" in one["not_computed"]
    # the files: CSV with units, a line per member; the JSON as printed; the figure; the provenance
    with open(tmp_path / "design.csv") as fh:
        table = list(csv.reader(fh))
    header, body = table[0], table[1:]
    assert len(body) == 2 and all(len(r) == len(header) for r in body)
    assert all(h.endswith("]") and " [" in h for h in header), header
    assert "peak_root_bending_moment_N_m [N m]" in header and "total_mass_kg [kg]" in header
    col = header.index("peak_root_bending_moment_N_m [N m]")
    assert [float(r[col]) for r in body] == [r["results"]["peak_root_bending_moment_N_m"] for r in two["rows"]]
    saved = json.loads((tmp_path / "design.json").read_text())
    assert saved["rows"] == two["rows"]
    assert (tmp_path / "design.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    meta = json.loads((tmp_path / "metadata.json").read_text())
    assert meta["command"] == "design" and meta["files"] == ["design.csv", "design.json", "design.png"]
    assert set(meta["generated_models"]) == {"docking_n3", "docking_profiled_n3", "profile"}


def _result(accel, stress, f_full, f_half, docked=True):
    return {"docked": docked, "peak_tug_angular_acceleration_deg_s2": accel + 1,
            "peak_tug_angular_acceleration_filtered_deg_s2": accel + 0.5, "peak_first_phase_filtered_deg_s2": accel,
            "peak_root_bending_moment_N_m": 200 - stress,
            "peak_root_stress_as_uniform_moment_N_m": stress + 1, "peak_stress_as_uniform_moment_N_m": stress,
            "first_frequency_full_length_Hz": f_full, "first_frequency_half_length_Hz": f_half}


def test_the_front_and_the_best_of_each_objective_on_figures_made_by_hand():
    members = family(presets.paper_long(), [2, 4], [5.0], [4.0])  # uniform, taper_r2, taper_r4, step_s5m_r4
    results = [_result(10, 100, 0.10, 0.20),   # uniform
               _result(8, 120, 0.12, 0.18),    # lower acceleration, higher moment: on the front
               _result(9, 130, 0.09, 0.25),    # beaten by taper_r2 in both: off the front
               _result(5, 50, 0.30, 0.40, docked=False)]  # best everywhere, but did not dock: not ranked
    assert pareto_front(results) == [1, 0]
    best = {b["objective"]: b for b in best_per_objective(members, results)}
    filtered = best["peak_first_phase_filtered_deg_s2"]
    assert filtered["best"] == "taper_r2" and filtered["gain_over_uniform_percent"] == pytest.approx(20.0)
    whole = best["peak_tug_angular_acceleration_filtered_deg_s2"]  # 8.5 against 10.5
    assert whole["best"] == "taper_r2" and whole["gain_over_uniform_percent"] == pytest.approx(100 * 2 / 10.5)
    stress = best["peak_stress_as_uniform_moment_N_m"]
    assert stress["best"] == "uniform" and stress["gain_over_uniform_percent"] == 0
    moment = best["peak_root_bending_moment_N_m"]  # 200 - stress: 70 against the uniform's 100
    assert moment["best"] == "taper_r4" and moment["gain_over_uniform_percent"] == pytest.approx(30.0)
    assert best["first_frequency_full_length_Hz"]["best"] == "taper_r2"
    assert best["first_frequency_full_length_Hz"]["gain_over_uniform_percent"] == pytest.approx(20.0)
    half = best["first_frequency_half_length_Hz"]
    assert half["best"] == "taper_r4" and half["gain_over_uniform_percent"] == pytest.approx(25.0)
    failed = [results[0], {"failure": "the integrator failed"}, results[2], results[3]]
    assert pareto_front(failed) == [2, 0]  # without taper_r2, taper_r4 is beaten by no one


@pytest.mark.parametrize("argv, words", [
    (["--ratios", "0"], ["--ratios", ">= 0.01", "<= 100"]),
    (["--ratios", "2,x"], ["--ratios", "'x'", "not a finite number"]),
    (["--ratios", ","], ["--ratios", "empty"]),
    (["--ratios", "2,2"], ["--ratios", "twice"]),
    (["--steps", "10"], ["--steps", "> 0 m", "< probe.length = 10 m"]),
    (["--steps", "0"], ["--steps", "> 0 m"]),
    (["--steps", "5,5"], ["--steps", "twice"]),
    (["--step-ratios", "1"], ["--step-ratios", "!= 1"]),
    (["--step-ratios", "1000"], ["--step-ratios", "<= 100"]),
    (["--step-ratios", "4,4"], ["--step-ratios", "twice"]),
    (["--workers", "0"], ["--workers", ">= 1"]),
    (["--time-limit", "-1"], ["--time-limit", "> 0"]),
    (["--set", "probe.torsional_stiffness=5"], ["spatial model only"]),
    (["--set", "probe.damping_ratio=0.01"], ["probe.damping_ratio", "must be 0", "probe.joint_damping"]),
])
def test_bad_input_is_one_line_and_status_2(capsys, argv, words):
    code = main(["design", *CHEAP, *argv])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    assert all(w in err for w in words), err


def test_a_scenario_with_a_profile_is_refused(capsys, tmp_path):
    path = tmp_path / "tapered.toml"
    path.write_text("[probe.profile]\ndistance_from_tip = [0.0, 10.0]\nbending_stiffness = [950.0, 2850.0]\n"
                    "mass_per_length = [0.7, 1.3]\n")
    code = main(["design", *CHEAP, "--scenario", str(path)])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and "probe.profile" in err and "without" in err, err
    with pytest.raises(ParameterError, match="--ratios"):
        family(presets.paper_long(), [0.001], [], [4.0])


def test_the_printed_answer_names_the_best_the_gain_and_what_is_not_computed(capsys, monkeypatch):
    from casadock.cli import design

    made = [_result(10, 100, 0.10, 0.20), _result(8, 120, 0.12, 0.18), _result(9, 130, 0.09, 0.25),
            {"failure": "the integrator failed at t = 0.1 s"}]
    monkeypatch.setattr(design, "run_design", lambda members, *a, **k: [dict(r) for r in made])
    code = main(["design", *CHEAP, "--ratios", "2,4", "--steps", "5", "--step-ratios", "4"])
    out, err = capsys.readouterr()
    assert code == 3
    assert err.strip().splitlines()[-1] == ("casadock design: numerical failure: 1 of 4 members failed (first, "
                                            "step_s5m_r4: the integrator failed at t = 0.1 s)")
    lines = out.splitlines()
    assert ("best peak tug angular acceleration, filtered, of the first contact phase: taper_r2, 8 deg/s^2 "
            "against the uniform probe's 10: 20.0 % better") in lines
    assert ("best peak root bending moment: taper_r4, 70 N m against the uniform probe's 100: 30.0 % better") in lines
    assert any(ln.startswith("not computed: constant_rate_final_vibration_energy_J: not asked for "
                             "(casadock design --retraction") for ln in lines)
    assert [ln.split()[0] for ln in lines[1:5]] == ["uniform", "taper_r2", "taper_r4", "step_s5m_r4"]
    assert lines[4].split()[1] == "failed"


@pytest.mark.parametrize("damping", [0.0, 1.9])
def test_the_joint_moments_root_is_the_generated_root_moment(damping):
    from casadock.simulate import SimulationOptions, simulate_docking
    from casadock.studies.design import joint_moments, peak_stress_along

    (member,) = [m for m in family(presets.paper_long().with_values({"probe.links": 3, "probe.joint_damping": damping}),
                                   [], [5.0], [4.0]) if m.kind == "step"]
    result = simulate_docking(member.scenario, SimulationOptions(time_limit=0.14))
    moments = joint_moments(result)
    root = np.abs(result.root_bending_moment)
    assert root.max() > 0.1  # past the first contact
    assert np.abs(np.abs(moments[:, 0]) - root).max() <= 1e-9 * root.max()
    # the stress at each joint: its moment over the tube's section there (joints at 10, 6.67 and 3.33 m
    # from the tip: the root section at the first two, the tip section, beyond the step at 5 m, at the third)
    stress, where = peak_stress_along(result, 1900.0)
    EJ = member.scenario.probe.profile.bending_stiffness
    expected = max(np.abs(moments[:, 0]).max() / (EJ[-1] / 1900) ** (2 / 3),
                   np.abs(moments[:, 1]).max() / (EJ[-1] / 1900) ** (2 / 3),
                   np.abs(moments[:, 2]).max() / (EJ[0] / 1900) ** (2 / 3))
    assert stress == pytest.approx(expected, rel=1e-12) and where in (10.0, 10.0 - 10 / 3, 10.0 - 20 / 3)


@pytest.mark.slow  # two dockings and two 60 s retractions at n = 3
def test_the_retraction_option_adds_each_members_constant_rate_retraction(capsys):
    """``--retraction``: every member's E_vib(T) of the constant-rate retraction from its latched
    state; the uniform member's is ``casadock retract --strategy constant``'s, and the taper's
    (the profiled retraction chain) another; the answer ranks it."""
    one = _json(capsys, ["design", "--links", "3", "--ratios", "1,4", "--steps", "none", "--retraction", "--json"])
    key = "constant_rate_final_vibration_energy_J"
    assert key not in one["not_computed"] and key in [o["key"] for o in one["objectives"]]
    uniform, tapered = (r["results"] for r in one["rows"])
    retract = _json(capsys, ["retract", "--links", "3", "--strategy", "constant", "--json"])
    assert uniform[key] == retract[key]
    assert tapered[key] > 0 and tapered[key] != uniform[key]
    assert tapered["constant_rate_energy_balance_error_J"] < 1e-3 * tapered[key]
    assert [b for b in one["best"] if b["objective"] == key][0]["uniform"] == uniform[key]
