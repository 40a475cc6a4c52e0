"""``casadock montecarlo``: docking success probability over initial-condition uncertainty.

Distributions (see :mod:`casadock.studies.montecarlo`) come from a ``[montecarlo]`` table in the
``--scenario`` file and from ``--set montecarlo.QUANTITY=SPEC`` (``normal(0, 0.6)``,
``uniform(-20, 20)``, a number, or one field: ``--set montecarlo.offset_sd=0.3``); every
other section and ``--set`` is the scenario's, as for ``casadock dock``.
"""

from __future__ import annotations


from ..parallel import BACKENDS
from ..errors import NumericalError
from ..params import ParameterError, presets, read_scenario_file
from ..progress import Progress
from ..simulate import SimulationOptions
from ..params.uncertainty import SPATIAL_QUANTITIES, uncertainty_from
from ..report.montecarlo import csv_text, paired
from ..studies.montecarlo import MC_OPTIONS, run_montecarlo
from ..atomic import write_text
from ..report.provenance import provenance, write_metadata
from .common import run_names, add_scenario_options, check_workers, emit_json, naming_flags, output_dir, path_arg, planar_only, refuse_case_with_compare, set_values

SECTION = "montecarlo"


def register(ap) -> None:
    add_scenario_options(ap)
    ap.add_argument("--model", choices=("planar", "spatial"), default="planar",
                    help="planar, or spatial: also samples the offset out of the plane, the debris' spin and "
                    "the direction of its tumble, the tug's pitch [%(default)s]")
    ap.add_argument("--compare", action="store_true",
                    help="run both probes (long and short) over the same samples")
    ap.add_argument("--samples", type=int, default=100, metavar="N", help="number of samples [%(default)s]")
    ap.add_argument("--seed", type=int, default=0, metavar="S", help="random seed [%(default)s]")
    ap.add_argument("--workers", type=int, default=1, metavar="K",
                    help="worker processes (local) or LocalCluster workers (dask) [%(default)s]")
    ap.add_argument("--backend", default="local", metavar="{" + ",".join(BACKENDS) + "}",
                    help="local: this machine's process pool; dask: dask.distributed [%(default)s]")
    ap.add_argument("--scheduler", metavar="ADDRESS",
                    help="Dask scheduler address (tcp://host:8786); default: a LocalCluster")
    ap.add_argument("--time-limit", type=float, default=MC_OPTIONS.time_limit, metavar="S",
                    help="simulated time before a run is a timeout [%(default)s]")
    ap.add_argument("--json", action="store_true", help="print exactly one JSON object")
    ap.add_argument("--out", type=path_arg, metavar="DIR",
                    help="write the samples and outcomes (CSV), the success-probability map and the docked runs' "
                    "peak loads (PNG) here")
    ap.set_defaults(func=run)


def _split_inputs(args):
    """Scenario values and Monte Carlo distributions from --scenario and --set, kept apart, and
    the source of each scenario value (the file's path, --set or --links)."""
    scenario_values: dict = {}
    mc_values: dict = {}
    sources: dict = {}
    if args.scenario:
        for name, val in read_scenario_file(args.scenario).items():
            if name.startswith(SECTION + "."):
                mc_values[name[len(SECTION) + 1:]] = val
            else:
                scenario_values[name], sources[name] = val, str(args.scenario)
    for name, val in set_values(args.set, args.links).items():
        if name.startswith(SECTION + "."):
            mc_values[name[len(SECTION) + 1:]] = val
        else:
            scenario_values[name] = val
            sources[name] = "--links" if name == "probe.links" and args.links is not None else "--set"
    return scenario_values, uncertainty_from(mc_values), mc_values, sources


def _check_completed(case: str, result) -> None:
    """NumericalError (exit 3) when no sample's simulation completed and some failed: a success
    probability of 0 over failed runs is no answer. A batch whose every start is outside the
    nozzle completes no run either, and is bad input (exit 2)."""
    counts = result.counts()
    completed = sum(r.simulated_outcome is not None and r.outcome != "failed" for r in result.runs)
    if completed:
        return
    if counts["failed"]:
        rest = result.samples - counts["failed"]
        others = f", and the other {rest} started outside the nozzle" if rest else ""
        raise NumericalError(f"montecarlo {case} probe: no run completed: the integrator failed in {counts['failed']} "
                             f"of {result.samples} samples{others}; likely an extreme parameter (casadock params); "
                             "try values nearer the presets")
    raise ParameterError(f"montecarlo {case} probe: no run completed: every one of the {result.samples} samples "
                         "starts outside the nozzle; narrow montecarlo.offset (or offset_z) or widen nozzle.exit_radius")


@naming_flags
def run(args) -> int:
    if args.backend not in BACKENDS:
        raise ParameterError(f"--backend must be one of {', '.join(BACKENDS)}, not {args.backend!r}")
    if args.scheduler and args.backend != "dask":
        raise ParameterError("--scheduler needs --backend dask")
    if args.samples < 1:
        raise ParameterError(f"--samples must be >= 1, not {args.samples}")
    if args.seed < 0:  # before any stage line (draw_samples checks it too, for the API)
        raise ParameterError(f"--seed must be an integer >= 0, not {args.seed}")
    check_workers(args.workers)
    if not (args.time_limit > 0 and args.time_limit <= 1e4):
        raise ParameterError(f"--time-limit = {args.time_limit:g} s is out of range: must be > 0 and <= 10000 s")
    values, uncertainty, distributions, sources = _split_inputs(args)
    spatial = args.model == "spatial"
    if not spatial:
        planar_only(dict.fromkeys(values, "--set or the scenario file"))
        extra = [q for q, _, _ in SPATIAL_QUANTITIES if any(k == q or k.startswith(q + "_") for k in distributions)]
        if extra:
            raise ParameterError(f"montecarlo.{extra[0]} is sampled by the spatial model only: give --model spatial, "
                                 "or leave it out")
    refuse_case_with_compare(args)
    cases = presets.CASES if args.compare else (args.case,)
    scenarios = {c: presets.case(c).with_values(values) for c in cases}
    names = run_names(scenarios)
    scenarios = {names[c]: sc for c, sc in scenarios.items()}
    options = SimulationOptions(**{**{f: getattr(MC_OPTIONS, f) for f in MC_OPTIONS.__dataclass_fields__},
                                   "time_limit": args.time_limit})
    out = output_dir(args.out)
    results = {}
    for c, sc in scenarios.items():
        bar = Progress(f"montecarlo {c:5s}" if c in presets.CASES else f"montecarlo, {presets.probe_label(sc)}")
        try:
            results[c] = run_montecarlo(sc, args.samples, args.seed, uncertainty, options, workers=args.workers,
                                        backend=args.backend, scheduler=args.scheduler, progress=bar,
                                        model=args.model)
        finally:
            bar.close()
        if out:
            write_text(out / f"montecarlo_{c}.csv", csv_text(results[c]))
    if out:
        from ..report import plots  # matplotlib: only for a command that draws

        plots.success_probability_map(results, out / "success_map.png")
        plots.montecarlo_loads(results, out / "montecarlo_loads.png")
    summaries = {c: r.summary() for c, r in results.items()}
    models = ["spatial_docking"] if spatial else sorted({f"docking_n{sc.probe.links}" for sc in scenarios.values()})
    prov = provenance("montecarlo", args, scenarios if args.compare else scenarios[next(iter(scenarios))],
                      dict.fromkeys(scenarios, sources) if args.compare else sources, models)
    prov["distributions"] = uncertainty.describe(spatial)
    if out:
        write_metadata(out, prov, [f"montecarlo_{c}.csv" for c in results] + ["success_map.png", "montecarlo_loads.png"])
    for c, r in results.items():
        _check_completed(c, r)
    if args.json:
        tagged = {c: ({"model": "spatial", **s.to_json()} if spatial else s.to_json()) for c, s in summaries.items()}
        if args.compare:
            obj = dict(tagged)
            (a, ra), (b, rb) = results.items()
            obj[f"paired_{a}_vs_{b}"] = paired(ra, rb).to_json()
        else:
            obj = next(iter(tagged.values()))
        emit_json({**obj, "provenance": prov})
        return 0
    for c, s in summaries.items():
        lo, hi = s.ci95
        counts = ", ".join(f"{k} {v}" for k, v in s.outcomes.items())
        label = f"{c:5s} probe" if c in presets.CASES else presets.probe_label(scenarios[c])
        print(f"{label}: P(docked) = {s.success_probability:.3f} (95 % CI {lo:.3f}-{hi:.3f}) over "
              f"{s.samples} samples [{counts}]; {s.runs_per_second:.2f} runs/s")
        loads = s.peaks_docked
        if loads.peak_contact_force_N is not None:
            a, f = loads.peak_tug_angular_acceleration_deg_s2, loads.peak_contact_force_N
            print(f"      peak loads over the {s.outcomes.get('docked', 0)} docked runs (median / 95th percentile / "
                  f"largest): tug angular acceleration {a.median:.0f} / {a.p95:.0f} / {a.max:.0f} deg/s^2, "
                  f"contact force {f.median:.0f} / {f.p95:.0f} / {f.max:.0f} N")
    if args.compare:
        (a, ra), (b, rb) = results.items()
        pr = paired(ra, rb)
        print(f"paired: only {a} docked {pr.first_only}, only {b} docked {pr.second_only} "
              f"(McNemar p = {pr.mcnemar_p:.3g})")
    if out:
        print(f"wrote {args.out}/")
    return 0
