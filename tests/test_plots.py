"""Figures, the animation and progress: each writes what it says, from small runs."""

from __future__ import annotations

import io
import json
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image

from casadock import progress
from casadock.cli import main
from casadock.params import presets
from casadock.report import plots, reproduce, sketch
from casadock.simulate import SimulationOptions, simulate_docking


@pytest.fixture(scope="module")
def runs():
    """Both probes, 3 links, to the throat (about a second each)."""
    opts = SimulationOptions(time_limit=2.0, output_step=1e-4)
    return {c: simulate_docking(presets.case(c).with_values({"probe.links": 3}), opts) for c in presets.CASES}


def _png(path, width=None, height=None):
    assert path.stat().st_size > 1000
    with Image.open(path) as im:
        assert im.format == "PNG"
        w, h = im.size
    if width is not None:
        assert w == width, (w, width)
    if height is not None:
        assert h == height, (h, height)
    return w, h


def test_fig7_has_one_panel_per_probe(runs, tmp_path):
    plots.tug_angular_acceleration(runs, tmp_path / "fig7.png")
    _png(tmp_path / "fig7.png", 8 * 130, round((3.3 * 2 + 0.4) * 130))


def test_loads_figure_has_a_column_per_run(runs, tmp_path, monkeypatch):
    figures = []
    monkeypatch.setattr(plots, "_save", lambda fig, path: figures.append(fig) or path)
    plots.docking_loads(runs, tmp_path / "loads.png")
    labels = [ax.get_ylabel() for ax in figures[0].axes]
    assert labels == ["contact force [N]"] * len(runs) + ["root bending moment [N m]"] * len(runs)


def test_retraction_figure_draws_the_torque_when_a_run_flies_one(tmp_path, monkeypatch):
    figures = []
    monkeypatch.setattr(plots, "_save", lambda fig, path: figures.append(fig) or path)
    t = np.linspace(0.0, 60.0, 61)

    def run(torque):
        return SimpleNamespace(t=t, length=10 - t / 12, rate=np.full_like(t, -1 / 12), vibration_energy=np.exp(-t / 30),
                               mid_acceleration=np.cos(t), torque=torque)

    manoeuvre = SimpleNamespace(initial_length=10.0, final_length=5.0, duration=60.0)
    constant = SimpleNamespace(baseline=run(np.zeros_like(t)), optimal=None, manoeuvre=manoeuvre, start="latched")
    plots.retraction_figure(constant, tmp_path / "c.png")
    torque = SimpleNamespace(baseline=run(np.zeros_like(t)), optimal=run(np.sin(t / 10)), manoeuvre=manoeuvre,
                             start="latched")
    plots.retraction_figure(torque, tmp_path / "t.png")
    assert len(figures[0].axes) == 4  # the constant rate flies no torque
    assert len(figures[1].axes) == 5 and figures[1].axes[4].get_ylabel() == "tug torque [N m]"


def test_a_response_of_many_cycles_is_drawn_as_its_envelope_and_a_window(tmp_path, monkeypatch):
    """Fig. 11's 5 m response has about 150 cycles in the panel: drawn line by line it is a
    solid block; its envelope and the first tenth of the span show it."""
    figures = []
    monkeypatch.setattr(plots, "_save", lambda fig, path: figures.append(fig) or path)
    t = np.linspace(0.0, 3.0, 3000)
    plots.mid_probe_history_figure(t, 0.1 * np.sin(2 * np.pi * 50 * t), tmp_path / "dense.png", "dense")
    plots.mid_probe_history_figure(t, 0.1 * np.sin(2 * np.pi * t), tmp_path / "slow.png", "slow")
    dense, slow = figures
    assert len(dense.axes) == 2 and "envelope (150 cycles)" in [x.get_text() for x in dense.axes[0].get_legend().get_texts()]
    assert dense.axes[1].get_xlim()[1] < 0.35  # the window: the first tenth of 3 s
    assert len(slow.axes) == 1 and slow.axes[0].get_legend() is None


@pytest.mark.slow
def test_system_sketch(tmp_path):
    for case in presets.CASES:
        sc = presets.case(case).with_values({"probe.links": 3})
        w, h = _png(sketch.system_sketch(sc, tmp_path / f"sketch_{case}.png"), 14 * 110)
        assert 300 < h < w


@pytest.mark.slow
def test_docking_snapshots_and_geometry(runs, tmp_path):
    for case, r in runs.items():
        _png(sketch.docking_snapshots(r, tmp_path / f"snap_{case}.png"), 12 * 110, round(8.2 * 110))
        # the chain's last point, taken to the debris frame, is the model's own tip
        rows = np.arange(0, r.t.size, 50)
        tip = sketch.debris_frame(r, rows, sketch.probe_points(r, rows))[:, -1, :]
        np.testing.assert_allclose(tip, r.tip[rows], atol=1e-9)


def test_animation_has_frames(runs, tmp_path):
    path = sketch.docking_animation(runs["long"], tmp_path / "dock.gif", frames=8, dpi=40)
    with Image.open(path) as im:
        assert im.n_frames > 1


def test_success_map(tmp_path):
    rng = np.random.default_rng(0)
    results = {}
    for case in presets.CASES:
        rows = [SimpleNamespace(values=(rng.normal(0, 0.6), 2, 0, 0, 0, rng.uniform(-20, 20)),
                                outcome=rng.choice(["docked", "missed"])) for _ in range(60)]
        results[case] = SimpleNamespace(runs=rows, scenario=presets.case(case), model="planar",
                                        summary=lambda: SimpleNamespace(ci95=(0.4, 0.6), success_probability=0.5,
                                                                        samples=60))
    w, h = _png(plots.success_probability_map(results, tmp_path / "map.png"))
    assert w > 1000 and h > 500


@pytest.mark.slow
def test_modes_figures_titles_fit(tmp_path):
    from casadock.analyse import modes
    sc = reproduce.table2_base()
    spectra = modes.spectra(sc, [5.0, 10.0], 3)
    reproduce.write_modes_outputs(tmp_path, sc, spectra, 3, "paper-printed")
    for name in ("fig8_mode_shapes_l10", "fig9_mode_shapes_l5", "fig10_mid_probe_l10", "fig11_mid_probe_l5",
                 "fig12_mid_probe_acceleration"):
        _png(tmp_path / f"{name}.png", 7 * 130, round(4.2 * 130))
    _png(plots.table2_figure(reproduce.PAPER_TABLE2_LENGTHS, {"physical": modes.spectra(
        sc, reproduce.PAPER_TABLE2_LENGTHS, 3)}, reproduce.PAPER_TABLE2, tmp_path / "t2.png"))


def test_progress_summary_adds_up_the_outermost_stages_only():
    """A stage run within another (reproduce's docking within its docking section) is part of
    the outer one's time: the closing line lists and counts the outer stages only."""
    out = io.StringIO()
    progress.enable(out)
    try:
        with progress.stage("section"):
            with progress.stage("inner run"):
                pass
            with progress.stage("inner figures"):
                pass
        with progress.stage("next section"):
            pass
        line = progress.summary()
    finally:
        progress.disable()
    assert line.startswith("casadock: 2 stages in") and "section" in line and "next section" in line
    assert "inner" not in line


def test_progress_note_writes_a_line_only_where_progress_is_shown():
    out = io.StringIO()
    progress.note("IPOPT on 200 intervals: Solve_Succeeded", stream=None)  # disabled, not a terminal: nothing
    progress.enable(out)
    try:
        progress.note("reproduce: retraction: IPOPT on 200 intervals: Solve_Succeeded")
    finally:
        progress.disable()
    assert out.getvalue() == "casadock: reproduce: retraction: IPOPT on 200 intervals: Solve_Succeeded\n"


def test_progress_prints_stage_lines_off_a_terminal_and_reaches_100():
    out = io.StringIO()
    progress.enable(out)
    try:
        bar = progress.Progress("docking, long probe")
        sc = presets.paper_long().with_values({"probe.links": 3})
        simulate_docking(sc, SimulationOptions(time_limit=4.0, output_step=1e-4), progress=bar)
        bar.close()
        with progress.stage("figures"):
            pass
        line = progress.summary(write=True)
    finally:
        progress.disable()
    text = out.getvalue()
    lines = text.splitlines()
    assert lines[0] == "casadock: docking, long probe ..."
    assert bar.fraction == 1.0  # docked at 0.8 s of the 4 s limit: complete all the same
    assert "docking, long probe ... 100 %, done in" in text
    assert "figures ... 100 %, done in" in text
    assert lines[-1] == line and line.startswith("casadock: 2 stages in")
    # throttled: at most one line per 10 % (the run calls back 40 times)
    assert sum("docking, long probe ..." in ln for ln in lines) <= 12


def test_progress_failed_stage_and_default_silence():
    out = io.StringIO()
    progress.disable()  # the default, whatever an earlier `casadock` main() enabled
    quiet = progress.Progress("quiet", stream=out)  # not enabled, not a terminal: silent
    quiet(1, 2)
    quiet.close()
    assert out.getvalue() == ""
    loud = progress.Progress("work", enabled=True, stream=out)
    try:
        try:
            loud(3, 10)
            raise RuntimeError("boom")
        finally:
            loud.close()
    except RuntimeError:
        pass
    assert "work ... failed after" in out.getvalue() and loud.fraction < 1.0


def test_cli_modes_paper_printed_gives_the_reports_table_2(capsys):
    assert main(["modes", "--convention", "paper-printed", "--lengths", "5:10:1", "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["convention"] == "paper-printed"
    runs = reproduce.table2_spectra()
    label = next(k for k, v in reproduce.TABLE2_VARIANTS.items() if v == "paper-printed")
    report = runs[label]
    assert [r["length_m"] for r in obj["rows"]] == list(reproduce.PAPER_TABLE2_LENGTHS)
    for row, s in zip(obj["rows"], report, strict=True):
        assert row["omega_rad_s"] == [float(w) for w in s.omega]
    table, worst = reproduce.table2_markdown(runs)
    assert worst < 5e-3
    for i in range(3):
        line = next(ln for ln in table.splitlines() if ln.startswith(f"| {i + 1} | {label} |"))
        assert line == f"| {i + 1} | {label} | " + " | ".join(f"{r['omega_rad_s'][i]:.4g}" for r in obj["rows"]) + " |"


@pytest.mark.slow
def test_dock_out_writes_the_new_figures_and_animate_needs_out(tmp_path, capsys, monkeypatch):
    from functools import partial

    from casadock.report import sketch

    # a few frames: what is tested is that the command writes an animation, not its length
    monkeypatch.setattr(sketch, "docking_animation", partial(sketch.docking_animation, frames=6))
    assert main(["dock", "--links", "2", "--time-limit", "0.05", "--out", str(tmp_path), "--animate",
                 "--json"]) == 0
    json.loads(capsys.readouterr().out)
    for name in ("system_sketch.png", "docking_snapshots.png", "fig7_tug_angular_acceleration.png"):
        _png(tmp_path / name)
    with Image.open(tmp_path / "docking.gif") as im:
        assert im.n_frames > 1
    assert main(["dock", "--links", "2", "--animate"]) == 2
    assert "--out" in capsys.readouterr().err


@pytest.mark.slow
def test_spatial_dock_out_writes_its_history_and_scene_and_the_animation_has_frames(tmp_path, capsys):
    """The history's header names every column of its rows; the scene is a picture; the probe
    in it is the model's geometry: straight at the start, its root `reach` behind the tip."""
    from casadock.report import scene3d
    from casadock.simulate.spatial_docking import simulate_spatial_docking

    out = tmp_path / "out"
    assert main(["dock", "--model", "spatial", "--links", "2", "--time-limit", "0.15", "--set",
                 "initial.offset_z=0.4", "--out", str(out)]) == 0
    header, *rows = (out / "docking_long.csv").read_text().splitlines()
    assert len(header.split(",")) == len(rows[0].split(",")) == 1 + (14 + 3 * 2) + (12 + 3 * 2) + 3 + 1 + 3 + 3
    with Image.open(out / "scene_3d.png") as im:
        assert im.size[0] > 800
    scenario = presets.paper_long().with_values({"probe.links": 2, "initial.offset_z": 0.4})
    result = simulate_spatial_docking(scenario, SimulationOptions(time_limit=0.1))
    probe, _, _, tip = scene3d._geometry(result)
    assert np.allclose(tip[0], [-2.5, 1.0, 0.4]) and np.allclose(probe[0][:, 0], tip[0] - [10.0, 0.0, 0.0])
    gif = scene3d.spatial_animation(result, tmp_path / "a.gif", frames=4)
    with Image.open(gif) as im:
        assert im.n_frames == 4
    assert not list(tmp_path.glob(".*.tmp*"))
