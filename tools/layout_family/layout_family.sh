#!/bin/sh
# The layout benchmark family (issue 13): solves each generated instance with
# one default run and prints the table of success rate, objective relative
# to the best known, and median CPU and wall time per (shape, N, fill);
# per-instance rows go to OUT.csv. A run uses every core, as a default
# `satlayout layout optimize` run does (its annealing settles two candidate
# moves at once; from 20 to 39 movable parts on the round plate it is two
# runs of one candidate each, the best kept); the CPU column sums the threads.
# Usage: tools/layout_family/layout_family.sh [BUILD_DIR] [OUT] [grid options of layout_family run]
#   e.g. tools/layout_family/layout_family.sh build /tmp/family --n 10,20,40 --fill 0.5,0.7,0.75 --seeds 5
# Instances as files for `satlayout layout optimize`:
#   build/tools/layout_family/layout_family generate DIR --n 40 --fill 0.7 --seeds 3
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-"$here/build"}
out=${2:-"$here/build/layout-family"}
shift 2 2>/dev/null || shift $#
"$build/tools/layout_family/layout_family" run --csv "$out.csv" "$@" | tee "$out.md"
