#!/usr/bin/env bash
# The issue-9 benchmark as a user runs it: the 24 h GEO hold (t_s = 0.2 s,
# gravity gradient + SRP) through the CLI on one core, then 1,000 Monte Carlo
# 1 h holds on 2 cores. Wall and processor time from /usr/bin/time; the
# simulator's own timing is in OUT/*/timing.json.
set -euo pipefail
cd "$(dirname "$0")/.."
satlayout=${SATLAYOUT:-build/apps/satlayout/satlayout}
out=${OUT:-out/bench-attitude}
mkdir -p "$out"
echo "== 24 h hold, reference-6, one core (taskset -c 0)"
/usr/bin/time -f "wall %e s, user %U s, sys %S s" taskset -c 0 "$satlayout" thrusters simulate \
  examples/thrusters/reference-6.yaml examples/maneuvers/hold-24h.yaml --quiet --out "$out/hold-24h"
cat "$out/hold-24h/timing.json"
echo "== 1,000 Monte Carlo 1 h holds, reference-6, 2 threads (taskset -c 0,1)"
/usr/bin/time -f "wall %e s, user %U s, sys %S s" taskset -c 0,1 "$satlayout" thrusters simulate \
  examples/thrusters/reference-6.yaml examples/maneuvers/hold-1h.yaml --quiet --monte-carlo 1000 --seed 1 \
  --threads 2 --out "$out/mc-1h"
cat "$out/mc-1h/timing.json"
