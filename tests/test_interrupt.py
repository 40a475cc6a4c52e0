"""Ctrl-C and SIGTERM: recorded as a flag (casadock.interrupt), exit 130 / 143 with one line on
stderr and nothing on stdout, wherever the signal arrives (Python code, a compiled chunk,
CVODES, IPOPT); a signal that a solver turned into an error that a layer below tolerates
still ends the work."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import casadi as ca
import pytest

from casadock import interrupt
from casadock.errors import Interrupted, Terminated
from casadock.parallel import run_tasks

EXIT = {signal.SIGINT: (130, "casadock: interrupted"), signal.SIGTERM: (143, "casadock: terminated")}


def _signalled(argv: list[str], sig: int, first_line: str, delay: float) -> tuple[int, str, list[str]]:
    """Run ``casadock argv``, send ``sig`` ``delay`` s after its first stderr line that starts
    with ``first_line``: (exit status, stdout, stderr lines)."""
    # cwd outside the checkout: `python -m` puts cwd first on sys.path, where the source tree's
    # casadock/ (without derivation/ and generated/ inside it) would shadow the installed one
    proc = subprocess.Popen([sys.executable, "-m", "casadock", *argv], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=Path(__file__).parent)
    lines = []
    try:
        while not lines or not lines[-1].startswith(first_line):
            line = proc.stderr.readline()
            assert line, ("the command ended before its first progress line", lines)
            lines.append(line)
        time.sleep(delay)
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    return proc.returncode, out, [ln for ln in lines + err.splitlines(True) if ln.strip()]


def _check(code, out, lines, sig):
    status, message = EXIT[sig]
    text = "".join(lines)
    assert (code, out) == (status, ""), (code, out, text[-1000:])
    assert lines[-1].strip() == message and sum(ln.strip() == message for ln in lines) == 1, text[-1000:]
    assert "Traceback" not in text and "numerical failure" not in text, text[-1000:]


def _cases(delays, quick):
    """(signal, delay) for SIGINT and SIGTERM at each delay, as ``SIGINT-0.3``; the pairs not in
    ``quick`` are the slow tier's (the quick one keeps each signal and each phase once)."""
    return [pytest.param(sig, delay, id=f"{sig.name}-{delay}",
                         marks=() if (sig.name, delay) in quick else pytest.mark.slow)
            for sig in (signal.SIGINT, signal.SIGTERM) for delay in delays]


@pytest.mark.parametrize("sig, delay", _cases([0.0, 0.3, 0.8], {("SIGINT", 0.0), ("SIGTERM", 0.8)}))
def test_an_interrupted_docking_exits_130_or_143(sig, delay):
    """A slow approach (0.4 m/s: about 4 s simulated, seconds of wall) so that every delay
    falls inside the run."""
    argv = ["dock", "--links", "10", "--time-limit", "5", "--set", "initial.speed=0.4"]
    _check(*_signalled(argv, sig, "casadock: dock", delay), sig)


@pytest.mark.parametrize("sig, delay", _cases([0.2, 0.8], {("SIGINT", 0.2), ("SIGTERM", 0.8)}))
def test_an_interrupted_retraction_exits_130_or_143(sig, delay):
    """Signalled in the CVODES simulations or in IPOPT's solve."""
    argv = ["retract", "--links", "3", "--start", "mode", "--duration", "60", "--intervals", "60"]
    _check(*_signalled(argv, sig, "casadock retract", delay), sig)


def _cvodes_after_a_signal():
    """A CVODES integration during which this process receives SIGINT: CasADi ends it with a
    RuntimeError (the handler's exception, turned into the solver's failure)."""
    x = ca.SX.sym("x", 2)
    F = ca.integrator("F", "cvodes", {"x": x, "ode": ca.vertcat(x[1], -1e4 * x[0])}, 0, list(range(1, 100)),
                      {"reltol": 1e-12, "abstol": 1e-12, "max_num_steps": 10**8})
    threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT)).start()  # seconds before CVODES is done
    F(x0=[1, 0])


def test_a_signal_that_casadi_turned_into_an_error_is_still_recorded():
    with interrupt.handling():
        with pytest.raises(RuntimeError) as failure:
            _cvodes_after_a_signal()
        assert not isinstance(failure.value, KeyboardInterrupt)
        assert interrupt.received() == signal.SIGINT
        with pytest.raises(Interrupted):
            interrupt.check()


def _tolerant(item):
    """A run whose failure the study counts (as Monte Carlo does), not raises."""
    try:
        if item == 1:
            _cvodes_after_a_signal()
        return "ok"
    except RuntimeError:
        return "failed"


def test_the_executor_stops_after_a_run_that_swallowed_the_signal():
    with interrupt.handling():
        with pytest.raises(Interrupted):
            run_tasks(_tolerant, [0, 1, 2, 3])


def test_handling_restores_the_handlers_and_nests():
    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    with interrupt.handling():
        with interrupt.handling():  # a pool inside the command line: the record is kept
            with pytest.raises(Terminated):
                os.kill(os.getpid(), signal.SIGTERM)
                time.sleep(1)  # the handler runs here
        assert interrupt.received() == signal.SIGTERM
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before
    assert interrupt.received() is None
    interrupt.check()  # outside the block, nothing is left to raise


def test_a_signal_inside_cvodes_is_polled_after_the_call_not_raised_through_it():
    """A SIGTERM while CVODES integrates the retraction (10 links: its right-hand side checks for
    signals) ends the run as Terminated, and CVODES writes nothing: raised through it, the
    handler's exception was its "rhs failed: KeyboardInterrupt", a line before the command's."""
    import contextlib
    import io

    from casadock import Manoeuvre, presets
    from casadock.drive import constant_rate_profile
    from casadock.model import mode_state, retraction_model, retraction_parameters
    from casadock.simulate import simulate_retraction

    model = retraction_model(10)
    p = retraction_parameters(model, presets.paper_long())
    x0 = mode_state(model, p, 10.0, 1.0)
    err = io.StringIO()
    with interrupt.handling(), contextlib.redirect_stderr(err):
        threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGTERM)).start()  # seconds before it is done
        with pytest.raises(Terminated):
            simulate_retraction(model, p, x0, constant_rate_profile(Manoeuvre()))
    assert err.getvalue() == ""
