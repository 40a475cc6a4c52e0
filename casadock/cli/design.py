"""``casadock design``: the design study of a probe of varying cross-section.

The probe's length and mass held (the scenario's uniform probe: by default the paper's long
probe, 10 m and 10 kg), a family of profiles (casadock.studies.design): linear tapers of EJ of
root-to-tip ratio ``--ratios``, telescopic probes of two sections with the step at each of
``--steps`` [m from the tip] and each ratio of ``--step-ratios``, and the uniform probe, the
reference. Each member's planar docking and first elastic frequency at the full length and at
half of it run on the executor (``--workers``, ``--backend local|dask``) with progress. It
prints one line per member, the best member of each objective and its gain over the uniform
probe, the Pareto front (the peak bending stress along the probe against the filtered peak
tug angular acceleration of the first contact phase); ``--out DIR`` writes design.csv, design.json, the figure design.png and
metadata.json. ``--retraction`` adds each member's constant-rate retraction from its latched state,
E_vib(T) (left out without it, and said so).
"""

from __future__ import annotations

import csv
import io
import math

from ..atomic import write_text
from ..parallel import BACKENDS
from ..params import ParameterError
from ..params.profile import profile_json
from .. import progress
from ..progress import Progress
from ..report.provenance import provenance, write_metadata
from ..simulate import INTEGRATORS, SimulationOptions
from ..studies.design import (FRONT, RETRACTION_DURATION, best_per_objective, better, family, not_computed,
                              objectives, pareto_front, run_design)
from ..studies.sweep import flatten
from .common import (add_scenario_options, check_workers, emit_json, json_text, naming_flags, output_dir, path_arg,
                     scenario_and_sources)
from .dock import generated_names
from .sweep import result_unit

DEFAULT_RATIOS = "0.0625,0.125,0.25,0.5,1,2,4,8"
DEFAULT_STEP_RATIOS = "0.25,4"
FILES = ["design.csv", "design.json", "design.png"]


def register(ap) -> None:
    add_scenario_options(ap)
    ap.add_argument("--ratios", default=DEFAULT_RATIOS, metavar="R,R,...",
                    help="the tapers' root-to-tip bending stiffness ratios EJ(root)/EJ(tip) [1], each >= 0.01 and "
                    "<= 100; 1 is the uniform probe, always run as the reference [%(default)s]")
    ap.add_argument("--steps", default=None, metavar="S,S,...|none",
                    help="the two-section probes' step stations [m from the tip], each > 0 and < probe.length; "
                    "none: no stepped probe [the quarters of probe.length: 2.5,5,7.5 for 10 m]")
    ap.add_argument("--step-ratios", default=DEFAULT_STEP_RATIOS, metavar="R,R,...",
                    help="the stepped probes' root-to-tip section stiffness ratios [1], each >= 0.01, <= 100, != 1: "
                    "a stepped probe per ratio and station [%(default)s]")
    ap.add_argument("--integrator", choices=INTEGRATORS, default=SimulationOptions.integrator,
                    help="the dockings' CasADi integrator plugin [%(default)s]")
    ap.add_argument("--time-limit", type=float, default=SimulationOptions.time_limit, metavar="S",
                    help="each docking gives up after this many seconds of simulated time [%(default)s]")
    ap.add_argument("--workers", type=int, default=1, metavar="K",
                    help="worker processes (local) or LocalCluster workers (dask) for the members [%(default)s]")
    ap.add_argument("--backend", default="local", metavar="{" + ",".join(BACKENDS) + "}",
                    help="local: this machine's process pool; dask: dask.distributed [%(default)s]")
    ap.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler address; default: a LocalCluster")
    ap.add_argument("--retraction", action="store_true",
                    help="also E_vib(T) of each member's constant-rate retraction from its latched state, L to L/2 in "
                    f"{RETRACTION_DURATION:g} s (about a minute a member at n = 10) [off]")
    ap.add_argument("--json", action="store_true", help="print exactly one JSON object: every member's row and the answer")
    ap.add_argument("--out", type=path_arg, metavar="DIR",
                    help="write design.csv, design.json, design.png and metadata.json here")
    ap.set_defaults(func=run)


def _numbers(flag: str, text: str, unit: str) -> list[float]:
    """The comma-separated numbers of ``flag``; ParameterError in one line otherwise."""
    items = [t.strip() for t in text.split(",")]
    if not any(items):
        raise ParameterError(f"{flag}: the list is empty; give numbers A,B,C [{unit}]")
    out = []
    for t in items:
        try:
            value = float(t)
        except ValueError:
            value = math.nan
        if not math.isfinite(value):
            raise ParameterError(f"{flag}: {t!r} is not a finite number [{unit}]")
        out.append(value)
    return out


def _steps(args, length: float) -> list[float]:
    if args.steps is None:
        return [length / 4, length / 2, 3 * length / 4]
    if args.steps.strip().lower() == "none":
        return []
    return _numbers("--steps", args.steps, "m")


def _check(args) -> None:
    if args.backend not in BACKENDS:
        raise ParameterError(f"--backend must be one of {', '.join(BACKENDS)}, not {args.backend!r}")
    if args.scheduler and args.backend != "dask":
        raise ParameterError("--scheduler needs --backend dask")
    check_workers(args.workers)


@naming_flags
def run(args) -> int:
    from ..model import check_start

    _check(args)
    options = SimulationOptions(integrator=args.integrator, time_limit=args.time_limit)  # checks itself
    base, sources = scenario_and_sources(args, args.case, "planar")
    ratios = _numbers("--ratios", args.ratios, "1")
    members = family(base, ratios, _steps(args, base.probe.length), _numbers("--step-ratios", args.step_ratios, "1"))
    for m in members:  # every member checked before any is run
        try:
            check_start(m.scenario)
        except ParameterError as exc:
            raise ParameterError(f"design member {m.name}: {exc}") from None
    out = output_dir(args.out)
    bar = Progress(f"design: {len(members)} profiles, {base.probe.links} links")
    try:
        results = run_design(members, options, args.workers, args.backend, args.scheduler, progress=bar,
                             retraction=args.retraction)
    finally:
        bar.close()
    front = pareto_front(results)
    best = best_per_objective(members, results)
    rows = [{"member": i, "name": m.name, "kind": m.kind, "root_to_tip_ratio": m.ratio, "step_from_tip_m": m.step_m,
             "pareto": i in front, "profile": profile_json(m.scenario.probe.profile) if m.scenario.probe.profile else None,
             "results": r} for i, (m, r) in enumerate(zip(members, results))]
    L = base.probe.length
    retracted = [f"retraction_profiled_n{base.probe.links}", f"retraction_n{base.probe.links}"] if args.retraction else []
    prov = provenance("design", args, base, sources,
                      sorted(generated_names("planar", [m.scenario for m in members]) + ["profile"] + retracted))
    obj = {"command": "design", "length_m": L, "mass_kg": base.probe.mass_per_length * L,
           "frequency_lengths_m": [L, L / 2], "objectives": [{"key": k, "sense": s, "unit": u, "words": w}
                                                            for k, s, u, w in objectives(args.retraction)],
           "front_objectives": list(FRONT), "rows": rows, "pareto_front": [members[i].name for i in front],
           "best": best, "not_computed": not_computed(args.retraction), "provenance": prov}
    text = json_text(obj)  # checked whole before anything is written
    if out:
        from ..report.plots import design_figure  # matplotlib: only for a command that draws

        write_text(out / "design.json", text + "\n")
        write_text(out / "design.csv", _csv(rows))
        design_figure(rows, best, out / "design.png")
        write_metadata(out, prov, FILES)
    if args.json:
        emit_json(obj)
    else:
        _print(rows, best, L, args.retraction)
        if out:
            print(f"wrote {args.out}/")
    failed = [r for r in rows if "failure" in r["results"]]
    if failed:
        progress.say(f"casadock design: numerical failure: {len(failed)} of {len(rows)} members failed (first, "
              f"{failed[0]['name']}: {failed[0]['results']['failure']})")
        return 3
    return 0


def _csv(rows: list[dict]) -> str:
    """design.csv: one line per member, its definition and every result (units in the headers,
    ``name [unit]``; the profile's stations are in design.json)."""
    inputs = [("member", "1"), ("name", "-"), ("kind", "-"), ("root_to_tip_ratio", "1"),
              ("step_from_tip_m", "m"), ("pareto", "-")]
    flat = [flatten(r["results"]) for r in rows]
    keys: dict[str, str] = {}
    for f in flat:
        for k, v in f.items():
            if k not in keys or v is not None:
                keys.setdefault(k, result_unit(k, v))
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([f"{k} [{u}]" for k, u in inputs] + [f"{k} [{u}]" for k, u in keys.items()])
    for r, f in zip(rows, flat):
        cells = [r[k] for k, _ in inputs] + [f.get(k) for k in keys]
        w.writerow(["" if c is None else repr(c) if isinstance(c, float) else c for c in cells])
    return buf.getvalue()


def _print(rows: list[dict], best: list[dict], length: float, retraction: bool) -> None:
    """One line per member, then the best per objective against the uniform probe."""
    head = ["profile", "peak accel [deg/s^2]", "filtered [deg/s^2]", "1st phase [deg/s^2]", "root moment [N m]",
            "root stress [N m]", "stress [N m]", f"f1 {length:g} m [Hz]", f"f1 {length / 2:g} m [Hz]"]
    head += ["E_vib(T) [J]"] * retraction + ["front"]
    keys = [k for k, *_ in objectives(retraction)]
    widths = [max(13, len(h)) for h in head]
    widths[0] = max(len(r["name"]) for r in rows)
    print("  ".join(f"{h:>{w}}" for h, w in zip(head, widths)))
    for r in rows:
        res = r["results"]
        if "failure" in res:
            cells = [r["name"], "failed"] + [""] * (len(head) - 2)
        else:
            cells = [r["name"]] + [f"{res[k]:.4g}" if k in res else "-" for k in keys] + ["*" if r["pareto"] else
                                                                   "" if res["docked"] else "not docked"]
        print("  ".join(f"{c:>{w}}" for c, w in zip(cells, widths)))
    if not best:
        print("best: none ranked, no member docked (within --time-limit) without a failure")
    for b in best:
        gain = b["gain_over_uniform_percent"]
        print(f"best {b['words']}: {b['best']}, {b['value']:.4g} {b['unit']}"
              + ("" if gain is None else f" against the uniform probe's {b['uniform']:.4g}: {better(gain)}"))
    print("root stress, stress: the peak bending stress at the root, and at the chain's joints along the probe, "
          "as the moment on the uniform probe's section, M (EJ0/EJ)^(2/3); front: not beaten in both the first "
          "contact phase's filtered acceleration and the stress along the probe")
    for key, why in not_computed(retraction).items():
        print(f"not computed: {key}: {why}")
