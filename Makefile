# gearvib: `make serve` starts the service on the embedded default; `make test` lints (ruff, mypy)
# and then runs every test.
VENV ?= .venv
PYTHON ?= python3
HOST ?= 127.0.0.1
PORT ?= 8000
STAMP := $(VENV)/.installed

.PHONY: serve test bench lint

$(STAMP): pyproject.toml setup.py
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[test,dev]'
	touch $(STAMP)

serve: $(STAMP)
	$(VENV)/bin/gearvib serve --host $(HOST) --port $(PORT)

test: $(STAMP) lint
	bash scripts/ensure-test-services.sh
	$(VENV)/bin/pytest -q -ra --durations=30 -n 2 --dist loadgroup

bench: $(STAMP)
	for script in bench/bench_*.py; do $(VENV)/bin/python $$script || exit 1; done

lint: $(STAMP)
	$(VENV)/bin/ruff check gearvib app worker tests bench
	$(VENV)/bin/ruff format --check gearvib app worker tests bench
	$(VENV)/bin/mypy gearvib app worker
