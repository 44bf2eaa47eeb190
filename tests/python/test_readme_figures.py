"""Every figure the README calls asserted is asserted at that figure by the line that
tests/README.md names (the table comes from python/readme_figures.py)."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))

import readme_figures as rf  # noqa: E402


def row_failures(row, readme):
    """Why one row of the table does not hold, or None."""
    said, path, n, text = row
    if rf.flat(said) not in rf.flat(readme):
        return f"the README no longer states: {said}"
    lines = (ROOT / path).read_text().splitlines()
    if not (0 < n <= len(lines)) or lines[n - 1].strip() != text:
        return f"{path}:{n} is not `{text}`"
    return None


def test_every_row_of_the_table_holds():
    readme = (ROOT / "README.md").read_text()
    rows = rf.rows_of(rf.TABLE.read_text())
    assert len(rows) == len(rf.FIGURES) >= 30
    failures = [f for f in (row_failures(r, readme) for r in rows) if f]
    assert failures == [], failures


def test_the_table_is_current():
    """tests/README.md is what python/readme_figures.py writes: no line number has moved."""
    assert rf.TABLE.read_text() == rf.table(), "run: python python/readme_figures.py"


def test_a_row_that_no_longer_holds_is_caught():
    readme = (ROOT / "README.md").read_text()
    said, path, n, text = rf.rows_of(rf.TABLE.read_text())[4]
    assert row_failures((said, path, n, text), readme) is None
    assert row_failures((said.replace("50 000", "50 001"), path, n, text), readme)
    assert row_failures((said, path, n + 1, text), readme)
    assert row_failures((said, path, n, text.replace("50_000", "100_000")), readme)
