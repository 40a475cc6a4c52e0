"""``casadock params``: every parameter with its value, unit, valid range and source."""

from __future__ import annotations

from ..params import iter_parameters, range_text
from .common import add_scenario_options, emit_json, scenario_from


def register(ap) -> None:
    add_scenario_options(ap)
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.set_defaults(func=run)


def run(args) -> int:
    scenario = scenario_from(args)
    rows = [dict(name=name, value=value, unit=meta["unit"], range=range_text(meta),
                 source=meta["source"], description=meta["doc"])
            for name, value, meta in iter_parameters(scenario)]
    if args.json:
        emit_json({"case": args.case, "parameters": rows})
        return 0
    w = max(len(r["name"]) for r in rows)
    print(f"# case: {args.case}")
    print(f"{'parameter':<{w}}  {'value':>10}  {'unit':<8}  {'valid range':<18}  source")
    for r in rows:
        value = "unset" if r["value"] is None else f"{r['value']:g}"
        print(f"{r['name']:<{w}}  {value:>10}  {r['unit']:<8}  {r['range']:<18}  {r['source']}")
    return 0
