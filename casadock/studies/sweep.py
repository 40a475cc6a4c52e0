"""Trade studies: one command run over the cartesian product of swept parameters.

An axis is a scenario parameter and its values, written as on the command line's ``--set``:
a range ``START:STOP:STEP`` (STOP included when the steps land on it, within 1e-9 of a step;
a negative STEP runs downwards) or a list ``A,B,C``::

    probe.length=5:10:1                   -> 5, 6, 7, 8, 9, 10 m
    probe.bending_stiffness=1900,5000,30680

:func:`grid` gives the points (the first axis varies slowest); casadock.parallel.run_points
runs a point function of the scenario that returns the point's figures as JSON (the command
line's: casadock.cli.sweep) over their scenarios on the executor (this process, a local pool
or Dask, the results in the points' order whatever the workers).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

from ..params import ParameterError, spec

#: the most points one sweep may have (each is at least one simulation)
MAX_POINTS = 10_000


@dataclass(frozen=True)
class Axis:
    """One swept parameter: its dotted name, unit and values (in that unit)."""

    name: str
    unit: str
    values: tuple


def parse_axis(name: str, text: str) -> Axis:
    """The axis of ``--set name=text`` (module docstring); ParameterError, in one line naming
    the assignment, for an unknown name, a value that is not a number, a step of 0 or of the
    wrong sign, an empty list, or more than :data:`MAX_POINTS` values."""
    where = f"--set {name}={text}"
    try:
        meta = spec(name)
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from None
    unit = meta["unit"]
    if ":" in text:
        values = _range(where, text, unit)
    else:
        items = [v.strip() for v in text.split(",")]
        if not any(items):
            raise ParameterError(f"{where}: the list is empty; give values A,B,C or a range START:STOP:STEP")
        values = tuple(_number(where, v, unit) for v in items)
        if len(set(values)) != len(values):
            raise ParameterError(f"{where}: a value appears twice in the list")
    if len(values) > MAX_POINTS:
        raise ParameterError(f"{where} gives {len(values)} values: at most {MAX_POINTS}")
    if meta["integer"]:
        if not all(float(v).is_integer() for v in values):
            raise ParameterError(f"{where}: {name} takes integers, not {', '.join(f'{v:g}' for v in values)}")
        values = tuple(int(v) for v in values)
    return Axis(name, unit, values)


def _number(where: str, text: str, unit: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise ParameterError(f"{where}: {text!r} is not a finite number" + (f" [{unit}]" if unit != "1" else ""))
    return value


def _range(where: str, text: str, unit: str) -> tuple[float, ...]:
    parts = text.split(":")
    if len(parts) != 3:
        raise ParameterError(f"{where}: a range is START:STOP:STEP (e.g. 5:10:1), not {text!r}")
    start, stop, step = (_number(where, p.strip(), unit) for p in parts)
    if step == 0:
        raise ParameterError(f"{where}: STEP is 0; give a step > 0 (or < 0 for a range downwards)")
    if (stop - start) * step < 0:
        raise ParameterError(f"{where}: the range is empty: STEP = {step:g} runs away from STOP = {stop:g}; "
                             f"give STEP {'< 0' if step > 0 else '> 0'}")
    count = math.floor((stop - start) / step + 1e-9) + 1
    if count > MAX_POINTS:
        raise ParameterError(f"{where} gives {count} values: at most {MAX_POINTS}")
    # round to 12 significant digits: 0.1 steps give 0.3, not 0.30000000000000004
    return tuple(float(f"{start + i * step:.12g}") for i in range(count))


def grid(axes: list[Axis]) -> list[dict]:
    """The points of the cartesian product of ``axes``: [{name: value}], the first axis slowest."""
    names = [a.name for a in axes]
    if len(set(names)) != len(names):
        twice = next(n for n in names if names.count(n) > 1)
        raise ParameterError(f"--set {twice} is swept twice: give it once")
    points = [dict(zip(names, combo)) for combo in itertools.product(*(a.values for a in axes))]
    if len(points) > MAX_POINTS:
        raise ParameterError(f"the sweep has {len(points)} points: at most {MAX_POINTS}")
    return points


def flatten(obj: dict, prefix: str = "") -> dict:
    """A JSON object's leaves as one level: nested keys joined by ".", list items numbered from 1
    (``omega_rad_s: [a, b]`` -> ``omega_rad_s.1``, ``omega_rad_s.2``)."""
    out = {}
    for key, value in obj.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, name + "."))
        elif isinstance(value, (list, tuple)):
            out.update(flatten({str(i + 1): v for i, v in enumerate(value)}, name + "."))
        else:
            out[name] = value
    return out
