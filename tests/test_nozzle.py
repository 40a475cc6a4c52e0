"""The nozzle's wall as the runtime reads it (casadock.model, from the generated
``nozzle_wall``) against the geometry of docs/design.md worked by hand: a cone from the
throat plane (s = d_t, radius R_t) to the exit plane (s = d_e, radius R_e), wall radius
R(s) = R_t + (s - d_t) tan(alpha), alpha the half-angle, and the gap to a generatrix
g = (R(s) - |zeta|) cos(alpha) - r, which is zero at |zeta| = R(s) - r / cos(alpha)."""

from __future__ import annotations

import math

import pytest

from casadock import presets
from casadock.model import check_start, max_offset, nozzle_wall, wall_radius
from casadock.params import ParameterError

#: the paper's nozzle with a 4 cm tip, and a narrow, long one with a 1 cm tip (not the presets'
#: numbers, so that a formula that happened to fit one cone fails on the other)
GEOMETRIES = [
    {"contact.tip_radius": 0.04},
    {"nozzle.exit_radius": 0.6, "nozzle.throat_radius": 0.15, "nozzle.exit_distance": 3.2,
     "nozzle.throat_distance": 0.7, "contact.tip_radius": 0.01},
]


def _by_hand(sc, s: float) -> tuple[float, float]:
    nz, r = sc.nozzle, sc.contact.tip_radius
    alpha = math.atan2(nz.exit_radius - nz.throat_radius, nz.exit_distance - nz.throat_distance)
    radius = nz.throat_radius + (s - nz.throat_distance) * math.tan(alpha)
    return radius, radius - r / math.cos(alpha)


@pytest.mark.parametrize("values", GEOMETRIES)
def test_the_wall_is_the_cone_of_the_design_document(values):
    sc = presets.paper_long().with_values(values)
    nz = sc.nozzle
    span = nz.exit_distance - nz.throat_distance
    for s in (nz.throat_distance, nz.throat_distance + 0.3 * span, nz.exit_distance, nz.exit_distance + 0.5):
        radius, bound = nozzle_wall(sc, s)
        hand_radius, hand_bound = _by_hand(sc, s)
        assert radius == pytest.approx(hand_radius, rel=1e-14, abs=1e-15)
        assert bound == pytest.approx(hand_bound, rel=1e-14, abs=1e-15)
        assert wall_radius(sc, s) == bound
    assert nozzle_wall(sc, nz.throat_distance)[0] == pytest.approx(nz.throat_radius, rel=1e-15)
    assert nozzle_wall(sc, nz.exit_distance)[0] == pytest.approx(nz.exit_radius, rel=1e-15)
    assert max_offset(sc) == pytest.approx(_by_hand(sc, nz.exit_distance)[1], rel=1e-14)


def test_a_start_outside_the_wall_is_refused():
    sc = presets.paper_long().with_values({"contact.tip_radius": 0.04})
    edge = max_offset(sc)
    assert check_start(sc.with_values({"initial.offset": 0.99 * edge})) is not None
    for offset in (edge, -1.01 * edge):
        with pytest.raises(ParameterError, match=r"initial\.offset = .* m puts the tip outside the nozzle"):
            check_start(sc.with_values({"initial.offset": offset}))
