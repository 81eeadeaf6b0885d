"""The book's local Sphinx extensions (book/_ext) on small documents of their own.

The built book exercises ``sphinx_toctree_titles`` only with flat contents (its documents
hold no sub-toctree); tests/test_browser.py checks it there, page by page. Here: contents
with a sub-toctree, sections below it, and the shapes it leaves to Sphinx.
"""

from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from docutils import nodes
from sphinx import addnodes
from sphinx.environment.adapters import toctree
from sphinx.util.matching import Matcher
from sphinx.util.tags import Tags

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "book" / "_ext"))
import sphinx_toctree_titles as shortcut  # noqa: E402

sys.path.pop(0)


def _entry(docname: str, anchor: str, title: str, *below: nodes.Node) -> nodes.list_item:
    ref = nodes.reference("", "", nodes.Text(title), internal=True, refuri=docname,
                          anchorname=anchor)  # fmt: skip
    item = nodes.list_item("", addnodes.compact_paragraph("", "", ref))
    if below:
        item.append(nodes.bullet_list("", *below))
    return item


def _toctree(*entries: str) -> addnodes.toctree:
    node = addnodes.toctree()
    node["entries"] = [(None, e) for e in entries]
    node["includefiles"] = list(entries)
    return node


def _env() -> SimpleNamespace:
    """Three documents: ``a`` (sections, and a sub-toctree of ``b`` inside a section), ``b``
    (sections two deep), ``c`` (a toctree of ``a`` and ``c2`` at its top level: a shape the
    shortcut leaves to Sphinx), ``c2``."""
    a = nodes.bullet_list("", _entry("a", "", "title A", _entry("a", "#s1", "section S1"),
                                     _entry("a", "#s2", "section S2", _toctree("b"))))  # fmt: skip
    t = _entry("b", "#t", "section T", _entry("b", "#u", "section U"))
    b = nodes.bullet_list("", _entry("b", "", "title B", t))
    c = nodes.bullet_list("", _entry("c", "", "title C"), _toctree("c2"))
    c2 = nodes.bullet_list("", _entry("c2", "", "title C2", _entry("c2", "#v", "section V")))
    tocs = {"a": a, "b": b, "c": c, "c2": c2}
    return SimpleNamespace(tocs=tocs, metadata={d: {} for d in tocs})


def _entries(env: SimpleNamespace, titles_only: bool, collapse: bool = False) -> str:
    result = toctree._entries_from_toctree(
        env, True, titles_only, collapse, True, Tags(), set(), Matcher([]), Matcher([]),
        _toctree("a", "c"), [],
    )  # fmt: skip
    return "".join(node.pformat() for node in result)


@pytest.mark.parametrize("titles_only", [True, False])
@pytest.mark.parametrize("collapse", [False, True])
def test_the_same_entries_with_and_without_the_shortcut(titles_only, collapse):
    env = _env()
    before = {d: t.pformat() for d, t in env.tocs.items()}
    shortcut.uninstall()
    try:
        sphinx_own = _entries(env, titles_only, collapse)
        assert shortcut.install()
        ours = _entries(env, titles_only, collapse)
    finally:
        shortcut.uninstall()
    assert ours == sphinx_own
    assert {d: t.pformat() for d, t in env.tocs.items()} == before  # the contents untouched
    if titles_only and not collapse:  # the sub-toctree's document came in, no section did
        assert "title B" in sphinx_own and "title C2" in sphinx_own
        assert "section" not in sphinx_own


def test_what_the_shortcut_keeps_and_what_it_leaves_to_sphinx():
    env = _env()
    light = shortcut.titles_and_subtrees(env.tocs["a"])
    assert [type(n).__name__ for n in light.findall()] == [
        "bullet_list", "list_item", "compact_paragraph", "reference", "Text", "bullet_list",
        "toctree",
    ]  # fmt: skip
    assert shortcut.titles_and_subtrees(env.tocs["c"]) is None  # a toctree at the top level
    only = nodes.bullet_list("", _entry("d", "", "D", addnodes.only("", _toctree("b"))))
    assert shortcut.titles_and_subtrees(only) is None
