# The two commands of the README:
#   make demo   set everything up, then run `prtkit demo` (the built-in default job)
#   make test   set everything up, then run the whole test suite
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup demo test bench clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e ".[test,bench]"
	touch $(STAMP)

setup: $(STAMP)

demo: setup
	$(BIN)/prtkit demo

test: setup
	$(BIN)/python -m pytest

bench: setup
	for b in benchmarks/*.py; do $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) prtkit-demo

# The web viewer: TypeScript in viewer/, built into src/prtkit/viewer/static/ (committed, so users need no
# Node.js). Run after changing viewer/src; tests/viewer checks the committed bundle in headless Chromium.
.PHONY: viewer
viewer:
	cd viewer && npm ci --no-audit --no-fund && npm run build
