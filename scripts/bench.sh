#!/usr/bin/env bash
# npm run bench: builds both targets and times the benchmark scenarios in headless Chromium and
# natively under xvfb-run. Prints a table, writes build/bench/bench.json. Options go to bench.mjs
# (e.g. `npm run bench -- --quick`, `--target web`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
bash scripts/build.sh web native
exec node scripts/bench.mjs "$@"
