"""``casadock params``: every parameter with its value, unit, valid range and source."""

from __future__ import annotations

from ..params import iter_parameters, range_text
from ..report.provenance import provenance
from .common import add_scenario_options, emit_json, scenario_and_sources


def register(ap) -> None:
    add_scenario_options(ap)
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.set_defaults(func=run)


def run(args) -> int:
    scenario, sources = scenario_and_sources(args)
    # a value set by the scenario file, --set or --links names it as its source
    rows = [dict(name=name, value=value, unit=meta["unit"], range=range_text(meta),
                 source=sources.get(name, meta["source"]), description=meta["doc"])
            for name, value, meta in iter_parameters(scenario)]
    if args.json:
        prov = provenance("params", args, scenario, sources)
        emit_json({"case": args.case, "parameters": rows,
                   "provenance": {k: v for k, v in prov.items() if k != "scenario"}})  # the rows above are it
        return 0
    w = max(len(r["name"]) for r in rows)
    print(f"# case: {args.case}")
    print(f"{'parameter':<{w}}  {'value':>10}  {'unit':<8}  {'valid range':<18}  source")
    for r in rows:
        value = "unset" if r["value"] is None else f"{r['value']:g}"
        print(f"{r['name']:<{w}}  {value:>10}  {r['unit']:<8}  {r['range']:<18}  {r['source']}")
    return 0
