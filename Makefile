# The two commands of the README: `make demo` and `make test` (each sets everything up first).
.PHONY: setup demo test lint bench fuzz mutation

setup:
	./scripts/setup.sh

demo: setup
	.venv/bin/semmem run --scene tests/data/scenes/experiment1.yaml "YuMi, pick the screw!" "YuMi, pick the green nut!" --memory .semmem/demo.sqlite3 --explain

test: setup
	.venv/bin/python -m pytest -q

lint: setup
	.venv/bin/ruff check .
	.venv/bin/mypy

bench: setup
	.venv/bin/python bench/bench_plan.py

fuzz: setup
	.venv/bin/python bench/fuzz.py --jobs 2

# Mutation testing of the core (docs/mutation.md): the modules touched since SINCE (a commit;
# every core module when empty). Heavy: minutes per module; not part of `make test`.
mutation: setup
	.venv/bin/python scripts/mutation.py $(if $(SINCE),--since $(SINCE))
