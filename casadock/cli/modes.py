"""``casadock modes``: natural frequencies of the probe with its tip bodies (Table 2, Figs. 8-12)."""

from __future__ import annotations

import math

from ..analyse import modes
from ..errors import NumericalError
from ..params import ParameterError, presets, require
from ..report.provenance import provenance, write_metadata
from .common import emit_json, naming_flags, output_dir, path_arg, scenario_and_sources


def register(ap) -> None:
    ap.add_argument("--model", choices=("planar", "spatial"), default="planar",
                    help="planar (bending in the plane) or spatial (bending, the same in both planes for a round "
                    "probe, and torsion) [%(default)s]")
    ap.add_argument("--lengths", default="5:10:1", metavar="START:STOP:STEP",
                    help="probe lengths [m], STOP included [%(default)s]")
    ap.add_argument("--count", type=int, default=3, metavar="N",
                    help="number of elastic modes (rigid-body modes excluded) [%(default)s]")
    ap.add_argument("--convention", default="physical", metavar="{" + ",".join(modes.VARIANTS) + "}",
                    help="boundary conditions: physical (Hamilton's principle), paper (eqs. 5-6 as "
                    "printed) or paper-printed (eqs. 5-6 and eq. 13's J1/EJ as printed: the paper's "
                    "Table 2, as the report shows it) [%(default)s]")
    ap.add_argument("--scenario", type=path_arg, metavar="FILE.toml", help="TOML file of [section] key = value")
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override one parameter (repeatable). The tip bodies' centres are at the "
                    "probe's ends (nozzle.throat_distance = tug.probe_offset = 0) unless set here")
    ap.add_argument("--json", action="store_true", help="print exactly one JSON object")
    ap.add_argument("--out", type=path_arg, metavar="DIR", help="write the table (CSV) and Figs. 8-12 (PNG) here")
    ap.set_defaults(func=run)


#: Longest probe [m] --lengths accepts: beyond it the boundary problem's scales under- or
#: overflow (1e308 m gave 0.0 rad/s for every mode).
MAX_LENGTH = 1e3
#: Shortest: below it the scales underflow the other way (1e-300 m: the eigenvalues of the
#: Wittrick-Williams count did not converge).
MIN_LENGTH = 1e-3


def parse_lengths(text: str) -> list[float]:
    """``"5:10:1"`` -> [5, 6, ..., 10] [m]; STOP is included when the steps reach it."""
    parts = text.split(":")
    try:
        start, stop, step = (float(v) for v in parts) if len(parts) == 3 else (float(text),) * 2 + (1.0,)
    except ValueError:
        raise ParameterError(f"--lengths expects START:STOP:STEP in m (e.g. 5:10:1), not {text!r}") from None
    if not all(math.isfinite(v) for v in (start, stop, step)):
        raise ParameterError(f"--lengths {text!r}: values must be finite numbers [m]")
    if start < MIN_LENGTH:
        raise ParameterError(f"--lengths START = {start:g} m is out of range: must be >= {MIN_LENGTH:g} m "
                             "(a probe, not a pin)")
    if stop > MAX_LENGTH:
        raise ParameterError(f"--lengths STOP = {stop:g} m is out of range: must be <= {MAX_LENGTH:g} m "
                             "(a probe, not a tether)")
    if stop < start:
        raise ParameterError(f"--lengths STOP = {stop:g} m is out of range: must be >= START = {start:g} m")
    if step <= 0:
        raise ParameterError(f"--lengths STEP = {step:g} m is out of range: must be > 0 m")
    n = int(math.floor((stop - start) / step + 1e-9)) + 1
    if n > 1000:
        raise ParameterError(f"--lengths {text!r} gives {n} lengths: at most 1000")
    # to 12 significant digits (5.3, not 5.300000000000001), never to 12 decimals, which made 1e-300 m 0 m
    return [float(f"{start + i * step:.12g}") for i in range(n)]


#: the source of the values modes sets over the long probe's preset (modes.classic)
CLASSIC_SOURCE = "casadock modes: the tip bodies' centres at the probe's ends (Section 3.2)"


def scenario(args):
    """The scenario ``casadock modes`` computes (the long probe with the tip bodies' centres at
    the probe's ends, then --scenario and --set) and the sources of the values it sets."""
    sc, given = scenario_and_sources(args, model=args.model, base=modes.classic(presets.paper_long()))
    return sc, {**dict.fromkeys(("nozzle.throat_distance", "tug.probe_offset"), CLASSIC_SOURCE), **given}


def generated_names(model: str) -> list[str]:
    """The generated modules ``casadock modes`` evaluates."""
    return ["boundary", "torsion"] if model == "spatial" else ["boundary"]


def check_spectrum(s) -> None:
    """NumericalError unless every frequency of the spectrum ``s`` is positive and finite."""
    if not all(math.isfinite(w) and w > 0 for w in s.omega):
        raise NumericalError(f"the boundary problem's root finding gave omega = "
                             f"{', '.join(f'{w:g}' for w in s.omega)} rad/s at l = {s.length:g} m: not positive "
                             "and finite; likely an extreme parameter (casadock params); try values nearer the "
                             "presets")


def check_options(args) -> None:
    """--convention, --count and --model together (also ``casadock sweep modes``')."""
    if args.convention not in modes.VARIANTS:
        raise ParameterError(f"--convention must be one of {', '.join(modes.VARIANTS)}, not {args.convention!r}")
    require("count", args.count, "1", 1, modes.MAX_COUNT, integer=True, cli="--count")  # the profile's, below
    if args.model == "spatial" and args.convention != "physical":
        raise ParameterError(f"--model spatial takes --convention physical, not {args.convention!r}: the paper's "
                             "printed boundary conditions have no torsion")


@naming_flags
def run(args) -> int:
    check_options(args)
    lengths = parse_lengths(args.lengths)
    sc, sources = scenario(args)
    if sc.probe.profile is not None:
        return run_profiled(args, sc, lengths, sources)
    out = output_dir(args.out)
    vsc, conv = modes.variant(sc, args.convention)
    spectra = modes.spectra(vsc, lengths, args.count, conv)
    for s in spectra:
        check_spectrum(s)
    if out:
        from ..report.reproduce import write_modes_outputs  # matplotlib: only for a command that draws

        files = write_modes_outputs(out, sc, spectra, args.count, args.convention)
    prov = provenance("modes", args, sc, sources, generated_names(args.model))
    if out:
        write_metadata(out, prov, files)
    torsion = None
    if args.model == "spatial":
        from ..analyse.torsion import torsional_frequencies

        torsion = [torsional_frequencies(sc, s.length, args.count) for s in spectra]
    _answer(args, sc, [s.length for s in spectra], [s.omega for s in spectra], torsion,
            {"convention": args.convention}, prov, f"{args.convention} convention")
    if out and not args.json:
        print(f"wrote {args.out}/")
    return 0


def _answer(args, sc, lengths, bending, torsion, keys: dict, prov: dict, what: str) -> None:
    """The frequencies [rad/s] per length: ``--json`` (``keys`` first, a row per length,
    torsion beside bending with --model spatial) or a table, seven significant digits
    (1.000135 rad/s is not "1"); ``what`` names the problem in the table's title."""
    if args.json:
        rows = [{"length_m": L, "omega_rad_s": [float(v) for v in w]} for L, w in zip(lengths, bending)]
        if torsion is not None:
            for row, w in zip(rows, torsion):
                row["torsion_omega_rad_s"] = [float(v) for v in w]
        emit_json({**({"model": "spatial"} if torsion is not None else {}), **keys, "rows": rows,
                   "provenance": prov})
        return
    offsets = (sc.tug.probe_offset, sc.nozzle.throat_distance)
    where = ("tip bodies' centres at the probe's ends" if offsets == (0.0, 0.0) else
             f"tug centre {offsets[0]:g} m behind the root, debris centre {offsets[1]:g} m beyond the tip")
    print(f"Natural frequencies omega_i [rad/s], {what} ({where}); rigid-body modes excluded")
    print(" i " + "".join(f"{f'l={L:g} m':>12s}" for L in lengths))
    for i in range(args.count):
        print(f"{i + 1:2d} " + "".join(f"{w[i]:12.7g}" for w in bending))
    if torsion is not None:
        print("Torsional frequencies [rad/s] (the probe between the tug's and the debris' axial inertias)")
        for i in range(args.count):
            print(f"{i + 1:2d} " + "".join(f"{w[i]:12.7g}" for w in torsion))


def run_profiled(args, sc, lengths: list[float], sources: dict) -> int:
    """``casadock modes`` for a probe of varying cross-section (probe.profile): the deployed
    length l is the part of the profile within l of the tip; the continuum's frequencies
    (casadock.analyse.profile_modes), bending and, with --model spatial, torsion."""
    from ..analyse import profile_modes

    profile = sc.probe.profile
    if args.convention != "physical":
        raise ParameterError(f"--convention {args.convention} and probe.profile: the paper's printed boundary "
                             "conditions are the uniform probe's; a profile takes --convention physical")
    if args.out is not None:
        raise ParameterError("--out and probe.profile: the figures (Figs. 8-12) draw the uniform probe's mode "
                             "shapes; leave --out out for a profile (the table is printed, or --json)")
    if lengths[-1] > sc.probe.length:
        raise ParameterError(f"--lengths STOP = {lengths[-1]:g} m is out of range: with probe.profile, must be "
                             f"<= probe.length = {sc.probe.length:g} m (the deployed part of the profiled probe)")
    bending = [profile_modes.natural_frequencies(sc, L, args.count) for L in lengths]
    torsion = ([profile_modes.torsional_frequencies(sc, L, args.count) for L in lengths]
               if args.model == "spatial" else None)
    for L, w in zip(lengths, bending + (torsion or [])):
        if not all(math.isfinite(v) and v > 0 for v in w):
            raise NumericalError(f"the profiled boundary problem gave omega = {', '.join(f'{v:g}' for v in w)} "
                                 f"rad/s at l = {L:g} m: not positive and finite; likely an extreme parameter "
                                 "(casadock params); try values nearer the presets")
    _answer(args, sc, lengths, bending, torsion, {"convention": "physical", "profile": profile.source},
            provenance("modes", args, sc, sources, models=("profile",)),
            f"the profiled probe ({profile.source}), physical convention; l: the deployed part from the tip")
    return 0
    offsets = (sc.tug.probe_offset, sc.nozzle.throat_distance)
    where = ("tip bodies' centres at the probe's ends" if offsets == (0.0, 0.0) else
             f"tug centre {offsets[0]:g} m behind the root, debris centre {offsets[1]:g} m beyond the tip")
    print(f"Natural frequencies omega_i [rad/s] of the profiled probe ({profile.source}), physical convention "
          f"({where}); rigid-body modes excluded; l: the deployed part from the tip")
    print(" i " + "".join(f"{f'l={L:g} m':>11s}" for L in lengths))
    for i in range(args.count):
        print(f"{i + 1:2d} " + "".join(f"{w[i]:11.4g}" for w in bending))
    if torsion is not None:
        print("Torsional frequencies [rad/s] (the probe between the tug's and the debris' axial inertias)")
        for i in range(args.count):
            print(f"{i + 1:2d} " + "".join(f"{w[i]:11.4g}" for w in torsion))
    return 0
