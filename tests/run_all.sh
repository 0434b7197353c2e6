#!/usr/bin/env bash
# Every test of LightLab, in the order a failure is easiest to read: the Release ctest suite
# (unit, CLI, lab under xvfb-run, graders, fast path, stress, photometry), then the extra stages the
# parts add under tests/stages/ (format, fuzz runs, no-lab build, sanitizer build, subproject). Each stage that runs ctest has its
# counts added up; the last line is the summary "tests: N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."

log_dir=$(mktemp -d)
stages_failed=0
stage() {  # stage NAME COMMAND...: run one stage, keep its output for the counts
    local name=$1; shift
    echo "== $name"
    if "$@" 2>&1 | tee "$log_dir/$(echo "$name" | tr -c 'a-zA-Z0-9\n' '_').log"; then
        echo "== $name: passed"
    else
        stages_failed=$((stages_failed + 1))
        echo "== $name: FAILED"
    fi
}

stage "ctest (Release)" ctest --preset release -j2
# Then the extra stages (tests/stages/*.sh, in name order): the .clang-format check, a short libFuzzer
# run of each fuzz target, the build without the window (LIGHTLAB_BUILD_LAB=OFF, its whole suite),
# the whole suite again under ASan + UBSan, and LightLab vendored by a parent project. They are part of every run, CI's included (from a clean clone on
# 2 cores: docs/numerics.md, "Test times"); LIGHTLAB_STAGES=none leaves them out for a quick local run.
if [ "${LIGHTLAB_STAGES:-all}" != "none" ]; then
    for extra in tests/stages/*.sh; do
        [ -e "$extra" ] || continue
        stage "$(basename "$extra" .sh)" bash "$extra"
    done
fi

# ctest closes with "NN% tests passed, F tests failed out of T"; add them up over all stages.
passed=0
failed=0
while read -r f t; do
    passed=$((passed + t - f))
    failed=$((failed + f))
done < <(grep -hoE '[0-9]+ tests failed out of [0-9]+' "$log_dir"/*.log | awk '{print $1, $6}')
rm -rf "$log_dir"
# A stage that failed without a ctest line (a build error, a fuzz crash) counts as one failed test.
[ "$stages_failed" -gt 0 ] && [ "$failed" -eq 0 ] && failed=$stages_failed
echo "tests: $passed passed, $failed failed"
[ "$stages_failed" -eq 0 ]
