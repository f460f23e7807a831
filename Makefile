# The two commands a newcomer needs (README.md): `make eval` and `make test`.
# Both create or reuse .venv in the repo and install llmdp with its dependencies from PyPI.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
ALFWORLD_DATA ?= $(abspath ../shared/alfworld)
export ALFWORLD_DATA
SPLIT ?= valid_unseen
EVAL_ARGS ?=
PYTEST_ARGS ?=
MUTATE_ARGS ?=

.PHONY: setup eval replay test lint mutate clean

$(BIN)/.installed: pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,ray]'
	touch $@

setup: $(BIN)/.installed

eval: setup
	$(BIN)/llmdp eval --split $(SPLIT) $(EVAL_ARGS)

replay: setup
	$(BIN)/llmdp replay --split $(SPLIT)

test: setup
	$(BIN)/python -m pytest -q $(PYTEST_ARGS)

# Mutation testing of the core (docs/mutation.md): slow, so not part of `make test`.
# MUTATE_ARGS: groups (world goal records selection cache agent run) and --children N.
mutate: setup
	$(BIN)/python -m pip install --quiet -e '.[mutation]'
	$(BIN)/python scripts/mutate.py $(MUTATE_ARGS)

lint: setup
	$(BIN)/ruff check src tests benchmarks scripts
	$(BIN)/lint-imports

clean:
	rm -rf $(VENV) build *.egg-info
