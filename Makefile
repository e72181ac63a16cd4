# The two commands of the README: `make demo` and `make test` (each sets everything up first).
.PHONY: setup demo test lint bench fuzz

setup:
	./scripts/setup.sh

demo: setup
	.venv/bin/semmem scene clear --memory .semmem/demo.sqlite3
	.venv/bin/semmem run "YuMi, pick the screw!" "YuMi, pick the green nut!" --memory .semmem/demo.sqlite3 --explain

test: setup
	.venv/bin/python -m pytest -q

lint: setup
	.venv/bin/ruff check .
	.venv/bin/mypy

bench: setup
	.venv/bin/python bench/bench_plan.py

fuzz: setup
	.venv/bin/python bench/fuzz.py --jobs 2
