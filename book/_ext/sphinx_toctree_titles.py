"""Spare Sphinx 7.4 a full copy of every document's contents for each page's sidebar.

The theme's sidebar (sphinx-book-theme's ``sbt-sidebar-nav.html``) asks every page for the
book's toctree with ``titles_only=True``: document titles, no sections. Sphinx 7.4 builds it
in ``_entries_from_toctree``: for each document it first copies the document's whole table
of contents (``_toctree_standard_entry``, pruned at the document's ``tocdepth``, not at the
caller's ``maxdepth``), then, because of ``titles_only``, deletes everything below the title
except sub-toctrees. The API page's table of contents lists every documented object (4167
nodes), so each of the book's 64 pages (the 51 source pages of ``sphinx.ext.viewcode``
included) copied it once for nothing: about a third of a full build's time (14 of 42 s,
measured with cProfile on 2026-12-24).

With ``titles_only``, this extension hands ``_toctree_standard_entry`` what the deletion would
have left: each top-level entry's title, and below it only the sub-toctrees found there. The
resulting toctree is the same node for node; the pages are byte-identical
(``tests/test_browser.py`` checks the equivalence on the built book's environment, every
page, both ways). Where the shortcut's reasoning does not cover a document's contents (a
``tocdepth`` set, ``collapse``, ``only`` nodes, an entry of another shape), Sphinx's own path
runs. Only for the Sphinx versions it was checked against (:data:`CHECKED`); elsewhere it
does nothing.
"""

from __future__ import annotations

import contextvars
from typing import Any

import sphinx
from docutils import nodes
from sphinx import addnodes
from sphinx.environment.adapters import toctree as _toctree

#: Sphinx versions (major, minor) whose toctree code this was written and checked against.
CHECKED = {(7, 4)}

_ORIGINAL_ENTRIES = _toctree._entries_from_toctree
_ORIGINAL_STANDARD_ENTRY = _toctree._toctree_standard_entry
#: Whether the toctree being resolved keeps titles only (set around each resolution).
_TITLES_ONLY: contextvars.ContextVar[bool] = contextvars.ContextVar("titles_only", default=False)


def _entries_from_toctree(env: Any, prune: bool, titles_only: bool, *args: Any, **kwargs: Any):
    token = _TITLES_ONLY.set(titles_only)
    try:
        return _ORIGINAL_ENTRIES(env, prune, titles_only, *args, **kwargs)
    finally:
        _TITLES_ONLY.reset(token)


def titles_and_subtrees(toc: nodes.bullet_list) -> nodes.bullet_list | None:
    """What ``titles_only`` keeps of a document's contents, as fresh nodes; ``None`` where
    the contents have a shape this does not cover (then Sphinx's own path runs).

    Each top-level entry keeps its title paragraph and, if it had a sub-list, that list with
    only the sub-toctrees found anywhere below the entry (Sphinx's deletion does
    ``top_level[1][:] = subtrees``, or drops the sub-list when there are none).
    """
    light = toc.copy()
    for item in toc.children:
        if not isinstance(item, nodes.list_item) or not 1 <= len(item) <= 2:
            return None
        if not isinstance(item[0], addnodes.compact_paragraph):
            return None
        kept = item.copy()
        kept.append(item[0].deepcopy())
        if len(item) == 2:
            if not isinstance(item[1], nodes.bullet_list):
                return None
            subtrees = []
            for node in item[1].findall():
                if isinstance(node, addnodes.only):
                    return None
                if isinstance(node, addnodes.toctree):
                    subtrees.append(node.copy())
            sub = item[1].copy()
            sub.extend(subtrees)
            kept.append(sub)
        light.append(kept)
    return light


def _toctree_standard_entry(
    title: str,
    ref: str,
    maxdepth: int,
    toc: nodes.bullet_list,
    toctree_ancestors: Any,
    prune: bool,
    collapse: bool,
    tags: Any,
):
    if _TITLES_ONLY.get() and maxdepth <= 0 and not collapse:
        light = titles_and_subtrees(toc)
        if light is not None:
            toc = light
    return _ORIGINAL_STANDARD_ENTRY(
        title, ref, maxdepth, toc, toctree_ancestors, prune, collapse, tags
    )


def install() -> bool:
    """Put the shortcut in place (idempotent); whether this Sphinx is one it was checked on."""
    if tuple(sphinx.version_info[:2]) not in CHECKED:
        return False
    _toctree._entries_from_toctree = _entries_from_toctree
    _toctree._toctree_standard_entry = _toctree_standard_entry
    return True


def uninstall() -> None:
    """Sphinx's own functions back (for the equivalence test)."""
    _toctree._entries_from_toctree = _ORIGINAL_ENTRIES
    _toctree._toctree_standard_entry = _ORIGINAL_STANDARD_ENTRY


def setup(app: Any) -> dict[str, bool]:
    install()
    return {"parallel_read_safe": True, "parallel_write_safe": True}
