"""Messages that say what happened: the value as given, no overflow where none was, the file
a full disk stopped, a cache folder that is discarded is removed; and an error line starts a
line of its own after a progress bar, and never goes to stdout."""

from __future__ import annotations

import contextlib
import errno
import io
import os

from casadock import atomic
from casadock.cli import main
from casadock.cli.modes import parse_lengths
from casadock.model import cache
from casadock.progress import PREFIX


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
