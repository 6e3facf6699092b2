"""Shared test fixtures: where the real data lives, and the tools some tests need.

Tests that need a tool the Python extras cannot install (Mitsuba when not installed, node + chromium, glslang)
skip with the reason locally; under CI=true (as `.ci/run` sets) the same test fails instead, and any other skip
is turned into a failure too, so CI cannot pass by skipping.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

pytest_plugins = ["pytester"]          # tests/packaging/test_ci_guards.py runs a small suite

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "tests" / "data"
VIEWER_NODE_MODULES = REPO / "viewer" / "node_modules"
CHROMIUM = Path(os.environ.get("PRTKIT_CHROMIUM", "/usr/bin/chromium"))


def in_ci() -> bool:
    """True under CI=true, where a missing tool is a failure, not a skip."""
    return os.environ.get("CI", "").lower() == "true"


def skip_or_fail(why: str):
    """Skip with `why` locally; fail with it under CI=true."""
    if in_ci():
        pytest.fail(f"this test must run in CI (CI=true), but {why}")
    pytest.skip(why)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Under CI=true a skip of any kind (importorskip, a skip mark) is reported as a failure with its reason."""
    outcome = yield
    report = outcome.get_result()
    if in_ci() and report.skipped and not hasattr(report, "wasxfail"):
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = f"skipped under CI=true, where every test must run: {reason}"


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    """The same for a whole module skipped at import (a module-level importorskip or skip)."""
    outcome = yield
    report = outcome.get_result()
    if in_ci() and report.skipped:
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = f"{collector.nodeid} skipped under CI=true, where every test must run: {reason}"


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """tests/data: the real meshes, probes, scenes and published tables (origins in tests/data/SOURCES.md)."""
    if not DATA.is_dir():
        pytest.fail(f"the test data folder {DATA} is missing; it ships with the repository")
    return DATA


@pytest.fixture(scope="session")
def mitsuba():
    """Mitsuba 3 with its scalar_rgb variant set (llvm_ad_rgb needs libLLVM >= 16): the independent reference
    path tracer and image reader. It is in the `test` extra; without it the tests skip (fail under CI=true)."""
    try:
        import mitsuba as mi
    except ImportError as e:
        skip_or_fail(f"Mitsuba 3 is the independent reference (pip install -e '.[test]'): {e}")
    mi.set_variant("scalar_rgb")
    return mi


def missing_browser_tools() -> str | None:
    """Why headless-Chromium tests cannot run here, or None."""
    if shutil.which("node") is None:
        return "node is not installed"
    if not CHROMIUM.exists():
        return f"{CHROMIUM} is missing (make browser-deps installs Debian's chromium)"
    for pkg in ("playwright-core", "gltf-validator"):
        if not (VIEWER_NODE_MODULES / pkg).is_dir():
            return f"viewer/node_modules/{pkg} is missing (make browser-deps, or cd viewer && npm ci)"
    if not (REPO / "src" / "prtkit" / "viewer" / "static" / "index.html").is_file():
        return "the viewer bundle is not built (make viewer)"
    return None


@pytest.fixture(scope="session")
def browser_tools():
    """node + Debian's chromium + viewer/node_modules; skips (fails under CI=true) when one is missing."""
    why = missing_browser_tools()
    if why:
        skip_or_fail(f"browser tests need node + chromium + viewer/node_modules: {why}")
    return True


def _run_node(script: Path, *args, timeout: float = 150.0, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(["node", str(script), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=REPO, env=env)


class SharedChromium:
    """The session's one headless Chromium (tests/viewer/chromium_server.mjs), started at the first browser
    script: the scripts connect to it through PRTKIT_CHROMIUM_WS and each opens a fresh context, instead of
    each launching a browser (about a second each, several under load). If it cannot start, `env()` leaves the
    variable out and every script launches its own browser, as before."""

    def __init__(self):
        self.proc = None
        self.endpoint = None

    def env(self) -> dict:
        if self.proc is None:
            self._start()
        return {**os.environ, "PRTKIT_CHROMIUM_WS": self.endpoint} if self.endpoint else dict(os.environ)

    def _start(self) -> None:
        import queue
        import threading

        self.proc = subprocess.Popen(["node", str(REPO / "tests" / "viewer" / "chromium_server.mjs")],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                     text=True, cwd=REPO)
        lines = queue.Queue()
        threading.Thread(target=lambda: lines.put(self.proc.stdout.readline()), daemon=True).start()
        try:
            line = lines.get(timeout=120)           # generous: Chromium's first start on a loaded machine
        except queue.Empty:
            line = ""
        if line.startswith("ws://"):
            self.endpoint = line.strip()
        else:
            self.close()

    def close(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.stdin.close()
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


@pytest.fixture(scope="session")
def run_node(browser_tools):
    """run_node(script, *args, timeout=150) -> CompletedProcess of `node script args...` in the repository root;
    browser scripts share the session's Chromium (SharedChromium)."""
    chromium = SharedChromium()
    yield lambda script, *args, timeout=150.0: _run_node(script, *args, timeout=timeout, env=chromium.env())
    chromium.close()


@pytest.fixture(scope="session")
def glslang() -> str:
    """Path of glslangValidator (Debian's glslang-tools; `make shader-deps` installs it). Skips locally, fails
    under CI=true, when missing."""
    exe = shutil.which("glslangValidator")
    if exe is None:
        skip_or_fail("glslangValidator is not installed (make shader-deps, or apt-get install glslang-tools)")
    return exe
