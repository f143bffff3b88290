# The two commands: `make figures` builds every figure into out/, `make test` runs the tests.
# Both make .venv on first use and install bsviz into it with the pinned constraints.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
OUT ?= out
JOBS ?= 2
export VTK_DEFAULT_OPENGL_WINDOW ?= vtkEGLRenderWindow

.PHONY: figures test test-fast baselines bench lint clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed: $(BIN)/python pyproject.toml constraints.txt
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[test,html,movie]'
	touch $@

figures: $(VENV)/.installed
	$(BIN)/bsviz build --out $(OUT) --jobs $(JOBS) --html --walks

test: $(VENV)/.installed
	$(BIN)/python -m pytest -q

# Everything that needs no renderer (no test marked render, browser or slow): the loop to run
# while working. A test that draws without its 'render' mark fails here (BSVIZ_NO_RENDER=1).
test-fast: $(VENV)/.installed
	BSVIZ_NO_RENDER=1 $(BIN)/python -m pytest -q -m "not render and not browser and not slow"

# Regenerate the image baselines on purpose, after looking at every changed image:
# all of them, or one figure (or pattern) with `make baselines ID=hovey-1.5`.
baselines: $(VENV)/.installed
	$(BIN)/bsviz build $(ID) --out tests/baseline --jobs $(JOBS) --force
	rm -f tests/baseline/index.html tests/baseline/.bsviz-cache.json tests/baseline/*.gif

bench: $(VENV)/.installed
	for b in basis curve surface knots; do $(BIN)/python benchmarks/bench_$$b.py || exit 1; done

lint: $(VENV)/.installed
	$(BIN)/ruff check bsviz lessons tests benchmarks
	$(BIN)/ruff format --check bsviz lessons tests benchmarks

clean:
	rm -rf $(OUT) tests/failed
