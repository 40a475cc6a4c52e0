"""casadock reproduce: the modes section against the paper's printed Table 2."""

import json
import re

import pytest

from casadock.params import presets
from casadock.report import reproduce


@pytest.mark.slow
def test_modes_section_reproduces_table_2_as_printed(tmp_path):
    text = reproduce.modes_section(tmp_path)
    for fig in ("fig8_mode_shapes_l10.png", "fig9_mode_shapes_l5.png", "fig10_mid_probe_l10.png",
                "fig11_mid_probe_l5.png", "fig12_mid_probe_acceleration.png", "modes_frequencies.csv"):
        assert (tmp_path / fig).stat().st_size > 0
        if fig.endswith(".png"):
            assert fig in text  # the report shows every figure
    rows = [ln for ln in text.splitlines() if "paper, with eq. 13" in ln]
    assert len(rows) == 3
    for i, row in enumerate(rows):
        values = [float(v) for v in re.findall(r"\|\s*([0-9.]+)\s*(?=\|)", row)[1:]]
        # The paper's printed equations give its printed table to within half a per cent.
        for v, ref in zip(values, reproduce.PAPER_TABLE2[i], strict=True):
            assert abs(v / ref - 1) < 5e-3, (i, v, ref)


@pytest.mark.slow
def test_retraction_section_writes_its_table_and_figures(tmp_path):
    text = reproduce.retraction_section(tmp_path, links=2, plants=1, intervals=60)
    for name in ("retraction_latched.png", "retraction_mpc.png", "retraction_estimation.png", "retraction_constant.csv",
                 "retraction_optimal.csv", "retraction_summary.json"):
        assert (tmp_path / name).stat().st_size > 0
        if name.endswith(".png"):
            assert name in text  # the report shows every figure
    rows = [ln for ln in text.splitlines() if ln.startswith(("| constant rate", "| optimal", "| receding"))]
    assert len(rows) == 3 and "IPOPT" not in rows[1], rows


@pytest.mark.slow
def test_spatial_section_writes_its_table_scene_and_summaries(tmp_path):
    import json

    text = reproduce.spatial_section(tmp_path, links=2)
    assert (tmp_path / "scene_3d.png").stat().st_size > 0 and "scene_3d.png" in text
    summaries = json.loads((tmp_path / "spatial_docking_summary.json").read_text())
    assert len(summaries) == 1 + len(reproduce.SPATIAL_STARTS)
    rows = [ln for ln in text.splitlines() if ln.startswith(("| the paper's", "| out of", "| nutating"))]
    docking, retraction = rows[:3], rows[3:]
    assert len(rows) == 6 and all("docked" in r for r in docking), rows
    assert "contacts in both" in text  # the planar start: the planar model's contacts
    # the spatial retraction from each docking: the planar start's stays in the plane
    retracted = json.loads((tmp_path / "spatial_retraction_summary.json").read_text())
    assert list(retracted) == list(summaries)
    planar = retracted["the paper's (planar)"]["final_vibration_energy_by_family_J"]
    assert planar["bending_y"] == 0 and planar["torsion"] == 0 and planar["bending_z"] > 0
    assert all(r["final_vibration_energy_by_family_J"]["torsion"] > 0 for n, r in retracted.items() if n != "the paper's (planar)")
    assert "retraction_spatial.png" in text and (tmp_path / "retraction_spatial.png").stat().st_size > 0
    assert len(retraction) == 3


def test_spin_sense_section_docks_both_senses(tmp_path):
    """The second sense is the first one's scenario with omega0 negated, nothing else."""
    from casadock.simulate import SimulationOptions, simulate_docking

    options = SimulationOptions(time_limit=0.3)
    results = {c: simulate_docking(presets.case(c).with_values({"probe.links": 2}), options) for c in presets.CASES}
    text = reproduce.spin_sense_section(tmp_path, results, options)
    table = [ln for ln in text.splitlines() if ln.startswith("| +10 ") or ln.startswith("| -10 ")]
    assert len(table) == 2
    saved = json.loads((tmp_path / "docking_spin_sense.json").read_text())
    assert set(saved) == {"omega0_+10_deg_s", "omega0_-10_deg_s"}
    assert saved["omega0_+10_deg_s"]["long"] == results["long"].summary.to_json()
    opposite = simulate_docking(presets.paper_long().with_values({"probe.links": 2, "debris.angular_velocity_deg_s": -10}),
                                options).summary.to_json()
    assert {k: v for k, v in saved["omega0_-10_deg_s"]["long"].items() if k != "wall_s"} == \
        {k: v for k, v in opposite.items() if k != "wall_s"}
