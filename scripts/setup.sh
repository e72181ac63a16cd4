#!/usr/bin/env bash
# Set up semmem on a fresh machine: system libraries, a virtual environment, the package with
# all its extras, and what perception builds from the project's own models.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}

# open3d needs libusb-1.0 at import; rapper (raptor2-utils) checks exported RDF in the tests;
# Virtuoso (virtuoso-opensource) is the second SPARQL server the remote-store tests start;
# Graphviz (graphviz) lays out and draws `semmem show`'s figures, in the fonts of
# fonts-dejavu-core; Chromium and its driver (chromium, chromium-driver) run the operator
# page's browser tests, headless.
missing=""
for pkg in libusb-1.0-0 raptor2-utils virtuoso-opensource graphviz fonts-dejavu-core \
           chromium chromium-driver; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing="$missing $pkg"
done
if [ -n "$missing" ]; then
    if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
            --no-install-recommends $missing
        # the package's own service is not needed: the tests start Virtuoso on loopback
        if command -v service >/dev/null 2>&1; then
            service virtuoso-opensource-7 stop >/dev/null 2>&1 || true
        fi
    elif command -v apt-get >/dev/null 2>&1; then
        echo "semmem setup: please run: sudo apt-get update && sudo apt-get install -y$missing" >&2
    fi
fi

[ -x .venv/bin/python ] || "$PYTHON" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# the CPU build of torch (a plain 'torch' would download a CUDA build of several GB)
.venv/bin/python -c "import torch" 2>/dev/null || .venv/bin/python -m pip install -q "torch==2.13.0"
.venv/bin/python -m pip install -q -e ".[all,dev]"
# perception's template database: views rendered from the project's own part models (cached in
# ~/.cache/semmem, rebuilt by itself when the models change; about 10 s)
.venv/bin/semmem perception build-templates >/dev/null
echo "semmem setup: done ($(.venv/bin/semmem --version))"
