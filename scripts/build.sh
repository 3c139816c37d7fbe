#!/usr/bin/env bash
# Builds the named targets: web (build/web/), native (build/native/grass), native-asan.
#   scripts/build.sh web native
set -euo pipefail
cd "$(dirname "$0")/.."
# Debian's Emscripten needs its acorn module from Debian's nodejs tree.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
[ $# -gt 0 ] || set -- web native
for target in "$@"; do
  case "$target" in
    web|native|native-debug|native-asan) ;;
    *) echo "[build] unknown target '$target' (web, native, native-debug, native-asan)" >&2; exit 2 ;;
  esac
  echo "[build] $target"
  if ! cmake --preset "$target" > "build/configure-$target.log" 2>&1; then
    mkdir -p build; cat "build/configure-$target.log" >&2
    echo "[build] ERROR: configuring '$target' failed (log above; build/configure-$target.log)" >&2
    exit 1
  fi
  if ! cmake --build --preset "$target"; then
    echo "[build] ERROR: building '$target' failed (compiler output above)" >&2
    exit 1
  fi
done
