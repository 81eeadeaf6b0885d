"""End-to-end test of the built book (_build/html) in headless Chromium.

The book is served from 127.0.0.1 with Python's http.server and opened through selenium with
Debian's chromium and chromedriver (installed by .ci/install_chromium.sh). Every chapter page
must show its notebook figures, typeset its math with the bundled MathJax, log no console error
and load nothing from another origin (the book must work offline).

The module builds the HTML itself first, from the committed notebooks (``jupyter-book build
-W``, as ``make html`` does, but without rewriting ``book/scorecard.md``: test_book checks the
committed page against the results). ``make test`` therefore does not build the book before
pytest: the build (about 32 s from nothing, 42 s before book/_ext/sphinx_toctree_titles.py;
a few seconds when only some pages changed) runs on one worker while the other runs other
tests, instead of in front of the whole suite. A failing
build fails :func:`test_the_book_builds_with_warnings_as_errors`, browser or not.

Without the browser the page tests are skipped, except under CI (the environment variable CI
set), where they fail: CI must really run them.
"""

from __future__ import annotations

import functools
import http.server
import os
import re
import shutil
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest
import yaml

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
TOC = ROOT / "_toc.yml"
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
CHROME_ARGS = (
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-dev-shm-usage",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--window-size=1280,1024",
)
PAGE_LOAD_TIMEOUT = 20  # seconds, per page
MATHJAX_TIMEOUT = 20


def _toc_files(node: object) -> list[str]:
    """Every `file:` entry of a jb-book _toc.yml, in order, at any depth."""
    found: list[str] = []
    if isinstance(node, dict):
        if isinstance(node.get("file"), str):
            found.append(node["file"])
        for value in node.values():
            found.extend(_toc_files(value))
    elif isinstance(node, list):
        for item in node:
            found.extend(_toc_files(item))
    return found


def chapter_pages() -> list[str]:
    """The toc's pages under book/chapters, as paths without suffix (book/chapters/ch2_models)."""
    toc = yaml.safe_load(TOC.read_text(encoding="utf-8")) or {}
    pages = []
    for entry in _toc_files(toc):
        stem = re.sub(r"\.(md|ipynb)$", "", entry.strip().lstrip("./"))
        if stem.startswith("book/chapters/") and stem not in pages:
            pages.append(stem)
    return pages


def _missing_requirements() -> list[str]:
    missing = []
    if not (HTML / "index.html").is_file():
        missing.append(f"{HTML / 'index.html'} does not exist (the book build made none)")
    for exe in (CHROMIUM, CHROMEDRIVER):
        if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
            missing.append(f"{exe} is missing (run `bash .ci/install_chromium.sh`)")
    return missing


@pytest.fixture(scope="module")
def built_book() -> Path:
    """``_build/html``, built from the committed notebooks (the HTML only: no execution, and
    ``book/scorecard.md`` is left as committed)."""
    from suspension_lib.reproduction import pipeline

    pipeline.build_html(quiet=True)
    return HTML


def test_the_book_builds_with_warnings_as_errors(built_book: Path) -> None:
    assert (built_book / "index.html").is_file()
    for page in chapter_pages():
        assert (built_book / f"{page}.html").is_file(), f"{page} was not built"


def test_the_sidebar_shortcut_changes_no_toctree(built_book: Path) -> None:
    """book/_ext/sphinx_toctree_titles.py: on the built book's environment, the sidebar's
    toctree (the theme's call: titles only, maxdepth 1, not collapsed, hidden included) of
    every page, and of a source page of viewcode, is the same node for node with the
    shortcut and with Sphinx's own code; and the shortcut does engage for the API page."""
    import pickle
    import sys

    from sphinx import addnodes
    from sphinx.environment.adapters import toctree
    from sphinx.util.tags import Tags

    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        import sphinx_toctree_titles as shortcut
    finally:
        sys.path.pop(0)
    doctrees = ROOT / "_build" / ".doctrees"
    env = pickle.loads((doctrees / "environment.pickle").read_bytes())
    root = pickle.loads((doctrees / f"{env.config.root_doc}.doctree").read_bytes())

    class Builder:  # what _resolve_toctree asks of the HTML builder
        tags = Tags()

        def get_relative_uri(self, source: str, target: str) -> str:
            return f"{source} -> {target}"

    def sidebars() -> dict[str, list[str]]:
        pages = [*sorted(env.all_docs), "_modules/suspension_lib/model/_engine"]
        return {
            page: [
                toctree._resolve_toctree(
                    env, page, Builder(), node, prune=True, maxdepth=1, titles_only=True,
                    collapse=False, includehidden=True,
                ).pformat()
                for node in root.findall(addnodes.toctree)
            ]
            for page in pages
        }  # fmt: skip

    shortcut.uninstall()
    try:
        sphinx_own = sidebars()
        assert shortcut.install()
        ours = sidebars()
    finally:
        shortcut.uninstall()
    assert ours == sphinx_own
    assert len(sphinx_own) >= 10 and all(sphinx_own.values())
    api = env.tocs["book/api"]
    light = shortcut.titles_and_subtrees(api)
    assert light is not None
    assert sum(1 for _ in light.findall()) * 20 < sum(1 for _ in api.findall())


@pytest.fixture(scope="module")
def _requirements(built_book: Path) -> None:
    missing = _missing_requirements()
    if not missing:
        return
    reason = "browser test not run: " + "; ".join(missing)
    if os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no"):
        pytest.fail(reason + " [CI is set: this test must run]", pytrace=False)
    pytest.skip(reason)


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:
        pass


@pytest.fixture(scope="module")
def server(_requirements: None) -> str:
    """Serve _build/html on 127.0.0.1 on a free port; yields the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    httpd.daemon_threads = True
    thread = threading.Thread(target=httpd.serve_forever, name="book-http", daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=5)


def _start_chrome(start, attempts: int = 3):
    """``start()``, again (up to ``attempts`` times) if chromedriver did not come up.

    Selenium gives chromedriver a port it found free by binding port 0 and releasing it; a
    process that binds or connects in between (the Dask tests on the other worker) can take
    it, and chromedriver then exits (or selenium talks to whatever took the port). A new
    attempt gets a new port (the chapter kernels avoid the race with Unix sockets,
    suspension_lib.reproduction.kernels; selenium has no such option). A browser that cannot
    start at all still fails, after the last attempt."""
    for attempt in range(attempts):
        try:
            return start()
        except Exception:
            if attempt == attempts - 1:
                raise
    raise AssertionError("unreachable")


@pytest.fixture(scope="module")
def driver(_requirements: None, tmp_path_factory: pytest.TempPathFactory):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for arg in CHROME_ARGS:
        options.add_argument(arg)
    profile = tmp_path_factory.mktemp("chromium-profile")
    options.add_argument(f"--user-data-dir={profile}")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    drv = _start_chrome(lambda: webdriver.Chrome(
        # An explicit driver path: selenium-manager must not try to download one.
        service=Service(executable_path=CHROMEDRIVER), options=options,
    ))  # fmt: skip
    drv.set_page_load_timeout(PAGE_LOAD_TIMEOUT)
    drv.set_script_timeout(MATHJAX_TIMEOUT)
    try:
        yield drv
    finally:
        drv.quit()
        shutil.rmtree(profile, ignore_errors=True)


def _open(driver, url: str) -> None:
    """Load url with an empty console log buffer, so that later entries belong to this page."""
    driver.get_log("browser")  # drain
    driver.get(url)


def _severe(driver) -> list[str]:
    return [e["message"] for e in driver.get_log("browser") if e.get("level") == "SEVERE"]


def _wait_for_mathjax(driver) -> None:
    from selenium.webdriver.support.ui import WebDriverWait

    WebDriverWait(driver, MATHJAX_TIMEOUT, poll_frequency=0.1).until(
        lambda d: d.execute_script(
            "return window.MathJax && MathJax.startup && MathJax.startup.promise ? 'ok' : null"
        ),
        message="MathJax did not start (window.MathJax.startup.promise never appeared)",
    )
    result = driver.execute_async_script(
        """
        const done = arguments[arguments.length - 1];
        MathJax.startup.promise.then(() => done('ok'), (err) => done('error: ' + err));
        """
    )
    assert result == "ok", f"MathJax typesetting failed: {result}"


def _foreign(base: str, urls: list[str]) -> list[str]:
    """The urls (as resolved by the browser) that are not on the origin base."""
    origin = urlsplit(base)
    out = []
    for url in urls:
        parts = urlsplit(url)
        if parts.scheme in ("data", "blob", "about"):
            continue
        if (parts.scheme, parts.netloc) != (origin.scheme, origin.netloc):
            out.append(url)
    return out


_LOADED_URLS_JS = """
const linkRels = ['stylesheet', 'preload', 'modulepreload', 'prefetch', 'preconnect',
                  'dns-prefetch', 'icon', 'font'];
const scripts = Array.from(document.querySelectorAll('script[src]'), (s) => s.src);
const links = Array.from(document.querySelectorAll('link[href]'))
  .filter((l) => l.relList.length === 0 || linkRels.some((r) => l.relList.contains(r))
                 || l.getAttribute('as') === 'font')
  .map((l) => l.href);
const fetched = performance.getEntriesByType('resource').map((e) => e.name);
return {scripts: scripts, links: links, fetched: fetched};
"""


@pytest.mark.parametrize("page", chapter_pages())
def test_chapter_page(driver, server: str, page: str) -> None:
    url = f"{server}/{page}.html"
    _open(driver, url)
    assert "404" not in driver.title, f"{url} was not built: {driver.title}"
    _wait_for_mathjax(driver)

    images = driver.execute_script(
        """
        return Array.from(document.querySelectorAll('.cell_output img'), (img) => ({
          src: img.currentSrc || img.src, complete: img.complete, width: img.naturalWidth}));
        """
    )
    assert images, f"{url}: no <img> in the notebook outputs (.cell_output img)"
    loaded = [i for i in images if i["complete"] and i["width"] > 0]
    assert loaded, f"{url}: no notebook output image loaded: {images}"
    broken = [i["src"] for i in images if not (i["complete"] and i["width"] > 0)]
    assert not broken, f"{url}: output images that did not load: {broken}"

    n_math = driver.execute_script("return document.querySelectorAll('mjx-container').length")
    assert n_math > 0, f"{url}: no typeset math (no mjx-container element)"

    resources = driver.execute_script(_LOADED_URLS_JS)
    external = {kind: _foreign(server, urls) for kind, urls in resources.items()}
    external = {kind: urls for kind, urls in external.items() if urls}
    assert not external, f"{url}: loads resources from outside the book (offline?): {external}"

    # Code inputs are collapsed (myst-nb hide-input: inside a closed <details>).
    shown = driver.execute_script(_SHOWN_INPUTS_JS)
    assert not shown, f"{url}: code inputs shown expanded: {shown[:3]}"

    # Every figure (notebook output image) has a caption.
    uncaptioned = driver.execute_script(_UNCAPTIONED_JS)
    assert not uncaptioned, f"{url}: output images without a figure caption: {uncaptioned}"

    # The generated box "What reproduces and what does not" is near the top (before any h2).
    place = driver.execute_script(_BOX_PLACE_JS)
    assert place == "top", f"{url}: chapter summary box: {place}"

    severe = _severe(driver)
    assert not severe, f"{url}: console errors: {severe}"


_SHOWN_INPUTS_JS = """
return Array.from(document.querySelectorAll('.cell .cell_input'))
  .filter((el) => { const d = el.closest('details'); return !d || d.open; })
  .map((el) => el.textContent.trim().slice(0, 60));
"""

_UNCAPTIONED_JS = """
return Array.from(document.querySelectorAll('.cell_output img'))
  .filter((img) => { const f = img.closest('figure');
                     const c = f && f.querySelector('figcaption');
                     return !(c && c.textContent.trim()); })
  .map((img) => img.currentSrc || img.src);
"""

_BOX_PLACE_JS = """
const box = document.querySelector('.sc-box');
if (!box) return 'missing';
const h2 = document.querySelector('article section h2');
if (!h2) return 'top';
return (box.compareDocumentPosition(h2) & Node.DOCUMENT_POSITION_FOLLOWING) ? 'top' : 'after a h2';
"""

_OVERFLOW_JS = """
const out = [];
const doc = document.documentElement;
if (doc.scrollWidth > window.innerWidth + 1) {
  out.push('page ' + doc.scrollWidth + ' > ' + window.innerWidth);
}
for (const t of document.querySelectorAll('article table, main table')) {
  const box = t.parentElement;
  if (t.scrollWidth > box.clientWidth + 1) {
    out.push('table ' + t.scrollWidth + ' > ' + box.clientWidth);
  }
  if (box.scrollWidth > box.clientWidth + 1) out.push('scrolling box around a table');
}
return out;
"""

_VERDICT_COLUMN_JS = """
const out = [];
for (const th of document.querySelectorAll('table.sc-table th.sc-verdict')) {
  const r = th.getBoundingClientRect();
  if (r.width <= 0 || r.right > window.innerWidth) out.push('Verdict header cut: ' + r.right);
}
for (const td of document.querySelectorAll('table.sc-table td.sc-verdict')) {
  const span = td.firstElementChild || td;
  const r = span.getBoundingClientRect(), c = td.getBoundingClientRect();
  if (r.right > c.right + 1 || r.right > window.innerWidth) out.push('cut: ' + td.textContent);
}
return out;
"""


_TABLE_ROWS_JS = """
const table = arguments[0];
const text = (c) => c.innerText.trim();
return [Array.from(table.querySelectorAll('thead th'), text),
        Array.from(table.querySelectorAll('tbody tr'),
                   (row) => Array.from(row.querySelectorAll('th, td'), text))];
"""


def _table_rows(table) -> tuple[list[str], list[list[str]]]:
    """(header cells, body rows as lists of cell texts) of a rendered table.

    In one script (the rendered text of each cell, as selenium's ``.text``): a WebDriver call
    per cell made the scorecard page alone take about 20 s.
    """
    header, rows = table.parent.execute_script(_TABLE_ROWS_JS, table)
    return header, rows


def _check_scorecard_layout(driver, url: str) -> None:
    """At 1280 × 900: no horizontal overflow, the Verdict column visible, verdicts coloured."""
    from selenium.webdriver.common.by import By

    overflow = driver.execute_script(_OVERFLOW_JS)
    assert not overflow, f"{url}: horizontal overflow at 1280 px: {overflow[:5]}"
    cut = driver.execute_script(_VERDICT_COLUMN_JS)
    assert not cut, f"{url}: Verdict column not fully visible: {cut[:5]}"
    assert driver.find_elements(By.CSS_SELECTOR, "table.sc-table th.sc-verdict")
    colour = driver.execute_script(
        "const s = document.querySelector('span.sc-reproduced');"
        "return s ? getComputedStyle(s).backgroundColor : null;"
    )
    assert colour and colour not in ("rgba(0, 0, 0, 0)", "transparent"), (
        f"{url}: verdicts are not coloured (book/_static/scorecard.css not loaded?)"
    )
    assert driver.find_elements(By.CSS_SELECTOR, "svg.sc-chart"), f"{url}: no summary chart"


def test_scorecard_page(driver, server: str) -> None:
    from selenium.webdriver.common.by import By

    url = f"{server}/book/scorecard.html"
    driver.set_window_size(1280, 900)
    try:
        _open(driver, url)
        _check_scorecard_layout(driver, url)
    finally:
        driver.set_window_size(1280, 1024)
    tables = driver.find_elements(By.TAG_NAME, "table")
    assert tables, f"{url}: no table"

    # The summary table: a "Reproduced" column (independent predictions) with a count in every
    # chapter row, and at least one independent prediction reproduced.
    counts = []
    for table in tables:
        header, rows = _table_rows(table)
        if "Reproduced" in header and "Chapter" in header:
            col = header.index("Reproduced")
            counts += [r[col] for r in rows if r and r[0].startswith("ch") and len(r) > col]
    assert counts, f"{url}: no summary table (Chapter, Reproduced columns)"
    assert all(c.isdigit() for c in counts), f"{url}: summary counts {counts}"
    assert sum(int(c) for c in counts) > 0, f"{url}: no independent prediction reproduced"

    # The ch2 section's claim table: at least one claim with the verdict "reproduced".
    sections = driver.find_elements(
        By.XPATH, "//section[h2[starts-with(normalize-space(.), 'ch2')]]"
    )
    assert sections, f"{url}: no section headed 'ch2: ...'"
    verdicts = []
    for table in sections[0].find_elements(By.TAG_NAME, "table"):
        header, rows = _table_rows(table)
        if "Verdict" in header:
            col = header.index("Verdict")
            verdicts += [r[col] for r in rows if len(r) > col]
    assert "reproduced" in verdicts, f"{url}: no ch2 claim reproduced; verdicts: {verdicts}"

    severe = _severe(driver)
    assert not severe, f"{url}: console errors: {severe}"


def test_index_and_api_pages(driver, server: str) -> None:
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    _open(driver, f"{server}/index.html")
    WebDriverWait(driver, PAGE_LOAD_TIMEOUT, poll_frequency=0.1).until(
        lambda d: (
            d.current_url.endswith("/book/intro.html")
            and d.execute_script("return document.readyState") == "complete"
        ),
        message="index.html did not redirect to book/intro.html",
    )
    assert driver.find_elements(By.TAG_NAME, "h1"), "book/intro.html has no heading"
    severe = _severe(driver)
    assert not severe, f"index.html -> {driver.current_url}: console errors: {severe}"

    url = f"{server}/book/api.html"
    _open(driver, url)
    # The page's text in one call (selenium's .text walks every node of this long page).
    body = driver.execute_script("return document.body.textContent")
    assert "suspension_lib.params" in body, f"{url}: does not document suspension_lib.params"
    severe = _severe(driver)
    assert not severe, f"{url}: console errors: {severe}"


def test_chrome_start_is_attempted_again_then_fails_for_good():
    calls = []

    def flaky():
        calls.append(1)
        if len(calls) < 3:
            raise RuntimeError("chromedriver exited")
        return "driver"

    assert _start_chrome(flaky) == "driver" and len(calls) == 3

    def broken():
        calls.append(1)
        raise RuntimeError("no browser")

    calls.clear()
    with pytest.raises(RuntimeError, match="no browser"):
        _start_chrome(broken)
    assert len(calls) == 3
