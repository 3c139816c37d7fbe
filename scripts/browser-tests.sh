#!/usr/bin/env bash
# Runs the browser tests once per engine (Chromium, Firefox, WebKit; tests/lib/driver.mjs), one
# test file at a time, and prints each engine's wall time. Firefox and WebKit need an X display:
# they run under xvfb-run (a screen large enough for the tests' 2200x1300 window); headless
# Chromium needs none. Which files run in which engine: tests/browser/engines.txt.
#   scripts/browser-tests.sh                          every engine, every file of tests/browser/
#   scripts/browser-tests.sh --engine chromium,webkit tests/browser/page.test.mjs
#   GRASS_ENGINES=firefox scripts/browser-tests.sh    (--engine wins over GRASS_ENGINES)
# Runs every engine even when one fails; ends non-zero if any did.
set -uo pipefail
cd "$(dirname "$0")/.."

engines=${GRASS_ENGINES:-chromium,firefox,webkit}
files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --engine|--engines) [ $# -ge 2 ] || { echo "[browser] --engine needs a list" >&2; exit 2; }; engines=$2; shift 2 ;;
    --engine=*|--engines=*) engines=${1#*=}; shift ;;
    *) files+=("$1"); shift ;;
  esac
done
[ ${#files[@]} -gt 0 ] || files=(tests/browser/)

# The files given (folders: their *.test.mjs), less those that engines.txt keeps out of engine $1.
exceptions=tests/browser/engines.txt
excluded() {  # engine -> the lines of engines.txt that do not run in it, as "file|test"
  [ -f "$exceptions" ] || return 0
  grep -vE '^[[:space:]]*(#|$)' "$exceptions" | awk -F'|' -v e="$1" '{
    gsub(/^[ \t]+|[ \t]+$/, "", $1); gsub(/^[ \t]+|[ \t]+$/, "", $2); gsub(/[ \t]/, "", $3);
    n = split($3, r, ","); ok = 0; for (i = 1; i <= n; ++i) if (r[i] == e) ok = 1;
    if (!ok) print $1 "|" $2 }'
}
files_for() {
  local f
  for f in "${files[@]}"; do
    if [ -d "$f" ]; then ls "${f%/}"/*.test.mjs; else echo "$f"; fi
  done | while read -r f; do
    excluded "$1" | grep -qxF "$(basename "$f")|*" || echo "$f"
  done
}
# node --test arguments that skip the excluded tests of engine $1 by name. Node 22 has
# --test-skip-pattern; node 20 only --test-name-pattern, which runs a test when the pattern
# matches it or an enclosing test, so the negative pattern must not match the root test (<root>).
skip_args() {
  local names
  names=$(excluded "$1" | cut -d'|' -f2- | grep -vx '\*' | sed 's/[][\.*^$+?(){}|/]/\\&/g' | paste -sd'|')
  [ -n "$names" ] || return 0
  if node --test-skip-pattern=x -e 0 2>/dev/null; then echo "--test-skip-pattern=^(?:$names)\$"
  else echo "--test-name-pattern=^(?!(?:<root>|$names)\$)"; fi
}

summary=()
status=0
IFS=',' read -ra list <<< "$engines"
for engine in "${list[@]}"; do
  case "$engine" in
    chromium) run=() ;;
    firefox|webkit) run=(xvfb-run -a -s "-screen 0 2560x1600x24") ;;
    *) echo "[browser] unknown engine '$engine' (chromium, firefox, webkit)" >&2; exit 2 ;;
  esac
  mapfile -t these < <(files_for "$engine")
  if [ ${#these[@]} -eq 0 ]; then summary+=("$engine: no test files"); continue; fi
  mapfile -t skip < <(skip_args "$engine")
  echo "[browser] $engine: ${#these[@]} files: $(for f in "${these[@]}"; do basename "$f" .test.mjs; done | tr '\n' ' ')"
  [ ${#skip[@]} -eq 0 ] || echo "[browser] $engine: not run here (tests/browser/engines.txt): $(excluded "$engine" | wc -l) tests"
  start=$SECONDS
  if GRASS_ENGINE=$engine "${run[@]}" node --test --test-concurrency=1 "${skip[@]}" "${these[@]}"; then result=passed; else result=FAILED; status=1; fi
  summary+=("$engine: $result in $((SECONDS - start)) s (${#these[@]} files)")
done
for line in "${summary[@]}"; do echo "[browser] $line"; done
exit $status
