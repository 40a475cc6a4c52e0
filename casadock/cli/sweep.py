"""``casadock sweep dock|modes|retract``: a trade study in one process.

The command's own options, and ``--set NAME=START:STOP:STEP`` or ``--set NAME=A,B,C`` for each
swept parameter (casadock.studies.sweep); a ``--set`` with a single value is fixed, as for the
command itself. The points (the cartesian product of the swept values) run on the executor
(``--workers``, ``--backend local|dask``), each as the single command would run it, and a
point whose run fails numerically is recorded as such while the others run on.

``--out DIR`` writes ``sweep.csv`` and ``sweep.json`` (one row per point: its swept inputs,
the results, and every parameter of its scenario; units in the CSV's headers, ``name [unit]``,
``[1]`` a dimensionless number, ``[-]`` text or a flag), the figure ``sweep.png`` (``--plot``
against the first swept input, a line per value of the others) and ``metadata.json``.
"""

from __future__ import annotations

import argparse
import csv
import importlib
import io
import json
import re
from dataclasses import dataclass

from ..atomic import write_text
from ..parallel import BACKENDS, run_points
from ..params import ParameterError, Scenario, iter_parameters, parse_assignment
from .. import progress
from ..progress import Progress
from ..report.provenance import provenance, write_metadata
from ..studies.sweep import flatten, grid, parse_axis
from .common import check_workers, emit_json, json_text, naming_flags, output_dir, path_arg, planar_only, set_values

TARGETS = {
    "dock": "docking simulations (casadock dock), one per point",
    "modes": "natural frequencies (casadock modes) at each point's probe.length",
    "retract": "retraction studies (casadock retract: constant or optimal), one per point",
}

#: the result each target's figure draws unless --plot says otherwise (retract: the strategy's)
DEFAULT_PLOT = {"dock": "peak_tug_angular_acceleration_deg_s2", "modes": "omega_rad_s.1",
                "retract": "final_vibration_energy_J"}

#: options of the single commands that a sweep does not take, and why
REFUSED = {
    "compare": ("--compare", "sweep one case (--case), or sweep the probe's parameters"),
    "animate": ("--animate", "a sweep writes no animations"),
    "stride": ("--stride", "a sweep writes no histories"),
    "ensemble": ("--ensemble", "a sweep runs each point once"),
}


# --- the points: each target's figures of one scenario, as the single command computes them ---

@dataclass(frozen=True)
class DockPoint:
    """One docking simulation: ``casadock dock --json``'s summary (with ``model`` spatial, the
    spatial model's)."""

    options: object  # casadock.simulate.SimulationOptions
    model: str = "planar"

    def __call__(self, scenario: Scenario) -> dict:
        from .dock import simulation

        return simulation(self.model)(scenario, self.options).summary.to_json()


@dataclass(frozen=True)
class ModesPoint:
    """The first ``count`` elastic frequencies at the scenario's probe length, as ``casadock
    modes --convention <convention>`` gives them (``omega_rad_s``; with ``model`` spatial also
    ``torsion_omega_rad_s``)."""

    convention: str
    count: int
    model: str = "planar"

    def __call__(self, scenario: Scenario) -> dict:
        from ..analyse import modes
        from .modes import check_spectrum

        vsc, conv = modes.variant(scenario, self.convention)
        (spectrum,) = modes.spectra(vsc, [scenario.probe.length], self.count, conv)
        check_spectrum(spectrum)
        row = {"length_m": spectrum.length, "omega_rad_s": [float(w) for w in spectrum.omega]}
        if self.model == "spatial":
            from ..analyse.torsion import torsional_frequencies

            row["torsion_omega_rad_s"] = [float(w) for w in torsional_frequencies(scenario, spectrum.length,
                                                                                   self.count)]
        return row


@dataclass(frozen=True)
class RetractPoint:
    """One retraction study (``casadock retract --json``'s summary): ``kwargs`` are
    :func:`casadock.studies.retract`'s after the scenario (manoeuvre, strategy, start, problem,
    solver, mode_energy, samples, tolerance). IPOPT's failure, status 3 for ``casadock
    retract``, is the point's ``failure`` beside the summary that says how far it came."""

    kwargs: dict

    def __call__(self, scenario: Scenario) -> dict:
        from ..studies import retract

        study = retract(scenario, **self.kwargs)
        row = study.summary().to_json()
        if study.result is None:
            row["failure"] = f"IPOPT did not solve the retraction's optimal control problem ({row['status']})"
        return row


#: the options the sweep's help leaves out: refused (REFUSED, --format, modes' --lengths), or the
#: ensemble's and the controller's, which a sweep's constant or optimal retraction does not read
HIDDEN = set(REFUSED) | {"format", "lengths", "spread", "plants", "seed", "replan_every", "horizon"}


def register(ap) -> None:
    from . import _Parser  # the command line's parser: one-line errors, status 2

    sub = ap.add_subparsers(dest="target", required=True, metavar="{" + ",".join(TARGETS) + "}",
                            parser_class=_Parser)
    for name, help_line in TARGETS.items():
        p = sub.add_parser(name, help=help_line, conflict_handler="resolve",
                           description=f"casadock sweep {name}: {help_line}; --set NAME=START:STOP:STEP or "
                           "NAME=A,B,C sweeps NAME (the cartesian product of every swept NAME)")
        importlib.import_module(f"{__package__}.{name}").register(p)
        for action in p._actions:  # the single command's options a sweep refuses or ignores: not in its help
            if action.dest in HIDDEN:
                action.help = argparse.SUPPRESS
        p.add_argument("--workers", type=int, default=1, metavar="K",
                       help="worker processes (local) or LocalCluster workers (dask) for the points [%(default)s]")
        p.add_argument("--backend", default="local", metavar="{" + ",".join(BACKENDS) + "}",
                       help="local: this machine's process pool; dask: dask.distributed [%(default)s]")
        p.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler address; default: a LocalCluster")
        p.add_argument("--plot", metavar="RESULT", default=DEFAULT_PLOT[name],
                       help="the result the figure draws against the first swept input [%(default)s"
                       + ("; with --strategy constant, constant_rate_final_vibration_energy_J" if name == "retract"
                          else "") + "]")
        p.add_argument("--json", action="store_true", help="print exactly one JSON object: every point's row")
        p.add_argument("--out", type=path_arg, metavar="DIR",
                       help="write sweep.csv, sweep.json, sweep.png and metadata.json here")
        p.set_defaults(func=run)


def _split_sets(sets: list[str]):
    """(the swept axes, the fixed --set assignments) of the --set list."""
    axes, fixed = [], []
    for text in sets:
        name, value = parse_assignment(text)
        if ":" in value or "," in value:
            axes.append(parse_axis(name, value))
        else:
            fixed.append(text)
    return axes, fixed


def _refuse(args) -> None:
    for dest, (flag, why) in REFUSED.items():
        if getattr(args, dest, None):
            raise ParameterError(f"{flag} is not a sweep's option: {why}")
    if getattr(args, "format", "csv") != "csv":
        raise ParameterError("--format is not a sweep's option: a sweep writes its table as CSV and JSON")
    if args.target == "modes" and args.lengths != "5:10:1":
        raise ParameterError("--lengths is not a sweep's option: sweep --set probe.length=START:STOP:STEP")
    if args.target == "retract" and args.strategy == "mpc":
        raise ParameterError("--strategy mpc is not swept: give --strategy constant or optimal")
    if args.backend not in BACKENDS:
        raise ParameterError(f"--backend must be one of {', '.join(BACKENDS)}, not {args.backend!r}")
    if args.scheduler and args.backend != "dask":
        raise ParameterError("--scheduler needs --backend dask")
    check_workers(args.workers)


def _settings(args, fixed: list[str]):
    """(base scenario, its sources, the point function, the start check, generated modules per
    scenario) of the target, from its own flags with the fixed --set assignments only."""
    single = argparse.Namespace(**{**vars(args), "set": fixed, "workers": 1})
    if args.target == "dock":
        from ..model import check_start
        from ..simulate.spatial_docking import check_spatial_start
        from . import dock
        from .common import scenario_and_sources

        base, sources = scenario_and_sources(single, args.case, args.model)
        check = check_spatial_start if args.model == "spatial" else check_start
        return base, sources, DockPoint(dock.options(single), args.model), check, \
            lambda sc: dock.generated_names(args.model, [sc])
    if args.target == "modes":
        from . import modes

        modes.check_options(single)
        base, sources = modes.scenario(single)
        return base, sources, ModesPoint(args.convention, args.count, args.model), None, \
            lambda sc: modes.generated_names(args.model)
    from . import retract

    base, sources, kwargs = retract.study_settings(single)
    return base, sources, RetractPoint(kwargs), None, lambda sc: retract.generated_names(single, sc.probe.links, sc.probe.profile is not None)


_UNITS = (("_deg_s2", "deg/s^2"), ("_rad_s2", "rad/s^2"), ("_m_s2", "m/s^2"), ("_rad_s", "rad/s"),
          ("_deg_s", "deg/s"), ("_m_s", "m/s"), ("_N_m", "N m"), ("_kg", "kg"), ("_Hz", "Hz"), ("_hz", "Hz"), ("_J", "J"), ("_N", "N"),
          ("_s", "s"), ("_m", "m"), ("_deg", "deg"))


def result_unit(key: str, value) -> str:
    """The unit a result's key names by its suffix (``peak_contact_force_N``: N; ``omega_rad_s.2``:
    rad/s, and the same where this point has None); "1" for another number (a count, a ratio), "-" for
    text or a flag."""
    if isinstance(value, bool) or isinstance(value, str):
        return "-"
    stem = re.sub(r"(\.\d+)+$", "", key)
    return next((unit for suffix, unit in _UNITS if stem.endswith(suffix)), "1")


def _csv(axes, rows: list[dict]) -> str:
    """sweep.csv: point, the swept inputs, the results, the full scenario (module docstring)."""
    flat = [flatten(r["results"]) for r in rows]
    keys: dict[str, str] = {}  # every result's key, in order of appearance, and its unit
    for f in flat:
        for k, v in f.items():
            if k not in keys or v is not None:
                keys.setdefault(k, result_unit(k, v))
    units = {name: meta["unit"] for name, _, meta in iter_parameters(rows[0]["_scenario"])}
    header = (["point"] + [f"{a.name} [{a.unit}]" for a in axes] + [f"{k} [{u}]" for k, u in keys.items()]
              + [f"scenario.{name} [{unit}]" for name, unit in units.items()])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r, f in zip(rows, flat):
        cells = ([r["point"]] + [r["inputs"][a.name] for a in axes] + [f.get(k) for k in keys]
                 + [r["scenario"][name] for name in units])
        w.writerow(["" if c is None else repr(c) if isinstance(c, float) else c for c in cells])
    return buf.getvalue()


def _results_named(args) -> list[str]:
    """The (flattened) result keys a point of the target gives: --plot is checked against them
    before any point runs."""
    from dataclasses import fields

    if args.target == "dock":
        from ..simulate.docking import DockingSummary
        from ..simulate.spatial_docking import SpatialDockingSummary

        return [f.name for f in fields(SpatialDockingSummary if args.model == "spatial" else DockingSummary)]
    if args.target == "modes":
        families = ["omega_rad_s"] + (["torsion_omega_rad_s"] if args.model == "spatial" else [])
        return ["length_m"] + [f"{f}.{k + 1}" for f in families for k in range(args.count)]
    from ..studies.summary import OptimisationSummary, RetractionStudySummary

    return [f.name for cls in (RetractionStudySummary, OptimisationSummary) for f in fields(cls)]


def _check_plot(args, sample: dict) -> str:
    """The --plot result's unit; ParameterError if the results have no such number."""
    flat = flatten(sample)
    value = flat.get(args.plot)
    if args.plot not in flat or isinstance(value, (str, bool)):
        numbers = [k for k, v in flat.items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        raise ParameterError(f"--plot {args.plot!r} is not a numeric result of sweep {args.target}: one of "
                             f"{', '.join(numbers)}")
    return result_unit(args.plot, value)


@naming_flags
def run(args) -> int:
    _refuse(args)
    axes, fixed = _split_sets(args.set)
    if not axes:
        raise ParameterError("casadock sweep needs a swept parameter: --set NAME=START:STOP:STEP or --set NAME=A,B,C")
    fixed_names = set(set_values(fixed, getattr(args, "links", None)))
    for a in axes:
        if a.name in fixed_names:
            how = "--links" if a.name == "probe.links" and getattr(args, "links", None) is not None else "--set"
            raise ParameterError(f"{a.name} is swept and also fixed by {how}: give it once")
    points = grid(axes)
    base, sources, point, check, models = _settings(args, fixed)
    if args.target == "retract" and args.strategy == "constant" and args.plot == DEFAULT_PLOT["retract"]:
        args.plot = "constant_rate_final_vibration_energy_J"  # the constant strategy's own figure
    known = _results_named(args)
    if args.plot not in known:
        raise ParameterError(f"--plot {args.plot!r} is not a result of sweep {args.target}: one of {', '.join(known)}")
    if getattr(args, "model", "planar") == "planar":
        planar_only(dict.fromkeys((a.name for a in axes), "--set"))
    scenarios = []
    for values in points:  # every point checked before any is run
        try:
            sc = base.with_values(values)
            scenarios.append(check(sc) if check else sc)
        except ParameterError as exc:
            shown = ", ".join(f"{k} = {v:g}" for k, v in values.items())
            raise ParameterError(f"sweep point {shown}: {exc}") from None
    out = output_dir(args.out)
    bar = Progress(f"sweep {args.target}: {len(scenarios)} points")
    try:
        results = run_points(point, scenarios, args.workers, args.backend, args.scheduler, progress=bar)
    finally:
        bar.close()
    rows = [{"point": i, "inputs": values, "results": res,
             "scenario": {name: value for name, value, _ in iter_parameters(sc)}, "_scenario": sc}
            for i, (values, res, sc) in enumerate(zip(points, results, scenarios))]
    ok = [r for r in rows if "failure" not in r["results"]]
    unit = _check_plot(args, ok[0]["results"]) if ok else "1"
    swept = {a.name: "swept (--set)" for a in axes}
    prov = provenance(f"sweep {args.target}", args, base, {**sources, **swept},
                      sorted({m for sc in scenarios for m in models(sc)}))
    obj = {"command": f"sweep {args.target}",
           "axes": [{"name": a.name, "unit": a.unit, "values": list(a.values)} for a in axes],
           "rows": [{k: v for k, v in r.items() if k != "_scenario"} for r in rows], "provenance": prov}
    text = json_text(obj)  # checked whole before anything is written
    if out:
        from ..report.plots import sweep_figure  # matplotlib: only for a command that draws

        write_text(out / "sweep.json", text + "\n")
        write_text(out / "sweep.csv", _csv(axes, rows))
        sweep_figure(axes, rows, args.plot, unit, out / "sweep.png")
        write_metadata(out, prov, ["sweep.csv", "sweep.json", "sweep.png"])
    if args.json:
        emit_json(obj)
    else:
        _print(args, axes, rows, unit)
        if out:
            print(f"wrote {args.out}/")
    failed = [r for r in rows if "failure" in r["results"]]
    if failed:
        progress.say(f"casadock sweep: numerical failure: {len(failed)} of {len(rows)} points failed (first, point "
              f"{failed[0]['point']}: {failed[0]['results']['failure']})")
        return 3
    return 0


def _print(args, axes, rows, unit: str) -> None:
    """One line per point: its swept inputs and the --plot result."""
    head = [f"{a.name} [{a.unit}]" for a in axes] + [f"{args.plot} [{unit}]"]
    widths = [max(12, len(h)) for h in head]
    print("  ".join(f"{h:>{w}}" for h, w in zip(head, widths)))
    for r in rows:
        value = flatten(r["results"]).get(args.plot)
        cells = [f"{r['inputs'][a.name]:g}" for a in axes]
        cells.append("failed" if "failure" in r["results"] else json.dumps(value) if not isinstance(value, float)
                     else f"{value:.6g}")
        print("  ".join(f"{c:>{w}}" for c, w in zip(cells, widths)))
