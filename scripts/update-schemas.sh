#!/usr/bin/env bash
# Rewrites schemas/<kind>.schema.json from the field definitions the readers
# read through (`satlayout schema KIND`). Run after changing a reader's
# fields; the test InputKinds.TheCommittedSchemasAreTheGeneratedOnes fails
# until then.
set -euo pipefail
cd "$(dirname "$0")/.."
satlayout="${BUILD_DIR:-build}/apps/satlayout/satlayout"
mkdir -p schemas
rm -f schemas/*.schema.json
for kind in $("$satlayout" schema --list | awk '{print $1}'); do
  "$satlayout" schema "$kind" --out "schemas/$kind.schema.json"
done
ls schemas
