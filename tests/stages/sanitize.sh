#!/usr/bin/env bash
# CI stage (run by tests/run_all.sh after the Release ctest): the whole test suite again, built with
# AddressSanitizer and UndefinedBehaviorSanitizer (docs/numerics.md, "Sanitizers").
#
# Builds everything in build-sanitize/ with -DLIGHTLAB_SANITIZE=ON (GCC, ASan + UBSan, every UB report
# fatal, LeakSanitizer on except in the lab's windows: see below) and runs every ctest test there: unit, CLI, the lab under xvfb-run, the
# graders, the fast path, student mode, stress and photometry. The Debian libraries (SFML, ImGui,
# Mesa) are not instrumented; ASan still sees every access our code makes to their memory.
#
# To stay within CI's budget on 2 cores: -O1 instead of -O2, -g1 (line tables: reports name file and
# line, but no variables), and the fast path's SIMD kernel compiled
# for AVX3 (AVX-512), AVX2 and the portable fallback only (Highway's SSSE3 and SSE4 targets off).
# Locally: bash tests/stages/sanitize.sh   (LIGHTLAB_SANITIZE_JOBS=N to build with N jobs)
set -euo pipefail
cd "$(dirname "$0")/../.."

jobs=${LIGHTLAB_SANITIZE_JOBS:-2}
build=build-sanitize
start=$SECONDS

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTLAB_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
      -DCMAKE_CXX_FLAGS=-DHWY_DISABLED_TARGETS=6144 >/dev/null  # HWY_SSE4 | HWY_SSSE3 = 2^11 + 2^12
echo "sanitize: building everything (-j$jobs)"
cmake --build "$build" -j"$jobs"
built=$SECONDS

# abort_on_error: the first report fails the test; detect_leaks: LeakSanitizer too.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The error measurement in the stress tests on fewer samples: instrumented code is ~10× slower.
export LIGHTLAB_STRESS_SAMPLES=${LIGHTLAB_STRESS_SAMPLES:-16384}
status=0
# Left to the Release and no-lab stages, where they run as well: the grader's verdicts on its 48
# sample submissions (grading: wrong.*, correct.*, similarity.*: the same grader code on other
# student files, about 6.5 s each under the sanitizers, mostly g++ compiling the submission; the
# grader's own code is run under the sanitizers by the solutions, stubs, adversarial and platform
# tests), and the documentation's reference check (a shell script: nothing to instrument).
skip='^(lab xvfb:|grading: (wrong|correct|similarity)\.|references\.)'
# Everything else but the lab's windows, with LeakSanitizer.
ctest --test-dir "$build" -j2 --output-on-failure -E "$skip" || status=1
# The lab's windows (xvfb-run) under ASan + UBSan without LeakSanitizer: Mesa's OpenGL driver, loaded
# with dlopen and unloaded at exit, leaves two blocks of 56 bytes that LeakSanitizer reports with
# stacks it cannot attribute (the driver is gone by then, so its frames show as addresses in whatever
# module now occupies them), and no suppression can name them. Every memory error and every undefined
# behaviour in the lab still fails its test. The legibility sweeps and the every-tab check (every
# preset, language, layout and tab: minutes under the sanitizers, layout measured, not memory) run in
# the Release stage; here every preset is still opened, pinned and drawn by the other lab tests.
ASAN_OPTIONS=${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0} ctest --test-dir "$build" -j2 --output-on-failure \
    -R '^lab xvfb:' -E 'legibility sweep at|legibility at 1024x768: every tab' || status=1
echo "sanitize: build $((built - start)) s, tests $((SECONDS - built)) s"
exit $status
