"""The test suite itself: no test or doctest compares something with itself."""
from __future__ import annotations

import ast
import doctest
import functools
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: the folders whose doctests are checked for self-comparisons (the code of tests/ is checked too)
DOCTESTED = ("pyjsb_highalpha", "tools", "aircraft", "engine", "benchmarks")


def _python_files(*tops):
    for top in tops:
        yield from sorted(p for p in (REPO / top).rglob("*.py") if ".venv" not in p.parts)


@functools.lru_cache(maxsize=None)
def _parse(path: Path) -> ast.Module:
    return ast.parse(path.read_text(encoding="utf-8"))


def _self_comparisons(source: str, where: str, line0: int = 0) -> list[str]:
    """``where:line: code`` for each comparison of an expression with itself and each ``assert <constant>``."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return []
    found = []
    for n in ast.walk(tree):
        if isinstance(n, ast.Compare):
            items = [n.left, *n.comparators]
            if any(ast.dump(a) == ast.dump(b) for a, b in zip(items, items[1:])):
                found.append(f"{where}:{line0 + n.lineno}: {ast.unparse(n)}")
        elif isinstance(n, ast.Assert) and isinstance(n.test, ast.Constant) and n.test.value:
            found.append(f"{where}:{line0 + n.lineno}: {ast.unparse(n)}")
        elif (isinstance(n, ast.Call) and len(n.args) >= 2
              and getattr(n.func, "attr", getattr(n.func, "id", "")).startswith(("assert", "allclose", "isclose",
                                                                                  "array_equal"))
              and ast.dump(n.args[0]) == ast.dump(n.args[1])):
            found.append(f"{where}:{line0 + n.lineno}: {ast.unparse(n)}")
    return found


def _doctests(tree: ast.Module):
    """(example source, the file line before its first line) for every doctest example in a module.

    Walks the statements only (modules, classes, functions), not the expressions: docstrings live there.
    """
    parser = doctest.DocTestParser()
    todo = [tree]
    while todo:
        n = todo.pop()
        text = ast.get_docstring(n, clean=False)
        if text and ">>>" in text:
            start = n.body[0].value.lineno                # the docstring's first line
            for ex in parser.get_examples(text):
                yield ex.source, start + ex.lineno - 1
        for child in n.body:
            if isinstance(child, (ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
                todo.append(child)
            elif isinstance(child, (ast.If, ast.Try)):     # definitions under `if TYPE_CHECKING:` / try-except
                todo.extend(c for c in ast.walk(child) if isinstance(c, (ast.ClassDef, ast.FunctionDef)))


def test_the_self_comparison_check_finds_them():
    """The check below catches the forms it looks for (and not a comparison with another value)."""
    assert len(_self_comparisons("assert f(x) == f(x)\nassert True\nnp.testing.assert_allclose(a, a)\n", "t")) == 3
    assert _self_comparisons("assert f(x) == f(y)\nassert f(1) == 2\nnp.testing.assert_allclose(a, b)\n", "t") == []
    text = '"""\n>>> g(1) == g(1)\nTrue\n"""\n'
    assert [_self_comparisons(src, "m", line0) for src, line0 in _doctests(ast.parse(text))] == [["m:2: g(1) == g(1)"]]


def test_no_self_comparisons():
    """No test or doctest compares an expression with itself (it cannot fail), nor asserts a constant.

    The code of tests/ and the doctests of every module; not the library's code, where ``x != x`` is the
    NaN test.
    """
    found = []
    for path in _python_files("tests"):
        found += _self_comparisons(path.read_text(encoding="utf-8"), path.relative_to(REPO).as_posix())
    for path in _python_files("tests", *DOCTESTED):
        source = path.read_text(encoding="utf-8")
        if ">>>" in source:
            for src, line0 in _doctests(_parse(path)):
                found += _self_comparisons(src, path.relative_to(REPO).as_posix() + " (doctest)", line0)
    assert not found, "comparisons that cannot fail (compare with a literal, an analytic value or another path):\n" \
                      + "\n".join(found)
