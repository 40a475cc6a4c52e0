"""Inputs in their declared ranges that would hold more than the machine has, or run for ever,
are refused before anything is allocated: one line naming the flag and the largest value that
fits, exit 2 (casadock.budget); and the memory estimates hold against a traced run."""

from __future__ import annotations

import contextlib
import io
import re
import tracemalloc
from pathlib import Path

import pytest

from casadock import Manoeuvre, SimulationOptions, budget, presets, simulate_docking
from casadock.cli import main
from casadock.drive import constant_rate_profile
from casadock.model import chain_model, mode_state, retraction_model, retraction_parameters
from casadock.progress import PREFIX
from casadock.simulate import check_grid, simulate_retraction
from casadock.simulate.options import HISTORY_BYTES
from casadock.simulate.retraction import GRID_BYTES, planned_steps

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    lines = [ln for ln in err.getvalue().strip().splitlines()
             if not ln.startswith(PREFIX) and not ln.startswith("casadock retract: ") or "error" in ln]
    return code, out.getvalue(), lines


@pytest.mark.parametrize("argv, flag", [
    # a near-zero speed never docks: 10 us histories up to the limit (about 1 TB at 10 000 s)
    (["dock", "--time-limit", "10000", "--set", "initial.speed=1e-3", "--json"], "--time-limit"),
    (["montecarlo", "--time-limit", "10000", "--samples", "2", "--workers", "2", "--json"], "--time-limit"),
    (["montecarlo", "--samples", "1000000000", "--json"], "--samples"),
    (["retract", "--strategy", "constant", "--start", "mode", "--intervals", "2000", "--samples", "1000",
      "--json"], "--intervals"),
])
def test_histories_beyond_the_memory_are_refused_before_they_grow(monkeypatch, argv, flag):
    """(With 1 GB to spare, as a small machine; the first three are beyond any machine.)"""
    monkeypatch.setattr(budget, "available", lambda: 2_000_000_000)
    code, out, lines = run(argv)
    assert code == 2 and out == "" and len(lines) == 1, lines
    assert flag in lines[0] and re.search(r"must be <= [0-9.e+]+ |at most [0-9.e+]+ points", lines[0]), lines[0]
    assert "of memory" in lines[0]


@pytest.mark.parametrize("argv, flag, bound", [
    (["retract", "--strategy", "constant", "--duration", "1e9"], "--duration", "<= 3600 s"),
    (["retract", "--strategy", "constant", "--start", "mode", "--mode-energy", "1e300"], "--mode-energy", "<= "),
    (["modes", "--count", "1000000", "--json"], "--count", "<= 1000"),
    (["modes", "--count", "101", "--lengths", "5", "--scenario", str(EXAMPLES / "tapered.toml"), "--json"],
     "--count", "<= 100"),
])
def test_inputs_that_would_run_for_ever_have_a_bound(argv, flag, bound):
    code, out, lines = run(argv)
    assert code == 2 and out == "" and len(lines) == 1, lines
    assert lines[0].count(flag) >= 1 and bound in lines[0], lines[0]


def test_the_bound_is_the_machines(monkeypatch):
    """The same run fits or not by the memory there is: with 1 MB to spare, the default
    docking's 0.4 million output points are refused, naming what would fit."""
    monkeypatch.setattr(budget, "available", lambda: 2_000_000)
    code, out, lines = run(["dock", "--json"])
    assert code == 2 and "--time-limit must be <= 0.0" in lines[0] and "1 MB to spare" in lines[0], lines


def test_the_history_estimate_covers_a_traced_run():
    """A docking that never docks keeps its history to the time limit: its traced peak (numpy
    reports to tracemalloc) is within the estimate, and the estimate is not more than twice
    the peak."""
    sc = presets.paper_long().with_values({"initial.speed": 1e-3})
    opts = SimulationOptions(time_limit=0.1)
    simulate_docking(sc, SimulationOptions(time_limit=0.02))  # the functions built, outside the trace
    model = chain_model("docking", sc.probe.links)
    width = model.nx + model.outputs.size1_out(0)
    estimate = (opts.time_limit / opts.output_step + 1) * width * HISTORY_BYTES
    tracemalloc.start()
    try:
        result = simulate_docking(sc, opts)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert result.outcome == "timeout"
    assert peak <= estimate <= 2 * peak, (peak, estimate)


def test_the_links_range_ends_where_a_run_still_finishes():
    """probe.links runs to 60 (benchmarks/bench_links.py: past it, the first run's C compilation
    takes over 8 min and the interpreted run about 10 min a simulated second); 61 is refused
    with that reason, in one line, before anything is derived."""
    top = presets.paper_long().with_values({"probe.links": 60})
    assert top.probe.links == 60
    code, out, lines = run(["dock", "--links", "61", "--json"])
    assert code == 2 and out == "" and len(lines) == 1
    assert "<= 60 (beyond 60 links the model's C compilation takes over 8 min" in lines[0], lines


def _mode_run(links: int, stiffness: float, **values):
    sc = presets.paper_long().with_values({"probe.links": links, "probe.bending_stiffness": stiffness, **values})
    model = retraction_model(links)
    p = retraction_parameters(model, sc)
    return model, p, mode_state(model, p, 10.0, 1.0)


@pytest.mark.parametrize("links, stiffness", [(2, 1e8), (3, 1e6)])
def test_the_planned_steps_are_the_integrators_count(links, stiffness):
    """The estimate a retraction is refused by (omega_max T steps: CVODES' Adams is held by its
    stability at the top elastic mode) against the integrator's own count of its steps, within
    the factor of two it claims, on a short manoeuvre whose fast top mode dominates them (about
    a dozen steps per interval restart the integrator)."""
    model, p, x0 = _mode_run(links, stiffness)
    man = Manoeuvre(10.0, 9.0, 12.0, intervals=24)
    run = simulate_retraction(model, p, x0, constant_rate_profile(man), substeps=1, peak_step=0.25,
                              reltol=1e-6, abstol=1e-6)
    planned, omega = planned_steps(model, p, 9.0, man.duration)
    assert omega * man.duration > 100 * man.intervals  # the mode's steps, not the restarts', dominate
    assert 0.5 * planned <= run.steps <= 2 * planned, (run.steps, planned)


def test_a_probe_too_stiff_to_integrate_is_refused_naming_the_stiffness_that_fits():
    """EJ = 1e20 N m^2 puts the top mode at 7e8 rad/s: weeks of steps. Refused in one line,
    exit 2, before anything runs (the latched start's docking included); the stiffness it
    names fits the bound and 2 % more does not."""
    for start in (["--start", "mode"], []):
        code, out, lines = run(["retract", "--links", "2", *start, "--strategy", "constant",
                                "--set", "probe.bending_stiffness=1e20", "--json"])
        assert code == 2 and out == "" and len(lines) == 1, lines
        assert "integrator steps" in lines[0] and "probe.bending_stiffness = 1e+20" in lines[0], lines[0]
    fits = float(re.search(r"probe.bending_stiffness must be <= ([0-9.e+]+) N m\^2", lines[0]).group(1))
    man = Manoeuvre()
    # the documented ranges run: the default probe over the longest duration plans 4.1e6
    model, p, _ = _mode_run(10, presets.paper_long().probe.bending_stiffness)
    longest = planned_steps(model, p, man.final_length, 3600.0)[0]
    assert longest <= budget.MAX_STEPS and f"{longest:.2g}" == "4.1e+06"
    for factor, ok in ((1.0, True), (1.02, False)):
        model, p, _ = _mode_run(2, fits * factor)
        assert (planned_steps(model, p, man.final_length, man.duration)[0] <= budget.MAX_STEPS) == ok


def test_a_run_beyond_its_step_margin_stops_with_a_sentence(monkeypatch):
    """The integrator is held to a margin over the plan whatever the cause: with the margin
    shrunk, the run stops in its first interval, saying so (not CVODES' code)."""
    from casadock.simulate import retraction

    monkeypatch.setattr(retraction, "OUTPUT_STEPS", 5)
    monkeypatch.setattr(retraction, "STEPS_MARGIN", 0.01)
    model, p, x0 = _mode_run(2, 1900.0)
    with pytest.raises(RuntimeError, match=r"needed more than its 5 steps per output interval in interval 0 "):
        simulate_retraction(model, p, x0, constant_rate_profile(Manoeuvre(10.0, 9.0, 12.0, intervals=12)))


@pytest.mark.parametrize("argv", [
    ["retract", "--strategy", "constant", "--start", "mode", "--ensemble", "4", "--workers", "4"],
    ["retract", "--strategy", "mpc", "--plants", "4", "--workers", "4"],
])
def test_the_runs_at_once_on_the_workers_are_counted(monkeypatch, argv):
    """The ensemble's and the closed loop's runs are on their workers at once: with memory for
    two runs' histories, four workers are refused before anything runs, naming --workers,
    though one run fits."""
    model = retraction_model(presets.paper_long().probe.links)
    one = Manoeuvre().intervals * 10 * (model.nx + 2 * model.nq + 12) * GRID_BYTES  # 10 points an interval
    monkeypatch.setattr(budget, "available", lambda: 2 * 2 * one)  # half of it for the run: two runs
    check_grid(model, Manoeuvre().intervals, 10, runs=2)  # fits
    code, out, lines = run([*argv, "--json"])
    assert code == 2 and out == "" and len(lines) == 1, lines
    assert "for each of 4 runs at once" in lines[0] and "fewer --workers" in lines[0], lines[0]


def test_a_profiled_probe_too_stiff_to_integrate_names_its_profile():
    """The step bound of a profiled probe, whose springs come from [probe.profile]: the message
    scales the profile's stiffness, there being no probe.bending_stiffness in its chain."""
    from casadock.model import retraction_parameters, scenario_retraction_model
    from casadock.params import ParameterError, load_scenario
    from casadock.simulate.retraction import check_steps

    sc = load_scenario(Path(__file__).resolve().parents[1] / "examples" / "stepped.toml").with_values({"probe.links": 2})
    model = scenario_retraction_model(sc)
    with pytest.raises(ParameterError, match=r"profile's bending_stiffness must be scaled by <= "):
        check_steps(model, retraction_parameters(model, sc), 5.0, 1e9)
