"""casadock reproduce: the modes section against the paper's printed Table 2."""

import re

import pytest

from casadock.report import reproduce


@pytest.mark.slow
def test_modes_section_reproduces_table_2_as_printed(tmp_path):
    text = reproduce.modes_section(tmp_path)
    for fig in ("fig8_mode_shapes_l10.png", "fig9_mode_shapes_l5.png", "fig10_mid_probe_l10.png",
                "fig11_mid_probe_l5.png", "fig12_mid_probe_acceleration.png", "modes_frequencies.csv"):
        assert (tmp_path / fig).stat().st_size > 0
        if fig.endswith(".png"):
            assert fig in text  # the report shows every figure
    rows = [ln for ln in text.splitlines() if "paper, with eq. 13" in ln]
    assert len(rows) == 3
    for i, row in enumerate(rows):
        values = [float(v) for v in re.findall(r"\|\s*([0-9.]+)\s*(?=\|)", row)[1:]]
        # The paper's printed equations give its printed table to within half a per cent.
        for v, ref in zip(values, reproduce.PAPER_TABLE2[i], strict=True):
            assert abs(v / ref - 1) < 5e-3, (i, v, ref)


@pytest.mark.slow
def test_retraction_section_writes_its_table_and_figures(tmp_path):
    text = reproduce.retraction_section(tmp_path, links=2, plants=1, intervals=60)
    for name in ("retraction_latched.png", "retraction_mpc.png", "retraction_constant.csv",
                 "retraction_optimal.csv", "retraction_summary.json"):
        assert (tmp_path / name).stat().st_size > 0
        if name.endswith(".png"):
            assert name in text  # the report shows every figure
    rows = [ln for ln in text.splitlines() if ln.startswith(("| constant rate", "| optimal", "| receding"))]
    assert len(rows) == 3 and "IPOPT" not in rows[1], rows
