#!/usr/bin/env bash
# Installs what is missing, builds into build/ (Release) and runs every test; then builds the
# threaded code (the cache and its IO threads) with ThreadSanitizer into build-tsan/ and runs
# its tests there. Extra arguments go to the first ctest run (e.g. -R Convert).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/scripts/setup.sh"

isr_install_packages
isr_build
(cd "$ISR_BUILD" && isr_with_display ctest --output-on-failure -j2 "$@")

echo "==> ThreadSanitizer: cache and IO threads"
tsan="$ISR_ROOT/build-tsan"
if [ ! -f "$tsan/CMakeCache.txt" ]; then
  cmake -S "$ISR_ROOT" -B "$tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DISR_SANITIZE_THREAD=ON
fi
cmake --build "$tsan" -j2 --target isrCacheTests
(cd "$tsan" && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
  ctest --output-on-failure -R '^(Cache|PrefetchPlan)\.')
