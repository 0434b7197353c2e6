#!/usr/bin/env bash
# CI stage (run by tests/run_all.sh): everything but the window, built and tested without a GUI stack,
# as an autograder or a server builds LightLab (README "Dependencies"):
#   cmake -DLIGHTLAB_BUILD_LAB=OFF   core, the headless commands (render, shade, check, presets, bench),
#                                    student mode (`--impl student`), tests/grade and every test but the lab's
# in build-nolab/, configured so that it cannot find SFML, Dear ImGui or OpenGL: find_package(SFML) and
# find_package(OpenGL) are disabled, and pkg-config sees only a folder holding stb's and Highway's .pc
# files (ImGui is found through pkg-config). Then the generated compile and link lines are searched for
# sfml, imgui and libGL, and ctest runs the whole suite of that build.
# Uses ccache when it is installed: then the objects the Release build made are reused (core, the fast
# path and the tests compile to the same objects), and only what differs is compiled. Warnings are
# errors as in run.sh test's build (LIGHTLAB_WERROR=OFF matches a build/ configured without them).
set -euo pipefail
cd "$(dirname "$0")/../.."

build=build-nolab
jobs=${LIGHTLAB_NOLAB_JOBS:-2}
start=$SECONDS

# pkg-config with only what this build may use.
pc_dir=$(mktemp -d)
trap 'rm -rf "$pc_dir"' EXIT
for pc in stb libhwy; do
    found=$(pkg-config --variable=pcfiledir "$pc" 2>/dev/null || true)
    [ -n "$found" ] && cp "$found/$pc.pc" "$pc_dir/"
done
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)

PKG_CONFIG_LIBDIR=$pc_dir PKG_CONFIG_PATH= cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DLIGHTLAB_BUILD_LAB=OFF \
    --no-warn-unused-cli -DLIGHTLAB_WERROR=${LIGHTLAB_WERROR:-ON} -DCMAKE_DISABLE_FIND_PACKAGE_SFML=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenGL=ON \
    "${launcher[@]}" >/dev/null
echo "no-lab: building everything but the window (-j$jobs)"
cmake --build "$build" -j"$jobs"
built=$SECONDS

# Nothing of the GUI stack on any compile or link line.
leaks=$( (cat "$build/compile_commands.json"; find "$build" -name link.txt -exec cat {} +) \
         | grep -oiE '[^ "]*(sfml|imgui|libGL\.|libOpenGL|-lGL\b)[^ "]*' | sort -u || true)
if [ -n "$leaks" ]; then
    echo "no-lab: the build references the GUI stack:"
    echo "$leaks"
    exit 1
fi
grep -q 'LIGHTLAB_BUILD_LAB:BOOL=OFF' "$build/CMakeCache.txt"
echo "no-lab: no compile or link line names SFML, ImGui or OpenGL"

status=0
ctest --test-dir "$build" -j2 --output-on-failure || status=1
# The program says what it lacks when asked for the window (exit code 2), and the headless commands work.
set +e
"$build/bin/lightlab" --preset phong-table >/dev/null 2>"$build/no-lab-stderr.txt"
rc=$?
set -e
if [ $rc -ne 2 ] || ! grep -q 'LIGHTLAB_BUILD_LAB=OFF' "$build/no-lab-stderr.txt"; then
    echo "no-lab: opening the lab should fail with exit code 2 naming LIGHTLAB_BUILD_LAB=OFF (got $rc)"
    status=1
fi
echo "no-lab: build $((built - start)) s, tests $((SECONDS - built)) s"
exit $status
