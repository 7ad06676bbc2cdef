"""MkDocs hook: the docstrings' Sphinx roles (``:func:`~ringwing.simulate```), resolved as Sphinx would.

The docstrings are numpydoc, which cross-references with Sphinx roles; mkdocstrings renders a role
as its text (``:func:`` before the name in code).  This hook resolves each role the way Sphinx's
Python domain does (``sphinx.domains.python``, ``PythonDomain.find_obj``) against the objects of
the API reference, from the module and class whose docstring holds it:

* a name without a leading dot: the name itself, then ``class.name``, ``module.name`` and
  ``module.class.name`` (a module role, ``:mod:``, only the name itself);
* a name with a leading dot (``:mod:`.combine```, ``:func:`~.locate.locate```): ``module.class.name``,
  ``module.name``, the name itself, then any object whose name ends in ``.name`` (the only one);
* ``~`` shows the last part of the name only; a leading dot is not shown.

The docstring's module and class are those its object is documented under in the reference (the
heading's identifier: ``ringwing.analysis.corridor`` is in ``ringwing.analysis``), then those it is
defined in.  "The objects of the reference" are the identifiers mkdocs-autorefs knows when every
page has been rendered (each entry, under the name it is documented by and the one it is defined
under), so a resolved role is a link that works.

A role that does not resolve there is looked up the same way among the names of the code (an
importable module or an attribute of one, and Python's builtins, which Sphinx would find through
intersphinx): a private module or an internal constant has no reference entry, and the role is
shown as plain code, as Sphinx shows it.  A role that names nothing at all (a typo, a renamed or
removed function) is broken: a warning naming the page, the docstring's object, its file and the
name, which fails ``mkdocs build --strict``.  The build log (``INFO``) counts the three kinds,
and ``reference/crossrefs.json`` in the site lists every role with what it resolved to.
"""

from __future__ import annotations

import html
import importlib
import inspect
import json
import logging
import re

from mkdocs.plugins import event_priority

log = logging.getLogger("mkdocs.hooks.sphinx_roles")

ROLE = re.compile(r":(?:py:)?(func|class|mod|data|meth|attr|exc|obj|const):<code>(~?)([^<]*)</code>")
#: A role with its own title: ``:func:`the ellipse <ringwing.analysis.landing_ellipse>```.
TITLED = re.compile(r"^(.*?)\s*<([^<>]+)>$", flags=re.S)
#: Where a documented object's docstring starts: its ``doc-object`` block and its identifier.
OBJECT = re.compile(r'<div class="doc doc-object doc-(\w+)">\s*<(?:h\d|a) id="([^"]+)"')
PENDING = re.compile(r'<rw-role role="(\w+)" tilde="(~?)" owner="([^"]*)">([^<]*)</rw-role>')

#: ``{identifier: kind}`` of every documented object seen (module, class, function, attribute).
_kinds: dict[str, str] = {}
#: Roles seen, resolved and not: ``(page, owner, role, target, resolved identifier or None)``.
_roles: list[tuple[str, str, str, str, str | None]] = []


def resolve(role: str, target: str, module: str | None, cls: str | None, objects) -> str | None:
    """The identifier ``target`` refers to from a docstring in ``module`` (and class ``cls``), or None.

    ``objects`` is the collection of identifiers that exist.  ``cls`` is the class's name inside
    its module (``Ring``, not ``ringwing.Ring``).  ``target`` is the role's name without ``~``.
    """
    if target.startswith("."):  # Sphinx's "refspecific" search
        name = target[1:]
        candidates = []
        if module and cls:
            candidates.append(f"{module}.{cls}.{name}")
        if module:
            candidates.append(f"{module}.{name}")
        candidates.append(name)
        found = next((candidate for candidate in candidates if candidate in objects), None)
        if found is None:
            ending = [identifier for identifier in objects if identifier.endswith("." + name)]
            found = ending[0] if len(ending) == 1 else None
        return found
    if target in objects:
        return target
    if role == "mod":
        return None
    candidates = []
    if cls:
        candidates.append(f"{cls}.{target}")
    if module:
        candidates.append(f"{module}.{target}")
    if module and cls:
        candidates.append(f"{module}.{cls}.{target}")
    return next((candidate for candidate in candidates if candidate in objects), None)


def _is_module(path: str) -> bool:
    if _kinds.get(path) == "module":
        return True
    if path in _kinds:
        return False
    try:
        return inspect.ismodule(importlib.import_module(path))
    except Exception:  # not a module, or one that does not import here: not a context to read in
        return False


def _context(owner: str) -> tuple[str | None, str | None]:
    """The module and class (inside the module) a docstring of ``owner`` is read in, as Sphinx's.

    A module's docstring is read in the module, a class's in the class, a function's or
    attribute's in what holds it.
    """
    parts = owner.split(".")
    start = len(parts) if _kinds.get(owner) in ("module", "class") else len(parts) - 1
    for end in range(start, 0, -1):
        prefix = ".".join(parts[:end])
        if _is_module(prefix):
            inside = ".".join(parts[end:start])
            return prefix, inside or None
    return None, None


def _defined_at(owner: str) -> tuple[str | None, str]:
    """Where the object ``owner`` documents is defined: ``(identifier, file)``, if it can be imported."""
    parts = owner.split(".")
    for end in range(len(parts), 0, -1):
        try:
            holder = importlib.import_module(".".join(parts[:end]))
        except ImportError:
            continue
        chain = [holder]
        for part in parts[end:]:
            chain.append(getattr(chain[-1], part, None))
        value = chain[-1]
        if inspect.ismodule(value):
            return value.__name__, getattr(value, "__file__", None) or "?"
        if hasattr(value, "__qualname__") and hasattr(value, "__module__"):
            defined = f"{value.__module__}.{value.__qualname__}"
        else:  # an attribute: where the module or class that holds it is defined, and its name
            outer = chain[-2]
            if outer is None:  # a name the module does not have (mkdocstrings read it statically)
                return None, getattr(holder, "__file__", None) or "?"
            where = outer.__name__ if inspect.ismodule(outer) else f"{outer.__module__}.{outer.__qualname__}"
            defined, value = f"{where}.{parts[-1]}", outer
        try:
            return defined, inspect.getsourcefile(value) or "?"
        except TypeError:
            return defined, "?"
    return None, "?"


def on_pre_build(config):
    """Forget the roles of an earlier build (``mkdocs serve`` rebuilds in one process)."""
    _kinds.clear()
    _roles.clear()


def on_page_content(content, page, config, files):
    """Mark each role with the object whose docstring holds it (resolved in :func:`on_env`)."""
    owners = [(match.start(), match.group(2)) for match in OBJECT.finditer(content)]
    for match in OBJECT.finditer(content):
        _kinds.setdefault(match.group(2), match.group(1))

    def mark(match: re.Match) -> str:
        owner = next((ident for start, ident in reversed(owners) if start < match.start()), "")
        role, tilde, target = match.group(1), match.group(2), match.group(3)
        return f'<rw-role role="{role}" tilde="{tilde}" owner="{html.escape(owner)}">{target}</rw-role>'

    return ROLE.sub(mark, content)


def _shown(tilde: str, target: str) -> str:
    return target.rsplit(".", 1)[-1] if tilde else target.lstrip(".")


def in_code(name: str) -> bool:
    """Whether ``name`` is an importable module or an attribute of one (``ringwing.core.layout.QW``)."""
    parts = name.split(".")
    for end in range(len(parts), 0, -1):
        try:
            value = importlib.import_module(".".join(parts[:end]))
        except ImportError:
            # a module of an extra that is not installed (``ringwing.app.layout`` without dash) is in
            # the code all the same: its file is there (its attributes cannot be looked at)
            if _module_file_exists(".".join(parts[:end])):
                return True
            continue
        except Exception:  # a module that fails to import is not a target either
            return False
        for part in parts[end:]:
            if not hasattr(value, part):
                return False
            value = getattr(value, part)
        return True
    return False


def _module_file_exists(name: str) -> bool:
    """Whether ``name`` is a module whose file exists, found without running it."""
    import importlib.util

    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):  # its parent package does not import, or no such package
        return False


class _InCode:
    """The names of the code (modules and their attributes), looked up lazily as a collection."""

    def __contains__(self, name: str) -> bool:
        return bool(name) and not name.startswith(".") and in_code(name)

    def __iter__(self):  # the "any object ending in .name" search is not done over the code
        return iter(())


def _resolve_everywhere(role, target, owner, page, objects):
    """``(reference entry or None, name in the code or None, the docstring's file)``."""
    contexts = [_context(owner)] if owner else [(None, None)]
    defined, source = _defined_at(owner) if owner else (None, page.file.src_uri)
    if defined and defined != owner:
        contexts.append(_context(defined))
    linked = next(
        (found for module, cls in contexts if (found := resolve(role, target, module, cls, objects))), None
    )
    coded = None
    if linked is None:
        code = _InCode()
        contexts.append(("builtins", None))  # ``ValueError``: Python's own (Sphinx: intersphinx)
        coded = next(
            (found for module, cls in contexts if (found := resolve(role, target, module, cls, code))), None
        )
    return linked, coded, source


@event_priority(0)  # before mkdocs-autorefs (-50) turns the <autoref> elements into links
def on_env(env, config, files):
    """Resolve every marked role: a link, plain code (a name of the code without an entry), or a warning.

    A name of the code that has no reference entry (a private module, an internal constant,
    Python's ``ValueError``) is shown as code, as Sphinx shows a target it has no entry for; a
    name that is neither an entry nor in the code is a broken reference: a warning (an error
    under ``--strict``) naming the docstring's object, its file and the name.
    """
    autorefs = config.plugins["autorefs"]
    objects = set(autorefs._primary_url_map) | set(autorefs._secondary_url_map)
    for file in files:
        page = file.page
        if not (page and page.content and "<rw-role" in page.content):
            continue

        def link(match: re.Match, page=page) -> str:
            role, tilde, owner = match.group(1), match.group(2), html.unescape(match.group(3))
            target = html.unescape(match.group(4)).strip()
            titled = TITLED.match(target)
            title, target = (titled.group(1), titled.group(2).strip()) if titled else (None, target)
            linked, coded, source = _resolve_everywhere(role, target.lstrip("~"), owner, page, objects)
            shown = title or _shown(tilde or ("~" if target.startswith("~") else ""), target.lstrip("~"))
            _roles.append((page.file.src_uri, owner, role, target, linked or (coded and f"code:{coded}")))
            code = f"<code>{html.escape(shown)}</code>"
            if linked is None and coded is None:
                log.warning(
                    f"{page.file.src_uri}: the docstring of {owner or '(page text)'} ({source}) "
                    f"refers to :{role}:`{tilde}{target}`, which is neither in the reference nor in the code"
                )
            if linked is None:
                return code
            return f'<autoref identifier="{html.escape(linked)}">{code}</autoref>'

        page.content = PENDING.sub(link, page.content)
    linked = sum(bool(found) and not found.startswith("code:") for *_, found in _roles)
    coded = sum(bool(found) and found.startswith("code:") for *_, found in _roles)
    log.info(
        f"sphinx roles: {len(_roles)} cross-references; {linked} linked to the reference, {coded} name "
        f"code without a reference entry (shown as code), {len(_roles) - linked - coded} broken"
    )
    return env


def on_post_build(config):
    """Write every role and what it resolved to into ``reference/crossrefs.json`` of the site."""
    from pathlib import Path

    rows = [
        {"page": page, "docstring_of": owner, "role": role, "target": target, "resolved": found}
        for page, owner, role, target, found in _roles
    ]
    path = Path(config["site_dir"]) / "reference" / "crossrefs.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(rows, indent=1), encoding="utf-8")
