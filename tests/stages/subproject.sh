#!/usr/bin/env bash
# CI stage (run by tests/run_all.sh): LightLab vendored by a parent project with add_subdirectory
# (tests/subproject/), configured in build-subproject/ without a build type. Checks that LightLab
# finds its own files, keeps the parent's cache free of its CMAKE_BUILD_TYPE, builds `lightlab` with
# student mode and the benchmark (tests are off in a subproject by default), and that the parent's
# program and LightLab's `lightlab` find the presets in LightLab's scenes/.
# Uses ccache when installed: then most objects are the Release build's (run.sh test builds it with
# the same flags).
set -euo pipefail
cd "$(dirname "$0")/../.."

build=build-subproject
start=$SECONDS
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
rm -rf "$build"
cmake -S tests/subproject -B "$build" -DLIGHTLAB_SOURCE="$PWD" "${launcher[@]}" >/dev/null
if grep -qE '^CMAKE_BUILD_TYPE:[A-Z]+=.+' "$build/CMakeCache.txt"; then
    echo "subproject: LightLab wrote a CMAKE_BUILD_TYPE into the parent's cache:"
    grep '^CMAKE_BUILD_TYPE' "$build/CMakeCache.txt"
    exit 1
fi
# Then built as CI's Release build is (same flags, so ccache reuses its objects).
cmake "$build" -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_WERROR="${LIGHTLAB_WERROR:-ON}" >/dev/null
cmake --build "$build" -j"${LIGHTLAB_SUBPROJECT_JOBS:-2}" --target course_shades_a_point lightlab
built=$SECONDS

cd "$(mktemp -d)"   # not the source tree: the presets must come from what the build knows
env -u LIGHTLAB_SCENES "$OLDPWD/$build/course_shades_a_point"
lightlab=$OLDPWD/$build/lightlab/bin/lightlab
env -u LIGHTLAB_SCENES "$lightlab" presets | grep -q '^phong-table '
env -u LIGHTLAB_SCENES "$lightlab" render phong-table --size 32x24 --impl student -o student.png
env -u LIGHTLAB_SCENES "$lightlab" bench --help >/dev/null 2>&1 || { echo "subproject: lightlab was built without the benchmark"; exit 1; }
echo "subproject: build $((built - start)) s; the parent's program, presets, --impl student and bench work"
