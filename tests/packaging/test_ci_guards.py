"""tests/conftest.py's rule: a test whose tool is missing skips with the reason locally and fails under CI=true,
and under CI=true any other skip fails too. Checked by running a small suite with that conftest in a subprocess."""

from __future__ import annotations

from pathlib import Path

import pytest

CONFTEST = Path(__file__).resolve().parents[1] / "conftest.py"

INNER = '''
import sys

import pytest

sys.modules["mitsuba"] = None                  # `import mitsuba` raises ImportError from here on


def test_needs_mitsuba(mitsuba):
    pass


def test_needs_glslang(glslang):
    pass


def test_needs_a_browser(browser_tools):
    pass


def test_skips_by_itself():
    pytest.skip("a plain skip")


def test_runs():
    pass
'''


MODULE_SKIP = '''
import pytest

pytest.importorskip("no_such_module_for_prtkit", reason="a module-level importorskip")


def test_never_collected():
    pass
'''


@pytest.fixture
def inner(pytester, monkeypatch):
    pytester.makeconftest(CONFTEST.read_text())
    pytester.makepyfile(test_inner=INNER, test_skipped_module=MODULE_SKIP)
    monkeypatch.setenv("PATH", "/nonexistent")                   # no glslangValidator, no node
    monkeypatch.setenv("PRTKIT_CHROMIUM", "/nonexistent/chromium")

    def run(ci: str):
        monkeypatch.setenv("CI", ci)
        import sys
        # (a module failing at collection would stop the run before the tests: carry on to see them all)
        return pytester.run(sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-rsf", "-q",
                            "--continue-on-collection-errors", timeout=120)

    return run


def test_missing_tools_skip_with_their_reason_locally(inner):
    r = inner("")
    r.assert_outcomes(passed=1, skipped=5)
    out = r.stdout.str()
    for why in ("Mitsuba 3 is the independent reference", "glslangValidator is not installed",
                "browser tests need node + chromium", "a plain skip", "a module-level importorskip"):
        assert why in out, out


def test_under_ci_every_skip_is_a_failure(inner):
    r = inner("true")
    r.assert_outcomes(passed=1, failed=1, errors=4)       # three fixtures fail in setup, one module at collection
    assert r.ret == pytest.ExitCode.TESTS_FAILED
    out = r.stdout.str()
    for why in ("Mitsuba 3 is the independent reference", "glslangValidator is not installed",
                "browser tests need node + chromium"):
        assert f"Failed: this test must run in CI (CI=true), but {why}" in out, out
    assert "skipped under CI=true, where every test must run: Skipped: a plain skip" in out
    assert "test_skipped_module.py skipped under CI=true, where every test must run: Skipped: a module-level" in out
