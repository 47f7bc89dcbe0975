#!/usr/bin/env bash
# Installs the Debian 12 packages satlayout needs. Idempotent: when every
# package is already installed it returns at once without touching apt.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libpagmo-dev libnlopt-cxx-dev libnlopt-dev liblbfgspp-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev coinor-libclp-dev coinor-libcbc-dev libqhull-dev libboost-dev
  chromium clang libfuzzer-14-dev
  python3 python3-jsonschema python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
