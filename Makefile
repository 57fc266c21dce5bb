# make run: open the app.  make test: ruff, mypy and the tests, headless.
# make bundle: the standalone app in dist/freerot/, smoke-tested.
# Both build .venv from nothing and install the project with its extras.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test lint bench screenshots bundle clean

$(STAMP): pyproject.toml scripts/system-deps.sh
	bash scripts/system-deps.sh
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

run: $(STAMP)
	@if [ -z "$${DISPLAY:-}$${WAYLAND_DISPLAY:-}" ]; then \
		echo "make run: no display (DISPLAY is not set); on a machine without a screen use: xvfb-run -a make run" >&2; \
		exit 1; \
	fi
	$(BIN)/freerot

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/lint-imports
	$(BIN)/python scripts/check_translations.py

test: lint
	scripts/headless $(BIN)/python -m pytest -n 2 --dist loadfile

bench: $(STAMP)
	scripts/headless $(BIN)/python -m benchmarks.run_all $(if $(QUICK),--quick)

bundle: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev,bundle]'
	$(BIN)/pyinstaller --noconfirm --clean --log-level WARN \
		--distpath dist --workpath build/pyinstaller packaging/freerot.spec
	scripts/headless $(BIN)/python scripts/bundle_smoke.py dist/freerot

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis build dist
