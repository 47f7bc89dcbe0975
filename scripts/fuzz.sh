#!/usr/bin/env bash
# Fuzzes one reader with libFuzzer for a given time:
#   scripts/fuzz.sh TARGET SECONDS [libFuzzer options...]
# TARGET: parts | thrusters | layout | result. Builds build-fuzz/ with clang
# (-DSATLAYOUT_FUZZ=ON: coverage, ASan, UBSan) when needed. New interesting
# inputs go to fuzz/corpus/TARGET/; the examples and tests/bad_inputs are
# read-only seeds. Findings (crash-*, timeout-*, oom-*) land in
# build-fuzz/findings/TARGET/; minimise them with
#   build-fuzz/fuzz/fuzz_TARGET -minimize_crash=1 -runs=10000 FILE
# and keep the minimised file in fuzz/corpus/TARGET/ once fixed.
# Runs at low priority (nice 19): the machine is shared.
set -euo pipefail
cd "$(dirname "$0")/.."
target="${1:?usage: scripts/fuzz.sh TARGET SECONDS}"
seconds="${2:?usage: scripts/fuzz.sh TARGET SECONDS}"
shift 2
case "$target" in
  parts) seeds=(examples/parts tests/bad_inputs/parts) ;;
  thrusters) seeds=(examples/thrusters tests/bad_inputs/thrusters tests/bad_inputs/allocate) ;;
  layout) seeds=(examples/layout tests/bad_inputs/layout) ;;
  result) seeds=(tests/bad_inputs/result) ;;
  *) echo "fuzz.sh: unknown target '$target' (parts, thrusters, layout, result)" >&2; exit 2 ;;
esac
build_dir="${FUZZ_BUILD_DIR:-build-fuzz}"
if [ ! -x "$build_dir/fuzz/fuzz_$target" ] || [ "${FUZZ_REBUILD:-0}" = 1 ]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSATLAYOUT_FUZZ=ON \
    -DSATLAYOUT_BUILD_TESTS=OFF -DSATLAYOUT_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
  nice -n 19 cmake --build "$build_dir" --target "fuzz_$target" -j"$(nproc)"
fi
mkdir -p "fuzz/corpus/$target" "$build_dir/findings/$target"
# A dictionary of the readers' keys and units helps the mutator.
exec nice -n 19 "$build_dir/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=16384 -dict=fuzz/yaml.dict -print_final_stats=1 \
  -artifact_prefix="$build_dir/findings/$target/" "$@" "fuzz/corpus/$target" "${seeds[@]}"
