"""The committed viewer bundle (src/prtkit/viewer/static) is what `npm run build` makes from viewer/ and
js/three-prt/ (issue #8): the inputs' hash the build recorded matches the tree, and a rebuild into a temporary
folder gives byte-identical output files.

The rebuild needs node and viewer/node_modules (make browser-deps); without them it is skipped locally with the
reason and fails under CI=true, as the browser tests do.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
VIEWER = REPO / "viewer"


def _inputs() -> list[str]:
    """Every input of the build, relative to viewer/, as vite.config.ts's sourceFiles() lists them."""
    def ts(folder: str) -> list[str]:
        return [os.path.relpath(p, VIEWER).replace(os.sep, "/") for p in (VIEWER / folder).resolve().rglob("*.ts")]

    return sorted(["index.html", "package.json", "package-lock.json", "tsconfig.json", "vite.config.ts",
                   "../js/three-prt/package.json", *ts("src"), *ts("../js/three-prt/src")])


def _tree_hashes(folder: Path) -> dict[str, str]:
    return {p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_committed_bundle_matches_the_inputs_hash():
    """source-hash.txt (written by the build) is the hash of today's inputs: the page was rebuilt after the
    last change to the viewer, the package or their configuration. If this fails: `make viewer`."""
    from prtkit.viewer.server import STATIC

    h = hashlib.sha256()
    for f in _inputs():
        h.update((f + "\n").encode())
        h.update((VIEWER / f).read_bytes())
    assert (STATIC / "source-hash.txt").read_text().strip() == h.hexdigest(), "the bundle is stale: make viewer"


def test_committed_bundle_is_what_npm_run_build_makes(tmp_path):
    """`npm run build` (tsc, then vite) into a temporary folder: the same files with the same SHA-256 as the
    committed bundle, so the shipped page is provably built from these sources (and the build is deterministic)."""
    from prtkit.viewer.server import STATIC

    why = None
    if shutil.which("npm") is None or shutil.which("node") is None:
        why = "node/npm are not installed"
    elif not (VIEWER / "node_modules" / "vite").is_dir():
        why = "viewer/node_modules is missing (make browser-deps)"
    if why:
        if os.environ.get("CI", "").lower() == "true":
            pytest.fail(f"the bundle rebuild must run in CI, but {why}")
        pytest.skip(f"the bundle rebuild needs node + viewer/node_modules: {why}")
    out = tmp_path / "static"
    r = subprocess.run(["npm", "run", "build", "--", "--outDir", str(out), "--emptyOutDir"], cwd=VIEWER,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"npm run build failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    built, committed = _tree_hashes(out), _tree_hashes(STATIC)
    assert built.keys() == committed.keys(), f"files differ: built {sorted(built)}, committed {sorted(committed)}"
    changed = [f for f in built if built[f] != committed[f]]
    assert not changed, f"{changed} differ from a fresh build: run `make viewer` and commit the bundle"
