PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
DEVSTAMP := $(VENV)/.installed-dev

.PHONY: venv venv-dev serve test test-fast test-slow bench load openapi image check-image lint-docker clean

$(PY):
	$(PYTHON) -m venv $(VENV) || python3 -m venv $(VENV)

$(STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e .
	touch $@

$(DEVSTAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP) $@

venv: $(STAMP)

venv-dev: $(DEVSTAMP)

serve: $(STAMP)
	$(VENV)/bin/uvicorn app.main:app --host 127.0.0.1 --port 8000

test: $(DEVSTAMP)
	$(PY) -m pytest -m "slow or not slow"

test-fast: $(DEVSTAMP)
	$(PY) -m pytest

test-slow: $(DEVSTAMP)
	$(PY) -m pytest -m slow

bench: $(STAMP)
	$(PY) bench/bench_exact.py
	$(PY) bench/bench_milp.py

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

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info
