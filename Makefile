# The two commands of the README: `make demo` and `make test` (each sets everything up first).
# Setup runs again only when what it installs from changed (a stamp in .venv): the second
# `make demo` goes straight to the cell.
.PHONY: setup demo test test-all lint bench bench-surface fuzz mutation reasoner-server figures

STAMP = .venv/.semmem-setup
PYTEST = .venv/bin/python -m pytest -q -n 2

setup: $(STAMP)

$(STAMP): pyproject.toml setup.py scripts/setup.sh
	./scripts/setup.sh
	touch $(STAMP)

demo: setup
	.venv/bin/semmem run --scene tests/data/scenes/experiment1.yaml "YuMi, pick the screw!" "YuMi, pick the green nut!" --memory .semmem/demo.sqlite3 --explain

# The suite without the slowest tests (simulated pick sweeps, real SPARQL servers, the fuzzing
# campaign, the wheel build): about ten minutes on two cores. `make test-all` runs every test.
test: setup
	$(PYTEST) -m "not slow and not server"

test-all: setup
	$(PYTEST)

lint: setup
	.venv/bin/ruff check .
	.venv/bin/mypy

bench: setup
	.venv/bin/python bench/bench_plan.py

bench-surface: setup
	.venv/bin/python bench/bench_surface.py

fuzz: setup
	.venv/bin/python bench/fuzz.py --jobs 2

# The figures of docs/figures/ and the README, drawn again from fresh memories (Graphviz).
figures: setup
	./scripts/figures.sh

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
