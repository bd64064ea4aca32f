"""The public API: every exported name exists and is documented; the package is typed."""

from __future__ import annotations

import importlib
import inspect
from pathlib import Path

import pytest
import ukiyoe as ue

MODULES = [
    "ukiyoe",
    "ukiyoe.scene",
    "ukiyoe.styles",
    "ukiyoe.camera",
    "ukiyoe.renderer",
    "ukiyoe.frame",
    "ukiyoe.errors",
    "ukiyoe.stages",
    "ukiyoe.demo",
    "ukiyoe.bench",
    "ukiyoe.cli",
]


@pytest.mark.parametrize("name", MODULES)
def test_every_public_name_is_documented(name: str) -> None:
    module = importlib.import_module(name)
    assert module.__doc__, f"{name} has no docstring"
    for attr in module.__all__:
        value = getattr(module, attr)
        if inspect.isclass(value) or inspect.isfunction(value) or inspect.ismodule(value):
            assert inspect.getdoc(value), f"{name}.{attr} has no docstring"
        if inspect.isclass(value) and value.__module__.startswith("ukiyoe"):
            for member, item in vars(value).items():
                if member.startswith("_"):
                    continue
                if inspect.isfunction(item) or isinstance(item, (property, classmethod)):
                    assert inspect.getdoc(item), f"{name}.{attr}.{member} has no docstring"


def test_native_functions_are_documented() -> None:
    for attr in ue._ukiyoe.__all__:
        if attr != "__version__":
            assert getattr(ue._ukiyoe, attr).__doc__, f"_ukiyoe.{attr} has no docstring"


def test_package_ships_stubs_and_marker() -> None:
    folder = Path(ue.__file__).parent
    assert (folder / "py.typed").is_file()
    stub = (folder / "_ukiyoe.pyi").read_text()
    for attr in ue._ukiyoe.__all__:
        assert attr in stub, f"_ukiyoe.{attr} is missing from _ukiyoe.pyi"


def test_version_is_the_crates() -> None:
    assert ue.__version__.count(".") == 2
    assert all(part.isdigit() for part in ue.__version__.split("."))


def test_enums_are_choices_not_strings() -> None:
    for enum_type in (ue.BuiltinPattern, ue.Shading, ue.Preset, ue.Projection):
        assert all(isinstance(m.value, str) for m in enum_type)
    assert ue.Projection("orthographic") is ue.Projection.ORTHOGRAPHIC


def test_the_package_modules_import_one_way() -> None:
    """Runtime imports between the package's modules form no cycle (imports under
    ``TYPE_CHECKING`` are for annotations only and are left out)."""
    import ast

    package = Path(ue.__file__).parent
    graph: dict[str, set[str]] = {}
    for path in package.glob("*.py"):
        tree = ast.parse(path.read_text())
        typing_only = {
            id(n)
            for node in ast.walk(tree)
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)
            for n in ast.walk(node)
        }
        graph[path.stem] = {
            (node.module or "").split(".")[0] or alias.name
            for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and node.level == 1 and id(node) not in typing_only
            for alias in node.names
        } - {"_ukiyoe"}

    def visit(module: str, trail: tuple[str, ...]) -> None:
        assert module not in trail, " -> ".join((*trail, module))
        for imported in graph.get(module, ()):
            visit(imported, (*trail, module))

    for module in graph:
        visit(module, ())
