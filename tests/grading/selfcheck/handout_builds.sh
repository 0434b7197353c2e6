#!/usr/bin/env bash
# ctest `grading: handout_builds`: the exported default handout (prebuilt core, no core source,
# docs/grading.md#the-handout-without-core-source) still builds and grades.
#   1. CMake configures it as a student's `bash run.sh build` does (the lab and the tests on);
#   2. it builds the lightlab program with student mode and the exercises (the solutions as the
#      student's files), and `render --impl student` draws what core draws;
#   3. its own tests/grade builds its grader (tests/grading/standalone/) and grades the solutions:
#      every visible check passes (the hidden ones are not in a handout).
# The builds are where a student's are, HANDOUT/build and HANDOUT/build-grade: the compiler cache then
# finds every object whose source and headers are the repository's.
#   handout_builds.sh HANDOUT SOLUTIONS SCRATCH      (SCRATCH: the logs, images and results.json)
set -euo pipefail
handout="$1" solutions="$2" scratch="$3"
rm -rf "$scratch" "$handout/build" "$handout/build-grade" "$handout/answers" && mkdir -p "$scratch" "$handout/answers"
cp "$solutions"/ex*.cpp "$handout/answers/"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
step() {  # step NAME COMMAND...: the command's output in SCRATCH/NAME.log, its end on failure
    local name="$1"
    shift
    if ! "$@" > "$scratch/$name.log" 2>&1 < /dev/null; then
        echo "handout_builds: $name failed; the end of $scratch/$name.log:" >&2
        tail -n 40 "$scratch/$name.log" >&2
        exit 1
    fi
}
step configure-as-students cmake -S "$handout" -B "$scratch/students" -DCMAKE_BUILD_TYPE=Release
step configure cmake -S "$handout" -B "$handout/build" -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_BUILD_LAB=OFF \
    -DLIGHTLAB_BUILD_TESTS=OFF -DLIGHTLAB_STUDENT_DIR="$handout/answers" "${launcher[@]}"
step build cmake --build "$handout/build" --target lightlab -j "${LIGHTLAB_HANDOUT_JOBS:-2}"
export LIGHTLAB_SCENES="$handout/scenes"
step render-core "$handout/build/bin/lightlab" render phong-table -o "$scratch/core.png"
step render-student "$handout/build/bin/lightlab" render phong-table -o "$scratch/student.png" --impl student
grep -q "every exercise is implemented" "$scratch/render-student.log" ||
    { echo "handout_builds: student mode did not take every exercise from the solutions:" >&2; cat "$scratch/render-student.log" >&2; exit 1; }
cmp -s "$scratch/core.png" "$scratch/student.png" ||
    { echo "handout_builds: the solutions in student mode do not draw phong-table as core does" >&2; exit 1; }
# tests/grade configures its own build; CMake takes the compiler launcher from the environment.
command -v ccache > /dev/null && export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
step grade "$handout/tests/grade" "$handout/answers" --json "$scratch/results.json"
passed=$(grep -c '"status": "passed"' "$scratch/results.json" || true)
failed=$(grep -c '"status": "failed"' "$scratch/results.json" || true)
checks=$(($(grep -c '"id": "ex' "$handout/exercises/manifest.json") * 2))  # edge cases and random inputs
if [ "$failed" != 0 ] || [ "$passed" != "$checks" ]; then
    echo "handout_builds: grading the solutions in the handout: $passed of $checks visible checks passed, $failed failed" >&2
    tail -n 30 "$scratch/grade.log" >&2
    exit 1
fi
grep -q "Similarity" "$scratch/grade.log" &&
    { echo "handout_builds: the handout's grader compared with references it must not have" >&2; exit 1; }
echo "handout_builds: the handout builds lightlab and student mode against the prebuilt core; its tests/grade gives the solutions all $checks visible checks"
