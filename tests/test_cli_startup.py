"""What a command imports: the usage and the parameter list answer without CasADi, numpy or the
simulation floors, and no command that draws nothing imports matplotlib. Each check runs in
a fresh interpreter, whose sys.modules is the command's own."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from casadock.cli import COMMANDS, parser


def _modules_after(commands: list[list[str]]) -> dict:
    """For each command, run in turn by casadock.cli.main in one fresh interpreter, the heavy
    packages in sys.modules after it: {command: [package, ...]}."""
    script = f"""
import contextlib, io, json, sys
from casadock.cli import main
seen = {{}}
for argv in {commands!r}:
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        try:
            code = main(argv)
        except SystemExit as exc:
            code = exc.code
    assert code == 0, (argv, code)
    seen[" ".join(argv)] = sorted(p for p in ("matplotlib", "casadi", "numpy", "scipy") if p in sys.modules)
print(json.dumps(seen))
"""
    # cwd outside the checkout: `python -c` puts cwd first on sys.path, where the source tree's
    # casadock/ (without derivation/ and generated/ inside it) would shadow the installed one
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                         cwd=Path(__file__).parent)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout)


def test_usage_and_parameters_import_no_solver():
    seen = _modules_after([["--help"]])
    assert seen["--help"] == [], seen
    seen = _modules_after([["params"], ["params", "--json", "--case", "short"]])
    assert all(mods == [] for mods in seen.values()), seen


def test_commands_that_draw_nothing_import_no_matplotlib():
    commands = [["dock", "--links", "2", "--time-limit", "0.01"],
                ["dock", "--links", "2", "--time-limit", "0.01", "--json"],
                ["modes", "--lengths", "5:6:1", "--count", "1"],
                ["montecarlo", "--json", "--links", "2", "--samples", "2", "--time-limit", "0.01"],
                ["retract", "--strategy", "constant", "--links", "2", "--start", "mode", "--duration", "40",
                 "--intervals", "10", "--json"],
                ["regenerate", "--check", "--links", "1"]]
    seen = _modules_after(commands)
    assert all("matplotlib" not in mods for mods in seen.values()), seen
    assert "casadi" in seen["dock --links 2 --time-limit 0.01"]  # the check sees what a command imports


@pytest.mark.parametrize("name", sorted(set(COMMANDS) - {"regenerate"}))
def test_a_subcommand_declares_its_options_when_parsed(name, capsys):
    """The usage lists every subcommand with its line; a subcommand's own --help, its options
    declared by its module on parsing, is complete."""
    assert f"    {name}" in parser().format_help()
    with pytest.raises(SystemExit) as exit_:
        parser().parse_args([name, "--help"])
    assert exit_.value.code == 0
    text = capsys.readouterr().out
    assert text.startswith(f"usage: casadock {name} [-h]") and "options:" in text
