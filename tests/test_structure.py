"""The layout holds: imports flow one way, the app uses the engine's public face only
(`grader`), benchmarks import the rooms they measure
by names that exist, and no function or module grows past what a reader takes in at once.

Imports are read with `ast`, lazy ones (inside functions) included: a circle broken only
by a lazy import is still a circle.
"""

from __future__ import annotations

import ast
import importlib
import re
from collections.abc import Iterator
from pathlib import Path
from typing import TypeGuard

import pytest

import grader

ROOT = Path(__file__).resolve().parent.parent
MAX_FUNCTION_LINES = 80
MAX_MODULE_LINES = 500


def _modules(package: str) -> dict[str, Path]:
    found = {}
    for path in sorted((ROOT / package).rglob("*.py")):
        if "migrations" in path.parts:
            continue
        parts = path.relative_to(ROOT).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        found[name] = path
    return found


def _imports(path: Path, module: str) -> Iterator[tuple[str, list[str], int]]:
    """(imported module, names, line) of every import in a file, at any depth."""
    is_package = path.name == "__init__.py"
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, [], node.lineno
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = module.split(".") if is_package else module.split(".")[:-1]
                anchor = anchor[: len(anchor) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            yield base, [a.name for a in node.names], node.lineno


def _graph(package: str) -> dict[str, set[str]]:
    modules = _modules(package)
    graph: dict[str, set[str]] = {name: set() for name in modules}
    for name, path in modules.items():
        for target, names, _line in _imports(path, name):
            candidates = [f"{target}.{n}" for n in names] or [target]
            for candidate in candidates:
                while candidate and candidate not in modules:
                    candidate = candidate.rpartition(".")[0]
                # The package's face imports its rooms; nothing inside imports the face.
                if candidate and candidate != name and candidate != package:
                    graph[name].add(candidate)
    return graph


def _circles(graph: dict[str, set[str]]) -> list[list[str]]:
    circles: list[list[str]] = []
    state: dict[str, int] = {}

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                circles.append([*path[path.index(nxt) :], nxt])
            elif nxt not in state:
                visit(nxt, path)
        path.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    return circles


def _rooms(graph: dict[str, set[str]], package: str) -> dict[str, set[str]]:
    """The graph between rooms (grader.scenes, grader.engine, ...), the face left out."""

    def room(module: str) -> str:
        return ".".join(module.split(".")[:2])

    rooms: dict[str, set[str]] = {}
    for source, targets in graph.items():
        if source == package:
            continue
        rooms.setdefault(room(source), set()).update(room(t) for t in targets if room(t) != room(source))
    return rooms


def test_the_structure_check_sees_a_circle() -> None:
    assert _circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c", "a"]]


def test_no_import_circle_in_the_engine() -> None:
    assert _circles(_graph("grader")) == []


def test_no_import_circle_between_the_engines_rooms() -> None:
    assert _circles(_rooms(_graph("grader"), "grader")) == []


def test_nothing_inside_the_engine_imports_its_face() -> None:
    offenders = [
        f"{name}:{line}"
        for name, path in _modules("grader").items()
        if name != "grader"
        for target, _names, line in _imports(path, name)
        if target == "grader"
    ]
    assert offenders == []


def test_no_import_circle_in_the_app() -> None:
    assert _circles(_graph("app")) == []


def _engine_imports(package: str) -> list[str]:
    """`module:line name` for every engine name the package takes from beyond the face."""
    public = {"grader": set(grader.__all__)}
    found = []
    for path in sorted((ROOT / package).rglob("*.py")):
        for target, names, line in _imports(path, package):
            if not (target == "grader" or target.startswith("grader.")):
                continue
            where = f"{path.relative_to(ROOT)}:{line}"
            if target not in public:
                found.append(f"{where} {target}")
            else:
                found += [f"{where} {target}.{n}" for n in names if n not in public[target]]
    return found


def test_the_app_uses_only_the_engines_public_names() -> None:
    assert _engine_imports("app") == []


def _unresolved_engine_imports(paths: list[Path]) -> list[str]:
    """`file:line module.name` for every engine name the files import that is not there."""
    found = []
    for path in paths:
        for target, names, line in _imports(path, path.stem):
            if target != "grader" and not target.startswith("grader."):
                continue
            try:
                module = importlib.import_module(target)
            except ImportError:
                found.append(f"{path.name}:{line} {target}")
                continue
            found += [f"{path.name}:{line} {target}.{n}" for n in names if not hasattr(module, n)]
    return found


def test_the_import_check_sees_a_name_that_is_not_there(tmp_path: Path) -> None:
    bench = tmp_path / "bench_x.py"
    bench.write_text("from grader.engine import Engine, Gone\nfrom grader.nowhere import x\n")
    found = _unresolved_engine_imports([bench])
    assert found == ["bench_x.py:1 grader.engine.Gone", "bench_x.py:2 grader.nowhere"]


def test_the_benchmarks_engine_imports_resolve() -> None:
    """Benchmarks measure rooms and take them from there (nothing runs them in the suite:
    a room renamed or a name moved shows here, not on the day a figure is wanted)."""
    assert _unresolved_engine_imports(sorted((ROOT / "benchmarks").rglob("*.py"))) == []


def _too_long(package: str) -> list[str]:
    found = []
    for name, path in _modules(package).items():
        text = path.read_text(encoding="utf-8")
        lines = len(text.splitlines())
        if lines > MAX_MODULE_LINES:
            found.append(f"{name}: {lines} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                length = (node.end_lineno or node.lineno) - node.lineno + 1
                if length > MAX_FUNCTION_LINES:
                    found.append(f"{name}.{node.name}: {length} lines")
    return found


def test_no_function_or_module_of_the_engine_is_too_long() -> None:
    assert _too_long("grader") == []


def test_no_function_or_module_of_the_app_is_too_long() -> None:
    assert _too_long("app") == []


@pytest.mark.parametrize("package", ["grader", "app"])
def test_the_sizes_check_reads_every_module(package: str) -> None:
    assert len(_modules(package)) > 10 and all(p.suffix == ".py" for p in _modules(package).values())


# -- one bilingual message type --------------------------------------------------------

_JAPANESE = re.compile(r"[\u3040-\u30ff\u3400-\u9fff\uff01-\uff5e]")
# The shapes of JSON that clients and data files read (a report's fields, the error
# body, scene.json) are the only other places a `*_ja` field stands: they are what a
# Text is written out as or read from.
_JSON_SHAPES = {"grader.report", "grader.scenes.model", "app.api.schemas", "app.api.openapi"}


def _says_japanese(node: ast.AST) -> bool:
    return any(
        isinstance(n, ast.Constant) and isinstance(n.value, str) and bool(_JAPANESE.search(n.value))
        for n in ast.walk(node)
    )


def _is_text(node: ast.AST) -> bool:
    return isinstance(node, ast.Constant | ast.JoinedStr) and not (
        isinstance(node, ast.Constant) and not isinstance(node.value, str)
    )


def _called(node: ast.AST, function: str) -> TypeGuard[ast.Call]:
    return isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == function


def _json_fields(tree: ast.AST) -> set[ast.AST]:
    """The annotated fields of the classes in a module (`message_ja: str`)."""
    return {
        item.target
        for cls in ast.walk(tree)
        if isinstance(cls, ast.ClassDef)
        for item in cls.body
        if isinstance(item, ast.AnnAssign)
    }


def _bilingual_shapes(tree: ast.AST, json_shapes: bool = False) -> Iterator[tuple[int, str]]:
    """(line, what) for every bilingual message built some other way than `Text`."""
    fields = _json_fields(tree) if json_shapes else set()
    for node in ast.walk(tree):
        if node in fields or (json_shapes and isinstance(node, ast.keyword | ast.Attribute)):
            continue  # a field of the JSON shape, written or read
        if isinstance(node, ast.Dict):
            keys = {k.value for k in node.keys if isinstance(k, ast.Constant)}
            if {"en", "ja"} <= keys or {"message", "message_ja"} <= keys:
                yield node.lineno, "a dict of languages"
        elif isinstance(node, ast.Tuple | ast.List):
            texts = [e for e in node.elts if _is_text(e)]
            if any(_says_japanese(e) for e in texts) and any(not _says_japanese(e) for e in texts):
                yield node.lineno, "an (en, ja) pair"
        elif isinstance(node, ast.Name | ast.arg | ast.keyword):
            name = (node.id if isinstance(node, ast.Name) else node.arg) or ""
            if name.lower() == "ja" or name.lower().endswith("_ja"):
                yield node.lineno, f"a name of its own for the Japanese ({name})"
        elif isinstance(node, ast.Attribute) and node.attr.lower().endswith("_ja"):
            yield node.lineno, f"the Japanese read apart from its English (.{node.attr}: use .text)"
        elif _called(node, "Diagnosis") and len(node.args) > 2:
            yield node.lineno, "a Diagnosis from two strings (Diagnosis.of takes a Text)"


def _bilingual_offenders(package: str) -> list[str]:
    found = []
    for name, path in _modules(package).items():
        if name == "grader.text":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        shapes = _bilingual_shapes(tree, json_shapes=name in _JSON_SHAPES)
        found += [f"{path.relative_to(ROOT)}:{line} {what}" for line, what in shapes]
    return found


def test_the_bilingual_check_sees_every_other_shape() -> None:
    source = (
        'A = {"en": "Yes", "ja": "はい"}\n'
        'B = ("Yes", "はい")\n'
        "def f(message: str, message_ja: str) -> None: ...\n"
        'hint, hint_ja = "a", "あ"\n'
        'D = Diagnosis("c", "error", "Yes", "はい")\n'
        'NAMES_JA = ("赤", "緑")\n'
        'OK = Text("Yes", "はい")\n'
        'ALSO_OK = ("max", "clamp")\n'
        "class Body:\n"
        "    message_ja: str\n"
        "SHOWN = d.message_ja\n"
    )
    lines = sorted({line for line, _what in _bilingual_shapes(ast.parse(source))})
    assert lines == [1, 2, 3, 4, 5, 6, 10, 11]
    assert sorted({line for line, _what in _bilingual_shapes(ast.parse(source), json_shapes=True)}) == [
        1, 2, 3, 4, 5, 6,
    ]  # fmt: skip


@pytest.mark.parametrize("package", ["grader", "app"])
def test_every_bilingual_message_is_one_text(package: str) -> None:
    """Japanese and English travel together as `grader.Text`: no dict of languages, no
    (en, ja) pair, no separate `*_ja` value beside an English one."""
    assert _bilingual_offenders(package) == []
