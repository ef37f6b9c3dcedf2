PYTHON ?= python3.11
VENV := .venv
PORT ?= 8000
# pytest worker processes for `make test` (pytest-xdist): one per core by default
TEST_WORKERS ?= auto
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
DEVSTAMP := $(VENV)/.installed-dev


.PHONY: venv venv-dev browser serve test lint test-fast test-slow test-web bench load openapi image check-image lint-docker \
	constraints clean

# advcoord needs CPython 3.11 or newer (constraints.txt is what it is tested with, on 3.11): stop
# with a clear message before any .venv is made.
$(PY):
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] < (3, 11))' 2>/dev/null || { \
	  echo "advcoord needs Python 3.11 or newer; '$(PYTHON)' is: $$(command -v $(PYTHON) >/dev/null 2>&1 && $(PYTHON) --version 2>&1 || echo 'not found')." >&2; \
	  echo "Install Python 3.11 or run: make $(MAKECMDGOALS) PYTHON=/path/to/python3" >&2; exit 1; }
	$(PYTHON) -m venv $(VENV) || { rm -rf $(VENV); exit 1; }

$(STAMP): pyproject.toml constraints.txt | $(PY)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt -e .
	touch $@

$(DEVSTAMP): pyproject.toml constraints.txt | $(PY)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -c constraints.txt -e '.[dev]'
	touch $(STAMP) $@

venv: $(STAMP)

venv-dev: $(DEVSTAMP)

# The browser tests drive Debian's chromium through Playwright (its own browser download is
# not used).  Installed with apt-get when missing (as root, or through sudo).
browser:
	@command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1 || [ -n "$$ADVCOORD_CHROMIUM" ] || { \
	  echo "Installing chromium for the browser tests (apt-get)"; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; elif command -v sudo >/dev/null 2>&1; then SUDO=sudo; else \
	    echo "The browser tests need chromium: run 'apt-get install chromium' as root, or set ADVCOORD_CHROMIUM" >&2; exit 1; fi; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends \
	    chromium fonts-dejavu-core >/dev/null; }

serve: $(STAMP)
	$(VENV)/bin/uvicorn app.main:app --host 127.0.0.1 --port $(PORT)

test: lint browser
	$(PY) -m pytest -n $(TEST_WORKERS) --dist worksteal -m "slow or not slow"

# ruff: the lint rules and the formatting configured in pyproject.toml (`ruff format .` fixes the latter);
# mypy: the types of solvers/ and app/ ([tool.mypy] in pyproject.toml)
lint: $(DEVSTAMP)
	$(PY) -m ruff check .
	$(PY) -m ruff format --check --quiet .
	$(PY) -m mypy

test-fast: $(DEVSTAMP) browser
	$(PY) -m pytest

test-web: $(DEVSTAMP) browser
	$(PY) -m pytest tests/web

test-slow: $(DEVSTAMP)
	$(PY) -m pytest -m slow

bench: $(STAMP)
	$(PY) bench/bench_exact.py
	$(PY) bench/bench_milp.py
	$(PY) bench/bench_limits.py

load: $(STAMP)
	bench/load.sh

image:
	docker build -t advcoord:latest .

check-image:
	scripts/check-image.sh

lint-docker: $(DEVSTAMP)
	$(VENV)/bin/hadolint Dockerfile

openapi: $(STAMP)
	$(PY) -m app.export_openapi

# The exact versions of a fresh install from the ranges in pyproject.toml, for constraints.txt.
constraints:
	rm -rf build/constraints-venv
	$(PYTHON) -m venv build/constraints-venv
	build/constraints-venv/bin/pip install --quiet --upgrade pip
	build/constraints-venv/bin/pip install --quiet '.[dev]'
	{ sed -n '1,2p' constraints.txt; build/constraints-venv/bin/pip freeze --exclude-editable | grep -iv '^advcoord'; } \
	  > constraints.new && mv constraints.new constraints.txt
	rm -rf build/constraints-venv

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .hypothesis build *.egg-info
