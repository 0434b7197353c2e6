#!/usr/bin/env bash
# CI stage (run by tests/run_all.sh after the Release ctest): core's tests under AddressSanitizer and
# UndefinedBehaviorSanitizer (docs/numerics.md, "Sanitizers").
#
# Builds in build-sanitize/ with -DLIGHTLAB_SANITIZE=ON (GCC, ASan + UBSan, every UB report fatal) and
# runs the test executables of core: unit, stress (which drives the fast path too: its edge scenes,
# its fuzz inputs, its error measurement) and photometry. The lab's xvfb tests, the CLI tests, the
# fast path's own suite (it runs `lightlab bench`) and the graders run in the Release stage only: they
# need the whole program (SFML, ImGui) instrumented, which the CI budget does not allow, while they
# exercise the same core code.
#
# To stay within CI's budget on 2 cores: -O1 instead of -O2, and the fast path's SIMD kernel compiled
# for AVX3 (AVX-512), AVX2 and the portable fallback only (Highway's SSSE3 and SSE4 targets off).
# Locally: bash tests/stages/sanitize.sh   (LIGHTLAB_SANITIZE_JOBS=N to build with N jobs)
set -euo pipefail
cd "$(dirname "$0")/../.."

jobs=${LIGHTLAB_SANITIZE_JOBS:-2}
build=build-sanitize
start=$SECONDS

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTLAB_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
      -DCMAKE_CXX_FLAGS=-DHWY_DISABLED_TARGETS=6144 >/dev/null  # HWY_SSE4 | HWY_SSSE3 = 2^11 + 2^12

# The core-level test executables that exist in this checkout (parts may not have been added yet).
available=$(cmake --build "$build" --target help)
targets=()
for t in lightlab_unit_tests lightlab_stress_tests lightlab_photometry_tests lightlab_photometry_report; do
    if grep -qx "\.\.\. $t" <<<"$available"; then targets+=("$t"); fi
done
echo "sanitize: building ${targets[*]} (-j$jobs)"
cmake --build "$build" -j"$jobs" --target "${targets[@]}"
built=$SECONDS

# halt_on_error: the first report fails the test; detect_leaks: LeakSanitizer too.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The error measurement in the stress tests on fewer samples: instrumented code is ~10× slower.
export LIGHTLAB_STRESS_SAMPLES=${LIGHTLAB_STRESS_SAMPLES:-16384}
# Only the tests of the executables built above (each part registers its tests with its prefix);
# the photometry tests that run the `lightlab` program are left to the Release stage.
ctest --test-dir "$build" -j2 --output-on-failure -R '^(unit:|stress:|photometry\.)' -E '^photometry\.lightlab check'
echo "sanitize: build $((built - start)) s, tests $((SECONDS - built)) s"
