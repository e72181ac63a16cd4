#!/usr/bin/env bash
# The three figures of docs/figures/ (and the README), drawn from a fresh memory by the
# commands a user runs: (a) the shipped ontology, (b) the paper's Experiment 1 scene, (c) the
# paper's Experiment 3 learning episode ("YuMi, pick the new object!", answered "sprocket is
# a part" and "pick_nut").
set -euo pipefail
cd "$(dirname "$0")/.."
SEMMEM=${SEMMEM:-.venv/bin/semmem}
out=docs/figures
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

"$SEMMEM" show --view prior --memory "$work/prior.sqlite3" -o "$out/prior.svg" -o "$out/prior.png"

"$SEMMEM" scene load tests/data/scenes/experiment1.yaml --memory "$work/exp1.sqlite3" >/dev/null
"$SEMMEM" show --view scene --memory "$work/exp1.sqlite3" \
    -o "$out/experiment1-scene.svg" -o "$out/experiment1-scene.png"

printf 'sprocket is a part\npick_nut\n' > "$work/answers.txt"
"$SEMMEM" run "YuMi, pick the new object!" --no-sim --scene tests/data/scenes/experiment3.yaml \
    --answers "$work/answers.txt" --memory "$work/exp3.sqlite3" >/dev/null
"$SEMMEM" show --episode last --memory "$work/exp3.sqlite3" \
    -o "$out/experiment3-episode.svg" -o "$out/experiment3-episode.png"
