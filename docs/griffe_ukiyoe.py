"""A griffe extension for the API reference: ukiyoe's docstrings are Markdown-friendly prose
with a few reStructuredText habits, which this turns into what mkdocstrings renders.

- Roles (``:class:`Scene```, ``:meth:`Renderer.reference_image```, ``:data:`STAGES```, with
  or without ``~``) become cross-references: ``<autoref optional>`` links to the object's
  page when it is documented, plain code when it is not (an optional reference never fails
  ``mkdocs build --strict``, and names outside the documented API stay readable).
- A paragraph ending in ``::`` before an indented literal block ends in ``:`` (the indented
  block is a Markdown code block already).
- A two-column simple table (``===  ===`` borders, as in :mod:`ukiyoe.viewer`) becomes a
  Markdown definition list.

Nothing in the package changes: the docstrings are rewritten in griffe's copy only.
"""

from __future__ import annotations

import html
import re
from collections.abc import Iterator
from typing import Any

import griffe

ROLE = re.compile(r":(?:py:)?(class|func|meth|attr|data|mod|exc|obj|const):`(~?)([^`<>]+)`")
BORDER = re.compile(r"^(=+)(\s+=+)+\s*$")


def _walk(obj: griffe.Object) -> Iterator[griffe.Object]:
    yield obj
    for member in obj.members.values():
        if member.is_alias:
            continue
        yield from _walk(member)  # type: ignore[arg-type]


def _lookup(root: griffe.Module, path: str) -> griffe.Object | griffe.Alias | None:
    try:
        return root.modules_collection[path]
    except (KeyError, griffe.AliasResolutionError, griffe.CyclicAliasError):
        return None


def _resolve(obj: griffe.Object, root: griffe.Module, name: str) -> str | None:
    """The canonical path of ``name`` as seen from ``obj``, or None."""
    candidates: list[str] = []
    head, _, rest = name.partition(".")
    scope: griffe.Object | None = obj
    while scope is not None:  # the object's own scope, then its parents'
        if head in scope.members:
            candidates.append(f"{scope.members[head].path}{'.' + rest if rest else ''}")
        scope = scope.parent
    candidates += [name, f"{root.name}.{name}"]
    for candidate in candidates:
        found = _lookup(root, candidate)
        if found is None:
            continue
        try:
            target = found.final_target if found.is_alias else found
        except (griffe.AliasResolutionError, griffe.CyclicAliasError):
            continue
        # A field with no docstring of its own is not rendered: point at its class instead.
        if target.is_attribute and target.docstring is None and target.parent is not None:
            if target.parent.is_class:
                target = target.parent
        return target.path
    return None


def _roles(text: str, obj: griffe.Object, root: griffe.Module) -> str:
    def replace(match: re.Match[str]) -> str:
        _, short, name = match.groups()
        name = name.strip().removesuffix("()")
        shown = name.rsplit(".", 1)[-1] if short else name
        if match.group(1) in ("meth", "func"):
            shown += "()"
        code = f"<code>{html.escape(shown)}</code>"
        path = _resolve(obj, root, name)
        if path is None:
            return code
        return f'<autoref optional identifier="{html.escape(path)}">{code}</autoref>'

    return ROLE.sub(replace, text)


def _literal_blocks(text: str) -> str:
    return re.sub(r"::\n(\s*\n)", r":\n\1", text)


def _simple_tables(text: str) -> str:
    lines = text.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        match = BORDER.match(lines[i])
        if not match or len(lines[i].split()) != 2:
            out.append(lines[i])
            i += 1
            continue
        second = lines[i].index("=", len(lines[i].split()[0]))
        end = next((j for j in range(i + 1, len(lines)) if BORDER.match(lines[j])), None)
        if end is None:
            out.append(lines[i])
            i += 1
            continue
        rows: list[tuple[str, str]] = []
        for line in lines[i + 1 : end]:
            term, definition = line[:second].strip(), line[second:].strip()
            if not term and rows:  # a continuation of the row above
                rows[-1] = (rows[-1][0], f"{rows[-1][1]} {definition}")
            elif term:
                rows.append((term, definition))
        for term, definition in rows:
            out += [f"**{term}**", f":   {definition}", ""]
        i = end + 1
    return "\n".join(out)


class ReSTHabits(griffe.Extension):
    """Rewrites the reST habits of ukiyoe's docstrings once the package is loaded."""

    def on_package(self, *, pkg: griffe.Module, **kwargs: Any) -> None:
        for obj in _walk(pkg):
            docstring = obj.docstring
            if docstring is None:
                continue
            value = _simple_tables(_literal_blocks(docstring.value))
            docstring.value = _roles(value, obj, pkg)
