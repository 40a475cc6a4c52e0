"""``casadock dock``: simulate the docking stage (Fig. 7)."""

from __future__ import annotations


from ..params.presets import CASES
from .. import progress
from ..model import check_start
from ..progress import Progress
from ..report.histories import write_docking_history, write_spatial_docking_history
from ..simulate import INTEGRATORS, SimulationOptions, simulate_docking
from ..simulate.spatial_docking import check_spatial_start, simulate_spatial_docking
from ..params import ParameterError
from .common import add_scenario_options, emit_json, naming_flags, output_dir, path_arg, refuse_case_with_compare, scenario_from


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
                    help="write the time histories (CSV), Fig. 7, the system sketch and the probe-shape "
                    "snapshots (PNG) here; with --model spatial, the history (every 10th output point and every "
                    "point in contact) and the 3-D scene at first contact and at the end")
    ap.add_argument("--animate", action="store_true",
                    help="also write an animated GIF of each run into --out (a few hundred frames; "
                    "about 10 s each)")
    ap.set_defaults(func=run)


@naming_flags
def run(args) -> int:
    if args.animate and args.out is None:
        raise ParameterError("--animate writes a GIF into --out DIR: give --out")
    refuse_case_with_compare(args)
    cases = CASES if args.compare else (args.case,)
    check = check_spatial_start if args.model == "spatial" else check_start
    simulate = simulate_spatial_docking if args.model == "spatial" else simulate_docking
    scenarios = {c: check(scenario_from(args, c, args.model)) for c in cases}  # before any stage line
    options = SimulationOptions(integrator=args.integrator, time_limit=args.time_limit, compiled=True if args.compiled else None)
    out = output_dir(args.out)
    results = {}
    for c, sc in scenarios.items():
        bar = Progress(f"dock: {c} probe, {sc.probe.links} links" + (", spatial" if args.model == "spatial" else ""))
        try:
            results[c] = simulate(sc, options, progress=bar)
        finally:
            bar.close()
        if out:
            if args.model == "spatial":  # its state is three times as wide: every 10th point, and in contact
                write_spatial_docking_history(results[c], out / f"docking_{c}.csv", stride=10)
            else:
                write_docking_history(results[c], out / f"docking_{c}.csv")
    if out and args.model == "spatial":
        from ..report import scene3d  # matplotlib: only for a command that draws

        for c, r in results.items():
            suffix = f"_{c}" if args.compare else ""
            with progress.stage(f"dock: the 3-D scene, {c} probe"):
                scene3d.spatial_scene(r, out / f"scene_3d{suffix}.png")
            if args.animate:
                with progress.stage(f"dock: animation, {c} probe"):
                    scene3d.spatial_animation(r, out / f"docking_3d{suffix}.gif")
    elif out:
        from ..report import plots, sketch  # matplotlib: only for a command that draws

        with progress.stage("dock: figures"):
            plots.tug_angular_acceleration(results, out / "fig7_tug_angular_acceleration.png")
            for c, r in results.items():
                suffix = f"_{c}" if args.compare else ""
                sketch.system_sketch(r.scenario, out / f"system_sketch{suffix}.png")
                sketch.docking_snapshots(r, out / f"docking_snapshots{suffix}.png")
        if args.animate:
            for c, r in results.items():
                with progress.stage(f"dock: animation, {c} probe"):
                    sketch.docking_animation(r, out / f"docking{f'_{c}' if args.compare else ''}.gif")
    progress.summary(write=True, extra="; ".join(
        f"{c}: {r.summary.outcome}, peak {r.summary.peak_tug_angular_acceleration_deg_s2:.0f} deg/s^2"
        for c, r in results.items()))
    if args.json:
        if args.compare:
            obj = {c: r.summary.to_json() for c, r in results.items()}
            peak = {c: r.summary.peak_tug_angular_acceleration_deg_s2 for c, r in results.items()}
            obj["peak_ratio_short_to_long"] = peak["short"] / peak["long"] if peak["long"] > 0 else None
            emit_json(obj)
        else:
            emit_json(results[args.case].summary.to_json())
        return 0
    for c, r in results.items():
        s = r.summary
        print(f"{c:5s} probe: {s.outcome}"
              + (f" at t = {s.t_dock_s:.4f} s" if s.docked else "")
              + f"; peak tug angular acceleration {s.peak_tug_angular_acceleration_deg_s2:.1f} deg/s^2; "
              f"peak contact force {s.peak_contact_force_N:.0f} N over {s.contacts} contacts "
              f"({s.wall_s:.1f} s wall)")
    if out:
        print(f"wrote {args.out}/")
    return 0
