#!/usr/bin/env bash
# Installs what is missing, builds into build/ (Release) and runs every test. Then a short run of
# each libFuzzer target (build-fuzz/, clang), and the tests again under the sanitizers: the
# cache, its IO threads and the analyses on worker threads with ThreadSanitizer (build-tsan/),
# every test with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/).
# Extra arguments go to the first ctest run (e.g. -R Convert).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/scripts/setup.sh"

isr_install_packages
isr_build
(cd "$ISR_BUILD" && isr_with_display ctest --output-on-failure -j2 "$@")

echo "==> libFuzzer: BIN files, scene files, colormap files, ISR3D checkpoints (${ISR_FUZZ_SECONDS:-30} s each)"
fuzz="$ISR_ROOT/build-fuzz"
if [ ! -f "$fuzz/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$ISR_ROOT" -B "$fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DISR_BUILD_FUZZERS=ON -DISR_BUILD_TESTING=OFF
fi
cmake --build "$fuzz" -j2 --target FuzzBinFile FuzzScene FuzzColorMaps FuzzISR3DCheckpoint
for pair in bin:FuzzBinFile scene:FuzzScene colormaps:FuzzColorMaps isr3d:FuzzISR3DCheckpoint; do
  corpus="${pair%%:*}" target="${pair##*:}"
  # New inputs go to a scratch folder; the checked-in corpus (seeds and every crash ever found,
  # kept as regressions) is only read.
  mkdir -p "$fuzz/work/$corpus"
  "$fuzz/bin/$target" -max_total_time="${ISR_FUZZ_SECONDS:-30}" -max_len=4096 -timeout=5 \
    -artifact_prefix="$fuzz/" "$fuzz/work/$corpus" "$ISR_ROOT/testing/fuzz/corpus/$corpus" 2>&1 | tail -n 3
done

sanitizer_build() { # DIRECTORY OPTION TARGET...
  local directory="$1" option="$2"
  shift 2
  if [ ! -f "$directory/CMakeCache.txt" ]; then
    cmake -S "$ISR_ROOT" -B "$directory" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-D$option=ON"
  fi
  cmake --build "$directory" -j2 --target "$@"
}

echo "==> ThreadSanitizer: the cache and its IO threads, the analyses on worker threads"
sanitizer_build "$ISR_ROOT/build-tsan" ISR_SANITIZE_THREAD isrCacheTests
(cd "$ISR_ROOT/build-tsan" && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
  ctest --output-on-failure -R '^(Cache|PrefetchPlan|ChangingFiles|AnalysisThreads)\.')

echo "==> AddressSanitizer + UndefinedBehaviorSanitizer: every test"
sanitizer_build "$ISR_ROOT/build-asan" ISR_SANITIZE_ADDRESS isr isr-viewer isrCoreTests isrCacheTests \
  isrRenderTests isrViewerCliTests isrViewerAppTests isrViewerFiguresTests isrViewerClippingTests isrViewerReloadTests isrViewerProbeTests isrViewerQuantitiesTests isrSettingsDialogTests isrAOTests TestPassesImage
render='^(Examples|AgentMapper|AOGroundTruth|ClipCaps|SceneClipping|SceneProbe|SceneReload|SSAOPass|SSAOImages|SSAOTiles|ShadowCubePass|ShadowCubeImages|ColorMapping|ColorRangeView|Translucency|CutoffLayers|CutoffMapper|ViewerCli|ViewerCompare|ViewerExport|Annotations|ViewerInvariance|Models/DepthCueInvariance|Models/ExactShadows|BenchSoak|BenchCutoff|ResidencyPool|isrViewerApp)\.'
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Leak checking everywhere but in the rendering tests (the passes, isr-viewer and its window),
# whose only leaks are Mesa's own allocations from JIT-compiled code (no symbols, nothing of ours).
(cd "$ISR_ROOT/build-asan" && ASAN_OPTIONS="detect_leaks=1:halt_on_error=1" \
  ctest --output-on-failure -j2 -E "$render")
(cd "$ISR_ROOT/build-asan" && ASAN_OPTIONS="detect_leaks=0:halt_on_error=1" \
  isr_with_display ctest --output-on-failure -R "$render")
