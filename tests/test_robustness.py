"""The command line's exit-status contract under bad input: every defect found by trying ~320
bad inputs (numerical failures, parsing, unreadable files, unwritable folders, signals, flags,
atomic outputs), one test each, each failing on the code before its fix (5559cca), and a
property-based fuzz of the parameter, scenario-file and distribution parsers. Exit codes: 0
success, 2 bad input, 3 numerical failure, 130/143 interrupted; one line on stderr, never a
traceback."""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import signal
import subprocess
import sys
import time
import types
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import casadock
from casadock.progress import PREFIX
from casadock import SimulationOptions, presets, simulate_docking
from casadock.cli import main
from casadock.params import ParameterError, iter_parameters, spec
from casadock.params.uncertainty import parse_distribution, uncertainty_from


def run(argv):
    """main(argv) in this process: (exit code, stdout, stderr), the streams captured at the
    Python level."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse
            code = exc.code
    return code, out.getvalue(), err.getvalue()


def error_lines(err: str) -> list[str]:
    """stderr less the progress lines (casadock.progress.PREFIX): what the error says."""
    return [ln for ln in err.strip().splitlines() if not ln.startswith(PREFIX)]


def one_line(err: str) -> str:
    lines = error_lines(err)
    assert len(lines) == 1 and "Traceback" not in err, err[-2000:]
    return lines[0]


# ---------------------------------------------------------------- numerical failures

@pytest.mark.parametrize("argv, solver", [
    (["dock", "--links", "1", "--set", "probe.bending_stiffness=1e308", "--json"], "erk integrator"),
    # a probe this stiff is refused before it runs (tests/test_budget.py); here the integrator
    # runs out of its steps because its margin is shrunk (below)
    (["retract", "--strategy", "constant", "--links", "2", "--start", "mode"], "retraction integrator"),
    (["modes", "--count", "3", "--lengths", "5", "--set", "probe.mass_per_length=1e-300", "--json"], "root finding"),
])
def test_solver_failures_are_one_line_exit_3(capfd, monkeypatch, argv, solver):
    from casadock.simulate import retraction

    monkeypatch.setattr(retraction, "OUTPUT_STEPS", 5)
    monkeypatch.setattr(retraction, "STEPS_MARGIN", 0.01)
    code = main(argv)
    captured = capfd.readouterr()  # fd level: CasADi's own warnings would show here
    err = [ln for ln in error_lines(captured.err)  # less retract's progress lines too
           if not (ln.startswith("casadock retract: ") and "failure" not in ln)]
    assert code == 3, captured.err
    assert len(err) == 1 and "Traceback" not in captured.err, captured.err[-2000:]
    assert solver in err[0] and "likely" in err[0] and "try" in err[0]
    assert captured.out == ""


def test_json_is_never_half_printed_nor_nan():
    code, out, err = run(["dock", "--links", "1", "--set", "initial.speed=1e308", "--json"])
    assert code == 3 and out == "" and "non-finite" in one_line(err)
    code, out, err = run(["dock", "--links", "1", "--set", "initial.speed=1e308"])
    assert code == 3 and "missed" not in out


def test_stiff_docking_ends_instead_of_hanging(tmp_path):  # it hung > 300 s before the integrator had a step budget
    t0 = time.perf_counter()
    # cwd outside the checkout: `python -m` puts cwd first on sys.path, where the source tree's
    # casadock/ (without derivation/ and generated/ inside it) would shadow the installed one
    proc = subprocess.run([sys.executable, "-m", "casadock", "dock", "--links", "2", "--set",
                           "probe.bending_stiffness=1e20", "--time-limit", "0.3"],
                          capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert proc.returncode == 3 and "budget" in one_line(proc.stderr)
    assert time.perf_counter() - t0 < 30


# ---------------------------------------------------------------- parsing

def test_nan_distribution_is_rejected():
    code, _, err = run(["montecarlo", "--set", "montecarlo.offset=nan", "--samples", "2"])
    assert code == 2 and "montecarlo.offset" in one_line(err) and "finite" in err


def test_toml_booleans_are_not_numbers(tmp_path):
    for line in ("links = true", "length = true"):
        f = tmp_path / "s.toml"
        f.write_text(f"[probe]\n{line}\n")
        code, _, err = run(["params", "--scenario", str(f)])
        assert code == 2 and "boolean" in one_line(err) and "probe." in err


@pytest.mark.parametrize("values, words", [
    ({"offset": "normal(0,-1)"}, ["sd >= 0"]),
    ({"speed": "uniform(5,1)"}, ["low <= high"]),
    ({"offset_sd": -1}, ["offset_sd", "sd >= 0"]),
])
def test_invalid_distributions_get_the_right_message(values, words):
    with pytest.raises(ParameterError) as exc:
        uncertainty_from(values)
    assert "must be numbers" not in str(exc.value) and "must be a number" not in str(exc.value)
    for w in words:
        assert w in str(exc.value)


@pytest.mark.parametrize("argv, both", [
    (["dock", "--links", "2", "--set", "probe.links=0"], ["--links 2", "probe.links=0"]),
    (["dock", "--set", "probe.length=3", "--set", "probe.length=4"], ["probe.length=3", "probe.length=4"]),
    (["montecarlo", "--samples", "2", "--links", "2", "--set", "montecarlo.offset=1", "--set", "montecarlo.offset=2"],
     ["offset=1", "offset=2"]),
])
def test_conflicts_are_not_resolved_silently(argv, both):
    code, _, err = run(argv)
    line = one_line(err)
    assert code == 2 and all(b in line for b in both), line


# ---------------------------------------------------------------- files and folders

def _bad_scenarios(tmp_path):
    binary = tmp_path / "binary.toml"
    binary.write_bytes(b"\xff\xfe\x00\x01[probe]\x80")
    deep = tmp_path / "deep.toml"
    deep.write_text("[probe]\nlength = " + "[" * 5000 + "]" * 5000 + "\n")
    return {"directory": str(tmp_path), "empty path": "", "binary": str(binary), "deep": str(deep)}


@pytest.mark.parametrize("command", ["dock", "params", "montecarlo", "modes", "retract"])
def test_unreadable_scenario_files_are_one_line(tmp_path, command):
    for what, path in _bad_scenarios(tmp_path).items():
        code, _, err = run([command, "--scenario", path])
        assert code == 2, (what, err[-500:])
        one_line(err)


@pytest.mark.parametrize("argv, target", [
    (["dock", "--links", "2", "--time-limit", "0.02"], "casadock.cli.dock.simulate_docking"),
    (["modes", "--lengths", "5"], "casadock.analyse.modes.spectra"),
    (["montecarlo", "--samples", "2", "--links", "2"], "casadock.cli.montecarlo.run_montecarlo"),
    (["reproduce"], "casadock.cli.reproduce.reproduce"),
    (["retract", "--strategy", "constant", "--links", "2"], "casadock.cli.retract.retract"),
])
def test_unwritable_out_is_found_before_computing(monkeypatch, argv, target):
    def computed(*a, **k):
        raise AssertionError("computed before checking --out")

    monkeypatch.setattr(target, computed)
    code, _, err = run([*argv, "--out", "/proc"])  # exists; nothing can be created there, not even by root
    assert code == 2 and "--out" in one_line(err)


# ---------------------------------------------------------------- SIGTERM and the pool

def _children(pid: int) -> set[int]:
    kids = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            with contextlib.suppress(OSError, IndexError):
                if int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    kids.add(int(entry.name))
    return kids


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
def test_sigterm_leaves_no_pool_workers(tmp_path):
    log = open(tmp_path / "stderr", "w+")  # not a pipe: orphaned workers would hold it open
    proc = subprocess.Popen([sys.executable, "-m", "casadock", "montecarlo", "--links", "2", "--samples", "400",
                             "--workers", "2", "--time-limit", "2"], stdout=subprocess.DEVNULL, stderr=log,
                            cwd=tmp_path)  # outside the checkout (test_stiff_docking_ends_instead_of_hanging)
    workers: set[int] = set()
    try:
        deadline = time.time() + 60
        while time.time() < deadline and len(workers) < 2:
            workers = _children(proc.pid)
            time.sleep(0.2)
        assert len(workers) >= 2, "the pool never started"
        time.sleep(0.5)
        proc.send_signal(signal.SIGTERM)
        code = proc.wait(timeout=30)
        time.sleep(0.5)
        alive = [w for w in workers if Path(f"/proc/{w}").exists()
                 and "Z" not in Path(f"/proc/{w}/stat").read_text().rsplit(")", 1)[1].split()[0]]
        log.seek(0)
        assert code == 143 and not alive, (code, alive, log.read()[-500:])
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.wait()
        for pid in workers:  # this test's orphans, should any be left (checked to be casadock's)
            with contextlib.suppress(OSError):
                if b"casadock" in Path(f"/proc/{pid}/cmdline").read_bytes():
                    os.kill(pid, signal.SIGKILL)
        log.close()


# ---------------------------------------------------------------- flags

def test_retract_equal_lengths_names_the_flags(monkeypatch):  # a ZeroDivisionError before
    _no_study(monkeypatch)
    code, _, err = run(["retract", "--from", "10", "--to", "10"])
    line = one_line(err)
    assert code == 2 and "--from" in line and "--to" in line


def test_the_study_checks_name_the_flag_the_user_typed():  # the study's own check, before computing
    code, _, err = run(["retract", "--from", "5", "--to", "10"])
    line = one_line(err)
    assert code == 2 and "--to" in line and "--from" in line and "final_length" not in line


def _no_study(monkeypatch):
    """Checks come before any computation: a retraction study reached is a failure (and the
    old code, which reached it, fails fast rather than solving an OCP)."""
    def computed(*a, **k):
        raise AssertionError("the study ran")

    monkeypatch.setattr("casadock.cli.retract.retract", computed)


def test_workers_are_capped(monkeypatch):
    import casadock.parallel as parallel

    _no_study(monkeypatch)

    seen = []
    real = parallel.ProcessPoolExecutor

    def recording(*a, max_workers=None, **k):
        seen.append(max_workers)
        return real(*a, max_workers=max_workers, **k)

    monkeypatch.setattr(parallel, "ProcessPoolExecutor", recording)
    assert parallel.run_tasks(abs, [-1, -2], workers=1000) == [1, 2]
    assert seen == [2]
    code, _, err = run(["montecarlo", "--workers", "1000", "--samples", "2"])
    assert code == 2 and "--workers" in one_line(err)
    for w in ("0", "-1", "2"):
        code, _, err = run(["retract", "--workers", w])
        assert code == 2 and "--workers" in one_line(err)


@pytest.mark.parametrize("argv, words", [
    (["regenerate", "--links", "61"], ["--links", "60"]),
    (["regenerate", "--bogus"], ["unrecognized"]),
    (["regenerate", "--into", ""], ["--into", "empty"]),
    (["regenerate", "--into", "{a file}", "--links", "1"], ["--into", "not a folder"]),
    (["dock", "--out", ""], ["--out", "empty"]),
])
def test_regenerate_and_empty_paths(argv, words, tmp_path):
    a_file = tmp_path / "a_file"  # a path that exists and is not a folder, wherever the tests run from
    a_file.write_text("")
    code, _, err = run([str(a_file) if a == "{a file}" else a for a in argv])
    line = one_line(err)
    assert code == 2 and all(w in line for w in words), line


def test_modes_absurd_length_and_jerk_weight(monkeypatch):
    _no_study(monkeypatch)
    code, _, err = run(["modes", "--lengths", "1e308"])
    assert code == 2 and "--lengths" in one_line(err)
    code, _, err = run(["retract", "--jerk-weight", "inf"])
    assert code == 2 and "--jerk-weight" in one_line(err)


def test_failed_ocp_predicts_nothing():
    from casadock.simulate import RetractionSummary
    from casadock.studies.retraction import RetractionStudy

    summary = RetractionSummary(initial_vibration_energy_J=1.0, final_vibration_energy_J=1.0, peak_vibration_energy_J=1.0,
                                peak_mid_acceleration_m_s2=0.1, peak_mid_acceleration_time_s=0.0,
                                peak_actuator_force_N=1.0, peak_torque_N_m=0.0,
                                final_length_m=5.0, actuator_work_J=0.0, dissipated_energy_J=0.0,
                                energy_balance_error_J=0.0)
    baseline = types.SimpleNamespace(summary=summary, t=np.zeros(11))
    solution = types.SimpleNamespace(status="Maximum_Iterations_Exceeded", success=False, solve_s=1.0, iterations=3000,
                                     predicted_final_vibration_energy_J=0.5, predicted_peak_mid_acceleration_m_s2=0.2,
                                     reference_final_vibration_energy_J=1.0, stages=())
    study = types.SimpleNamespace(strategy="optimal", start="mode", solution=solution, baseline=baseline, optimal=None,
                                  ensemble=None, result=None,
                                  manoeuvre=types.SimpleNamespace(duration=60.0, initial_length=10.0,
                                                                  final_length=5.0, intervals=10))
    out = RetractionStudy.summary(study)
    assert out.final_vibration_energy_J is None and out.optimisation.ratio_to_constant_rate is None
    assert out.optimisation.predicted_final_vibration_energy_J is None
    assert out.optimisation.predicted_peak_mid_acceleration_m_s2 is None
    assert out.to_json()["predicted_final_vibration_energy_J"] is None  # a null key, not a missing one


# ---------------------------------------------------------------- contacts from the integrator

@pytest.mark.parametrize("stiffness", [1e8, 1e14])
def test_contacts_do_not_depend_on_the_output_step(stiffness):  # counted from the integrator, not the grid
    sc = presets.paper_long().with_values({"probe.links": 2, "contact.stiffness": stiffness})
    fine, coarse = (simulate_docking(sc, SimulationOptions(time_limit=0.3, output_step=dt)).summary
                    for dt in (1e-5, 2e-4))
    assert fine.contacts == coarse.contacts >= 1
    assert fine.peak_contact_force_N == pytest.approx(coarse.peak_contact_force_N, rel=1e-4)
    assert fine.first_contact_duration_s == pytest.approx(coarse.first_contact_duration_s, abs=2e-8)
    if stiffness == 1e14:  # the contact lasts less than one 10 us output step
        assert fine.first_contact_duration_s < 1e-5


# ---------------------------------------------------------------- atomic outputs

def test_interrupted_csv_leaves_no_truncated_file(tmp_path, monkeypatch):
    from casadock.report import histories

    r = simulate_docking(presets.paper_long().with_values({"probe.links": 1}), SimulationOptions(time_limit=0.01))

    def interrupted(fname, *a, **k):
        Path(fname).write_text("t_s,x\n0,")
        raise KeyboardInterrupt

    monkeypatch.setattr(histories.np, "savetxt", interrupted)
    with pytest.raises(KeyboardInterrupt):
        histories.write_docking_history(r, tmp_path / "docking.csv")
    assert list(tmp_path.iterdir()) == []


# ---------------------------------------------------------------- --version, and no unit "1" after a count's range

def test_version_and_no_unit_one():
    code, out, _ = run(["--version"])
    assert code == 0 and casadock.__version__ in out
    code, _, err = run(["dock", "--links", "0"])
    assert code == 2 and one_line(err).endswith("must be >= 1 and <= 60"), err


# ---------------------------------------------------------------- property-based fuzz

NAMES = [name for name, _, _ in iter_parameters(presets.paper_long())]


def _out_of_range(name):
    meta = spec(name)
    bad = [st.just("nan"), st.just("inf"), st.just("-inf"), st.text(min_size=1).filter(_not_a_number)]
    if meta["low"] is not None:
        bad.append(st.floats(max_value=meta["low"], exclude_max=not meta["low_open"], allow_nan=False,
                             allow_infinity=False).map(repr))
    if meta["high"] is not None:
        bad.append(st.floats(min_value=meta["high"], exclude_min=not meta["high_open"], allow_nan=False,
                             allow_infinity=False).map(repr))
    if meta["integer"]:
        bad.append(st.floats(allow_nan=False, allow_infinity=False).filter(lambda v: not v.is_integer()).map(repr))
    return st.one_of(bad)


def _not_a_number(text):
    try:
        float(text)
        return False
    except ValueError:
        return True


@st.composite
def invalid_assignment(draw):
    name = draw(st.sampled_from(NAMES))
    value = draw(_out_of_range(name))
    return f"{name}={value}"


FUZZ = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@FUZZ
@given(invalid_assignment())
def test_fuzz_invalid_set_is_exit_2_one_line(assignment):
    if "\n" in assignment or "\r" in assignment or not assignment.partition("=")[2].strip():
        assignment = assignment.replace("\n", " ").replace("\r", " ") + "x"
    code, _, err = run(["params", "--set", assignment])
    assert code == 2, (assignment, err)
    one_line(err)


@FUZZ
@given(st.sampled_from(NAMES), st.one_of(st.booleans(), st.lists(st.integers(), max_size=2), st.text(),
                                          st.dictionaries(st.text(max_size=3), st.integers(), max_size=2)))
def test_fuzz_scenario_values_of_the_wrong_type(tmp_path_factory, name, value):
    section, key = name.split(".")
    if isinstance(value, str) and not _not_a_number(value):
        value = value + "?"  # a string that reads as a number is not wrong
    f = tmp_path_factory.mktemp("fuzz") / "s.toml"
    f.write_text(f"[{section}]\n{key} = {json.dumps(value) if not isinstance(value, dict) else _inline(value)}\n")
    code, _, err = run(["params", "--scenario", str(f)])
    assert code == 2, (f.read_text(), err)
    one_line(err)


def _inline(d):
    return "{" + ", ".join(f"{json.dumps(k)} = {v}" for k, v in d.items()) + "}"


@FUZZ
@given(st.binary(max_size=200))
def test_fuzz_scenario_file_bytes_never_traceback(tmp_path_factory, data):
    f = tmp_path_factory.mktemp("fuzz") / "s.toml"
    f.write_bytes(data)
    code, _, err = run(["params", "--scenario", str(f)])
    assert code in (0, 2), err
    if code == 2:
        one_line(err)


@FUZZ
@given(st.one_of(st.text(max_size=40), st.floats(), st.booleans(),
                 st.dictionaries(st.sampled_from(["kind", "mean", "sd", "low", "high", "value", "normal"]),
                                 st.one_of(st.floats(), st.text(max_size=5), st.booleans()), max_size=3)))
def test_fuzz_distributions_parse_or_say_why(value):
    try:
        dist = parse_distribution("offset", value)
    except ParameterError as exc:
        assert "\n" not in str(exc).strip() or "\n" in repr(value)
    else:
        lo, hi = dist.support()
        assert not (np.isnan(lo) or np.isnan(hi))


@pytest.mark.parametrize("argv, words", [
    (["retract", "--strategy", "mpc", "--seed", "-1", "--links", "2"], ["--seed", ">= 0"]),
])
def test_a_negative_seed_is_one_line_not_numpy_s_traceback(argv, words, capsys):
    from casadock.cli import main

    code = main(argv)
    text = capsys.readouterr().err
    err = [ln for ln in text.splitlines() if "error" in ln]  # after the stage lines, if any
    assert code == 2 and len(err) == 1 and all(w in err[0] for w in words) and "Traceback" not in text, text


def test_the_executor_refuses_no_workers_before_any_work():
    """study_mpc(workers=0) and every other composition reach the one executor."""
    from casadock.parallel import run_tasks
    from casadock.params import ParameterError

    for bad in (0, -1, 1.5, True):
        with pytest.raises(ParameterError, match="workers must be an integer >= 1"):
            run_tasks(abs, [1, 2], workers=bad)


def test_a_closed_stdout_is_one_line_on_stderr(tmp_path):
    """`casadock params --json >&-`: nowhere to print, exit 2, not an AttributeError."""
    proc = subprocess.run([sys.executable, "-c", "import os, sys; os.close(1); sys.stdout = None; "
                           "from casadock.cli import main; sys.exit(main(['params', '--json']))"],
                          capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert proc.returncode == 2 and "standard output is closed" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize("argv, words", [
    (["retract", "--strategy", "constant", "--torque", "50"], ["--torque", "--strategy"]),
    (["dock", "--compare", "--case", "short"], ["--case", "--compare"]),
    (["montecarlo", "--compare", "--case", "long", "--samples", "2"], ["--case", "--compare"]),
    (["regenerate", "--configuration", "bogus", "--links", "2", "--check"], ["--configuration", "'bogus'", "docking"]),
    (["dock", "--set", "probe.links=1e9"], ["probe.links", "integer", "<= 60"]),
])
def test_a_flag_that_would_be_ignored_or_a_bad_value_is_one_line(argv, words, capsys):
    """Flags another one overrides are errors, not silently ignored; a wrong-typed value names
    its valid range; regenerate's unknown configuration is one line, not a usage block."""
    from casadock.cli import main

    code = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and all(w in err[0] for w in words), err


def test_a_scenario_file_with_a_byte_order_mark_is_read(tmp_path):
    from casadock.params import load_scenario

    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf[probe]\nlength = 8\n")
    assert load_scenario(path).probe.length == 8.0


def test_integers_beyond_any_float_and_missing_arguments_are_parameter_errors(tmp_path, capsys):
    """A 400-digit link count (by --set, in TOML, through with_values), a None scenario, a None
    length: each a ParameterError naming what is wrong, never OverflowError or AttributeError."""
    import casadock
    from casadock.analyse import natural_frequencies
    from casadock.cli import main
    from casadock.params import ParameterError

    huge = 10**400
    with pytest.raises(ParameterError, match=r"probe.links = 10000000\.\.\. \(401 digits\) is out of range"):
        casadock.presets.paper_long().with_values({"probe.links": huge})
    (tmp_path / "big.toml").write_text(f"[probe]\nlinks = {huge}\n")
    for argv in (["dock", "--set", f"probe.links={huge}"], ["dock", "--scenario", str(tmp_path / "big.toml")]):
        assert main(argv) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "401 digits" in err[0], err
    for call in (lambda: casadock.simulate_docking(None), lambda: casadock.retract(None)):
        with pytest.raises(ParameterError, match="scenario must be a casadock Scenario"):
            call()
    with pytest.raises(ParameterError, match="length must be a number"):
        natural_frequencies(casadock.presets.paper_long(), None, 3)


@pytest.mark.parametrize("argv, flag", [(["dock", "--time-limit", "0"], "--time-limit"),
                                        (["montecarlo", "--seed", "-1", "--samples", "2"], "--seed")])
def test_messages_name_the_flag_the_user_typed(argv, flag, capsys):
    from casadock.cli import main

    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    internal = flag.lstrip("-").replace("-", "_")  # the option's name in the code: time_limit, seed
    assert len(err) == 1 and flag in err[0] and not re.search(rf"(?<![-\w]){internal}\b", err[0]), err
