"""MkDocs hook: the docstrings' Sphinx roles (``:func:`~ringwing.simulate```) as code, linked if they can.

The docstrings are numpydoc, which cross-references with Sphinx roles; mkdocstrings renders a role
as its text (``:func:`` before the name).  This drops the role, applies ``~`` (the last part of
the name only) and, for a full name (``ringwing...``), lets mkdocs-autorefs link it to its
reference entry: an optional reference, plain code where the name has no entry.  A relative name
(``.fields``, ``simulate_many``) stays plain code: the page it would resolve against is not known here.
"""

from __future__ import annotations

import html
import re

ROLE = re.compile(r":(?:func|class|mod|data|meth|attr|exc|obj|const|py:\w+):<code>(~?)([^<]*)</code>")


def _replace(match: re.Match) -> str:
    tilde, target = match.group(1), html.unescape(match.group(2)).strip()
    shown = target.rsplit(".", 1)[-1] if tilde else target.lstrip(".")
    code = f"<code>{html.escape(shown)}</code>"
    if target.startswith("ringwing."):
        return f'<autoref identifier="{html.escape(target)}" optional>{code}</autoref>'
    return code


def on_page_content(content, page, config, files):
    """Rewrite the roles in a page's HTML (before mkdocs-autorefs resolves its references)."""
    return ROLE.sub(_replace, content)
