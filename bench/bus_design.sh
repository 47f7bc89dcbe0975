#!/bin/sh
# Study L's satellite end to end (issue 10): `layout design` on
# examples/layout/geo-comsat.yaml for seeds 1..N, one run each, pinned to one
# core; every result re-checked by `layout check` and by the independent
# Python geometry check (bench/check_layout_result.py). Prints one line per
# seed (feasible, wall and processor time of the whole command, nominal
# sum |products|, attempts) and the median wall time.
# Usage: bench/bus_design.sh [BUILD_DIR] [SEEDS] [OUT_DIR]
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
seeds=${2:-10}
out=${3:-$(mktemp -d)}
exe="$build/apps/satlayout/satlayout"
mkdir -p "$out"
: > "$out/times.txt"
for s in $(seq 1 "$seeds"); do
  dir="$out/seed-$s"
  start=$(date +%s.%N)
  rc=0
  taskset -c 0 "$exe" layout design "$here/examples/layout/geo-comsat.yaml" --seed "$s" --runs 1 --out "$dir" --quiet || rc=$?
  end=$(date +%s.%N)
  wall=$(echo "$end - $start" | bc)
  check=$("$exe" layout check --quiet "$dir/result.json" >/dev/null 2>&1 && echo ok || echo FAIL)
  indep=$(python3 "$here/bench/check_layout_result.py" "$dir/result.json" >/dev/null 2>&1 && echo ok || echo FAIL)
  python3 - "$dir" "$s" "$rc" "$wall" "$check" "$indep" <<'PY'
import json, sys
d, s, rc, wall, check, indep = sys.argv[1:]
r = json.load(open(d + "/result.json"))
t = json.load(open(d + "/timing.json"))
p = r["design"]["conditions"]["nominal"]["mass_properties"]["products"]
prod = abs(p["Ixy"]) + abs(p["Iyz"]) + abs(p["Ixz"])
cpu = sum(x["cpu_seconds"] for x in t["detail_runs"])
print(f"seed {s}: exit {rc}, feasible {r['feasible']}, layout check {check}, independent check {indep}, "
      f"wall {float(wall):.2f} s (detail-layout cpu {cpu:.2f} s), attempts {len(r['design']['attempts'])}, "
      f"nominal sum|products| {prod:.3e} kg*m^2")
PY
  echo "$wall" >> "$out/times.txt"
done
sort -n "$out/times.txt" | awk '{v[NR]=$1} END {m = (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2; printf "median wall time %.2f s over %d seeds\n", m, NR}'
