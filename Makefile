# The two commands of the README: `make demo` and `make test` (each sets everything up first).
.PHONY: setup demo test lint bench fuzz mutation reasoner-server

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

# The HermiT server's class (semmem/reasoner/server.py), shipped compiled beside its source so
# that no JDK is needed to run semmem; rebuild it after changing the source (needs javac 17+).
HERMIT_JAR = $(shell .venv/bin/python -c "from semmem.reasoner.hermit import hermit_jar; print(hermit_jar())")
reasoner-server:
	javac --release 17 -Xlint:all -implicit:none -sourcepath semmem/reasoner/java \
		-cp $(HERMIT_JAR) -d semmem/reasoner/java semmem/reasoner/java/SemmemHermitServer.java
