#!/usr/bin/env bash
# Runs test files several times, to see a bound's run-to-run spread and to catch a test that fails
# by chance (docs/TESTING.md). Each run appends its bounds to build/test-bounds.jsonl under the run's
# name (GRASS_RUN=<label>-<n>); `node scripts/margins.mjs` then lists the tightest margins.
#   scripts/repeat-tests.sh --times 10 --engine chromium tests/browser/trampling.test.mjs
#   scripts/repeat-tests.sh --times 3 --load tests/browser/quality.test.mjs tests/native/gamepad.test.mjs
# --load keeps one core busy with another process for the whole time (a shared CI machine).
# Browser files run through scripts/browser-tests.sh (one engine list for all), native files with
# node --test. Ends non-zero if any run failed; prints "N passed, N failed" over the runs.
set -uo pipefail
cd "$(dirname "$0")/.."
times=3 engines=chromium load=0 label=repeat
files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --times) times=${2:?--times needs a number}; shift 2 ;;
    --engine|--engines) engines=${2:?--engine needs a list}; shift 2 ;;
    --load) load=1; shift ;;
    --label) label=${2:?--label needs a name}; shift 2 ;;
    -*) echo "[repeat] unknown option '$1' (--times N, --engine LIST, --load, --label NAME)" >&2; exit 2 ;;
    *) files+=("$1"); shift ;;
  esac
done
[[ "$times" =~ ^[1-9][0-9]*$ ]] || { echo "[repeat] --times takes a positive whole number, not '$times'" >&2; exit 2; }
[ ${#files[@]} -gt 0 ] || { echo "[repeat] name the test files to run" >&2; exit 2; }
browser=() native=()
for f in "${files[@]}"; do
  [ -f "$f" ] || { echo "[repeat] no such test file: $f" >&2; exit 2; }
  case "$f" in tests/native/*) native+=("$f") ;; *) browser+=("$f") ;; esac
done

busy=
if [ $load = 1 ]; then
  nice -n 0 sh -c 'while :; do :; done' & busy=$!
  trap 'kill $busy 2>/dev/null' EXIT
  echo "[repeat] one core kept busy by process $busy"
fi
passed=0 failed=0
for ((n = 1; n <= times; ++n)); do
  start=$SECONDS ok=1
  export GRASS_RUN="$label-$n"
  if [ ${#browser[@]} -gt 0 ]; then bash scripts/browser-tests.sh --engine "$engines" "${browser[@]}" || ok=0; fi
  if [ ${#native[@]} -gt 0 ]; then node --test --test-concurrency=1 "${native[@]}" || ok=0; fi
  if [ $ok = 1 ]; then passed=$((passed + 1)); r=passed; else failed=$((failed + 1)); r=FAILED; fi
  echo "[repeat] run $n of $times: $r in $((SECONDS - start)) s"
done
echo "[repeat] $passed passed, $failed failed"
[ $failed = 0 ]
