"""Messages that say what happened: the value as given, no overflow where none was, the file
a full disk stopped, a cache folder that is discarded is removed; and an error line starts a
line of its own after a progress bar, and never goes to stdout."""

from __future__ import annotations

import contextlib
import errno
import io
import json
import os
import subprocess
import sys

import pytest

from casadock import atomic, progress
from casadock.cli import main
from casadock.cli.modes import parse_lengths
from casadock.model import cache
from casadock.progress import PREFIX, Progress


def run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), [ln for ln in err.getvalue().strip().splitlines() if not ln.startswith(PREFIX)]


def test_a_length_is_shown_as_given():
    code, out, err = run(["modes", "--lengths", "1e-300:1e-300:1"])
    assert code == 2 and len(err) == 1 and "1e-300 m" in err[0] and "0.0 m" not in err[0], err
    assert parse_lengths("5:6:0.1")[3] == 5.3 and parse_lengths("1e-3:3e-3:1e-3") == [1e-3, 2e-3, 3e-3]


def test_a_start_too_slow_for_its_momentum_is_no_overflow():
    """At 1e-300 m/s the linear momentum's square underflows: its relative drift is no figure
    (None), not a NaN that fails the run as an overflow."""
    code, out, err = run(["dock", "--set", "initial.speed=1e-300", "--time-limit", "0.01", "--json"])
    assert code == 0, err
    assert '"outcome": "timeout"' in out and '"momentum_drift_rel": null' in out


def test_a_full_disk_names_the_file(tmp_path, monkeypatch):
    def full(fd):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    out = tmp_path / "out"
    code, _, err = run(["modes", "--lengths", "5", "--out", str(out)])
    assert code == 2 and len(err) == 1, err
    assert repr(str(out / "modes_frequencies.csv")) in err[0] and "No space left" in err[0], err
    assert list(out.iterdir()) == []  # no staging folder, no part of the run


def test_a_cache_entry_that_is_a_folder_is_removed(tmp_path, capsys):
    entry = tmp_path / "docking_n3.so"
    (entry / "inside").mkdir(parents=True)
    assert cache.verified_bytes(entry) is None
    assert not entry.exists() and "discarding" in capsys.readouterr().err
    atomic.write_bytes(entry, b"rebuilt")  # and the rebuilt entry can take its place
    assert entry.read_bytes() == b"rebuilt"


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_an_error_after_a_bar_starts_a_line_of_its_own(monkeypatch):
    """A bar on a terminal is redrawn in place (``\\r``, no newline); the error after it, or
    a log line, starts a fresh line."""
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    bar = Progress("ensemble", enabled=True, stream=term)
    bar(0.5, 1.0)
    progress.say("casadock retract: error: --bogus")
    assert term.getvalue().splitlines()[-1] == "casadock retract: error: --bogus"
    assert term.getvalue().count("\n") == 2  # the bar's line ended, then the error's


@pytest.mark.parametrize("argv", [
    ["dock", "--bogus", "--json"],  # argparse's error
    ["modes", "--count", "0", "--json"],  # a ParameterError
    ["retract", "--strategy", "constant", "--start", "mode", "--mode-energy", "1e300", "--json"],  # log lines too
])
def test_with_stderr_closed_nothing_reaches_stdout(tmp_path, argv):
    """``2>&-``: Python's sys.stderr is None, where print(file=sys.stderr) writes to stdout,
    into the --json reader's input; the exit status alone says what happened."""
    done = subprocess.run([sys.executable, "-m", "casadock", *argv], cwd=tmp_path, stdout=subprocess.PIPE,
                          preexec_fn=lambda: os.close(2), timeout=120)
    assert done.returncode == 2 and done.stdout == b""


def test_with_stderr_closed_a_run_still_answers(tmp_path):
    """The stage lines and the closing summary go nowhere; the JSON comes whole, exit 0 (the
    summary's write had raised: exit 1 and no JSON)."""
    done = subprocess.run([sys.executable, "-m", "casadock", "dock", "--time-limit", "0.05", "--json"], cwd=tmp_path,
                          stdout=subprocess.PIPE, preexec_fn=lambda: os.close(2), timeout=120)
    assert done.returncode == 0 and json.loads(done.stdout)["outcome"] == "timeout"


def test_a_signal_that_a_c_extension_turned_into_another_error_still_exits_by_the_signal(monkeypatch):
    """A SIGTERM arriving inside CasADi's DM.__array__ came out as a SystemError traceback,
    exit 1 (once in a few runs of test_interrupt's retraction); the recorded signal decides."""
    from casadock import interrupt
    from casadock.cli import dock

    def terminated_inside_casadi(args):
        interrupt._received.append(15)
        raise SystemError("<function DM.__array__> returned a result with an exception set")

    monkeypatch.setattr(dock, "run", terminated_inside_casadi)
    code, out, err = run(["dock", "--json"])
    assert (code, out, err) == (143, "", [])  # "casadock: terminated" alone, a PREFIX line
