#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and runs the main
# job: the whole design chain on study L's satellite (examples/geo-comsat.yaml)
# -> out/example/report.html. Then re-checks the written layout and thruster
# files with their own sub-commands.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
satlayout=./build/apps/satlayout/satlayout
out=out/example

echo "== design: examples/geo-comsat.yaml"
status=0
"$satlayout" design examples/geo-comsat.yaml --out "$out" || status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then exit "$status"; fi

echo "== re-check from the written files"
"$satlayout" layout check "$out/stages/bus/result.json" --quiet
"$satlayout" thrusters analyze "$out/stages/analyze/input.yaml" --format table | grep "positive spanning:"

echo "report: $out/report.html"
exit "$status"
