"""Every output traceable to its inputs: the provenance of --json and --out (the scenario with
units and sources, the options, the version, the generated models' hashes, read here from the
generated files' own headers), the names of runs that are not the paper's, and history files
a tool can read (units in every column name, CSV and .npz alike)."""

from __future__ import annotations

import importlib
import importlib.util
import json
import re
from pathlib import Path

import numpy as np
import pytest

import casadock
from casadock.cli import main
from casadock.params import iter_parameters, presets
from casadock.simulate import SimulationOptions, simulate_docking

QUICK = ["--links", "2", "--time-limit", "0.02"]
ROOT = Path(__file__).resolve().parent.parent
RETRACT = ["--strategy", "constant", "--start", "mode", "--links", "2", "--intervals", "20"]


def _header_hash(module: str) -> str:
    """The derivation-input hash the generated module's header line states."""
    text = Path(importlib.import_module(f"casadock.generated.{module}").__file__).read_text()
    return re.search(r"^# Derivation inputs sha256: ([0-9a-f]{64})$", text, re.M).group(1)


def _json(capsys, argv) -> dict:
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_dock_json_carries_the_scenario_options_version_and_model_hash(capsys):
    obj = _json(capsys, ["dock", *QUICK, "--set", "contact.damping=100", "--json"])
    prov = obj["provenance"]
    assert prov["casadock_version"] == casadock.__version__ and prov["command"] == "dock"
    assert prov["options"]["time_limit"] == 0.02 and prov["options"]["set"] == ["contact.damping=100"]
    rows = {r["name"]: r for r in prov["scenario"]}
    assert list(rows) == [name for name, _, _ in iter_parameters(presets.paper_long())]
    assert rows["contact.damping"] == {"name": "contact.damping", "value": 100.0, "unit": "N s/m", "source": "--set"}
    assert rows["probe.links"]["source"] == "--links" and rows["probe.links"]["value"] == 2
    assert rows["tug.mass"] == {"name": "tug.mass", "value": 150.0, "unit": "kg", "source": "Table 1"}
    assert prov["generated_models"] == {"docking_n2": _header_hash("docking_n2")}


def test_a_profiled_docking_names_the_profiled_chains_model(capsys):
    obj = _json(capsys, ["dock", "--links", "3", "--time-limit", "0.02", "--json",
                         "--scenario", str(ROOT / "examples" / "tapered.toml")])
    assert obj["provenance"]["generated_models"] == {"docking_profiled_n3": _header_hash("docking_profiled_n3")}


def test_modes_and_retract_json_name_the_models_they_ran(capsys):
    prov = _json(capsys, ["modes", "--lengths", "5", "--count", "1", "--json"])["provenance"]
    assert prov["generated_models"] == {"boundary": _header_hash("boundary")}
    sources = {r["name"]: r["source"] for r in prov["scenario"]}
    assert "tip bodies' centres at the probe's ends" in sources["nozzle.throat_distance"]
    prov = _json(capsys, ["retract", *RETRACT, "--json"])["provenance"]
    assert prov["generated_models"] == {"retraction_n2": _header_hash("retraction_n2")}  # no docking: mode start


def test_the_scenario_file_is_the_source_of_the_values_it_sets(capsys):
    path = str(ROOT / "examples" / "zenit2_stage2.toml")
    rows = {r["name"]: r for r in _json(capsys, ["params", "--scenario", path, "--json"])["parameters"]}
    assert rows["debris.mass"]["value"] == 9000.0 and rows["debris.mass"]["source"] == path
    assert rows["tug.mass"]["source"] == path  # the file sets it, to the paper's value
    assert rows["tug.axial_inertia"]["source"].startswith("chosen")  # the file leaves it
    assert main(["params", "--scenario", path]) == 0
    line = next(ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("debris.mass "))
    assert line.endswith(path) and "Table 1" not in line


def test_out_folder_has_metadata_beside_histories_with_units(tmp_path, capsys):
    assert main(["retract", *RETRACT, "--out", str(tmp_path), "--format", "npz"]) == 0
    capsys.readouterr()
    meta = json.loads((tmp_path / "metadata.json").read_text())
    assert meta["casadock_version"] == casadock.__version__ and meta["command"] == "retract"
    assert meta["files"] == ["retraction.png", "retraction_constant.npz"]
    assert all((tmp_path / f).exists() for f in meta["files"])
    assert meta["summary"]["strategy"] == "constant" and meta["generated_models"]
    with np.load(tmp_path / "retraction_constant.npz") as data:
        assert "t_s" in data.files and "vibration_energy_J" in data.files


def test_a_probe_other_than_the_papers_is_not_called_the_long_probe(capsys):
    custom = ["--set", "probe.length=7", "--set", "probe.bending_stiffness=5000"]
    assert main(["dock", *QUICK, *custom]) == 0
    out = capsys.readouterr().out
    assert "probe l = 7 m, EJ = 5000 N m^2" in out and "long" not in out
    obj = _json(capsys, ["dock", "--compare", *QUICK, "--set", "probe.length=7", "--json"])
    assert {"l7m_EJ1900", "l7m_EJ30680", "peak_ratio_l7m_EJ30680_to_l7m_EJ1900"} <= set(obj)
    assert not {"long", "short"} & set(obj)
    assert set(obj["provenance"]["scenario"]) == {"l7m_EJ1900", "l7m_EJ30680"}
    obj = _json(capsys, ["dock", "--compare", *QUICK, "--json"])  # the paper's probes keep their names
    assert {"long", "short", "peak_ratio_short_to_long"} <= set(obj)


def _legend_and_titles(monkeypatch, results) -> str:
    from casadock.report import plots

    seen = []
    monkeypatch.setattr(plots, "_save", lambda fig, path: seen.append(fig))
    plots.tug_angular_acceleration(results, Path("unused.png"))
    fig = seen[0]
    texts = [t.get_text() for ax in fig.axes for t in ax.get_legend().get_texts()]
    texts += [ax.get_title() for ax in fig.axes] + [fig._suptitle.get_text()]
    return "\n".join(texts)


def test_the_papers_band_is_drawn_on_the_papers_scenarios_only(monkeypatch):
    options = SimulationOptions(time_limit=0.01, compiled=False)
    paper = simulate_docking(presets.paper_long().with_values({"probe.links": 1}), options)
    zenit = simulate_docking(presets.paper_long().with_values({"probe.links": 1, "debris.mass": 9000.0}), options)
    text = _legend_and_titles(monkeypatch, {"long": paper})
    assert "|α| < 50" in text and "paper Fig. 7" in text
    text = _legend_and_titles(monkeypatch, {"long": zenit})
    assert "|α| < 50" not in text and "paper Fig. 7" not in text
    assert "long probe (not the paper's scenario)" in text  # the paper's probe, on another debris


def test_history_columns_carry_units_and_npz_holds_the_csv_columns(tmp_path):
    from casadock.report.histories import write_docking_history

    r = simulate_docking(presets.paper_long().with_values({"probe.links": 1}),
                         SimulationOptions(time_limit=0.01, compiled=False))
    write_docking_history(r, tmp_path / "h.csv")
    write_docking_history(r, tmp_path / "h.npz", fmt="npz")
    header = (tmp_path / "h.csv").read_text().splitlines()[0].split(",")
    units = ("_s", "_m", "_rad", "_m_s", "_rad_s", "_rad_s2", "_deg_s2", "_N", "_N_m")
    assert all(col.endswith(units) for col in header), header
    assert {"x_tug_m", "theta_tug_rad", "phi_1_dot_rad_s", "x_debris_dot_m_s"} <= set(header)
    csv_rows = np.loadtxt(tmp_path / "h.csv", delimiter=",", skiprows=1)
    with np.load(tmp_path / "h.npz") as data:
        assert data.files == header
        np.testing.assert_array_equal(data["t_s"], r.t)
        np.testing.assert_array_equal(data["tug_angular_acceleration_deg_s2"],
                                      np.degrees(data["tug_angular_acceleration_rad_s2"]))
        # the text holds 10 significant digits of the same numbers
        np.testing.assert_allclose(csv_rows, np.column_stack([data[c] for c in header]), rtol=1e-9, atol=1e-300)
    replot = _replot()
    assert replot.load_history(tmp_path / "h.npz").keys() == replot.load_history(tmp_path / "h.csv").keys()


def _replot():
    spec = importlib.util.spec_from_file_location("replot", ROOT / "examples" / "replot.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_replot_redraws_a_sweep_folder_from_its_files(tmp_path, capsys):
    assert main(["sweep", "modes", "--count", "1", "--set", "probe.length=5,7", "--out", str(tmp_path)]) == 0
    capsys.readouterr()
    assert _replot().main([str(tmp_path), "--out", str(tmp_path / "again.png")]) == 0
    assert (tmp_path / "again.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_history_options_are_checked(capsys):
    assert main(["dock", "--stride", "0"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--stride" in err[0]
    with pytest.raises(SystemExit) as exit_:  # argparse's own check of a choice
        main(["dock", "--format", "hdf"])
    err = capsys.readouterr().err.strip().splitlines()
    assert exit_.value.code == 2 and len(err) == 1 and "--format" in err[0] and "npz" in err[0]


def test_modes_text_gives_seven_significant_digits(capsys):
    omega = _json(capsys, ["modes", "--lengths", "5", "--count", "2", "--json"])["rows"][0]["omega_rad_s"]
    assert main(["modes", "--lengths", "5", "--count", "2"]) == 0
    out = capsys.readouterr().out
    for w in omega:
        assert f"{w:.7g}" in out
