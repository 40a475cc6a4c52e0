"""Typed results: frozen dataclasses read by attribute, turned into JSON only at the edge.

A :class:`Record` is a frozen dataclass whose :meth:`Record.to_json` gives the JSON-ready
dict, keys the field names in their order: nested records become objects, tuples lists. Two
kinds of field stand for keys that only some results have: one declared with :func:`merged`
holds a record (or None) whose keys are merged into its parent's (none when it is None); one
declared with :func:`omitted` is left out while it is None.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, is_dataclass


def merged(default=None):
    """A field holding a record (or None) whose keys :meth:`Record.to_json` merges into the parent's."""
    return field(default=default, metadata={"merged": True})


def omitted(default=None):
    """A field whose key :meth:`Record.to_json` leaves out while its value is None."""
    return field(default=default, metadata={"omitted": True})


def to_json(value):
    """``value`` with every record (any dataclass) a dict and every tuple a list."""
    if is_dataclass(value) and not isinstance(value, type):
        out = {}
        for f in fields(value):
            v = getattr(value, f.name)
            if f.metadata.get("merged"):
                out.update(to_json(v) if v is not None else {})
            elif v is not None or not f.metadata.get("omitted"):
                out[f.name] = to_json(v)
        return out
    if isinstance(value, (list, tuple)):
        return [to_json(v) for v in value]
    if isinstance(value, dict):
        return {k: to_json(v) for k, v in value.items()}
    return value


@dataclass(frozen=True)
class Record:
    """Base of the typed results."""

    def to_json(self) -> dict:
        return to_json(self)
