#!/usr/bin/env bash
# npm test: set up, build web and native, run the C++ unit tests (ctest), then the browser and
# native tests (node --test). Ends non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
mkdir -p build
bash scripts/build.sh web native

echo "[test] C++ unit tests (ctest)"
ctest --test-dir build/cmake-native --output-on-failure

echo "[test] browser and native tests (node --test)"
# One file at a time: the machine has two cores and each test drives a software GPU.
node --test --test-concurrency=1 tests/browser/ tests/native/
