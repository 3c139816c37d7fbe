#!/usr/bin/env bash
# Regenerates the golden images on purpose (after an intended visual change); review the PNGs in
# tests/goldens/ before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
bash scripts/build.sh web native
GRASS_UPDATE_GOLDENS=1 node --test --test-concurrency=1 tests/browser/golden.test.mjs tests/native/golden.test.mjs
git status --short tests/goldens
