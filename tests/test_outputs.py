"""--out folders are written aside and moved into place whole (casadock.cli.common.output_dir,
casadock.atomic): two runs into one folder leave one run's files, not a mix; a run that fails
leaves none of its own; what a killed writer left is removed by the next one."""

from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
import time

import pytest

from casadock import atomic
from casadock.cli import main
from casadock.report import reproduce

#: A writer of 30 files into one --out, a few ms apart, each saying which run wrote it.
WRITER = """
import sys, time
from pathlib import Path
from casadock.cli.common import output_dir, outputs
with outputs():
    out = output_dir(Path(sys.argv[1]))
    for i in range(30):
        (out / f"part{i:02d}.txt").write_text(sys.argv[2])
        time.sleep(0.005)
"""


def test_two_runs_into_one_out_leave_one_runs_files(tmp_path):
    out = tmp_path / "out"
    runs = [subprocess.Popen([sys.executable, "-c", WRITER, str(out), tag], cwd=tmp_path) for tag in ("A", "B")]
    assert [r.wait(60) for r in runs] == [0, 0]
    texts = {p.read_text() for p in out.iterdir()}
    assert len(list(out.iterdir())) == 30 and len(texts) == 1, sorted(p.read_text() for p in sorted(out.iterdir()))


def _run(argv):
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()) as err:
        return main(argv), err.getvalue()


def test_a_run_that_fails_leaves_none_of_its_files(tmp_path, monkeypatch):
    """modes --out writes its table, then a figure fails: the folder keeps what it had, no part
    of the run, and no staging folder."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "modes_frequencies.csv").write_text("the previous run's\n")
    (out / "notes.txt").write_text("the user's\n")
    real = atomic.write_text

    def table_then_full_disk(path, text, *a):
        real(path, text, *a)
        raise OSError(28, "No space left on device", str(path.parent / "fig8_mode_shapes_l10.png"))

    monkeypatch.setattr(reproduce, "write_text", table_then_full_disk)
    code, err = _run(["modes", "--lengths", "5", "--out", str(out)])
    assert code == 2 and "fig8_mode_shapes_l10.png" in err
    assert sorted(p.name for p in out.iterdir()) == ["modes_frequencies.csv", "notes.txt"]
    assert (out / "modes_frequencies.csv").read_text() == "the previous run's\n"


def test_a_killed_writers_temporary_files_are_removed_by_the_next(tmp_path):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    old = time.time() - 2 * atomic.STALE_AGE
    stale = [tmp_path / f".docking_long.csv.{dead.pid}.k3j2.tmp", tmp_path / f".casadock-out.{dead.pid}.x9.tmp"]
    stale[0].write_text("half")
    stale[1].mkdir()
    (stale[1] / "fig.png").write_text("half")
    young = tmp_path / f".report.md.{dead.pid}.ab12.tmp"  # may be mid-write in another PID namespace
    living = tmp_path / f".report.md.{os.getppid()}.cd34.tmp"
    for p in (young, living):
        p.write_text("")
    for p in stale + [living]:
        os.utime(p, (old, old))
    atomic.write_text(tmp_path / "report.md", "whole")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([young.name, living.name, "report.md"])


@pytest.mark.parametrize("entry", ["file", "folder"])
def test_outputs_replace_entries_of_the_same_name_only(tmp_path, entry):
    folder = tmp_path / "out"
    folder.mkdir()
    (folder / "keep.txt").write_text("user")
    staging = atomic.staging_folder(folder)
    if entry == "folder":
        (folder / "sub").mkdir()
        (folder / "sub" / "old.txt").write_text("old")
        (staging / "sub").mkdir()
        (staging / "sub" / "new.txt").write_text("new")
    else:
        (folder / "sub").write_text("old")
        (staging / "sub").write_text("new")
    atomic.move_into(staging, folder)
    assert sorted(p.name for p in folder.iterdir()) == ["keep.txt", "sub"]
    assert (folder / "sub" / "new.txt").exists() if entry == "folder" else (folder / "sub").read_text() == "new"
