#!/usr/bin/env bash
# npm start: set up, build the web release into build/web/, serve it (PORT, default 8080).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
mkdir -p build
bash scripts/build.sh web
exec node scripts/serve.mjs build/web --port "${PORT:-8080}"
