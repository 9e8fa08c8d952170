# octomj: `make demo` runs the default scenario, `make test` runs the test suite.
# Both set everything up on a fresh machine: Debian packages for headless rendering,
# a virtual environment, the package and its compiled MuJoCo plugins.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
export MUJOCO_GL ?= egl

.PHONY: setup demo test test-install test-slow bench clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	@bash tools/ensure-system-packages.sh
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	$(PY) -c "from octomj.plugins.build import build_library; build_library()"
	@touch $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/octomj demo

test: $(STAMP)
	$(PY) -c "from octomj.plugins.build import build_library; build_library()"
	$(PY) -m pytest -q

# the wheel as a user installs it: fresh virtual environment, no compiler, another folder
test-install: $(STAMP)
	PYTHON=$(abspath $(PY)) bash tools/check-install.sh

test-slow: $(STAMP)
	$(PY) -m pytest -q -m slow

bench: $(STAMP)
	$(VENV)/bin/octomj bench

clean:
	rm -rf $(VENV) build *.egg-info octomj/plugins/_build
