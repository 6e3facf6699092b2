"""`python -m prtkit` runs the same CLI as the `prtkit` script: same version, same one-line errors."""

from __future__ import annotations

import subprocess
import sys

from prtkit import __version__


def run_module(*args) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "prtkit", *args], capture_output=True, text=True, timeout=120)


def test_python_m_prtkit_prints_the_version():
    r = run_module("--version")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == f"prtkit, version {__version__}"


def test_python_m_prtkit_lists_the_commands_and_exits_2_on_bad_usage():
    r = run_module("--help")
    assert r.returncode == 0 and "bake" in r.stdout and "render" in r.stdout
    r = run_module("no-such-command")
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "no-such-command" in lines[0] and "Traceback" not in r.stderr
