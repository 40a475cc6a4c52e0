"""``casadock dock``: simulate the docking stage (Fig. 7)."""

from __future__ import annotations


from ..params.presets import CASES, probe_label
from .. import progress
from ..model import check_start
from ..progress import Progress
from ..report.histories import FORMATS, write_docking_history, write_spatial_docking_history
from ..report.provenance import provenance, write_metadata
from ..simulate import INTEGRATORS, SimulationOptions, simulate_docking
from ..simulate.spatial_docking import check_spatial_start, simulate_spatial_docking
from ..params import ParameterError
from .common import (add_scenario_options, emit_json, naming_flags, output_dir, path_arg, refuse_case_with_compare,
                     run_names, scenario_and_sources)


#: the docking models: the planar one (the paper's) and the spatial one (docs/design.md)
MODELS = ("planar", "spatial")


def register(ap) -> None:
    add_scenario_options(ap)
    ap.add_argument("--model", choices=MODELS, default="planar",
                    help="planar (the paper's) or spatial (a tumbling, nutating debris; a probe that bends in "
                    "two planes and twists) [%(default)s]")
    ap.add_argument("--compare", action="store_true", help="run both probes (long and short)")
    ap.add_argument("--integrator", choices=INTEGRATORS, default=SimulationOptions.integrator,
                    help="CasADi integrator plugin [%(default)s]")
    ap.add_argument("--time-limit", type=float, default=SimulationOptions.time_limit, metavar="S",
                    help="give up after this many seconds of simulated time [%(default)s]")
    ap.add_argument("--compiled", action="store_true",
                    help="insist on the simulation compiled to C (erk only; the default wherever a C compiler "
                    "exists: about a second once per machine and set of settings, then several times as fast, "
                    "the same numbers)")
    ap.add_argument("--json", action="store_true", help="print exactly one JSON object")
    ap.add_argument("--out", type=path_arg, metavar="DIR",
                    help="write the time histories (CSV), Fig. 7, the loads (contact force and root bending "
                    "moment), the system sketch and the probe-shape snapshots (PNG) here; with --model spatial, the history (every 10th output point and every "
                    "point in contact) and the 3-D scene at first contact and at the end; metadata.json: the "
                    "scenario, the options, the version and the generated model's hash")
    ap.add_argument("--stride", type=int, default=None, metavar="K",
                    help="--out's histories: every K-th output point (10 us apart) and every point in contact "
                    "[planar 1, spatial 10]")
    ap.add_argument("--format", choices=FORMATS, default="csv",
                    help="--out's histories: CSV text, or numpy's compressed .npz (one array per column) [%(default)s]")
    ap.add_argument("--animate", action="store_true",
                    help="also write an animated GIF of each run into --out (a few hundred frames; the long "
                    "probe's took 34 s at a load of 3, longer on a busier machine)")
    ap.set_defaults(func=run)


def options(args) -> SimulationOptions:
    """The simulation's settings of ``casadock dock``'s flags (also ``casadock sweep dock``'s)."""
    return SimulationOptions(integrator=args.integrator, time_limit=args.time_limit,
                             compiled=True if args.compiled else None)


def simulation(model: str):
    """The docking simulation of ``model``: simulate_docking (planar) or simulate_spatial_docking."""
    return simulate_spatial_docking if model == "spatial" else simulate_docking


def generated_names(model: str, scenarios) -> list[str]:
    """The generated modules the docking runs of ``scenarios`` evaluate (planar: a probe with a
    profile runs the profiled chain's, docs/design.md)."""
    if model == "spatial":
        return ["spatial_docking"]
    return sorted({f"docking{'_profiled' if sc.probe.profile is not None else ''}_n{sc.probe.links}"
                   for sc in scenarios})


@naming_flags
def run(args) -> int:
    if args.animate and args.out is None:
        raise ParameterError("--animate writes a GIF into --out DIR: give --out")
    if args.stride is not None and not 1 <= args.stride <= 10**6:
        raise ParameterError(f"--stride = {args.stride} is out of range: must be >= 1 and <= 1000000")
    refuse_case_with_compare(args)
    cases = CASES if args.compare else (args.case,)
    check = check_spatial_start if args.model == "spatial" else check_start
    simulate = simulation(args.model)
    built = {c: scenario_and_sources(args, c, args.model) for c in cases}
    scenarios = {c: check(sc) for c, (sc, _) in built.items()}  # before any stage line
    names = run_names(scenarios)
    opts = options(args)
    out = output_dir(args.out)
    stride = args.stride or (10 if args.model == "spatial" else 1)  # spatial: its state is three times as wide
    write = write_spatial_docking_history if args.model == "spatial" else write_docking_history
    results, files = {}, []
    for c, sc in scenarios.items():
        name = names[c]
        bar = Progress(f"dock: {probe_label(sc)}, {sc.probe.links} links" + (", spatial" if args.model == "spatial" else ""))
        try:
            results[name] = simulate(sc, opts, progress=bar)
        finally:
            bar.close()
        if out:
            files.append(f"docking_{name}.{args.format}")
            write(results[name], out / files[-1], stride=stride, fmt=args.format)
    prov = provenance("dock", args, {names[c]: sc for c, sc in scenarios.items()} if args.compare else scenarios[args.case],
                      {names[c]: src for c, (_, src) in built.items()} if args.compare else built[args.case][1],
                      generated_names(args.model, scenarios.values()))
    if out and args.model == "spatial":
        from ..report import scene3d  # matplotlib: only for a command that draws

        for name, r in results.items():
            suffix = f"_{name}" if args.compare else ""
            with progress.stage(f"dock: the 3-D scene, {probe_label(r.scenario)}"):
                files.append(f"scene_3d{suffix}.png")
                scene3d.spatial_scene(r, out / files[-1])
            if args.animate:
                with progress.stage(f"dock: animation, {probe_label(r.scenario)}"):
                    files.append(f"docking_3d{suffix}.gif")
                    scene3d.spatial_animation(r, out / files[-1])
    elif out:
        from ..report import plots, sketch  # matplotlib: only for a command that draws

        with progress.stage("dock: figures"):
            files += ["fig7_tug_angular_acceleration.png", "docking_loads.png"]
            plots.tug_angular_acceleration(results, out / files[-2])
            plots.docking_loads(results, out / files[-1])
            for name, r in results.items():
                suffix = f"_{name}" if args.compare else ""
                files += [f"system_sketch{suffix}.png", f"docking_snapshots{suffix}.png"]
                sketch.system_sketch(r.scenario, out / files[-2])
                sketch.docking_snapshots(r, out / files[-1])
        if args.animate:
            for name, r in results.items():
                with progress.stage(f"dock: animation, {probe_label(r.scenario)}"):
                    files.append(f"docking{f'_{name}' if args.compare else ''}.gif")
                    sketch.docking_animation(r, out / files[-1])
    if out:
        write_metadata(out, {**prov, "summary": _json(args, results)}, files)
    progress.summary(write=True, extra="; ".join(
        f"{name}: {r.summary.outcome}, peak {r.summary.peak_tug_angular_acceleration_deg_s2:.0f} deg/s^2"
        for name, r in results.items()))
    if args.json:
        emit_json({**_json(args, results), "provenance": prov})
        return 0
    for name, r in results.items():
        s = r.summary
        label = f"{name:5s} probe" if name in CASES else probe_label(r.scenario)
        print(f"{label}: {s.outcome}"
              + (f" at t = {s.t_dock_s:.4f} s" if s.docked else "")
              + f"; peak tug angular acceleration {s.peak_tug_angular_acceleration_deg_s2:.1f} deg/s^2; "
              f"peak contact force {s.peak_contact_force_N:.0f} N over {s.contacts} contacts "
              f"({s.wall_s:.1f} s wall)")
    if out:
        print(f"wrote {args.out}/")
    return 0


def _json(args, results: dict) -> dict:
    """The summary object of ``--json``: one run's summary, or with --compare each run's under
    its name and the ratio of the second's peak to the first's (``peak_ratio_short_to_long``
    for the paper's probes)."""
    if not args.compare:
        return next(iter(results.values())).summary.to_json()
    obj = {name: r.summary.to_json() for name, r in results.items()}
    (a, ra), (b, rb) = results.items()
    peak_a, peak_b = ra.summary.peak_tug_angular_acceleration_deg_s2, rb.summary.peak_tug_angular_acceleration_deg_s2
    obj[f"peak_ratio_{b}_to_{a}"] = peak_b / peak_a if peak_a > 0 else None
    return obj
