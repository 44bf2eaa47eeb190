"""Every figure the book calls asserted is asserted by the test line that docs/asserted.md
names for its id (the map comes from python/figures_map.py)."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))

import figures_map as fm  # noqa: E402


def test_every_entry_of_the_map_holds():
    assert len(fm.FIGURES) >= 30
    assert fm.failures() == []


def test_the_map_page_is_current():
    """docs/asserted.md is what python/figures_map.py writes."""
    assert fm.MAP.read_text() == fm.table(), "run: python python/figures_map.py"


def test_an_entry_that_no_longer_holds_is_caught(monkeypatch):
    """A figure changed in the book, an id lost or doubled, an assertion changed in its test
    or a span with no entry: each fails the map."""
    fid, said, path, text = fm.FIGURES[4]
    assert "50 000" in said and "50_000" in text
    page, span = fm.spans()[fid][0]
    book = fm.BOOK / page
    original = book.read_text()

    def with_page(new_text, figures=fm.FIGURES):
        monkeypatch.setattr(fm, "FIGURES", figures)
        book.write_text(new_text)
        try:
            return fm.failures()
        finally:
            book.write_text(original)

    assert with_page(original) == []
    assert with_page(original.replace(span, span.replace("50 000", "50 001")))
    assert with_page(original.replace(f'id="fig-{fid}"', 'id="fig-renamed"'))
    assert with_page(original + f'\n<span id="fig-{fid}">{span}</span>\n')
    assert with_page(original + '\n<span id="fig-unlisted">1 bar</span>\n')
    changed = [(f, s, p, t.replace("50_000", "100_000")) if f == fid else (f, s, p, t)
               for f, s, p, t in fm.FIGURES]
    assert with_page(original, changed)
    assert book.read_text() == original
