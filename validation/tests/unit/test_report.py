"""Unit tests of granular_validation.core.report."""

from __future__ import annotations

import numpy as np
import pandas as pd

from granular_validation.core.report import markdown_table, write_markdown_report


def test_markdown_table():
    df = pd.DataFrame({"N": [16, 32], "L2 error": [5.1234e-3, 1.29e-3], "case": ["a|b", "c"]})
    assert markdown_table(df) == (
        "| N | L2 error | case |\n"
        "| ---: | ---: | :--- |\n"
        "| 16 | 0.005123 | a\\|b |\n"
        "| 32 | 0.00129 | c |"
    )
    indexed = pd.DataFrame({"order": [1.79]}, index=pd.Index(["Gerris"], name="code"))
    assert markdown_table(indexed, "{:.2f}").splitlines()[2] == "| Gerris | 1.79 |"
    assert "NaN" in markdown_table(pd.DataFrame({"x": [np.nan]}))


def test_write_markdown_report(tmp_path):
    df = pd.DataFrame({"N": [16], "error": [5.1e-3]})
    out = write_markdown_report(tmp_path / "report" / "bagnold.md", "Bagnold layer",
                                tables=[("Errors", df)], figures=[("Convergence", "fig/conv.png")],
                                notes=["stress-free lid", "rho_ambient = 1.2"])
    text = out.read_text()
    assert text.startswith("# Bagnold layer\n")
    assert "**Errors**\n\n| N | error |" in text
    assert "![Convergence](fig/conv.png)" in text
    assert "## Notes\n\n- stress-free lid\n- rho_ambient = 1.2\n" in text


def test_checks_pass_fail_and_exit_status(tmp_path, capsys):
    from granular_validation.core.report import Check, checks_table, conclude

    within = Check("L2(u)", 4e-3, 1e-2)
    beyond = Check("hc error", -0.05, 0.03)       # |value| is compared: a negative error fails too
    not_a_number = Check("L2(p)", float("nan"), 1.0)
    condition = Check("steady", False)
    assert within.passed and not beyond.passed and not not_a_number.passed
    assert not condition.passed and Check("steady", True).passed

    assert conclude([within, Check("steady", True)], tmp_path) == 0
    assert conclude([within, beyond], tmp_path) == 1
    out = capsys.readouterr()
    assert "FAILED: hc error" in out.err and "passed: L2(u)" in out.out
    table = pd.read_csv(tmp_path / "checks.csv")
    assert list(table["passed"]) == ["yes", "NO"]
    assert list(checks_table([]).columns) == ["criterion", "value", "tolerance", "passed"]
