"""Declared fields: every settings dataclass states each field's unit, valid range or choices
in one place, and one validator checks them.

:func:`param` makes a dataclass field whose metadata is its declaration (the keys below);
:func:`check` runs from a ``__post_init__`` (or, for the scenario, from
:func:`casadock.params.validate`) and raises :class:`ParameterError` for the first field that
is not of its kind or not within its range, in the project's one style::

    tug.mass = 0.0 kg is out of range: must be > 0 kg
    probe.links must be an integer, not 2.5
    integrator must be one of erk, cvodes, rosenbrock, not 'rk4'

Cross-field conditions (``max_step <= chunk``) stay as code beside the call.

A field the command line sets declares its flag (``cli="--from"``): within
:func:`flag_names` (a command's run) every message names the setting by that flag, as the
user typed it, and elsewhere (the Python API) by its field name::

    --from = 12 m is out of range: must be > 0 m          (casadock retract --from 12 ...)
    initial_length = 12 m is out of range: must be > 0 m  (Manoeuvre(initial_length=12, ...))

Metadata keys: ``unit`` ("1" for a dimensionless quantity), ``low``/``high`` (None: no bound)
with ``low_open``/``high_open``, ``kind`` ("number", "integer", "flag", "choice" or None for a
field that is not checked here), ``choices``, ``optional`` (None allowed), ``source``, ``doc``,
``cli`` (the command-line flag that sets it, or ""); ``integer`` is ``kind == "integer"``.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
from dataclasses import MISSING, field, fields
from numbers import Integral, Real


class ParameterError(ValueError):
    """A parameter value is unknown or outside its valid range."""


KINDS = ("number", "integer", "flag", "choice")

#: whether messages name settings by their command-line flags (:func:`flag_names`)
_FLAG_NAMES = contextvars.ContextVar("flag_names", default=False)


@contextlib.contextmanager
def flag_names():
    """Within this context (a command-line run) messages name every setting that declares a
    flag by that flag."""
    token = _FLAG_NAMES.set(True)
    try:
        yield
    finally:
        _FLAG_NAMES.reset(token)


def label(name: str, cli: str = "") -> str:
    """How a message names the setting ``name`` whose command-line flag is ``cli``: by the flag
    within :func:`flag_names`, else by the name."""
    return cli if cli and _FLAG_NAMES.get() else name


def field_label(cls, name: str, prefix: str = "") -> str:
    """:func:`label` of the declared field ``name`` of the dataclass ``cls`` (``prefix + name``
    where it declares no flag, as :func:`check` names it)."""
    meta = next(f.metadata for f in fields(cls) if f.name == name)
    return label(prefix + name, meta.get("cli", ""))


def param(default=MISSING, unit: str = "1", low=None, high=None, *, low_open: bool = False,
          high_open: bool = False, integer: bool = False, choices: tuple | None = None, flag: bool = False,
          optional: bool | None = None, default_factory=MISSING, source: str = "", doc: str = "",
          cli: str = "", why: str = ""):
    """A dataclass field with its declaration: a number (an integer with ``integer``) in
    ``low``..``high`` [unit], one of ``choices``, or a ``flag`` (True or False). ``optional``
    (default: a default of None) lets the field be None, meaning "the stage's default";
    ``cli``: the command-line flag that sets it (module docstring); ``why``: the reason for
    its upper bound, which a message of a value above it gives."""
    kind = "choice" if choices is not None else "flag" if flag else "integer" if integer else "number"
    meta = dict(unit=unit, low=low, high=high, low_open=low_open, high_open=high_open, integer=kind == "integer",
                kind=kind, choices=choices, optional=default is None if optional is None else optional,
                source=source, doc=doc, cli=cli, why=why)
    if default_factory is not MISSING:
        return field(default_factory=default_factory, metadata=meta)
    return field(default=default, metadata=meta)


def unit_text(unit: str) -> str:
    """`` unit`` for a message, or nothing for a dimensionless ("1") quantity."""
    return "" if unit in ("1", "") else f" {unit}"


def unit_bracket(unit: str) -> str:
    """`` [unit]`` for a message, or nothing for a dimensionless ("1") quantity."""
    return "" if unit in ("1", "") else f" [{unit}]"


def range_text(meta: dict) -> str:
    """The valid range of a declared number: ``"> 0"``, ``">= 1 and <= 200"``."""
    lo, hi = meta["low"], meta["high"]
    if lo is None and hi is None:
        return "any finite value"
    parts = []
    if lo is not None:
        parts.append(f"{'>' if meta['low_open'] else '>='} {lo:g}")
    if hi is not None:
        parts.append(f"{'<' if meta['high_open'] else '<='} {hi:g}")
    return " and ".join(parts)


def in_range(meta: dict, value):
    """Whether ``value`` (a number, or elementwise an array) is finite and within the range
    ``meta`` declares."""
    if isinstance(value, Real):  # a number: no numpy, which `casadock params` need not start
        try:
            v = float(value)
        except OverflowError:  # an integer beyond any float: out of every finite range
            v = math.inf if value > 0 else -math.inf
        ok = math.isfinite(v)
    else:
        import numpy as np

        v = np.asarray(value, dtype=float)
        ok = np.isfinite(v)
    lo, hi = meta["low"], meta["high"]
    if lo is not None:
        ok &= (v > lo) if meta["low_open"] else (v >= lo)
    if hi is not None:
        ok &= (v < hi) if meta["high_open"] else (v <= hi)
    return ok if getattr(v, "ndim", 0) else bool(ok)


def check_value(name: str, value, meta: dict) -> None:
    """ParameterError unless ``value`` is what ``meta`` declares (module docstring)."""
    kind = meta.get("kind", "integer" if meta.get("integer") else "number")
    if kind is None or (value is None and meta.get("optional")):
        return
    name = label(name, meta.get("cli", ""))
    if kind == "choice":
        if value not in meta["choices"]:
            raise ParameterError(f"{name} must be one of {', '.join(meta['choices'])}, not {value!r}")
        return
    if kind == "flag":
        if not isinstance(value, bool):
            none = ", None (the default)" if meta.get("optional") else ""
            raise ParameterError(f"{name} must be True or False{none}, not {value!r}")
        return
    unit = unit_text(meta["unit"])
    if isinstance(value, bool) or not isinstance(value, Integral if kind == "integer" else Real):
        what = "an integer" if kind == "integer" else "a number"
        raise ParameterError(f"{name} must be {what}{unit_bracket(meta['unit'])}, not {value!r}")
    if not in_range(meta, value):
        # an infinity "within" a one-sided range is out of it too: say so
        one_sided = (meta["low"] is None) != (meta["high"] is None)
        finite = "finite and " if one_sided and not math.isfinite(value) else ""
        above = meta["high"] is not None and value > meta["high"]
        why = f" ({meta['why']})" if meta.get("why") and above else ""
        raise ParameterError(f"{name} = {_shown(value)}{unit} is out of range: must be {finite}{range_text(meta)}{unit}"
                             f"{why}")


def _shown(value) -> str:
    """``value`` for a message: an integer of more than 20 digits by its head and its length."""
    text = repr(value)
    if isinstance(value, Integral) and len(text) > 20:
        return f"{text[:8]}... ({len(text.lstrip('-'))} digits)"
    return text


def require(name: str, value, unit: str = "1", low=None, high=None, **declaration) -> None:
    """:func:`check_value` for a function's argument, declared where it is checked (the
    keywords of :func:`param`)."""
    check_value(name, value, param(None, unit, low, high, optional=False, **declaration).metadata)


def declared(obj):
    """(field name, value, metadata) of every declared field of the dataclass ``obj``."""
    for f in fields(obj):
        if "kind" in f.metadata:
            yield f.name, getattr(obj, f.name), f.metadata


def check(obj, prefix: str = ""):
    """Check every declared field of the dataclass ``obj`` (named ``prefix + name`` in the
    message); return ``obj``."""
    for name, value, meta in declared(obj):
        check_value(prefix + name, value, meta)
    return obj
