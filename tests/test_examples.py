"""The shipped examples and the docs' study scripts run against the installed package.

Each example runs whole in its quick mode (a 3-link probe, few samples or intervals); the
docs' study scripts take minutes to hours, so they are imported and asked for their usage,
which proves every name they import still exists. The scenario files load and validate.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
import sys
from pathlib import Path

import pytest

from casadock.params import load_scenario, presets

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))
DOC_SCRIPTS = sorted((ROOT / "docs").glob("*.py"))
#: examples whose quick mode still takes seconds (an OCP solve; replot.py's own run and two
#: processes, its reading tested in-process by test_provenance): the slow tier's
SLOW_EXAMPLES = {"retract.py", "replot.py"}


def _run(args, **env):
    # from outside the checkout, as a user runs them (CI installs the package; the checkout's
    # casadock/ lacks its derivation/ and generated/)
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "MPLBACKEND": "Agg", **env}, cwd=tempfile.gettempdir())


@pytest.mark.parametrize("script", [pytest.param(p, marks=pytest.mark.slow) if p.name in SLOW_EXAMPLES else p
                                    for p in EXAMPLES], ids=lambda p: p.name)
def test_example_runs_quick(script):
    out = _run([str(script), "--quick"])
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip()


@pytest.mark.parametrize("script", DOC_SCRIPTS, ids=lambda p: p.name)
def test_doc_script_imports_and_parses(script):
    out = _run([str(script), "--help"])
    assert out.returncode == 0, out.stderr[-2000:]
    assert "usage" in out.stdout


def test_paper_scenario_files_equal_the_presets():
    assert load_scenario(ROOT / "examples" / "paper_long.toml") == presets.paper_long()
    assert load_scenario(ROOT / "examples" / "paper_short.toml") == presets.paper_short()


def test_real_stage_scenario_loads():
    sc = load_scenario(ROOT / "examples" / "zenit2_stage2.toml")
    assert sc.debris.mass > 1000 and sc.nozzle.exit_radius > sc.nozzle.throat_radius


def _readme_block(after: str) -> str:
    """The README's first Python block after the line that starts with ``after``."""
    text = (ROOT / "README.md").read_text()
    rest = text[text.index("\n" + after):]
    start = rest.index("```python\n") + len("```python\n")
    return rest[start:rest.index("```", start)]


@pytest.mark.slow
def test_the_readme_closed_loop_snippet_finishes_and_reports_its_plans():
    """As a user runs it (a fresh process outside the checkout): it finishes, prints the two
    ratios, and its stderr has the stages and each plant's plans."""
    out = _run(["-c", _readme_block("The closed loop on perturbed plants")])
    assert out.returncode == 0, out.stderr[-2000:]
    ratios = [float(v) for v in out.stdout.split()]
    assert len(ratios) == 2 and all(0 < r < 10 for r in ratios), out.stdout
    for plant in (0, 1):
        assert f"casadock: plant {plant}: first plan: " in out.stderr, out.stderr[-2000:]
        assert f"casadock: plant {plant}: re-plan at 3 s: " in out.stderr, out.stderr[-2000:]
    assert "closed loop: plants ... 100 %, done in" in out.stderr
