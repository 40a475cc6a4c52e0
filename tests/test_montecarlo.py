"""Monte Carlo of docking success: sampling contract, distributions, outcome classifier,
statistics, reproducibility across backends, command line. CI-sized runs only."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from casadock import presets
from casadock.cli import main
from casadock.model import max_offset, wall_radius
from casadock.params.uncertainty import (QUANTITIES, Fixed, Normal, Uniform, Uncertainty, draw_samples,
                                        parse_distribution, uncertainty_from)
from casadock.report.montecarlo import csv_text, paired
from casadock.studies.montecarlo import MC_OPTIONS, classify, run_montecarlo, run_sample, wilson_interval
from casadock.params import ParameterError

# A cheap scenario for real runs: the long probe with 3 links.
SMALL = presets.case("long").with_values({"probe.links": 3})
# Wide offsets, so that a few samples start outside the nozzle (missed without simulation).
WIDE = uncertainty_from({"offset": "normal(0, 1.0)"})


# ---- sampling ---------------------------------------------------------------------------

def test_samples_follow_the_documented_draw_order():
    """Uniform variates default_rng(seed).random((n, 6)), row by row, columns in QUANTITIES
    order, through each quantity's quantile function."""
    unc = Uncertainty(offset=Uniform(-1.0, 1.0), speed=Uniform(1.5, 2.5), lateral_speed=Fixed(0.1),
                      tug_attitude_deg=Uniform(-3, 3), debris_attitude_deg=Uniform(-20, 20),
                      debris_angular_velocity_deg_s=Uniform(0, 30))
    u = np.random.default_rng(42).random((5, 6))
    want = np.column_stack([-1 + 2 * u[:, 0], 1.5 + u[:, 1], np.full(5, 0.1), -3 + 6 * u[:, 3],
                            -20 + 40 * u[:, 4], 30 * u[:, 5]])
    np.testing.assert_allclose(draw_samples(unc, 5, 42), want, rtol=0, atol=1e-12)


def test_sample_i_depends_only_on_seed_and_index():
    a = draw_samples(Uncertainty(), 7, 3)
    b = draw_samples(Uncertainty(), 50, 3)
    assert np.array_equal(a, b[:7])
    assert not np.array_equal(a, draw_samples(Uncertainty(), 7, 4))
    # Changing one distribution leaves the other columns' draws alone (common random numbers).
    c = draw_samples(uncertainty_from({"offset_sd": 0.1}), 7, 3)
    assert np.array_equal(a[:, 1:], c[:, 1:])
    np.testing.assert_allclose(c[:, 0], a[:, 0] / 6.0, rtol=1e-12)  # normal(0, 0.6) -> normal(0, 0.1)


def test_normal_quantiles():
    d = Normal(2.0, 0.5)
    np.testing.assert_allclose(d.ppf(np.array([0.5, 0.8413447460685429, 0.022750131948179195])),
                               [2.0, 2.5, 1.0], atol=1e-9)
    x = draw_samples(Uncertainty(), 4000, 1)
    assert abs(x[:, 1].mean() - 2.0) < 0.02 and abs(x[:, 1].std() - 0.2) < 0.01  # speed normal(2, 0.2)
    assert x[:, 5].min() >= -20 and x[:, 5].max() <= 20  # uniform(-20, 20)


# ---- distributions vocabulary -------------------------------------------------------------

@pytest.mark.parametrize("text, want", [
    ("normal(0, 0.6)", Normal(0.0, 0.6)), (" Uniform( -20 , 20 ) ", Uniform(-20.0, 20.0)),
    ("fixed(2)", Fixed(2.0)), ("1.5", Fixed(1.5)), (0.25, Fixed(0.25)),
    ({"normal": [1, 0.1]}, Normal(1.0, 0.1)), ({"kind": "uniform", "low": 0, "high": 3}, Uniform(0.0, 3.0)),
])
def test_parse_distribution(text, want):
    assert parse_distribution("speed", text) == want


@pytest.mark.parametrize("text", ["normal(0)", "gauss(0, 1)", "normal(a, 1)", "uniform(3, 1)", "normal(0, -1)",
                                  True, {"kind": "normal", "mean": 0}])
def test_parse_distribution_rejects(text):
    with pytest.raises(ParameterError, match="montecarlo.speed|normal|uniform"):
        parse_distribution("speed", text)


def test_uncertainty_errors_name_the_quantity():
    with pytest.raises(ParameterError, match="unknown Monte Carlo quantity montecarlo.spin"):
        uncertainty_from({"spin": "normal(0, 1)"})
    with pytest.raises(ParameterError, match="montecarlo.offset_high: montecarlo.offset is normal"):
        uncertainty_from({"offset_high": 2})
    with pytest.raises(ParameterError, match="initial.tug_attitude_deg's valid range"):
        uncertainty_from({"tug_attitude_deg": "uniform(-90, 10)"})
    # An unbounded normal is checked draw by draw: a speed <= 0 m/s is refused, naming the sample.
    with pytest.raises(ParameterError, match=r"sample \d+: montecarlo.speed .* initial.speed"):
        draw_samples(uncertainty_from({"speed": "normal(0.1, 1)"}), 20, 0)


# ---- outcome classifier -----------------------------------------------------------------

def test_classifier_on_crafted_cases():
    sc = presets.case("long")  # throat: s = 1 m, R_t = 0.2 m; exit: s = 2.5 m, R_e = 1.25 m; point tip
    assert wall_radius(sc, 1.0) == pytest.approx(0.2) and wall_radius(sc, 2.5) == pytest.approx(1.25)
    assert classify(sc, "docked", 12, 0.999, 0.15) == "docked"
    assert classify(sc, "docked", 0, 0.999, -0.05) == "docked"  # straight through, no contact
    assert classify(sc, "docked", 3, 0.999, 0.35) == "missed"  # crossed the throat plane outside the throat
    assert classify(sc, "exited", 4, 2.5004, -1.1) == "exited"  # bounced out
    assert classify(sc, "exited", 0, 2.5004, 0.3) == "missed"  # left without touching the wall
    assert classify(sc, "exited", 4, 2.5004, 1.4) == "missed"  # left through the wall
    assert classify(sc, "timeout", 40, 1.7, 0.1) == "timeout"
    with pytest.raises(ValueError):
        classify(sc, "bounced", 1, 2.0, 0.0)


def test_tip_outside_the_nozzle_is_missed_without_simulation():
    edge = max_offset(SMALL)
    for offset in (edge, -edge - 0.3):
        row = (offset, 2.0, 0.0, 0.0, 0.0, 10.0)
        r = run_sample(SMALL, MC_OPTIONS, 0, row)
        assert r.outcome == "missed" and r.simulated_outcome is None and r.peak_contact_force_N is None
        assert r.wall_s < 0.1


def test_a_real_run_docks_and_reports_peaks():
    r = run_sample(SMALL, MC_OPTIONS, 0, (0.9, 2.0, 0.0, 0.0, 0.0, 10.0))
    assert r.outcome == "docked" == r.simulated_outcome
    assert r.contacts >= 1 and r.peak_contact_force_N > 0 and r.peak_tug_angular_acceleration_deg_s2 > 0
    assert r.tip_s_m < SMALL.nozzle.throat_distance and abs(r.tip_zeta_m) < SMALL.nozzle.throat_radius


# ---- statistics -------------------------------------------------------------------------

def test_wilson_interval_against_published_values():
    # Wilson score intervals, 95 %: 5/10 -> (0.2366, 0.7634); 0/10 -> (0, 0.2775); 10/10 -> (0.7225, 1).
    assert wilson_interval(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    assert wilson_interval(10, 10) == pytest.approx((0.7225, 1.0), abs=1e-4)
    with pytest.raises(ValueError):
        wilson_interval(3, 2)


# ---- reproducibility across backends --------------------------------------------------------

N = 5


@pytest.fixture(scope="module")
def serial():
    return run_montecarlo(SMALL, N, 11, WIDE, workers=1)


def test_serial_batch(serial):
    counts = serial.counts()
    assert sum(counts.values()) == N
    assert counts["missed"] >= 1 and counts["docked"] >= 1  # seed 11 draws both kinds
    s = serial.summary()
    assert s.samples == N and s.success_probability == counts["docked"] / N
    assert s.ci95 == wilson_interval(counts["docked"], N)
    assert s.runs_per_second > 0


def test_process_pool_gives_identical_results(serial):
    pool = run_montecarlo(SMALL, N, 11, WIDE, workers=2)
    assert pool.runs == serial.runs  # every field but the wall time, exactly
    assert csv_text(pool) == csv_text(serial)


def test_dask_local_cluster_gives_identical_results(serial):
    distributed = pytest.importorskip("dask.distributed", reason="dask.distributed is not installed "
                                      "(pip install 'casadock[dask]')")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        result = run_montecarlo(SMALL, N, 11, WIDE, backend="dask", scheduler=cluster.scheduler_address)
    assert result.runs == serial.runs
    assert csv_text(result) == csv_text(serial)


@pytest.mark.slow
def test_fixed_seed_outcomes_match_independent_integrations(serial):
    """Every sample of a fixed seed through two other paths: the interpreted model functions
    (the batch runs compiled C; the same operations, so every figure must agree exactly), and a
    different integrator, CVODES Adams at 1e-10 (the batch: erk at 1e-8), which must reach the
    same outcome, contact count and, to its tolerance, the same event time and peaks. A speed-up
    of the batch path that changed what happens to a sample fails here."""
    from dataclasses import replace

    interpreted = replace(MC_OPTIONS, compiled=False)
    other = replace(MC_OPTIONS, integrator="cvodes", compiled=False, reltol=1e-10, abstol=1e-10)
    assert {r.outcome for r in serial.runs} >= {"docked", "missed"}
    for r in serial.runs:
        assert run_sample(SMALL, interpreted, r.index, r.values) == r  # every field but the wall time
        b = run_sample(SMALL, other, r.index, r.values)
        assert (b.outcome, b.simulated_outcome, b.contacts) == (r.outcome, r.simulated_outcome, r.contacts)
        if r.simulated_outcome is None:
            continue
        assert b.t_event_s == pytest.approx(r.t_event_s, abs=1e-5)
        for key in ("peak_tug_angular_acceleration_deg_s2", "peak_tug_angular_acceleration_filtered_deg_s2",
                    "peak_first_phase_filtered_deg_s2", "peak_contact_force_N"):
            assert getattr(b, key) == pytest.approx(getattr(r, key), rel=1e-4, abs=1e-6), key


def test_paired_comparison(serial):
    same = paired(serial, serial)
    assert same.first_only == same.second_only == 0 and same.mcnemar_p == 1.0
    with pytest.raises(ValueError, match="same samples"):
        paired(serial, run_montecarlo(SMALL, N, 12, WIDE))


def test_bad_batch_arguments():
    for kwargs, match in (({"samples": 0}, "samples"), ({"workers": 0}, "workers"),
                          ({"backend": "mpi"}, "backend"), ({"scheduler": "tcp://x:1"}, "needs --backend dask")):
        args = {"samples": 2, **kwargs}
        with pytest.raises(ParameterError, match=match):
            run_montecarlo(SMALL, args.pop("samples"), 0, **args)


# ---- command line ---------------------------------------------------------------------

def test_cli_json_and_out(tmp_path, capsys):
    toml = tmp_path / "mc.toml"
    toml.write_text('[probe]\nlinks = 3\n\n[montecarlo]\noffset = "normal(0, 1.0)"\n')
    rc = main(["montecarlo", "--scenario", str(toml), "--samples", "3", "--seed", "11", "--json",
               "--out", str(tmp_path / "o"), "--set", "montecarlo.speed=2"])
    assert rc == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["samples"] == 3 and obj["links"] == 3
    assert obj["distributions"]["offset"] == "normal(0, 1) m" and obj["distributions"]["speed"] == "fixed(2) m/s"
    assert set(obj["outcomes"]) >= {"docked", "exited", "missed", "timeout"}
    lo, hi = obj["ci95"]
    assert lo <= obj["success_probability"] <= hi and math.isfinite(obj["runs_per_second"])
    lines = (tmp_path / "o" / "montecarlo_long.csv").read_text().splitlines()
    assert len(lines) == 4 and lines[0].startswith("index,offset_m,speed_m_s,")
    assert (tmp_path / "o" / "success_map.png").stat().st_size > 1000
    assert (tmp_path / "o" / "montecarlo_loads.png").stat().st_size > 1000
    meta = json.loads((tmp_path / "o" / "metadata.json").read_text())
    assert meta["files"] == ["montecarlo_loads.png", "montecarlo_long.csv", "success_map.png"]
    sources = {r["name"]: r["source"] for r in meta["scenario"]}
    assert sources["probe.links"] == str(toml) and meta["distributions"]["speed"] == "fixed(2) m/s"


@pytest.mark.parametrize("argv, match", [
    (["--samples", "0"], "--samples must be >= 1"), (["--workers", "0"], "--workers must be >= 1"),
    (["--backend", "mpi"], "--backend must be one of local, dask"),
    (["--scheduler", "tcp://127.0.0.1:1"], "--scheduler needs --backend dask"),
    (["--set", "montecarlo.offset=gauss(0,1)"], "montecarlo.offset"),
])
def test_cli_bad_input_is_one_line(argv, match, capsys):
    assert main(["montecarlo", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err and "Traceback" not in err


def test_quantities_map_onto_scenario_parameters():
    sc = presets.case("long")
    for _, param, _ in QUANTITIES:
        sc.value(param)  # raises ParameterError if the vocabulary moved


def test_batch_options_do_not_step_over_a_grazing_contact():
    """Seed 1, sample 915, long probe: the tip grazes the throat's lip. Without a bound on the
    step, erk jumps over the whole contact and the tip leaves through the wall (classified
    missed); with MC_OPTIONS' 1 ms bound the wall deflects it into the throat."""
    row = draw_samples(Uncertainty(), 916, 1)[915]
    sc = presets.case("long")
    r = run_sample(sc, MC_OPTIONS, 915, row)
    assert r.outcome == "docked" and abs(r.tip_zeta_m) < sc.nozzle.throat_radius
    assert r.peak_contact_force_N < 1e5  # the unbounded step let it reach 1.4e6 N, 17 mm deep


def test_negative_seed_is_a_clear_error():
    with pytest.raises(ParameterError, match="seed must be an integer >= 0"):
        draw_samples(Uncertainty(), 3, -1)


def test_a_spatial_batch_draws_the_planar_samples_and_four_more():
    """The spatial quantities come from a stream of their own: the first six columns of a
    spatial draw are the planar draw's, so the two models' batches pair sample by sample."""
    planar = draw_samples(Uncertainty(), 50, 3)
    spatial = draw_samples(Uncertainty(), 50, 3, spatial=True)
    assert spatial.shape == (50, len(QUANTITIES) + 4)
    assert np.array_equal(spatial[:, :len(QUANTITIES)], planar)
    assert np.array_equal(draw_samples(Uncertainty(), 7, 3, spatial=True), spatial[:7])


def test_a_spatial_batch_is_the_same_in_one_or_two_processes():
    """Spatial samples simulated (n = 2): a start outside the nozzle by its radial offset is
    missed unsimulated; the batch does not depend on the worker count."""
    scenario = presets.paper_long().with_values({"probe.links": 2})
    unc = Uncertainty(offset=Normal(0.0, 0.5), offset_z=Normal(0.0, 0.5))
    one = run_montecarlo(scenario, 6, 2, unc, workers=1, model="spatial")
    two = run_montecarlo(scenario, 6, 2, unc, workers=2, model="spatial")
    assert one.runs == two.runs
    for r in one.runs:
        radial = math.hypot(r.values[0], r.values[len(QUANTITIES)])
        assert (r.simulated_outcome is None) == (radial >= max_offset(scenario))
    assert one.summary().distributions["offset_z"] == "normal(0, 0.5) m"


@pytest.mark.slow
def test_cli_spatial_out_writes_the_planar_batchs_files(tmp_path, capsys):
    """--model spatial --out: the planar batch's three files and metadata, the CSV with a
    column for every spatial quantity, its rows the batch's runs (read back against them)."""
    out = tmp_path / "o"
    argv = ["montecarlo", "--model", "spatial", "--links", "2", "--samples", "3", "--seed", "4", "--json"]
    assert main([*argv, "--out", str(out)]) == 0
    obj = json.loads(capsys.readouterr().out)
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["files"] == ["montecarlo_loads.png", "montecarlo_long.csv", "success_map.png"]
    assert meta["distributions"] == obj["provenance"]["distributions"] and "offset_z" in meta["distributions"]
    assert meta["generated_models"] == obj["provenance"]["generated_models"]
    rows = (out / "montecarlo_long.csv").read_text().splitlines()
    header = rows[0].split(",")
    assert len(rows) == 4 and {"offset_z_m", "spin_deg_s", "tumble_axis_deg", "tug_pitch_deg"} <= set(header)
    outcomes = [dict(zip(header, r.split(",")))["outcome"] for r in rows[1:]]
    assert {o: outcomes.count(o) for o in set(outcomes)} == {k: v for k, v in obj["outcomes"].items() if v}
    assert (out / "success_map.png").stat().st_size > 1000 and (out / "montecarlo_loads.png").stat().st_size > 1000


@pytest.mark.parametrize("argv", [["--set", "montecarlo.offset_z=normal(0, 0.1)"],
                                  ["--set", "montecarlo.spin_deg_s_high=5"],
                                  ["--set", "initial.offset_z=0.2"]])
def test_a_spatial_quantity_for_a_planar_batch_is_one_line(argv, capsys):
    code = main(["montecarlo", "--samples", "2", *argv])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "spatial" in err[0], err


@pytest.mark.parametrize("values, status, words", [
    (["--set", "probe.bending_stiffness=1e300", "--set", "montecarlo.offset=1.0"], 3, ["no run completed", "failed in 3 of 3"]),
    (["--set", "montecarlo.offset=2.0"], 2, ["no run completed", "outside the nozzle"]),
])
def test_a_batch_with_no_completed_run_says_so_and_exits_non_zero(values, status, words, capsys):
    """A success probability of 0 over failed runs is no answer: one line, exit 3 (failed) or 2
    (every start outside the nozzle), and no JSON."""
    code = main(["montecarlo", "--links", "2", "--samples", "3", "--json", *values])
    captured = capsys.readouterr()
    err = [ln for ln in captured.err.splitlines() if "error" in ln or "failure" in ln]
    assert code == status and captured.out == "" and len(err) == 1, (code, captured)
    assert all(w in err[0] for w in words), err
