#!/usr/bin/env bash
# Regenerates the golden images on purpose (after an intended visual change): the browser ones in
# every engine (web-*.png: Chromium, web-firefox-*.png, web-webkit-*.png) and the native ones;
# review the PNGs in tests/goldens/ before committing them.
#   npm run goldens -- --engine firefox     one engine's browser goldens (and the native ones)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
bash scripts/build.sh web native
GRASS_UPDATE_GOLDENS=1 bash scripts/browser-tests.sh "$@" tests/browser/golden.test.mjs
GRASS_UPDATE_GOLDENS=1 node --test --test-concurrency=1 tests/native/golden.test.mjs
git status --short tests/goldens
