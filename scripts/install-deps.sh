#!/usr/bin/env bash
# Installs every build/test dependency of bbx from Debian 12 packages (the same script CI uses).
# Nothing else is downloaded: no FetchContent, no vendored code.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libcli11-dev libfmt-dev libceres-dev libgtest-dev libgmock-dev
  nlohmann-json3-dev libssl-dev libbenchmark-dev libmatio-dev
  clang libclang-rt-14-dev
  gcc-avr avr-libc arduino-core-avr libsimavr-dev libelf-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
