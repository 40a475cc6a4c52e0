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
from .common import add_scenario_options, check_workers, emit_json, naming_flags, output_dir, path_arg, planar_only, refuse_case_with_compare, set_values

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
                    help="write the samples and outcomes (CSV) and the success-probability map (PNG) here")
    ap.set_defaults(func=run)


def _split_inputs(args):
    """Scenario values and Monte Carlo distributions from --scenario and --set, kept apart."""
    scenario_values: dict = {}
    mc_values: dict = {}
    if args.scenario:
        for name, val in read_scenario_file(args.scenario).items():
            if name.startswith(SECTION + "."):
                mc_values[name[len(SECTION) + 1:]] = val
            else:
                scenario_values[name] = val
    for name, val in set_values(args.set, args.links).items():
        if name.startswith(SECTION + "."):
            mc_values[name[len(SECTION) + 1:]] = val
        else:
            scenario_values[name] = val
    return scenario_values, uncertainty_from(mc_values), mc_values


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
    values, uncertainty, distributions = _split_inputs(args)
    spatial = args.model == "spatial"
    if not spatial:
        planar_only(dict.fromkeys(values, "--set or the scenario file"))
        extra = [q for q, _, _ in SPATIAL_QUANTITIES if any(k == q or k.startswith(q + "_") for k in distributions)]
        if extra:
            raise ParameterError(f"montecarlo.{extra[0]} is sampled by the spatial model only: give --model spatial, "
                                 "or leave it out")
    if spatial and args.out is not None:
        raise ParameterError("--out with --model spatial: the spatial batch's CSV and map are not written yet; "
                             "use --json")
    refuse_case_with_compare(args)
    cases = presets.CASES if args.compare else (args.case,)
    scenarios = {c: presets.case(c).with_values(values) for c in cases}
    options = SimulationOptions(**{**{f: getattr(MC_OPTIONS, f) for f in MC_OPTIONS.__dataclass_fields__},
                                   "time_limit": args.time_limit})
    out = output_dir(args.out)
    results = {}
    for c, sc in scenarios.items():
        bar = Progress(f"montecarlo {c:5s}")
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
    summaries = {c: r.summary() for c, r in results.items()}
    for c, r in results.items():
        _check_completed(c, r)
    if args.json:
        tagged = {c: ({"model": "spatial", **s.to_json()} if spatial else s.to_json()) for c, s in summaries.items()}
        if args.compare:
            obj = dict(tagged)
            obj["paired_long_vs_short"] = paired(results["long"], results["short"]).to_json()
            emit_json(obj)
        else:
            emit_json(tagged[args.case])
        return 0
    for c, s in summaries.items():
        lo, hi = s.ci95
        counts = ", ".join(f"{k} {v}" for k, v in s.outcomes.items())
        print(f"{c:5s} probe: P(docked) = {s.success_probability:.3f} (95 % CI {lo:.3f}-{hi:.3f}) over "
              f"{s.samples} samples [{counts}]; {s.runs_per_second:.2f} runs/s")
    if args.compare:
        pr = paired(results["long"], results["short"])
        print(f"paired: only long docked {pr.first_only}, only short docked {pr.second_only} "
              f"(McNemar p = {pr.mcnemar_p:.3g})")
    if out:
        print(f"wrote {args.out}/")
    return 0
