"""Work around a Sphinx 7.4 bug that emits some inline scripts twice.

Inline scripts added after the builder starts (sphinx-thebe's ``THEBE_JS_URL``,
sphinx-togglebutton's settings) are stored once with ``filename=None`` and once with ``""``,
so both copies reach the page and the browser reports ``Identifier 'THEBE_JS_URL' has
already been declared``. Fixed upstream in Sphinx 8.2 (sphinx-doc/sphinx#13402), which
jupyter-book 1.0.4 cannot use (it pins ``sphinx~=7.0``). Normalising the filename lets
Sphinx's own de-duplication see the two as one.
"""

from __future__ import annotations

from typing import Any

from sphinx.builders.html import StandaloneHTMLBuilder

_original_add_js_file = StandaloneHTMLBuilder.add_js_file


def _add_js_file(self: StandaloneHTMLBuilder, filename: str | None, **kwargs: Any) -> None:
    return _original_add_js_file(self, filename or "", **kwargs)


def setup(app: Any) -> dict[str, bool]:
    StandaloneHTMLBuilder.add_js_file = _add_js_file
    return {"parallel_read_safe": True, "parallel_write_safe": True}
