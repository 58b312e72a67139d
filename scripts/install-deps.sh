#!/usr/bin/env bash
# Installs every build/test dependency of bbx from Debian 12 packages (the same script CI uses),
# and bbx-report's JavaScript from the npm registry at the versions pinned in scripts/npm/. Nothing
# is downloaded at build time: no FetchContent, no vendored code.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libcli11-dev libfmt-dev libceres-dev libgtest-dev libgmock-dev
  nlohmann-json3-dev libssl-dev libbenchmark-dev libmatio-dev
  clang libclang-rt-14-dev
  gcc-avr avr-libc arduino-core-avr libsimavr-dev libelf-dev
  jq time  # tests/io: robustness and docs-vs-outputs suites
  chromium poppler-utils nodejs fonts-dejavu-core  # bbx-report: PDF step, browser test, pdftoppm, the page font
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

# bbx-report's JavaScript (docs/bbx-report.md "Plots"): vega + vega-lite, inlined into report.html at
# build time, and playwright-core, the driver of the browser test (it uses Debian's chromium, no
# browser download). Versions pinned by scripts/npm/package-lock.json; installed outside the tree.
npm_dir="$(cd "$(dirname "$0")" && pwd)/npm"
npm_prefix="${BBX_NPM_PREFIX:-/usr/local/lib/bbx-npm}"
if ! command -v npm >/dev/null; then  # Debian's nodejs has npm apart; a bundled one conflicts with it
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends npm
fi
if ! cmp -s "$npm_dir/package-lock.json" "$npm_prefix/package-lock.json" 2>/dev/null ||
   [ ! -d "$npm_prefix/node_modules/vega" ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd mkdir -p "$npm_prefix"
  $sudo_cmd cp "$npm_dir/package.json" "$npm_dir/package-lock.json" "$npm_prefix/"
  (cd "$npm_prefix" && $sudo_cmd npm ci --no-audit --no-fund --ignore-scripts --loglevel=error)
fi
