# The two commands: `make figures` builds every figure into out/, `make test` runs the tests.
# Both make .venv on first use and install bsviz into it with the pinned constraints.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
OUT ?= out
JOBS ?= 2
export VTK_DEFAULT_OPENGL_WINDOW ?= vtkEGLRenderWindow

.PHONY: figures test test-fast baselines bench lint locale clean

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
	rm -f tests/baseline/index.html tests/baseline/present.html tests/baseline/.bsviz-cache.json \
		tests/baseline/*.gif

bench: $(VENV)/.installed
	for b in basis curve surface knots; do $(BIN)/python benchmarks/bench_$$b.py || exit 1; done

lint: $(VENV)/.installed
	$(BIN)/ruff check bsviz lessons tests benchmarks
	$(BIN)/ruff format --check bsviz lessons tests benchmarks

# Translations (bsviz/figures/i18n.py): extract the msgids of the Cao lessons, walks, gallery,
# merge them into every bsviz/locale/<lang>/LC_MESSAGES/*.po, compile the .mo files (commit both;
# tests/test_i18n.py fails on an untranslated msgid or a .mo that does not match its .po).
# A new language: `$(BIN)/pybabel init -i bsviz/locale/cao.pot -d bsviz/locale -D cao -l de`.
locale: $(VENV)/.installed
	$(BIN)/pybabel extract --no-location --omit-header --sort-output -o bsviz/locale/cao.pot \
		lessons/cao_courbes.py lessons/cao_approximation.py \
		bsviz/figures/walks/casteljau.py bsviz/figures/walks/approximation.py
	$(BIN)/pybabel extract --no-location --omit-header --sort-output -o bsviz/locale/bsviz.pot \
		bsviz/app/gallery.py bsviz/app/present.py
	for d in cao bsviz; do \
		$(BIN)/pybabel update --no-fuzzy-matching --ignore-obsolete -w 100 \
			-i bsviz/locale/$$d.pot -d bsviz/locale -D $$d; \
		$(BIN)/pybabel compile -d bsviz/locale -D $$d; done

clean:
	rm -rf $(OUT) tests/failed
