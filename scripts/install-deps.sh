#!/usr/bin/env bash
# Installs the Debian packages RA-Nav Bench needs; does nothing when all are present.
set -euo pipefail
packages=(build-essential cmake pkg-config git
  libeigen3-dev libbox2d-dev libopencv-dev nlohmann-json3-dev catch2
  libosmesa6-dev libpng-dev liblbfgspp-dev libcli11-dev libbenchmark-dev
  libtorch-dev
  clang-14 libclang-rt-14-dev
  python3 python3-jsonschema)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
