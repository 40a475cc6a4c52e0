"""``casadock sweep``: the grid's syntax, rows that are the single commands' answers, the same
rows on one worker and on two, and the files of --out."""

from __future__ import annotations

import csv
import json

import pytest

from casadock.cli import main
from casadock.params import ParameterError
from casadock.studies.sweep import grid, parse_axis

DOCK = ["--links", "2", "--time-limit", "0.05"]
SWEPT = ["--set", "probe.length=5:6:1", "--set", "probe.bending_stiffness=1900,5000"]
#: figures that are timings, not results: they differ from run to run
TIMINGS = ("wall_s", "solve_s")


def _json(capsys, argv) -> dict:
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def _results(obj: dict) -> dict:
    return {k: v for k, v in obj.items() if k not in TIMINGS and k != "provenance"}


def test_ranges_include_stop_on_the_grid_and_lists_keep_their_order():
    assert parse_axis("probe.length", "5:10:1").values == (5, 6, 7, 8, 9, 10)
    assert parse_axis("probe.length", "5:10:2").values == (5, 7, 9)  # 10 is off the grid
    assert parse_axis("probe.length", "0.1:0.3:0.1").values == (0.1, 0.2, 0.3)
    assert parse_axis("probe.length", "10:5:-2.5").values == (10, 7.5, 5)
    assert parse_axis("probe.length", "7:7:1").values == (7,)
    assert parse_axis("probe.bending_stiffness", "1900,5000,30680").values == (1900, 5000, 30680)
    links = parse_axis("probe.links", "2,4")
    assert links.values == (2, 4) and all(isinstance(v, int) for v in links.values) and links.unit == "1"
    axes = [parse_axis("probe.length", "5,6"), parse_axis("probe.links", "2:3:1")]
    assert grid(axes) == [{"probe.length": 5, "probe.links": 2}, {"probe.length": 5, "probe.links": 3},
                          {"probe.length": 6, "probe.links": 2}, {"probe.length": 6, "probe.links": 3}]


@pytest.mark.parametrize("assignment, words", [
    ("probe.length=5:4:1", ["empty", "STEP"]),
    ("probe.length=5:10:0", ["STEP is 0"]),
    ("probe.length=5:10:-1", ["empty", "give STEP > 0"]),
    ("probe.colour=1,2", ["unknown parameter", "probe.colour"]),
    ("probe.length=a,b", ["'a'", "not a finite number", "m"]),
    ("probe.length=5:x:1", ["'x'", "not a finite number"]),
    ("probe.length=5:6", ["START:STOP:STEP"]),
    ("probe.length=,", ["empty"]),
    ("probe.length=5,5", ["twice"]),
    ("probe.links=2.5,3", ["integers"]),
    ("probe.length=-1,5", ["probe.length", "> 0"]),
])
def test_bad_sweep_syntax_is_one_line_and_status_2(capsys, assignment, words):
    code = main(["sweep", "dock", *DOCK, "--set", assignment])
    err = capsys.readouterr().err
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for w in words:
        assert w in lines[0], (w, lines[0])


@pytest.mark.parametrize("argv, words", [
    (["sweep", "dock", *DOCK], ["swept parameter"]),
    (["sweep", "dock", *DOCK, "--set", "probe.links=2,3"], ["probe.links", "--links"]),
    (["sweep", "dock", *DOCK, "--compare", *SWEPT], ["--compare"]),
    (["sweep", "modes", "--lengths", "5:6:1", "--set", "probe.bending_stiffness=1900,5000"], ["--lengths"]),
    (["sweep", "retract", "--strategy", "mpc", "--set", "probe.bending_stiffness=1900,5000"], ["mpc"]),
    (["sweep", "dock", *DOCK, "--plot", "colour", *SWEPT], None),  # checked once the results are in
])
def test_options_a_sweep_does_not_take_are_refused(capsys, argv, words):
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) >= 1
    last = err.strip().splitlines()[-1]
    for w in words or ["--plot", "not a result", "peak_contact_force_N"]:
        assert w in last, (w, last)


def test_dock_sweep_rows_are_the_single_commands_answers_on_one_worker_and_two(capsys, tmp_path):
    one = _json(capsys, ["sweep", "dock", *DOCK, *SWEPT, "--json"])
    two = _json(capsys, ["sweep", "dock", *DOCK, *SWEPT, "--json", "--workers", "2", "--out", str(tmp_path)])
    assert [r["inputs"] for r in one["rows"]] == [
        {"probe.length": 5, "probe.bending_stiffness": 1900}, {"probe.length": 5, "probe.bending_stiffness": 5000},
        {"probe.length": 6, "probe.bending_stiffness": 1900}, {"probe.length": 6, "probe.bending_stiffness": 5000}]
    assert [_results(r["results"]) for r in one["rows"]] == [_results(r["results"]) for r in two["rows"]]
    for row in one["rows"]:
        single = _json(capsys, ["dock", *DOCK, "--json", *(f"--set={k}={v:g}" for k, v in row["inputs"].items())])
        assert _results(row["results"]) == _results(single)
        assert row["scenario"] == {p["name"]: p["value"] for p in single["provenance"]["scenario"]}
    # the files: every CSV column with its unit, a row per point, the JSON as printed, the figure
    with open(tmp_path / "sweep.csv") as fh:
        table = list(csv.reader(fh))
    header, body = table[0], table[1:]
    assert len(body) == 4 and all(len(r) == len(header) for r in body)
    assert all(h == "point" or (h.endswith("]") and " [" in h) for h in header), header
    assert header[1:3] == ["probe.length [m]", "probe.bending_stiffness [N m^2]"]
    assert "peak_tug_angular_acceleration_deg_s2 [deg/s^2]" in header and "scenario.debris.mass [kg]" in header
    peak = header.index("peak_tug_angular_acceleration_deg_s2 [deg/s^2]")
    assert [float(r[peak]) for r in body] == [r["results"]["peak_tug_angular_acceleration_deg_s2"]
                                              for r in two["rows"]]
    saved = json.loads((tmp_path / "sweep.json").read_text())
    assert [r["results"] for r in saved["rows"]] == [r["results"] for r in two["rows"]]
    assert (tmp_path / "sweep.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    meta = json.loads((tmp_path / "metadata.json").read_text())
    assert meta["command"] == "sweep dock" and meta["files"] == ["sweep.csv", "sweep.json", "sweep.png"]
    sources = {p["name"]: p["source"] for p in meta["scenario"]}
    assert sources["probe.length"] == sources["probe.bending_stiffness"] == "swept (--set)"
    assert sources["probe.links"] == "--links" and sources["tug.mass"] == "Table 1"


@pytest.mark.slow
def test_modes_and_retract_sweeps_give_the_single_commands_answers(capsys):
    obj = _json(capsys, ["sweep", "modes", "--count", "2", "--set", "probe.length=5,7.5", "--json",
                         "--set", "probe.bending_stiffness=1900,30680"])
    assert len(obj["rows"]) == 4
    for row in obj["rows"]:
        single = _json(capsys, ["modes", "--count", "2", "--json", "--lengths", f"{row['inputs']['probe.length']:g}",
                                "--set", f"probe.bending_stiffness={row['inputs']['probe.bending_stiffness']:g}"])
        assert row["results"]["omega_rad_s"] == single["rows"][0]["omega_rad_s"]
    retract = ["--strategy", "constant", "--start", "mode", "--links", "2", "--intervals", "20"]
    obj = _json(capsys, ["sweep", "retract", *retract, "--set", "probe.bending_stiffness=1900,5000", "--json"])
    for row in obj["rows"]:
        single = _json(capsys, ["retract", *retract, "--json",
                                "--set", f"probe.bending_stiffness={row['inputs']['probe.bending_stiffness']:g}"])
        assert _results(row["results"]) == _results(single)


def test_a_point_outside_the_valid_range_is_named_before_any_is_run(capsys):
    code = main(["sweep", "dock", *DOCK, "--set", "initial.offset=0.5,1.3"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "sweep point initial.offset = 1.3" in err[0]
    assert "sweep dock" not in err[0]  # no stage line: nothing ran


def test_parse_axis_api_raises_parameter_error():
    with pytest.raises(ParameterError, match="STEP is 0"):
        parse_axis("probe.length", "1:2:0")


def test_a_point_that_fails_is_recorded_and_the_others_run_on(capsys, monkeypatch):
    from casadock.cli import dock
    from casadock.errors import NumericalError

    real = dock.simulation("planar")

    def fails_at_6_m(scenario, options):
        if scenario.probe.length == 6:
            raise NumericalError("the integrator failed at t = 0.1 s")
        return real(scenario, options)

    monkeypatch.setattr(dock, "simulation", lambda model: fails_at_6_m)
    code = main(["sweep", "dock", *DOCK, "--set", "probe.length=5,6", "--json"])
    captured = capsys.readouterr()
    rows = json.loads(captured.out)["rows"]
    assert code == 3
    assert "failure" not in rows[0]["results"] and rows[0]["results"]["outcome"] == "timeout"
    assert rows[1]["results"] == {"failure": "the integrator failed at t = 0.1 s"}
    assert captured.err.strip().splitlines()[-1] == ("casadock sweep: numerical failure: 1 of 2 points failed "
                                                     "(first, point 1: the integrator failed at t = 0.1 s)")
