# The two commands: `make book` (execute the chapters, build the HTML) and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install book execute html test lint clean

install: $(STAMP)

$(STAMP): requirements.txt constraints.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt -c constraints.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 >/dev/null
	touch $(STAMP)

## Execute every chapter notebook with papermill into book/chapters/, then build the HTML.
book: install
	$(BIN)/suspension book

## Only build the HTML from the committed executed notebooks (no execution).
html: install
	$(BIN)/suspension book --no-execute

## The whole test suite: unit tests, the API's doctests, nbval over book/chapters, the built
## book in Chromium.
## Unit tests, doctests and nbval run on both cores (pytest-xdist; one group per test file, the
## Dask files together: tests/conftest.py); NUMBA_NUM_THREADS=1 keeps each worker on one core.
## A notebook's cells must stay on one worker (one kernel): nbval and doctests by file.
XDIST := -n 2 --dist loadgroup
XDIST_FILES := -n 2 --dist loadfile
test: install
	$(BIN)/suspension book --no-execute --quiet
	NUMBA_NUM_THREADS=1 $(BIN)/python -m pytest -q $(XDIST) tests
	NUMBA_NUM_THREADS=1 $(BIN)/python -m pytest -q $(XDIST_FILES) --doctest-modules -p no:cacheprovider suspension_lib
	SUSPENSION_RESULTS_DIR=$(CURDIR)/_build/nbval-results NUMBA_NUM_THREADS=1 $(BIN)/python -m pytest -q $(XDIST_FILES) --nbval-lax --nbval-sanitize-with book/nbval_sanitize.cfg -p no:cacheprovider book/chapters

lint: install
	$(BIN)/ruff check suspension_lib tests benchmarks studies
	$(BIN)/ruff format --check suspension_lib tests benchmarks studies

clean:
	rm -rf _build runs
