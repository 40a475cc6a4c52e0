"""Options shared by the study subcommands: case, links, --set, --scenario, --json, --out; the
messages of a command's run naming the flags the settings declare."""

from __future__ import annotations

import argparse
import contextlib
import functools
import json
import shutil
import sys
from pathlib import Path

from .. import atomic
from ..errors import NumericalError
from ..parallel import WORKERS_PER_CORE, cores, max_workers
from ..params import presets
from ..params import SPATIAL_ONLY, ParameterError, Scenario, flag_names, parse_assignment, read_scenario_file


def naming_flags(run):
    """``run(args)`` with every message of the layers below naming a setting by the flag it
    declares (``--from``, not ``initial_length``: casadock.params.fields, ``cli``)."""
    @functools.wraps(run)
    def named(args):
        with flag_names():
            return run(args)

    return named


def path_arg(text: str) -> Path:
    """argparse type of a path option: an empty string is not the current directory."""
    if not text.strip():
        raise argparse.ArgumentTypeError("the path is empty")
    return Path(text)


class _Given(argparse.Action):
    """Store the value and note that it was given (``<dest>_given``), so that a flag that
    another one overrides is an error rather than silently ignored."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        setattr(namespace, f"{self.dest}_given", True)


def refuse_case_with_compare(args) -> None:
    """--compare runs both probes: a --case beside it would be ignored."""
    if args.compare and getattr(args, "case_given", False):
        raise ParameterError(f"--case {args.case} and --compare: --compare runs both probes; give one of them")


def add_scenario_options(ap: argparse.ArgumentParser, *, case: bool = True) -> None:
    if case:
        ap.add_argument("--case", choices=presets.CASES, default="long", action=_Given,
                        help="the paper's probe: long flexible (10 m) or short stiff (5 m) [%(default)s]")
    ap.add_argument("--links", type=int, metavar="N", help="number of probe links (probe.links)")
    ap.add_argument("--scenario", type=path_arg, metavar="FILE.toml",
                    help="TOML file of [section] key = value, applied over the case")
    ap.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                    help="override one parameter (repeatable), e.g. --set probe.length=8")


def set_values(sets: list[str], links: int | None = None) -> dict[str, str]:
    """The ``--set`` assignments (and ``--links``) as {name: value}. A name given twice, or
    ``--links`` with ``--set probe.links``, is a conflict: ParameterError naming both."""
    values: dict[str, str] = {}
    given: dict[str, str] = {}
    for text in sets:
        name, val = parse_assignment(text)
        if name in values:
            raise ParameterError(f"--set {given[name]} and --set {text} both set {name}: give it once")
        values[name], given[name] = val, text
    if links is not None:
        if "probe.links" in values:
            raise ParameterError(f"--links {links} and --set {given['probe.links']} both set probe.links: give it once")
        values["probe.links"] = links
    return values


def scenario_from(args, case: str | None = None, model: str | None = None, base: Scenario | None = None) -> Scenario:
    """``base`` (default: the case's preset), then the scenario file, then --links and --set,
    all validated; for a ``model`` of "planar", a parameter only the spatial model reads is an
    error, not ignored."""
    return scenario_and_sources(args, case, model, base)[0]


def scenario_and_sources(args, case: str | None = None, model: str | None = None,
                         base: Scenario | None = None, own: tuple[str, ...] = ()) -> tuple[Scenario, dict[str, str]]:
    """:func:`scenario_from`'s scenario and where each value that is not the base's came from:
    {name: "--set", "--links" or the scenario file's path}. ``own``: sections outside the
    scenario that the command reads itself (:func:`section_values`), left out here."""
    base = base or presets.case(case or getattr(args, "case", "long"))
    values = set_values(args.set, getattr(args, "links", None))  # conflicts first: they need no file
    values = {k: v for k, v in values.items() if k.partition(".")[0] not in own}
    given = {name: "--links" if name == "probe.links" and getattr(args, "links", None) is not None else "--set"
             for name in values}
    if args.scenario:
        from_file = {k: v for k, v in read_scenario_file(args.scenario).items() if k.partition(".")[0] not in own}
        given = {**dict.fromkeys(from_file, str(args.scenario)), **given}
        base = base.with_values(from_file)
    if model == "planar":
        planar_only(given)
    return (base.with_values(values) if values else base), given


def section_values(args, section: str) -> dict:
    """The ``[section]`` table of the --scenario file and the ``--set section.KEY=VALUE``
    assignments (these over those), as {KEY: value}: a section outside the scenario that a
    command reads itself."""
    values = {}
    if args.scenario:
        values.update({k.partition(".")[2]: v for k, v in read_scenario_file(args.scenario).items()
                       if k.partition(".")[0] == section})
    values.update({k.partition(".")[2]: v for k, v in set_values(args.set).items() if k.partition(".")[0] == section})
    return values


def run_names(scenarios: dict) -> dict:
    """{case: the run's name}: the paper's probe it has, else its length and EJ
    (casadock.params.presets.probe_name); a name two runs share gets its case appended."""
    names = {c: presets.probe_name(sc) for c, sc in scenarios.items()}
    taken = list(names.values())
    return {c: n if taken.count(n) == 1 else f"{n}_{c}" for c, n in names.items()}


def planar_only(given: dict[str, str]) -> None:
    """ParameterError if a parameter only the spatial model reads is among ``given`` ({name:
    where it came from}) for a planar run, which would ignore it."""
    spatial = [name for name in given if name in SPATIAL_ONLY]
    if spatial:
        where = given[spatial[0]]
        where = where if where.startswith("--") else f"the scenario file {where}"
        raise ParameterError(f"{spatial[0]} (from {where}) is a parameter of the spatial model only: "
                             "give --model spatial, or leave it out")


def json_text(obj) -> str:
    """``obj`` as JSON text, checked whole before anything is printed: a NaN or an infinity is
    a numerical failure (NumericalError), never a half-printed object."""
    try:
        return json.dumps(obj, indent=2, allow_nan=False)
    except ValueError:
        raise NumericalError(f"the result has a non-finite value ({_first_nonfinite(obj)}): the run diverged; "
                             "try parameters nearer the presets (casadock params)") from None


def _first_nonfinite(obj, path: str = "") -> str:
    if isinstance(obj, float) and not (obj == obj and abs(obj) != float("inf")):
        return f"{path or 'value'} = {obj}"
    items = obj.items() if isinstance(obj, dict) else enumerate(obj) if isinstance(obj, (list, tuple)) else ()
    for k, v in items:
        found = _first_nonfinite(v, f"{path}.{k}" if path else str(k))
        if found:
            return found
    return ""


def emit_json(obj) -> None:
    text = json_text(obj)
    sys.stdout.write(text + "\n")


#: The --out folders of this command's run: (the staging folder written into, the folder).
_staged: list[tuple[Path, Path]] = []


def output_dir(path: Path | None) -> Path | None:
    """The folder a command writes its --out ``path``'s files into: a staging folder created
    inside ``path`` (which is created if need be, so that an unusable --out fails before any
    computation), moved into ``path`` whole when the run ends (:func:`outputs`), so that two
    runs into one --out never leave a mix of their files, nor an interrupted run a part of its
    own. Every --out writer goes through here."""
    if path is None:
        return None
    try:
        staging = atomic.staging_folder(path)
    except OSError as exc:
        raise ParameterError(f"--out {str(path)!r} is not a writable directory: {exc.strerror or exc}") from None
    _staged.append((staging, path))
    return staging


@contextlib.contextmanager
def outputs():
    """Around a command's run: its staged --out folders (:func:`output_dir`) moved into place
    if it returns, removed if it raises (an error, an interrupt)."""
    try:
        yield
    except BaseException as exc:
        for staging, path in _staged:
            shutil.rmtree(staging, ignore_errors=True)
            if isinstance(exc, OSError):  # named by the folder the user gave, not the staging one
                exc.filename = str(exc.filename).replace(str(staging), str(path)) if exc.filename else str(path)
        raise
    else:
        for staging, path in _staged:
            atomic.move_into(staging, path)
    finally:
        _staged.clear()


def check_workers(workers: int) -> None:
    """--workers in [1, max_workers()]: more processes than that only cost memory."""
    limit = max_workers()
    if not 1 <= workers <= limit:
        raise ParameterError(f"--workers must be >= 1 and <= {limit} ({WORKERS_PER_CORE} x the {cores()} cores), "
                             f"not {workers}")
