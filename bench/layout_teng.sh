#!/bin/sh
# Teng et al. 2010 layout benchmark (SPEC §3.4) and its R = 600 mm variant:
# 10 seeded runs each through the CLI; prints the per-run table (success,
# f, time) and re-checks the best layout exactly from its JSON.
# Usage: bench/layout_teng.sh [BUILD_DIR] [RUNS]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
runs=${2:-10}
exe="$build/apps/satlayout/satlayout"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for case in teng-2010 teng-2010-r600; do
  echo "== $case: $runs runs, seeds 1..$runs"
  "$exe" layout optimize "$here/examples/layout/$case.yaml" --seed 1 --runs "$runs" --out "$out/$case" 2>/dev/null || true
  "$exe" layout check --quiet "$out/$case/result.json"
done
