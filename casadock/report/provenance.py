"""What a result was computed from, carried with it: every ``--json`` object (its
``provenance`` key) and every ``--out`` folder (``metadata.json``) holds

* ``casadock_version``: the installed version;
* ``command`` and ``options``: the subcommand and every option it ran with, defaults included;
* ``scenario``: every parameter with its value, unit and source (the paper's table or
  section, a choice this project made, ``--set``, ``--links`` or the scenario file's path);
  one list per run where a command runs several (``dock --compare``);
* ``generated_models``: the derivation-input hash (the ``Derivation inputs sha256`` of its
  header) of each generated module the command ran.

Imports nothing heavier than the vocabulary until a hash is asked for (``casadock params``
starts neither numpy nor CasADi).
"""

from __future__ import annotations

import json
from pathlib import Path

from ..atomic import write_text
from ..params import Scenario, iter_parameters
from ..params.profile import profile_json

#: the file of an --out folder that holds the provenance, beside the results it describes
METADATA = "metadata.json"


def parameter_rows(scenario: Scenario, sources: dict[str, str] | None = None) -> list[dict]:
    """Every parameter of ``scenario``: name, value, unit, source (``sources[name]`` where
    given, else the vocabulary's: the paper's table or section, or this project's choice)."""
    sources = sources or {}
    rows = [dict(name=name, value=value, unit=meta["unit"], source=sources.get(name, meta["source"]))
            for name, value, meta in iter_parameters(scenario)]
    profile = scenario.probe.profile
    if profile is not None:  # the stations, their units and the file they came from
        rows.append(dict(name="probe.profile", value=profile_json(profile), unit="(per station)",
                         source=profile.source))
    return rows


def options(args) -> dict:
    """The command's options (an argparse namespace) as JSON: paths as text, without the
    parser's bookkeeping (the handler, the ``*_given`` notes)."""
    out = {}
    for key, value in sorted(vars(args).items()):
        if key == "func" or key.endswith("_given"):
            continue
        if isinstance(value, Path):
            value = str(value)
        elif isinstance(value, (list, tuple)):
            value = [str(v) if isinstance(v, Path) else v for v in value]
        out[key] = value
    return out


def generated_models(names) -> dict[str, str]:
    """{module: its derivation-input hash} of the generated modules ``names``."""
    if not names:
        return {}
    from ..model.cache import fingerprint  # CasADi: only for a command that ran a model

    return {name: fingerprint(name) for name in names}


def provenance(command: str, args, scenario, sources: dict | None = None, models=()) -> dict:
    """The provenance object (module docstring). ``scenario``: a Scenario, or {run: Scenario}
    for a command of several runs, ``sources`` then {run: {name: source}}."""
    from .. import __version__

    if isinstance(scenario, Scenario):
        rows = parameter_rows(scenario, sources)
    else:
        rows = {run: parameter_rows(sc, (sources or {}).get(run)) for run, sc in scenario.items()}
    return {"casadock_version": __version__, "command": command, "options": options(args), "scenario": rows,
            "generated_models": generated_models(models)}


def write_metadata(out: Path, prov: dict, files: list[str]) -> Path:
    """``out/metadata.json``: the provenance and the files of the folder it describes."""
    return _write(out / METADATA, {**prov, "files": sorted(files)})


def _write(path: Path, obj: dict) -> Path:
    write_text(path, json.dumps(obj, indent=2, allow_nan=False) + "\n")
    return path
