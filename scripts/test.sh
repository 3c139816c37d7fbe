#!/usr/bin/env bash
# npm test: set up, build web, native and native-asan (AddressSanitizer + UndefinedBehaviorSanitizer,
# its own build dir, so compiled once per clone), run the C++ unit tests (ctest) in the release and
# the sanitizer build, then the browser tests in each engine (scripts/browser-tests.sh: Chromium,
# Firefox, WebKit) and the native tests (node --test; tests/native/sanitizers.test.mjs renders with
# the sanitizer build). Ends non-zero on any failure.
#   npm test -- --engine chromium      browser tests in the listed engines only (or GRASS_ENGINES=...)
set -euo pipefail
cd "$(dirname "$0")/.."
engines=${GRASS_ENGINES:-chromium,firefox,webkit}
while [ $# -gt 0 ]; do
  case "$1" in
    --engine|--engines) [ $# -ge 2 ] || { echo "[test] --engine needs a list (chromium,firefox,webkit)" >&2; exit 2; }; engines=$2; shift 2 ;;
    --engine=*|--engines=*) engines=${1#*=}; shift ;;
    *) echo "[test] unknown argument '$1' (--engine chromium,firefox,webkit)" >&2; exit 2 ;;
  esac
done
all=$SECONDS
bash scripts/bootstrap.sh
mkdir -p build
bash scripts/build.sh web native
start=$SECONDS
bash scripts/build.sh native-asan
echo "[test] native-asan build: $((SECONDS - start)) s"

echo "[test] C++ unit tests (ctest)"
ctest --test-dir build/cmake-native --output-on-failure

echo "[test] C++ unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (ctest)"
start=$SECONDS
bash tests/sanitizers/run.sh ctest --test-dir build/cmake-native-asan --output-on-failure
echo "[test] sanitizer unit tests: $((SECONDS - start)) s"

# One file at a time: the machine has two cores and each test drives a software GPU.
echo "[test] browser tests ($engines)"
browser=0
bash scripts/browser-tests.sh --engine "$engines" tests/browser/ || browser=1

echo "[test] native tests (node --test)"
start=$SECONDS
node --test --test-concurrency=1 tests/native/
echo "[test] native tests: $((SECONDS - start)) s"
[ $browser = 0 ] || { echo "[test] FAILED: browser tests (summary above)" >&2; exit 1; }
echo "[test] all passed in $((SECONDS - all)) s"
