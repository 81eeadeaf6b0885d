# The two commands: `make book` (execute the chapters, build the HTML) and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install book execute html test lint clean

## The pinned set (constraints.txt pins every package) is installed by uv, from PyPI, which
## fetches and unpacks in parallel: the whole install from nothing takes 25 s against 41 s with
## pip on 2 cores, the same versions (benchmarks/bench_install.py, both in one run, medians of
## 2 with empty download caches; benchmarks/results/install.txt). Where uv cannot be had or fails,
## pip installs it; `make install INSTALLER=pip` asks for pip. Neither byte-compiles here (pip
## does it one file at a time): compileall on both cores afterwards gives the same .pyc files
## (a file that does not compile is skipped, as pip skips it), except for the packages' own test
## suites (folders test/ and tests/: 2709 of the 9926 files, which nothing here imports): 14 s
## against 22 s for everything (two runs each, alternated, on 2 cores).
INSTALLER ?= uv
UV_VERSION := 0.13.8
PIP_INSTALL := $(BIN)/python -m pip install --quiet --upgrade pip && \
	$(BIN)/python -m pip install --quiet --no-compile -r requirements.txt -c constraints.txt
UV_INSTALL := $(BIN)/python -m pip install --quiet uv==$(UV_VERSION) && \
	$(BIN)/python -m uv pip install --python $(BIN)/python --quiet --no-compile \
	  -r requirements.txt -c constraints.txt
install: $(STAMP)

$(STAMP): requirements.txt constraints.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	if [ "$(INSTALLER)" = uv ]; then ( $(UV_INSTALL) ) || ( $(PIP_INSTALL) ); else $(PIP_INSTALL); fi
	$(BIN)/python -m compileall -q -j 0 -x '/tests?/' $$($(BIN)/python -c "import sysconfig; print(sysconfig.get_path('purelib'))") >/dev/null || true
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
## book in Chromium, in one pytest run on both cores (pytest-xdist): the longest work units
## first, a notebook's cells on one worker (one kernel), the Dask files together (conftest.py).
## NUMBA_NUM_THREADS=1 keeps each worker on one core. Chapter results of nbval's kernels go to
## _build/nbval-results (a unit test or doctest sets its own folder). Before pytest, the engine
## is compiled into numba's cache in two processes (tests/support/precompile.py: the physical
## model, the shock damper and the linearization in one, the listing model in the other), so
## that the workers and kernels do not compile the same functions at once (from an empty cache
## about 50 s; a part whose stamp in _build/precompile still holds is skipped, 0.4 s against
## 3.3 s for loading the warm cache). The book's HTML is built inside the run, by the browser
## tests (tests/test_browser.py), on one worker beside the other tests, from the committed
## notebooks. Each worker's chapter kernels are forked from one process that has imported the
## chapters' modules and loaded the compiled engine (tests/support/kernel_fork.py: about 1.3 s
## less a kernel for the imports, and 0.5 s less for a chapter's first calls of the three
## models' grids; SUSPENSION_TEST_KERNEL_FORK=0 switches it off).
## The package's own bytecode is written first: with PYTHONDONTWRITEBYTECODE set (as on these
## machines) no process writes the .pyc of what it imports, so every test subprocess and kernel
## would compile the package's sources again (0.3 s for the engine and chapter modules). For
## the same reason pytest is run with PYTHONDONTWRITEBYTECODE empty: pytest then keeps the test
## modules it has rewritten for their asserts (tests/__pycache__), which each worker otherwise
## rewrites again at every run (collection 4.7 s against 7.0 s, three runs each).
## NUMBA_THREADING_LAYER=workqueue: numba's threading layer that survives a fork, so that the
## kernels' zygote can load the compiled engine once for all its kernels (numba would pick
## GNU OpenMP, which does not; the engine's results do not depend on the layer or the
## thread count, tests/test_engine_lanes.py).
## Two workers, one a core: three (to fill the moments both wait on a kernel or a socket) were
## no faster, 175.5-188.7 s against 172.3-189.9 s (medians 187.8 and 186.5 s, three runs each,
## alternated, 2026-12-25): the third worker's collection and kernel zygote cost what it fills.
XDIST := -n 2 --dist loadgroup --no-loadscope-reorder
TEST_ENV := SUSPENSION_RESULTS_DIR=$(CURDIR)/_build/nbval-results NUMBA_NUM_THREADS=1 \
	NUMBA_THREADING_LAYER=workqueue PYTHONDONTWRITEBYTECODE=
test: install
	$(BIN)/python -m compileall -q -j 0 suspension_lib >/dev/null
	$(BIN)/python tests/support/precompile.py 0 2 & pid=$$!; \
	$(BIN)/python tests/support/precompile.py 1 2 && wait $$pid
	$(TEST_ENV) $(BIN)/python -m pytest -q $(XDIST) -p no:cacheprovider --doctest-modules --nbval-lax --nbval-sanitize-with book/nbval_sanitize.cfg tests suspension_lib book/chapters

lint: install
	$(BIN)/ruff check suspension_lib tests benchmarks studies
	$(BIN)/ruff format --check suspension_lib tests benchmarks studies

clean:
	rm -rf _build runs
