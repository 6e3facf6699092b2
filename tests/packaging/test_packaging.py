"""Packaging: lower bounds (no pins) with a constraints file, imports match the declared dependencies, metadata
that a library can depend on, the licence files, and the CI entry point's handling of pytest's exit codes."""

from __future__ import annotations

import ast
import importlib.metadata
import os
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.version import Version

REPO = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text())
PROJECT = PYPROJECT["project"]
#: Import names that differ from the distribution's name.
DIST_OF_IMPORT = {"PIL": "pillow", "OpenEXR": "openexr", "sklearn": "scikit-learn"}


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def requirements(extra: str | None = None) -> list[Requirement]:
    reqs = PROJECT["dependencies"] if extra is None else PROJECT["optional-dependencies"][extra]
    return [Requirement(r) for r in reqs]


def constraints(name: str = "constraints.txt") -> dict[str, Version]:
    out = {}
    for line in (REPO / name).read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, _, version = line.partition("==")
            assert version, f"constraints.txt: {line!r} is not an exact NAME==VERSION"
            out[canonical(name)] = Version(version)
    return out


def imports_of(folder: Path) -> dict[str, set[str]]:
    """Top-level modules imported anywhere under folder (absolute imports only) -> the files importing them."""
    seen: dict[str, set[str]] = {}
    for path in folder.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module else [])
            for n in names:
                seen.setdefault(n.split(".")[0], set()).add(str(path.relative_to(REPO)))
    return seen


def test_dependencies_have_lower_bounds_and_no_pins():
    for extra in (None, *PROJECT["optional-dependencies"]):
        for r in requirements(extra):
            ops = {s.operator for s in r.specifier}
            assert ">=" in ops, f"{r} ({extra or 'runtime'}): needs a tested lower bound"
            assert not ops & {"==", "===", "~="}, f"{r} ({extra or 'runtime'}): pinned; use a lower bound"


def test_constraints_pin_every_declared_dependency_within_its_bounds():
    pinned = constraints()
    for extra in (None, *PROJECT["optional-dependencies"]):
        for r in requirements(extra):
            name = canonical(r.name)
            assert name in pinned, f"constraints.txt has no exact version of {r.name}"
            assert r.specifier.contains(pinned[name]), f"constraints.txt {r.name}=={pinned[name]} breaks {r}"
    assert "prtkit" not in pinned


def test_the_lower_bounds_are_the_tested_lowest_versions():
    """constraints-lowest.txt (with which the whole suite was run) holds each dependency that the suite uses
    (runtime, `test`, `plot`; not the benchmark peers) at its lower bound."""
    lowest = constraints("constraints-lowest.txt")
    declared = {}
    for extra in (None, "test", "plot"):
        for r in requirements(extra):
            declared[canonical(r.name)] = Version(next(s.version for s in r.specifier if s.operator == ">="))
    assert lowest == declared


def test_runtime_imports_are_exactly_the_declared_dependencies():
    """Every third-party module that src/prtkit imports is declared (runtime, or the `plot` extra for
    matplotlib, the `dask` extra for the distributed bake), and every declared runtime dependency is imported somewhere (no unused ones, like imageio)."""
    stdlib = set(sys.stdlib_module_names) | {"__future__"}
    used = {canonical(DIST_OF_IMPORT.get(m, m)): files for m, files in imports_of(REPO / "src" / "prtkit").items()
            if m not in stdlib and m != "prtkit"}
    runtime = {canonical(r.name) for r in requirements()}
    plot = {canonical(r.name) for r in requirements("plot")}
    dask = {canonical(r.name) for r in requirements("dask")}
    undeclared = set(used) - runtime - plot - dask
    assert not undeclared, {u: sorted(used[u]) for u in undeclared}
    assert not runtime - set(used), f"declared but never imported: {sorted(runtime - set(used))}"
    assert plot == {"matplotlib"} and "matplotlib" not in runtime
    assert used["matplotlib"] == {"src/prtkit/cli/compress_cmd.py"}       # only `compress --sweep` plots
    for name in dask & set(used):                                        # only the distributed bake uses Dask
        assert used[name] == {"src/prtkit/bake/distributed.py"}, (name, used[name])


def test_the_test_extra_alone_has_everything_the_tests_import():
    """`pip install .[test]` (without `bench`) must collect and run every test."""
    stdlib = set(sys.stdlib_module_names) | {"__future__"}
    local = {"prtkit", "tests", "conftest"} | {p.stem for p in (REPO / "tests").rglob("*.py")}
    used = {canonical(DIST_OF_IMPORT.get(m, m)) for m in imports_of(REPO / "tests") if m not in stdlib | local}
    have = {canonical(r.name) for r in requirements() + requirements("test")}
    have |= {"packaging"}                                    # pytest's own dependency
    assert used - have == set(), f"tests import {sorted(used - have)}, which the test extra does not install"
    assert {"sphericart", "mitsuba", "pytest"} <= {canonical(r.name) for r in requirements("test")}


def test_python_upper_bound_matches_numbas_support():
    """requires-python stops after the newest CPython that the installed numba lists in its classifiers."""
    classifiers = importlib.metadata.metadata("numba").get_all("Classifier")
    minors = [int(m.group(1)) for c in classifiers if (m := re.fullmatch(r"Programming Language :: Python :: 3\.(\d+)", c))]
    spec = SpecifierSet(PROJECT["requires-python"])
    assert spec.contains(f"3.{max(minors)}") and not spec.contains(f"3.{max(minors) + 1}"), (spec, max(minors))
    assert spec.contains("3.11") and not spec.contains("3.10")
    ours = {c for c in PROJECT["classifiers"] if c.startswith("Programming Language :: Python :: 3.")}
    assert ours == {f"Programming Language :: Python :: 3.{m}" for m in range(11, max(minors) + 1)}


def test_metadata_urls_and_licence_files():
    md = importlib.metadata.metadata("prtkit")
    assert md["License-Expression"] == "MIT"
    assert set(md.get_all("License-File")) == {"LICENSE", "DATA-LICENSES.md"}
    urls = dict(u.split(", ", 1) for u in md.get_all("Project-URL"))
    assert urls["Repository"] == "https://github.com/prtkit/prtkit" and {"Homepage", "Issues"} <= set(urls)
    assert "Permission is hereby granted, free of charge" in (REPO / "LICENSE").read_text()


def test_data_terms_name_every_bundled_file():
    """DATA-LICENSES.md states the terms of every data file that ships (package data and tests/data)."""
    terms = (REPO / "DATA-LICENSES.md").read_text()
    shipped = [p.name for p in (REPO / "src" / "prtkit" / "data").iterdir() if p.name != "SOURCES.md"]
    tests = [str(p.relative_to(REPO / "tests" / "data")) for p in (REPO / "tests" / "data").rglob("*")
             if p.is_file() and p.name != "SOURCES.md" and p.parent.name != "licenses"]
    for name in shipped:
        assert f"`{name}`" in terms, f"DATA-LICENSES.md does not state the terms of src/prtkit/data/{name}"
    for name in tests:
        assert f"`{name}`" in terms, f"DATA-LICENSES.md does not state the terms of tests/data/{name}"
    bunny_row = next(ln for ln in terms.splitlines() if ln.startswith("| `bunny_zipper.npz`"))
    assert "not mit" in bunny_row.lower() and "stanford" in bunny_row.lower()


@pytest.mark.parametrize("pytest_output, pytest_rc, want_rc", [
    ("....\n4 passed in 1.23s\n", 0, 0),
    ("F...\n1 failed, 3 passed in 1.23s\n", 1, 2),
    ("\nno tests ran in 0.01s\n", 5, 2),
    ("", 0, 1),                                  # a make that ran no pytest at all
])
def test_ci_run_fails_on_no_tests_and_prints_the_closing_line(tmp_path, pytest_output, pytest_rc, want_rc):
    """.ci/run with a stand-in `make` that prints what pytest would: exit 5 (no tests) and a run with no closing
    line fail, and pytest's closing line is the last line printed."""
    fake = tmp_path / "make"
    fake.write_text(f"#!/bin/sh\n[ \"$1\" = test ] || exit 9\n[ \"$CI\" = true ] || exit 8\nprintf '%s' '{pytest_output}'\n"
                    f"[ {pytest_rc} = 0 ] || {{ echo 'make: *** [Makefile:1: test] Error {pytest_rc}'; exit 2; }}\n")
    fake.chmod(0o755)
    env = {**os.environ, "PATH": f"{tmp_path}:{os.environ['PATH']}", "CI": ""}
    r = subprocess.run(["bash", str(REPO / ".ci" / "run")], capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == want_rc, (r.stdout, r.stderr)
    last = r.stdout.strip().splitlines()[-1]
    closing = [ln for ln in pytest_output.splitlines() if ln.strip() and not set(ln) <= set(".F")]
    assert last == (closing[-1] if closing else "pytest printed no closing line")
    if pytest_rc == 5 or not closing:
        assert "ran no test" in r.stderr


def test_make_installs_with_the_constraints_and_the_plot_extra():
    """`make -n` (dry run) shows the install line that `make setup` would run."""
    r = subprocess.run(["make", "-n", "-B", "-C", str(REPO), "setup"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    install = [ln for ln in r.stdout.splitlines() if "pip install" in ln and "-e" in ln]
    assert install and "-c constraints.txt" in install[0] and "plot" in install[0] and "test" in install[0]
