# sumo-rl-drive: `make train` and `make test` set everything up themselves.
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.setup-stamp
# dev: tests and linters; video: mp4 recording; plots: reports (rliable); scale: studies on Ray;
# zoo: rl-zoo3 and Optuna (sumo-rl-drive zoo)
EXTRAS ?= dev,video,plots,scale,zoo

.PHONY: setup test train lint format bench networks overviews clean docker docker-smoke

setup: $(STAMP)

# Re-run the install only when the project's requirements change.
$(STAMP): pyproject.toml constraints.txt
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found (Python 3.11 is required)"; exit 1; }
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -c constraints.txt -e ".[$(EXTRAS)]"
	touch $(STAMP)

test: setup
	$(PY) -m pytest -m "not slow" $(PYTEST_ARGS)

# The main job: SAC on LaneKeeping-v0 (sumo-rl-drive train's defaults); a second `make train`
# reports the finished run, and one that was stopped continues from its last checkpoint.
train: setup
	$(VENV)/bin/sumo-rl-drive train --resume

# mypy checks what [tool.mypy] files names in pyproject.toml: the package and the two scripts.
lint: setup
	$(VENV)/bin/ruff check sumo_rl_drive tests networks/tools
	$(VENV)/bin/ruff format --check sumo_rl_drive tests networks/tools
	$(VENV)/bin/mypy

format: setup
	$(VENV)/bin/ruff check --fix sumo_rl_drive tests networks/tools
	$(VENV)/bin/ruff format sumo_rl_drive tests networks/tools

bench: setup
	$(VENV)/bin/sumo-rl-drive bench

networks: setup
	$(VENV)/bin/sumo-rl-drive networks build

overviews: setup
	$(VENV)/bin/sumo-rl-drive networks render --output docs/maps

# The Docker image (docker/build.sh: base image, pip's CA bundle, torch's CPU wheel; see the
# README's Docker section), and a check that it trains, runs a study and reports, as the caller.
IMAGE ?= sumo-rl-drive:latest
docker:
	IMAGE=$(IMAGE) PYTHON=$(PYTHON) docker/build.sh

docker-smoke: docker
	IMAGE=$(IMAGE) docker/smoke.sh

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache .mypy_cache
