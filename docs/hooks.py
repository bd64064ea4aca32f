"""MkDocs hooks (``hooks:`` in mkdocs.yml): everything on the site that the code can say itself.

- ``on_pre_build``: renders the figures into ``docs/figures/`` with ``docs/gen_figures.py``
  (skipped when they are up to date), so ``mkdocs build`` alone makes a complete site.
- ``on_files``: fails the build when a public name (``ukiyoe.__all__``) has no ``::: ukiyoe.NAME``
  on an API page, so the reference cannot fall behind the package.
- ``on_page_markdown`` fills markers in the pages:

  ``<!-- ukiyoe:cli -->``
      the command line reference, from the argparse parser of :mod:`ukiyoe.cli`;
  ``<!-- ukiyoe:examples -->``
      the gallery: each ``examples/*.py`` with its docstring, its output and its source;
  ``<!-- ukiyoe:count KEY -->`` and ``<!-- ukiyoe:param NAME -->``
      numbers measured while the figures were drawn (``docs/figures/stage-counts.json``);
  ``<!-- ukiyoe:printed NAME -->``
      what a command printed while the figures were made (``docs/figures/printed.json``).
"""

from __future__ import annotations

import argparse
import ast
import importlib.util
import json
import logging
import os
import re
import time
from pathlib import Path
from typing import Any

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
FIGURES = DOCS / "figures"
log = logging.getLogger("mkdocs.hooks.ukiyoe")

MARKER = re.compile(r"<!--\s*ukiyoe:(\w+)(?:\s+([\w.-]+))?\s*-->")
HELP_COLUMNS = "96"  # argparse wraps help to $COLUMNS; fixed, so the page does not depend on it
NOT_ON_API_PAGES = {"__version__"}  # a plain string, shown in the API overview's text


def _gen_figures() -> Any:
    spec = importlib.util.spec_from_file_location("ukiyoe_docs_figures", DOCS / "gen_figures.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def on_pre_build(config: Any, **kwargs: Any) -> None:
    start = time.perf_counter()
    rendered = _gen_figures().generate()
    took = time.perf_counter() - start
    if rendered:
        log.info("rendered the figures into docs/figures in %.1f s", took)
    else:
        log.info("figures up to date (docs/figures)")


def on_files(files: Any, config: Any, **kwargs: Any) -> Any:
    import ukiyoe

    documented: set[str] = set()
    for page in (DOCS / "api").glob("*.md"):
        documented |= set(re.findall(r"^::: ukiyoe\.(\w+)", page.read_text(), re.M))
    missing = sorted(set(ukiyoe.__all__) - documented - NOT_ON_API_PAGES)
    if missing:
        log.warning("public names with no '::: ukiyoe.NAME' on docs/api/*.md: %s", missing)
    return files


# ---------------------------------------------------------------------------------------------
# The command line reference


def _subcommands(parser: argparse.ArgumentParser) -> list[tuple[str, str, argparse.ArgumentParser]]:
    found = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help or "" for a in action._choices_actions}
            for name, sub in action.choices.items():
                found.append((name, helps.get(name, ""), sub))
    return found


def cli_reference() -> str:
    from ukiyoe import cli

    previous = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = HELP_COLUMNS
    try:
        parser = cli._parser()
        parts = ["## `ukiyoe`", "", "```text", parser.format_help().rstrip(), "```", ""]
        for name, summary, sub in _subcommands(parser):
            parts += [f"## `ukiyoe {name}`", ""]
            if summary:
                parts += [summary[0].upper() + summary[1:] + ".", ""]
            parts += ["```text", sub.format_help().rstrip(), "```", ""]
    finally:
        if previous is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = previous
    return "\n".join(parts)


# ---------------------------------------------------------------------------------------------
# The gallery of examples


def _docstring_parts(doc: str) -> tuple[str, list[str]]:
    """``(prose, usage lines)``: the indented lines of an example's docstring are its usage."""
    prose, usage = [], []
    for line in doc.strip().splitlines():
        (usage if line.startswith("    ") else prose).append(line)
    return "\n".join(prose).strip(), [u.strip() for u in usage]


def _committed_image(stem: str) -> str | None:
    """The image this example made on the shared models, committed in docs/gallery/."""
    name = stem.replace("_", "-")
    for candidate in sorted((DOCS / "gallery").glob("*.jpg"), key=lambda p: -len(p.stem)):
        if name == candidate.stem or name.startswith(candidate.stem + "-"):
            return f"gallery/{candidate.name}"
    return None


def examples_gallery() -> str:
    manifest_path = FIGURES / "examples" / "manifest.json"
    manifest = json.loads(manifest_path.read_text()) if manifest_path.is_file() else {}
    shared = ast.get_docstring(ast.parse((ROOT / "examples" / "_shared.py").read_text())) or ""
    parts = [shared.strip(), ""]
    for script in sorted((ROOT / "examples").glob("*.py")):
        if script.name.startswith("_"):
            continue
        source = script.read_text()
        prose, usage = _docstring_parts(ast.get_docstring(ast.parse(source)) or "")
        parts += [f"## `{script.name}`", "", prose, ""]
        if usage:
            parts += ["```sh", *usage, "```", ""]
        ran = manifest.get(script.stem)
        if ran:
            for image in ran["images"]:
                parts += [f"![{script.stem}](figures/examples/{image})", ""]
            parts += [
                "<small>Rendered by this script while the site was built "
                f"(`python examples/{script.name} OUT --size 640x360`).</small>",
                "",
            ]
            if ran["printed"]:
                parts += ["It printed:", "", "```text", *ran["printed"], "```", ""]
        else:
            committed = _committed_image(script.stem)
            if committed:
                parts += [f"![{script.stem}]({committed})", ""]
            parts += [
                "<small>It needs the shared test models (`../shared/models`), so it is not "
                "run for the site; the image is the one it made on them, committed in "
                "`docs/gallery/`.</small>",
                "",
            ]
        parts += [f'??? example "Source: `examples/{script.name}`"', ""]
        parts += ["    ```python", *[f"    {line}".rstrip() for line in source.splitlines()]]
        parts += ["    ```", ""]
    return "\n".join(parts)


# ---------------------------------------------------------------------------------------------
# Measured numbers


def _counts() -> dict[str, Any]:
    return json.loads((FIGURES / "stage-counts.json").read_text())


def _param_table(name: str) -> str:
    found = _counts()[f"param-{name}"]
    keys = list(next(iter(found.values())))
    header = ["value", *[k.replace("_", " ") for k in keys]]
    rows = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for value, numbers in found.items():
        rows.append("| " + " | ".join([value, *[str(numbers[k]) for k in keys]]) + " |")
    return "\n".join(rows)


def benchmarks() -> str:
    """BENCHMARKS.md less its title, its plots (docs/benchmarks/*.png) linked from here."""
    text = (ROOT / "BENCHMARKS.md").read_text().split("\n", 1)[1]
    return text.replace("](docs/benchmarks/", "](benchmarks/")


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any, **kwargs: Any) -> str:
    if "ukiyoe:" not in markdown:
        return markdown

    def fill(match: re.Match[str]) -> str:
        kind, argument = match.groups()
        if kind == "cli":
            return cli_reference()
        if kind == "examples":
            return examples_gallery()
        if kind == "count" and argument:
            return str(_counts()[argument])
        if kind == "printed" and argument:
            return json.loads((FIGURES / "printed.json").read_text())[argument]
        if kind == "param" and argument:
            return _param_table(argument)
        if kind == "benchmarks":
            return benchmarks()
        log.warning("%s: unknown marker %r", page.file.src_uri, match.group(0))
        return match.group(0)

    return MARKER.sub(fill, markdown)
