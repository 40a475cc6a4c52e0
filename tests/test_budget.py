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

from casadock import SimulationOptions, budget, presets, simulate_docking
from casadock.cli import main
from casadock.model import chain_model
from casadock.progress import PREFIX
from casadock.simulate.options import HISTORY_BYTES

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
