"""The command line: JSON contract, outputs, and every error path (one line, exit 2)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from casadock.cli import main

QUICK = ["--links", "2", "--time-limit", "0.02"]


def _error(capsys, argv):
    code = main(argv)
    err = capsys.readouterr().err
    return code, err


@pytest.mark.parametrize(
    "argv, words",
    [
        (["dock", "--set", "tug.mass=-1"], ["tug.mass", "kg", "> 0"]),
        (["dock", "--set", "probe.length=0"], ["probe.length", "m", "> 0"]),
        (["dock", "--links", "0"], ["probe.links", ">= 1"]),
        (["dock", "--set", "nozzle.exit_radius=0.1"], ["nozzle.exit_radius", "nozzle.throat_radius", "m"]),
        (["dock", "--set", "initial.offset=1.3"], ["initial.offset", "outside the nozzle", "m"]),
        (["dock", "--set", "probe.colour=1"], ["probe.colour", "unknown", "length"]),
        (["dock", "--set", "rocket.mass=1"], ["rocket.mass", "unknown", "tug"]),
        (["dock", "--set", "probe.length"], ["section.key=value"]),
        (["dock", "--set", "probe.length=abc"], ["probe.length", "number", "m"]),
        (["dock", "--set", "debris.angular_velocity_deg_s=400"], ["debris.angular_velocity_deg_s", "deg/s", "<= 360"]),
        (["dock", "--scenario", "/nonexistent/file.toml"], ["does not exist"]),
        (["params", "--set", "contact.stiffness=0"], ["contact.stiffness", "N/m", "> 0"]),
        (["dock", "--set", "initial.offset_z=0.5"], ["initial.offset_z", "spatial model only", "--model spatial"]),
        (["retract", "--set", "debris.spin_deg_s=5"], ["debris.spin_deg_s", "spatial model only"]),
        (["modes", "--set", "probe.torsional_stiffness=5"], ["probe.torsional_stiffness", "spatial model only"]),
        (["montecarlo", "--set", "tug.axial_inertia=5"], ["tug.axial_inertia", "spatial model only"]),
        (["dock", "--model", "spatial", "--set", "initial.offset_z=1.0"], ["offset_z", "outside the nozzle"]),
        (["dock", "--model", "spatial", "--set", "probe.damping_ratio=0.01"], ["probe.damping_ratio", "spatial"]),
    ],
)
def test_bad_input_is_one_line_naming_the_parameter(capsys, argv, words):
    code, err = _error(capsys, argv)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for w in words:
        assert w in lines[0], (w, lines[0])


def test_bad_scenario_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[probe\nlength = 5\n")
    code, err = _error(capsys, ["dock", "--scenario", str(bad)])
    assert code == 2 and "not valid TOML" in err and len(err.strip().splitlines()) == 1
    wrong = tmp_path / "wrong.toml"
    wrong.write_text("[probe]\nlength = -5\n")
    code, err = _error(capsys, ["dock", "--scenario", str(wrong)])
    assert code == 2 and "probe.length" in err


def test_argparse_errors_are_one_line_exit_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["dock", "--case", "medium"])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--case" in err[0]


def test_no_traceback_from_a_real_process(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "casadock", "dock", "--set", "debris.mass=0"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert "debris.mass" in proc.stderr


def test_dock_json_is_exactly_one_object(capsys):
    assert main(["dock", *QUICK, "--json"]) == 0
    out = capsys.readouterr().out
    obj = json.loads(out)  # raises if there is anything but one JSON document
    for key in ("docked", "outcome", "t_first_contact_s", "t_dock_s", "peak_tug_angular_acceleration_deg_s2",
                "peak_contact_force_N", "contacts", "momentum_drift_rel", "angular_momentum_drift_rel",
                "energy_drift_rel", "wall_s"):
        assert key in obj
    assert obj["outcome"] == "timeout" and obj["docked"] is False


@pytest.mark.slow
def test_dock_compare_writes_history_and_figure(tmp_path, capsys):
    assert main(["dock", "--compare", *QUICK, "--out", str(tmp_path), "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert set(obj) >= {"long", "short"}
    for case in ("long", "short"):
        header = (tmp_path / f"docking_{case}.csv").read_text().splitlines()[0]
        assert header.startswith("t_s,") and "tug_angular_acceleration_rad_s2" in header
    png = (tmp_path / "fig7_tug_angular_acceleration.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_scenario_file_and_set_apply_in_order(tmp_path, capsys):
    f = tmp_path / "s.toml"
    f.write_text("[probe]\nlength = 8.0\nbending_stiffness = 2500.0\n")
    assert main(["params", "--scenario", str(f), "--set", "probe.length=9", "--json"]) == 0
    rows = {r["name"]: r for r in json.loads(capsys.readouterr().out)["parameters"]}
    assert rows["probe.length"]["value"] == 9.0  # --set wins over the file
    assert rows["probe.bending_stiffness"]["value"] == 2500.0
    assert rows["probe.length"]["unit"] == "m" and rows["probe.length"]["source"]


def test_params_lists_every_parameter_with_unit_and_source(capsys):
    assert main(["params", "--case", "short"]) == 0
    out = capsys.readouterr().out
    for name in ("tug.mass", "tug.probe_offset", "probe.links", "probe.joint_damping", "debris.angular_velocity_deg_s",
                 "nozzle.throat_distance", "contact.tip_radius", "initial.speed"):
        assert name in out
    assert "30680" in out  # the short probe's EJ


def test_regenerate_check_passes_on_the_committed_modules(capsys):
    assert main(["regenerate", "--check", "--links", "2"]) == 0
    assert "up to date" in capsys.readouterr().out


def test_regenerate_rejects_bad_links(capsys):
    assert main(["regenerate", "--links", "0"]) == 2
    assert "--links" in capsys.readouterr().err


def test_dock_spatial_json_has_the_planar_keys_and_the_spatial_ones(capsys):
    assert main(["dock", "--model", "spatial", "--json", "--set", "initial.offset_z=0.3", *QUICK]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert main(["dock", "--json", *QUICK]) == 0
    planar = json.loads(capsys.readouterr().out)
    assert set(planar) < set(obj)
    assert set(obj) - set(planar) == {"model", "peak_tug_roll_acceleration_deg_s2", "peak_root_torsion_N_m"}
    assert obj["model"] == "spatial"


def test_modes_spatial_json_gives_the_torsion_family_beside_the_bending_one(capsys):
    """Bending as the planar model's (a round probe: both planes alike), and torsion: the
    first mode is the two axial inertias on the probe's spring GJ/l to O(iota l / I)."""
    assert main(["modes", "--model", "spatial", "--lengths", "10", "--count", "2", "--json"]) == 0
    spatial = json.loads(capsys.readouterr().out)
    assert main(["modes", "--lengths", "10", "--count", "2", "--json"]) == 0
    planar = json.loads(capsys.readouterr().out)
    (row,), (planar_row,) = spatial["rows"], planar["rows"]
    assert spatial["model"] == "spatial" and row["omega_rad_s"] == planar_row["omega_rad_s"]
    GJ, I_tug, I_debris = 1900 / 1.33, 60.0, 1000.0  # the tube's GJ, the default axial inertias
    assert abs(row["torsion_omega_rad_s"][0] / (GJ / 10 * (1 / I_tug + 1 / I_debris)) ** 0.5 - 1) < 1e-3
    assert main(["modes", "--model", "spatial", "--convention", "paper"]) == 2
