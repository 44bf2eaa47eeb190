"""The user guide as a reader gets it: the book built by `./run docs` (target/book), every
internal link and anchor resolved, and every page opened in headless Chromium, which must
render it, load each image, fetch nothing from outside the book and log no console error.

Chromium runs with every host name but 127.0.0.1 mapped to "not found", so that nothing a
page asks for leaves the machine; each request is still seen in the DevTools log."""

import functools
import http.server
import json
import re
import shutil
import threading
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urldefrag, urlparse

import pytest

ROOT = Path(__file__).resolve().parents[2]
BOOK = ROOT / "target" / "book"
SOURCE = ROOT / "docs"
CHROMIUM = "/usr/bin/chromium"
DRIVER = "/usr/bin/chromedriver"


class _Page(HTMLParser):
    """The ids a page defines and the references it makes (tag, attribute, value)."""

    def __init__(self):
        super().__init__()
        self.ids = set()
        self.refs = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name") if tag == "a" else ("id",):
            if a.get(key):
                self.ids.add(a[key])
        for attr in ("href", "src"):
            if a.get(attr) is not None and tag in ("a", "img", "link", "script", "iframe", "source"):
                self.refs.append((tag, attr, a[attr]))


@functools.lru_cache(maxsize=None)
def _parse(path):
    p = _Page()
    p.feed(Path(path).read_text(errors="replace"))
    return p


def pages_of(book):
    return sorted(p for p in Path(book).rglob("*.html") if "results" not in p.relative_to(book).parts)


def link_failures(book):
    """Every internal link, image and asset that does not resolve, every anchor that names no
    id of its page, and every asset (image, script, style sheet) from outside the book."""
    book = Path(book).resolve()
    _parse.cache_clear()
    out = []
    for page in pages_of(book):
        for tag, attr, value in _parse(page).refs:
            where = f"{page.relative_to(book)}: <{tag} {attr}={value!r}>"
            url = urlparse(value)
            if url.scheme in ("mailto", "javascript", "data"):
                continue
            if url.scheme or value.startswith("//"):
                if tag != "a":
                    out.append(f"{where} loads from outside the book")
                continue
            path, fragment = urldefrag(value)
            target = (page.parent / unquote(path)).resolve() if path else page
            if target.is_dir():
                target = target / "index.html"
            if not target.is_file() or book not in target.parents:
                out.append(f"{where}: no such file in the book")
                continue
            if fragment and target.suffix == ".html" and unquote(fragment) not in _parse(target).ids:
                out.append(f"{where}: no id {fragment!r} in {target.relative_to(book)}")
    return out


def summary_failures():
    """Pages of docs/ that the book's SUMMARY.md does not list (mdBook would leave them out)."""
    listed = set(re.findall(r"\]\(([^)#]+\.md)\)", (SOURCE / "SUMMARY.md").read_text()))
    return [f"docs/{p.name} is not in docs/SUMMARY.md" for p in sorted(SOURCE.glob("*.md"))
            if p.name != "SUMMARY.md" and p.name not in listed]


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def _serve(book):
    handler = functools.partial(_Quiet, directory=str(book))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def _browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--no-first-run", "--disable-extensions", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--window-size=1280,900",
                "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1"):
        opts.add_argument(arg)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    return webdriver.Chrome(service=Service(executable_path=DRIVER), options=opts)


_PAGE_STATE = """
const main = document.querySelector('main');
return {
  ready: document.readyState,
  title: document.title,
  text: main ? main.innerText.trim().length : -1,
  images: Array.from(document.images).map(i => [i.getAttribute('src'), i.complete, i.naturalWidth]),
};
"""


def browser_failures(book, pages):
    """What a reader would see go wrong on each page: a page that does not render (no main
    text), an image that does not load, a request outside the book, a console error."""
    server = _serve(book)
    base = f"http://127.0.0.1:{server.server_port}/"
    driver = _browser()
    out = []
    try:
        driver.set_page_load_timeout(30)
        for page in pages:
            name = Path(page).relative_to(book).as_posix()
            driver.get_log("performance")
            driver.get_log("browser")
            driver.get(base + name)
            state = driver.execute_script(_PAGE_STATE)
            if state["ready"] != "complete" or state["text"] <= 0:
                out.append(f"{name}: not rendered ({state['ready']}, {state['text']} characters of text)")
            for src, complete, width in state["images"]:
                if not complete or width <= 0:
                    out.append(f"{name}: the image {src} did not load")
            for entry in driver.get_log("performance"):
                msg = json.loads(entry["message"])["message"]
                if msg.get("method") == "Network.requestWillBeSent":
                    url = msg["params"]["request"]["url"]
                    if not url.startswith((base, "data:", "blob:", "about:")):
                        out.append(f"{name}: requests {url} from outside the book")
            for entry in driver.get_log("browser"):
                if entry["level"] == "SEVERE":
                    out.append(f"{name}: console error: {entry['message']}")
    finally:
        driver.quit()
        server.shutdown()
    return out


@pytest.fixture(scope="module")
def book():
    if not (BOOK / "index.html").is_file():
        pytest.fail("the book is not built: ./run docs")
    return BOOK


def test_every_page_of_docs_is_in_the_book():
    assert summary_failures() == []


def test_every_internal_link_and_anchor_resolves(book):
    assert len(pages_of(book)) >= 20
    assert link_failures(book) == []


def test_every_page_renders_in_chromium_with_its_images_and_nothing_from_outside(book):
    # toc.html is the sidebar for readers without JavaScript, a frame inside every page
    # rather than a page (its links are checked above)
    pages = [p for p in pages_of(book) if p.name != "toc.html"]
    assert len(pages) >= 20
    assert browser_failures(book, pages) == []


def test_every_figure_of_the_readme_is_in_the_book():
    """The README's figures are the book's: each image it shows stands in a book page too."""
    readme = (ROOT / "README.md").read_text()
    shown = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", readme)
    assert shown, "the README shows no figure"
    book_text = "".join(p.read_text() for p in SOURCE.glob("*.md"))
    for src in shown:
        assert (ROOT / src).is_file(), src
        assert src in book_text, f"{src} is in the README but in no page of the book"


def test_a_broken_image_link_anchor_or_outside_asset_is_caught(book, tmp_path):
    """The checks above fail on a book with one broken image, one broken link, one broken
    anchor and a style sheet from outside (a copy of the book, one page changed)."""
    copy = tmp_path / "book"
    shutil.copytree(book, copy, symlinks=False)
    page = copy / "experiments.html"
    html = page.read_text()
    assert link_failures(copy) == []
    assert browser_failures(copy, [page]) == []
    broken = ('<img src="results/no-such-figure.png" alt="missing">'
              '<a href="no-such-page.html">nowhere</a><a href="using.html#no-such-anchor">x</a>'
              '<link rel="stylesheet" href="https://fonts.example.com/outside.css">')
    page.write_text(html.replace("</main>", broken + "</main>", 1))
    links = link_failures(copy)
    assert any("no-such-figure.png" in f for f in links), links
    assert any("no-such-page.html" in f for f in links), links
    assert any("no-such-anchor" in f for f in links), links
    assert any("outside.css" in f and "outside the book" in f for f in links), links
    seen = browser_failures(copy, [page])
    assert any("no-such-figure.png did not load" in f for f in seen), seen
    assert any("fonts.example.com" in f and "outside the book" in f for f in seen), seen
    assert any("console error" in f for f in seen), seen


def test_the_readme_is_a_front_door():
    """At most 200 lines, the fmpy example within the first 60, the two set-up commands, and
    every link of it to a file of the repository."""
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 200, len(lines)
    first = next(i for i, line in enumerate(lines) if "simulate_fmu(" in line)
    assert first < 60, first
    text = "\n".join(lines)
    assert "./run demo" in text and "./run test" in text
    links = re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text)
    assert len(links) >= 15
    missing = [link for link in links if not (ROOT / link).exists()]
    assert missing == [], missing
