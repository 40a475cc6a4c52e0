"""The Monte Carlo study's output: a batch's samples as CSV (:func:`csv_text`) and the
sample-by-sample comparison of two batches over the same samples (:func:`paired`, a
:class:`Paired` record)."""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass

import numpy as np

from ..params.uncertainty import quantities
from ..records import Record
from ..studies.montecarlo import PEAK_FIELDS, MonteCarloResult


def csv_text(result: MonteCarloResult) -> str:
    """One row per sample: the sample, its outcome and peak loads; no timing, so the text is
    identical whatever the backend and worker count. Floats in repr (round-trip) form."""
    cols = (["index"] + [f"{name}_{_unit_tag(unit)}" if not name.endswith(("_deg", "_deg_s")) else name
                         for name, _, unit in quantities(result.model == "spatial")]
            + ["outcome", "simulated_outcome", "t_event_s", "contacts", *PEAK_FIELDS, "tip_s_m", "tip_zeta_m"])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in result.runs:
        cells = [r.index, *r.values, r.outcome, r.simulated_outcome, r.t_event_s, r.contacts,
                 *(getattr(r, k) for k in PEAK_FIELDS), r.tip_s_m, r.tip_zeta_m]
        w.writerow(["" if c is None else (repr(c) if isinstance(c, float) else c) for c in cells])
    return buf.getvalue()


def _unit_tag(unit: str) -> str:
    return unit.replace("/", "_")


@dataclass(frozen=True)
class Paired(Record):
    """Two batches over the same samples, compared sample by sample: how many docked in both,
    in neither, only in the first, only in the second, and the exact two-sided McNemar
    p-value of the difference."""

    both: int
    neither: int
    first_only: int
    second_only: int
    mcnemar_p: float


def paired(a: MonteCarloResult, b: MonteCarloResult) -> Paired:
    """Sample-by-sample comparison of two batches over the same samples (same seed and
    uncertainty): how often only one of them docked, and the exact two-sided McNemar p-value."""
    if [r.values for r in a.runs] != [r.values for r in b.runs]:
        raise ValueError("paired comparison needs the same samples (seed and uncertainty)")
    da = np.array([r.outcome == "docked" for r in a.runs])
    db = np.array([r.outcome == "docked" for r in b.runs])
    only_a, only_b = int((da & ~db).sum()), int((~da & db).sum())
    m = only_a + only_b
    tail = sum(math.comb(m, i) for i in range(min(only_a, only_b) + 1)) / 2**m if m else 1.0
    return Paired(both=int((da & db).sum()), neither=int((~da & ~db).sum()), first_only=only_a,
                  second_only=only_b, mcnemar_p=min(1.0, 2 * tail))
