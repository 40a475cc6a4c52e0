"""The tip-mass boundary problem (Section 3.2): frequencies, shapes, modal response, CLI.

References are independent of the code under test: textbook free-free and clamped-clamped
roots, a Hermite finite-element model (tests/fem_beam.py), the n-link chain of the
retraction configuration linearised with CasADi, and the paper's Table 2.
"""

from __future__ import annotations

import json
import math

import casadi as ca
import numpy as np
import pytest

from casadock.analyse import modes
from casadock.model import boundary
from casadock.cli import main
from casadock.model import chain_model
from casadock.params import ParameterError, Scenario

import fem_beam  # noqa: E402  (tests/ is on sys.path under pytest's rootdir conftest)

CLASSIC = modes.classic(Scenario())
NAMES = modes.parameter_names()
TIP = ("tug.mass", "tug.inertia", "debris.mass", "debris.inertia")

# cos(l) cosh(l) = 1: free-free (elastic) and clamped-clamped roots (e.g. Blevins, Table 8-1).
BEAM_ROOTS = np.array([4.730040745, 7.853204624, 10.995607838, 14.137165491, 17.278759657])


def _vector(length=10.0, **over):
    p = modes.parameter_vector(CLASSIC, length)
    for k, v in over.items():
        p[NAMES.index(k)] = v
    return p


def test_zero_tip_bodies_give_the_free_free_roots():
    for conv in modes.CONVENTIONS:
        s = modes.spectra_for_vectors(_vector(**{k: 0.0 for k in TIP}), 5, conv)[0]
        np.testing.assert_allclose(s.lam, BEAM_ROOTS, rtol=1e-9)


def test_huge_tip_bodies_give_the_clamped_roots_above_two_body_modes():
    s = modes.spectra_for_vectors(_vector(**{k: 1e12 for k in TIP}), 6)[0]
    assert np.all(s.lam[:2] < 0.05)  # the tug and debris oscillating on the probe as a spring
    np.testing.assert_allclose(s.lam[2:], BEAM_ROOTS[:4], rtol=1e-7)


# the quick tier keeps the long probe without and with the offsets a and d (every term)
@pytest.mark.parametrize("case", [
    dict(length=10.0, EJ=1900.0, mu=1.0, m1=150.0, J1=100.0, m2=1500.0, J2=3000.0),
    pytest.param(dict(length=5.0, EJ=30680.0, mu=1.0, m1=150.0, J1=100.0, m2=1500.0, J2=3000.0),
                 marks=pytest.mark.slow),
    pytest.param(dict(length=7.0, EJ=500.0, mu=2.5, m1=3.0, J1=0.2, m2=8.0, J2=1.5),  # light tips
                 marks=pytest.mark.slow),
    dict(length=10.0, EJ=1900.0, mu=1.0, m1=150.0, J1=100.0, m2=1500.0, J2=3000.0, a=0.4, d=1.0),
    pytest.param(dict(length=6.0, EJ=1900.0, mu=1.0, m1=20.0, J1=5.0, m2=1500.0, J2=3000.0, a=0.0, d=0.5),
                 marks=pytest.mark.slow),
])
def test_first_four_frequencies_agree_with_a_hermite_fem(case):
    sc = Scenario().with_values({
        "probe.bending_stiffness": case["EJ"], "probe.mass_per_length": case["mu"],
        "tug.mass": case["m1"], "tug.inertia": case["J1"], "debris.mass": case["m2"],
        "debris.inertia": case["J2"], "tug.probe_offset": case.get("a", 0.0),
        "nozzle.throat_distance": case.get("d", 0.0)})
    got = modes.natural_frequencies(sc, case["length"], 4)
    ref = fem_beam.frequencies(length=case["length"], EJ=case["EJ"], mu=case["mu"], m1=case["m1"],
                               J1=case["J1"], m2=case["m2"], J2=case["J2"], a=case.get("a", 0.0),
                               d=case.get("d", 0.0), elements=160)
    np.testing.assert_allclose(got, ref, rtol=1e-5)


def test_paper_convention_is_the_physical_problem_with_the_tug_negated_and_differs_from_fem():
    """Eqs. 5-6 as printed flip both signs at xi = 0 (equivalently m1, J1 -> -m1, -J1)."""
    paper = modes.natural_frequencies(CLASSIC, 8.0, 4, "paper")
    lam = modes.spectrum(CLASSIC, 8.0, 4, "paper").lam
    p_neg = _vector(8.0, **{"tug.mass": -150.0, "tug.inertia": -100.0})
    assert np.all(np.abs(modes.determinant(lam, p_neg, "physical")) < 1e-8 * np.abs(
        modes.determinant(lam * 1.01, p_neg, "physical")))
    fem = fem_beam.frequencies(length=8.0, EJ=1900.0, mu=1.0, m1=150.0, J1=100.0, m2=1500.0, J2=3000.0)
    assert np.all(np.abs(paper / fem - 1) > 0.05)


def _table2_reading(convention, tug_inertia):
    sc = CLASSIC.with_values({"tug.inertia": tug_inertia})
    return np.array([s.omega[:3] for s in modes.spectra(sc, range(5, 11), 3, convention)]).T


# Table 2 of the paper (rows i = 1..3, l = 5..10 m) [rad/s].
TABLE2 = np.array([[0.321, 0.395, 0.412, 0.411, 0.403, 0.392],
                   [27.15, 18.80, 13.79, 10.55, 8.34, 6.75],
                   [89.21, 61.45, 44.95, 34.33, 27.08, 21.92]])


def test_table2_is_reproduced_by_eqs_5_6_with_the_eq_13_misprint_and_by_nothing_physical():
    """docs/modes.md: Table 2 = eqs. 5-6 as printed + J1/EJ in eqs. 13-14 + corrected eq. 22."""
    misread = _table2_reading("paper", 100.0 / 1900.0)
    assert np.abs(misread / TABLE2 - 1).max() < 0.006
    for conv, J1 in (("paper", 100.0), ("physical", 100.0), ("physical", 100.0 / 1900.0)):
        assert np.abs(_table2_reading(conv, J1) / TABLE2 - 1).max() > 0.2


def test_paper_route_eqs_13_to_24_agrees_with_the_four_by_four():
    """The reduced determinant of eq. 20 vanishes at the roots; eq. 24's shape is the null vector."""
    p = _vector(10.0)
    for conv in modes.CONVENTIONS:
        lam = modes.spectrum(CLASSIC, 10.0, 4, conv).lam
        red = boundary.function(f"reduction_{conv}")
        B4 = boundary.function(f"boundary_matrix_{conv}")
        for x in lam:
            G, a, det, c = (np.asarray(v) for v in red(x, p))
            B = np.asarray(B4(x, p))
            scale = np.prod(np.linalg.norm(a, axis=1))
            assert abs(det.item()) < 1e-7 * scale
            assert np.linalg.norm(B @ c.ravel()) < 1e-7 * np.linalg.norm(B) * np.linalg.norm(c)


def test_root_count_check_catches_a_missed_root():
    """The Wittrick-Williams count is independent: it sees a root the grid skipped."""
    p = _vector(10.0)
    s = modes.spectrum(CLASSIC, 10.0, 4)
    coarse = 6.0  # one interval below the switch: the two roots in it give no sign change
    grid_roots = modes.grid_roots(p[:, None], "physical", s.bound, coarse, ramp=False)[0]
    assert grid_roots.size < modes.wittrick_williams_count(s.bound, p)
    # ... and spectrum() then refines its step until the count agrees
    np.testing.assert_allclose(modes.spectrum(CLASSIC, 10.0, 4, step=coarse).lam, s.lam, rtol=1e-12)
    for lam in (0.9 * s.lam[0], 0.5 * (s.lam[1] + s.lam[2]), 1.01 * s.lam[3]):
        assert modes.wittrick_williams_count(lam, p) == int(np.sum(s.lam < lam))


def test_modes_are_mass_orthonormal_including_the_tip_bodies():
    sc = CLASSIC.with_values({"nozzle.throat_distance": 0.7, "tug.probe_offset": 0.3})
    m = modes.mode_shapes(sc, 8.0, 6)
    xg = modes.GAUSS_POINTS * 8.0
    v = m.shape(xg)
    e = m.end_values() * np.array([1, 8.0, 1, 8.0])
    np.testing.assert_allclose(modes.inner_product(sc, 8.0, "physical", v, e, v, e), np.eye(6), atol=1e-9)
    assert m.basis[-1] == "exp" and m.basis[0] == "krylov"  # both branches exercised


def test_modal_response_of_a_single_mode_and_of_the_documented_bow():
    m = modes.mode_shapes(CLASSIC, 10.0, 6)
    # A mode as the initial shape: that mode alone, oscillating at its frequency.
    shape = lambda xi: 0.05 * m.shape(xi)[1] / np.abs(m.shape(np.linspace(0, 10, 101))[1]).max()  # noqa: E731
    r = modes.modal_response(m, shape)
    assert r.residual < 1e-6
    assert np.abs(np.delete(r.a, 1)).max() < 1e-6 * abs(r.a[1])
    t = np.linspace(0, 5, 7)
    np.testing.assert_allclose(r.deflection([5.0], t)[:, 0], shape(np.array([5.0]))[0] * np.cos(m.omega[1] * t),
                               atol=1e-6 * 0.05)  # the leakage bound above, times the amplitude
    # The bow: eq. 26 reproduces the initial deflection (rigid part removed) as modes are added.
    bow = modes.bow(modes.InitialBow(), 10.0)
    res = [modes.modal_response(modes.mode_shapes(CLASSIC, 10.0, k), bow).residual for k in (2, 4, 8)]
    assert res[0] > res[1] > res[2] and res[2] < 0.01
    d, acc = modes.mid_probe_history(CLASSIC, 10.0, np.linspace(0, 1, 5))
    assert np.isfinite(d).all() and np.isfinite(acc).all() and abs(d[0]) > 0.05


@pytest.mark.slow
def test_chain_converges_to_the_boundary_problem():
    """Retraction chain (tip welded to the debris), linearised at the straight state.

    The chain has n joint springs EJ/h at the root and between links but none at the tip:
    the discretisation is first order, errors ~ 1/n (measured: order 1.03, 1.01 for omega1, 2).
    """
    sc = CLASSIC  # nozzle.throat_distance = tug.probe_offset = 0
    ref = modes.natural_frequencies(sc, 10.0, 3)
    errors = []
    for n in (5, 10, 20, 40):
        m = chain_model("retraction", n)
        p = m.parameter_vector(sc)
        q, qd = ca.SX.sym("q", m.nq), ca.SX.sym("qd", m.nq)
        stiffness = ca.Function("K", [q, qd], [-ca.jacobian(m["forces"](q, qd, p), q)])
        straight = np.zeros(m.nq)
        straight[m.index("length")] = 10.0  # all deployed; the length itself is held fixed
        free = [k for k in range(m.nq) if k != m.index("length")]
        K = np.asarray(stiffness(straight, np.zeros(m.nq)))[np.ix_(free, free)]
        M = np.asarray(m["mass_matrix"](straight, p))[np.ix_(free, free)]
        # K v = w^2 M v through the Cholesky factor of M (numpy only: scipy is no test dependency)
        L = np.linalg.cholesky(M)
        A = np.linalg.solve(L, np.linalg.solve(L, (K + K.T) / 2).T)
        w2 = np.linalg.eigvalsh((A + A.T) / 2)
        # three rigid modes (x, y, rotation), zero to round-off (eps times cond(M) ~ 1e-8)
        assert np.all(np.abs(w2[:3]) < 1e-6 * w2[3])
        errors.append(np.sqrt(w2[3:6]) / ref - 1)
    errors = np.array(errors)
    assert np.all(np.abs(errors[-1]) < 0.02)
    order = np.log2(np.abs(errors[-2, :2] / errors[-1, :2]))
    assert np.all((order > 0.9) & (order < 1.2)), order
    # Richardson with the observed order 1 removes the leading error.
    extrapolated = 2 * errors[-1, :2] - errors[-2, :2]
    assert np.all(np.abs(extrapolated) < 0.1 * np.abs(errors[-1, :2]))


def test_bad_input_is_a_parameter_error():
    with pytest.raises(ParameterError, match="count"):
        modes.natural_frequencies(CLASSIC, 10.0, 0)
    with pytest.raises(ParameterError, match="convention"):
        modes.natural_frequencies(CLASSIC, 10.0, 3, "printed")
    with pytest.raises(ParameterError, match="m"):
        modes.natural_frequencies(CLASSIC, -1.0, 3)
    with pytest.raises(ParameterError, match="throat_distance"):
        modes.natural_frequencies(Scenario(), 10.0, 3, "paper")


def test_cli_json_and_errors(capsys):
    assert main(["modes", "--lengths", "5:10:1", "--count", "3", "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["convention"] == "physical" and [r["length_m"] for r in obj["rows"]] == [5, 6, 7, 8, 9, 10]
    fem = fem_beam.frequencies(length=7.0, EJ=1900.0, mu=1.0, m1=150.0, J1=100.0, m2=1500.0, J2=3000.0,
                               count=3)
    np.testing.assert_allclose(obj["rows"][2]["omega_rad_s"], fem, rtol=1e-5)
    for argv, word in ((["--lengths", "10:5:1"], "--lengths"), (["--count", "0"], "--count"),
                       (["--convention", "foo"], "--convention"), (["--lengths", "5:x:1"], "--lengths"),
                       (["--set", "probe.mass_per_length=0"], "mass_per_length")):
        assert main(["modes", *argv]) == 2
        err = capsys.readouterr().err
        assert word in err and err.count("\n") == 1


@pytest.mark.slow
def test_cli_writes_table_and_figures(tmp_path, capsys):
    assert main(["modes", "--lengths", "5:10:5", "--count", "2", "--convention", "paper", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "paper convention" in out
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "modes_frequencies.csv" in names and sum(n.startswith("fig") for n in names) == 5
    rows = (tmp_path / "modes_frequencies.csv").read_text().splitlines()
    assert rows[0].startswith("length_m") and len(rows) == 3
    assert math.isclose(float(rows[1].split(",")[1]), modes.natural_frequencies(CLASSIC, 5.0, 1, "paper")[0],
                        rel_tol=1e-9)
