"""``casadock params``: every parameter with its value, unit, valid range and source."""

from __future__ import annotations

from ..params import iter_parameters, range_text
from ..params.profile import PROPERTIES, TUBE
from ..params.scenario import PROFILED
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
    profile = scenario.probe.profile
    if args.json:
        out = {"case": args.case, "parameters": rows}
        if profile is not None:
            out["profile"] = profile_json(profile)
        emit_json(out)
        return 0
    w = max(len(r["name"]) for r in rows)
    print(f"# case: {args.case}")
    print(f"{'parameter':<{w}}  {'value':>10}  {'unit':<8}  {'valid range':<18}  source")
    for r in rows:
        value = "unset" if r["value"] is None else f"{r['value']:g}"
        if profile is not None and r["name"] in PROFILED:
            value = "profile"  # the profile's stations give it (below)
        print(f"{r['name']:<{w}}  {value:>10}  {r['unit']:<8}  {r['range']:<18}  {r['source']}")
    if profile is not None:
        print_profile(profile)
    return 0


def profile_json(profile) -> dict:
    """The profile's stations and their properties, with units and sources, as JSON."""
    out = {"source": profile.source, "form": profile.form, "torsion_source": profile.torsion_source,
           "units": {"distance_from_tip": "m", **{k: u for k, u, _ in PROPERTIES + (TUBE if profile.form == "tube" else ())}},
           "distance_from_tip": list(profile.distance_from_tip),
           **{k: list(getattr(profile, k)) for k, _, _ in PROPERTIES}}
    if profile.form == "tube":
        out.update({k: list(getattr(profile, k)) for k, _, _ in TUBE})
        m = profile.material
        out["material"] = {"youngs_modulus": m.youngs_modulus, "shear_modulus": m.shear_modulus, "density": m.density}
        out["units"]["material"] = {"youngs_modulus": "Pa", "shear_modulus": "Pa", "density": "kg/m^3"}
    return out


def print_profile(profile) -> None:
    """The profile as a table of stations (properties linear between them)."""
    print()
    print(f"# probe.profile ({profile.form} form; linear between stations; a step: two stations at one distance)")
    print(f"#   source: {profile.source}")
    print(f"#   torsion: {profile.torsion_source}")
    if profile.form == "tube":
        m = profile.material
        print(f"#   probe.material: youngs_modulus {m.youngs_modulus:g} Pa, shear_modulus {m.shear_modulus:g} Pa, "
              f"density {m.density:g} kg/m^3 (exact annulus at each station)")
    columns = [("distance_from_tip", "m")] + [(k, u) for k, u, _ in (TUBE if profile.form == "tube" else ())]
    columns += [(k, u) for k, u, _ in PROPERTIES]
    heads = [f"{k} [{u}]" for k, u in columns]
    print("  ".join(f"{h:>{max(len(h), 12)}}" for h in heads))
    for row in zip(*(getattr(profile, k) for k, _ in columns)):
        print("  ".join(f"{v:>{max(len(h), 12)}.6g}" for v, h in zip(row, heads)))
