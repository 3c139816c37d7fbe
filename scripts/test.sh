#!/usr/bin/env bash
# npm test: set up, build web, native and native-asan (AddressSanitizer + UndefinedBehaviorSanitizer,
# its own build dir, so compiled once per clone), run the C++ unit tests (ctest) in the release and
# the sanitizer build, then the browser and native tests (node --test; tests/native/sanitizers.test.mjs
# renders with the sanitizer build). Ends non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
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

echo "[test] browser and native tests (node --test)"
# One file at a time: the machine has two cores and each test drives a software GPU.
node --test --test-concurrency=1 tests/browser/ tests/native/
