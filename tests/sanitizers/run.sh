#!/usr/bin/env bash
# Runs a command with the project's sanitizer options, for the native-asan build:
#   bash tests/sanitizers/run.sh ctest --test-dir build/cmake-native-asan
#   bash tests/sanitizers/run.sh xvfb-run -a build/native-asan/grass --frames 1
# Every report is fatal: AddressSanitizer stops at the first error, UndefinedBehaviorSanitizer too
# (the build also passes -fno-sanitize-recover), LeakSanitizer fails the exit at the end.
# Options already in the environment come first, so a caller can add to them but the ones set here
# win; the suppressions file names only leaks inside the system's GL stack (see lsan.supp).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=1:halt_on_error=1:abort_on_error=0:\
strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:\
detect_odr_violation=2:allocator_may_return_null=0"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$here/lsan.supp:print_suppressions=0"
exec "$@"
