# sumo-rl-drive: `make train` and `make test` set everything up themselves.
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.setup-stamp
# Every package the venv holds, pip and setuptools included, at the version requirements.lock
# names: the package's dependencies and all its extras (dev, video, plots, peers, scale, zoo).
LOCK := requirements.lock
PIP_COMPILE_FLAGS := --all-extras --allow-unsafe --strip-extras --no-emit-index-url \
	--no-emit-find-links --no-emit-trusted-host -c constraints.txt

.PHONY: setup lock test train lint format bench networks overviews clean docker docker-smoke

setup: $(STAMP)

# Re-run the install only when the lock or the project's metadata change. pip-sync removes what
# the lock does not hold (a venv made before the lock changed); the package itself goes in last,
# editable, built with the lock's setuptools (no build isolation: nothing outside the lock).
$(STAMP): pyproject.toml $(LOCK)
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found (Python 3.11 is required)"; exit 1; }
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet -r $(LOCK)
	$(VENV)/bin/pip-sync --quiet $(LOCK)
	$(PIP) install --quiet --no-deps --no-build-isolation -e .
	touch $(STAMP)

# Regenerate the lock from pyproject.toml's ranges and constraints.txt's pins (pip-compile keeps
# every pin it can; LOCK_ARGS="--upgrade-package NAME" moves one, "--upgrade" all of them).
lock: setup
	CUSTOM_COMPILE_COMMAND="make lock" $(VENV)/bin/pip-compile --quiet $(PIP_COMPILE_FLAGS) \
		$(LOCK_ARGS) -o $(LOCK) pyproject.toml

# The tests in two parts: most of them in TEST_WORKERS processes (pytest-xdist; one per core, at
# most 4; a worker that runs out steals queued tests, so that the long tests at the end do not
# leave one idle), then the `serial` ones alone (timing that needs its core); the exit code is the first
# part's failure, else the second's; a part with no tests (exit 5) fails only when both have none.
TEST_WORKERS ?= auto --maxprocesses 4
test: setup
	$(PY) -m pytest -m "not slow and not serial" -n $(TEST_WORKERS) --dist worksteal $(PYTEST_ARGS); \
	first=$$?; \
	$(PY) -m pytest -m "serial and not slow" $(PYTEST_ARGS); \
	second=$$?; \
	if [ $$first -eq 5 ] && [ $$second -eq 5 ]; then exit 5; fi; \
	for rc in $$first $$second; do [ $$rc -ne 0 ] && [ $$rc -ne 5 ] && exit $$rc; done; exit 0

# The main job: SAC on LaneKeeping-v0 (sumo-rl-drive train's defaults), seed SEED (0); a second
# `make train` reports the finished run, and one that was stopped continues from its last checkpoint.
SEED ?= 0
train: setup
	$(VENV)/bin/sumo-rl-drive train --resume --seed $(SEED)

# mypy checks what [tool.mypy] files names in pyproject.toml: the package and the two scripts.
lint: setup
	$(VENV)/bin/ruff check sumo_rl_drive tests networks/tools
	$(VENV)/bin/ruff format --check sumo_rl_drive tests networks/tools
	$(VENV)/bin/mypy
	$(VENV)/bin/lint-imports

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
