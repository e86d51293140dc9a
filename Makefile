# kinocatch: one command to set up and run the pipeline, one to set up and run the tests.
#   make repro   - create/reuse .venv, install pinned deps + the package, run `dvc repro`
#   make test    - create/reuse .venv, install, ruff + pytest (incl. the ci-profile dvc smoke run)
#   make lab     - create/reuse .venv, install, start JupyterLab
#   make browser - Debian's Chromium for the replay page's browser test (make test runs it)
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
BIN := $(abspath $(VENV))/bin
RUN := env PATH="$(BIN):$$PATH" MUJOCO_GL=egl
# the CPU torch wheel lies on local disk on the project's machines; never pull a CUDA build
FIND_LINKS := $(if $(wildcard /opt/wheels),--find-links /opt/wheels,)

# root installs Debian packages itself; anyone else through sudo
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: setup browser repro test lab bench clean-venv

$(STAMP): pyproject.toml requirements.lock
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet $(FIND_LINKS) torch==2.13.0
	$(PY) -m pip install --quiet $(FIND_LINKS) -r requirements.lock
	$(PY) -m pip install --quiet --no-deps -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (kinocatch)" >/dev/null
	touch $(STAMP)

setup: $(STAMP)

browser:
	command -v chromium >/dev/null || { $(SUDO) apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium >/dev/null; }

repro: setup
	$(RUN) dvc repro

test: setup browser
	$(RUN) ruff check src tests benchmarks studies notebooks
	$(RUN) $(PY) -m pytest -q

lab: setup
	$(RUN) jupyter lab notebooks

bench: setup
	$(RUN) $(PY) benchmarks/env_throughput.py
	$(RUN) $(PY) benchmarks/stability.py
	$(RUN) $(PY) benchmarks/synthesis.py
	$(RUN) $(PY) benchmarks/ppo_throughput.py
	$(RUN) $(PY) -m kinocatch.report --diagnostics

clean-venv:
	rm -rf $(VENV)
