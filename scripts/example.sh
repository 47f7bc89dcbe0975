#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and runs the main
# job on the bundled example, writing its outputs to out/example/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
mkdir -p out/example
./build/apps/satlayout/satlayout massprops examples/parts/geo-bus.yaml --out out/example/massprops.json
./build/apps/satlayout/satlayout massprops examples/parts/geo-bus.yaml --format table
echo "wrote out/example/massprops.json"
