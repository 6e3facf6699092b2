"""The examples in every docstring of every prtkit module run and print what they say.

Each module is collected by walking the package, so an example added anywhere is run. The examples run with
the module's own globals and no option flags (as `python -m doctest` would), so an example must import what it
uses or rely on the module's imports, and its output must match exactly.
"""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import prtkit

MODULES = sorted(m.name for m in pkgutil.walk_packages(prtkit.__path__, "prtkit."))

#: Packages whose modules hold examples today: each must keep at least one that runs.
WITH_EXAMPLES = ("sh", "lighting", "scene", "bake", "compress", "params", "render", "export")


def run_examples(name: str) -> doctest.TestResults:
    mod = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=0)
    for test in finder.find(mod, name):
        runner.run(test)
    return runner.summarize(verbose=False)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run(name, capsys):
    res = run_examples(name)
    report = capsys.readouterr().out
    assert res.failed == 0, f"{res.failed} of {res.attempted} examples of {name} failed:\n{report}"


def test_every_package_is_walked_and_has_examples():
    """The walk finds every layer of the package, and each layer that has examples still runs some."""
    packages = {n.split(".")[1] for n in MODULES}
    assert set(WITH_EXAMPLES) | {"io", "cli", "viewer"} <= packages
    for pkg in WITH_EXAMPLES:
        examples = sum(len(t.examples) for n in MODULES if n.split(".")[1] == pkg
                       for t in doctest.DocTestFinder().find(importlib.import_module(n), n))
        assert examples > 0, f"prtkit.{pkg} has no docstring example left"
