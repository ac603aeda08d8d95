# The README's two commands: `make run` and `make test`. Both install what is missing first.
SHELL := /bin/bash
.DEFAULT_GOAL := help

PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
DMHUB := $(VENV)/bin/dmhub
PYTEST := $(VENV)/bin/pytest
PY_STAMP := $(VENV)/.installed
NODE_STAMP := frontend/node_modules/.installed
DIST := frontend/dist/index.html
FRONTEND_SRC := $(shell find frontend/src -type f 2>/dev/null) frontend/index.html frontend/vite.config.ts frontend/tsconfig.json

export DMHUB_HOST ?= 127.0.0.1
export DMHUB_PORT ?= 8000

.PHONY: help run test test-python test-postgres test-frontend e2e lint bench install frontend clean pdf-libs

help:
	@echo "make run    install what is missing, migrate, load the demo, serve on http://$(DMHUB_HOST):$(DMHUB_PORT)/"
	@echo "make test   install what is missing, run every test (SQLite; PostgreSQL too when DMHUB_TEST_DATABASE_URL is set)"
	@echo "make lint | bench | e2e | clean"

$(PY_STAMP): requirements.lock backend/pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.lock
	$(PY) -m pip install --quiet --no-deps -e backend
	@touch $@

$(NODE_STAMP): frontend/package.json frontend/package-lock.json
	cd frontend && npm ci --no-audit --no-fund --loglevel=error
	@touch $@

$(DIST): $(NODE_STAMP) $(FRONTEND_SRC)
	cd frontend && npm run --silent build

# WeasyPrint (PDF of model description documents) needs Debian's Pango/HarfBuzz; say so rather than fail later.
pdf-libs: $(PY_STAMP)
	@$(PY) -c "import weasyprint" >/dev/null 2>&1 || echo "warning: WeasyPrint cannot load its libraries, so \
	document PDFs will fail; install them with: apt-get install libpango-1.0-0 libpangoft2-1.0-0 \
	libharfbuzz-subset0 fonts-dejavu-core"

install: $(PY_STAMP) $(NODE_STAMP)
frontend: $(DIST)

run: $(PY_STAMP) $(DIST) pdf-libs
	$(DMHUB) migrate
	@if $(DMHUB) --help | grep -q ' demo '; then $(DMHUB) demo; fi
	$(DMHUB) serve

test: $(PY_STAMP) $(DIST) pdf-libs
	@$(MAKE) --no-print-directory test-frontend
	@$(MAKE) --no-print-directory test-python
	@if [ -n "$$DMHUB_TEST_DATABASE_URL" ]; then $(MAKE) --no-print-directory test-postgres; \
	 else echo "DMHUB_TEST_DATABASE_URL not set: PostgreSQL pass skipped"; fi

test-frontend: $(NODE_STAMP)
	cd frontend && npm run --silent typecheck && npx vitest run

test-python: $(PY_STAMP)
	DMHUB_TEST_BACKEND=sqlite $(PYTEST)

test-postgres: $(PY_STAMP)
	DMHUB_TEST_BACKEND=postgresql $(PYTEST) -m "uses_db and not fuzz"

e2e: $(PY_STAMP) $(DIST)
	$(PYTEST) -m e2e tests/e2e

.PHONY: client
# The generated API client: the backend's OpenAPI document and its TypeScript types (both committed;
# tests/test_openapi_client.py fails when they are out of date). Run after changing any route or schema.
client: $(PY_STAMP) $(NODE_STAMP)
	$(PY) frontend/scripts/write_openapi.py frontend/src/client/openapi.json
	cd frontend && npx openapi-typescript src/client/openapi.json -o src/client/schema.d.ts

lint: $(PY_STAMP) $(NODE_STAMP)
	$(VENV)/bin/ruff check backend tests bench migrations
	$(VENV)/bin/ruff format --check backend tests bench migrations
	$(VENV)/bin/mypy --strict backend/dmhub/science backend/dmhub/figures
	cd frontend && npm run --silent typecheck

bench: $(PY_STAMP)
	@set -e; for b in bench/bench_*.py; do echo "== $$b"; $(PY) $$b; done

clean:
	rm -rf $(VENV) frontend/node_modules frontend/dist var
