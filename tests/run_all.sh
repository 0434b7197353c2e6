#!/usr/bin/env bash
# Every test of LightLab, in the order a failure is easiest to read: the Release ctest suite
# (unit, lab under xvfb-run, graders, fast path, stress, photometry), then whatever extra stages
# the parts add under tests/stages/ (sanitizer build, fuzz runs). Ends with one summary line
# "N passed, N failed".
set -uo pipefail
cd "$(dirname "$0")/.."

passed=0
failed=0
stage() {  # stage NAME COMMAND...: run one stage, count it
    local name=$1; shift
    echo "== $name"
    if "$@"; then passed=$((passed + 1)); echo "== $name: passed"; else failed=$((failed + 1)); echo "== $name: FAILED"; fi
}

stage "ctest (Release)" ctest --preset release -j2
for extra in tests/stages/*.sh; do
    [ -e "$extra" ] || continue
    stage "$(basename "$extra" .sh)" bash "$extra"
done

echo "stages: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
