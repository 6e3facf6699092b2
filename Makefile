# The two commands of the README:
#   make demo   set everything up, then run `prtkit demo` (the built-in default job)
#   make test   set everything up, then run the whole test suite
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup browser-deps shader-deps demo test bench cli-docs clean

# constraints.txt holds the exact versions the suite was run with; pyproject.toml only lower bounds.
$(STAMP): pyproject.toml constraints.txt
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -c constraints.txt -e ".[test,bench,plot,dask]"
	touch $(STAMP)

setup: $(STAMP)

demo: setup
	$(BIN)/prtkit demo

# The viewer's browser tests need Debian's chromium, viewer/node_modules (playwright-core, gltf-validator) and
# js/three-prt/node_modules (three, typescript: the npm package's build and tests; the tests also install
# three@0.186.1 and the packed tarball from the npm registry into temporary folders).
# Without root and without chromium they are skipped with that reason (in CI, CI=true, they fail instead).
browser-deps: viewer/node_modules/.package-lock.json js/three-prt/node_modules/.package-lock.json
	@command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium; } || \
	  echo "note: chromium is not installed and cannot be installed without root; browser tests will be skipped"

viewer/node_modules/.package-lock.json: viewer/package-lock.json
	@if command -v npm >/dev/null 2>&1; then cd viewer && npm ci --no-audit --no-fund; \
	else echo "note: npm is not installed; browser tests will be skipped (in CI they fail)"; fi

js/three-prt/node_modules/.package-lock.json: js/three-prt/package-lock.json
	@if command -v npm >/dev/null 2>&1; then cd js/three-prt && npm ci --no-audit --no-fund; \
	else echo "note: npm is not installed; the three-prt tests will be skipped (in CI they fail)"; fi

# glslangValidator (Debian's glslang-tools) compiles the exported GLSL and HLSL shaders in tests/export.
# Without root and without it those tests are skipped with that reason (in CI, CI=true, they fail instead).
shader-deps:
	@command -v glslangValidator >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -q glslang-tools; } || \
	  echo "note: glslangValidator is not installed and cannot be installed without root; shader tests will be skipped"

test: setup browser-deps shader-deps
	$(BIN)/python -m pytest

bench: setup
	for b in benchmarks/*.py; do $(BIN)/python $$b || exit 1; done

cli-docs: setup
	tools/gen_cli_docs.sh

clean:
	rm -rf $(VENV) prtkit-demo

# The web viewer: TypeScript in viewer/, built into src/prtkit/viewer/static/ (committed, so users need no
# Node.js). Run after changing viewer/src; tests/viewer checks the committed bundle in headless Chromium.
.PHONY: viewer
viewer:
	cd viewer && npm ci --no-audit --no-fund && npm run build
