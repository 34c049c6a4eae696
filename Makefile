# havmj: `make demo` runs the main job, `make test` the whole suite. Both build .venv first.
VENV   ?= .venv
PY     := $(VENV)/bin/python
HAVMJ  := $(VENV)/bin/havmj
STAMP  := $(VENV)/.installed-stamp

.PHONY: install test demo docs models bench lint clean

$(STAMP): pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

lint: install
	$(VENV)/bin/ruff check .

test: install lint
	$(PY) -m pytest -q

demo: install
	$(HAVMJ) demo --out out

# The small PNGs the README shows (committed under docs/figures).
docs: install
	$(HAVMJ) figures --out docs/figures --dpi 72 --no-svg --extra

models: install
	$(HAVMJ) mjcf --all models/mjcf

bench: install
	$(PY) -m benchmarks

clean:
	rm -rf $(VENV) out .pytest_cache
