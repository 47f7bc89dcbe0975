#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and runs the main
# job on the bundled examples, writing every output to out/example/.
# Until the single design pipeline exists this runs its parts in turn: the
# component layout of study L's floors 2-3, the thruster analysis of the
# 12-thruster GEO set (JSON, table and picture), and mass properties.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
satlayout=./build/apps/satlayout/satlayout
out=out/example
mkdir -p "$out"

echo "== component layout: examples/layout/study-l-floors.yaml"
"$satlayout" layout optimize examples/layout/study-l-floors.yaml --seed 1 --runs 3 --out "$out/layout"
"$satlayout" layout check "$out/layout/result.json" --quiet

echo "== bus design: examples/layout/geo-comsat.yaml"
"$satlayout" layout design examples/layout/geo-comsat.yaml --seed 1 --out "$out/bus"
"$satlayout" layout check "$out/bus/result.json" --quiet

echo "== thruster configuration: examples/thrusters/geo-12.yaml"
"$satlayout" thrusters analyze examples/thrusters/geo-12.yaml --out "$out/thrusters-geo-12.json" \
  --svg "$out/thrusters-geo-12.svg"
"$satlayout" thrusters analyze examples/thrusters/geo-12.yaml --format table
"$satlayout" thrusters allocate examples/thrusters/geo-12.yaml --torque 5,-3,2 --method lp \
  --out "$out/allocation-lp.json"

echo "== thruster configuration design: examples/thrusters/study-t.yaml (study T, 6 thrusters)"
"$satlayout" thrusters optimize examples/thrusters/study-t.yaml --out "$out/thruster-design"

echo "== mass properties: examples/parts/geo-bus.yaml"
"$satlayout" massprops examples/parts/geo-bus.yaml --out "$out/massprops.json"

echo "wrote:"
find "$out" -type f | sort
