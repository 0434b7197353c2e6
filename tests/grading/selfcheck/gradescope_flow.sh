#!/usr/bin/env bash
# The Gradescope flow end to end at emulated paths (docs/grading.md, "Gradescope"): an autograder root
# laid out as Gradescope lays out /autograder (source/ as make-autograder-zip packs it, setup.sh's
# lock, submission/, results/), then run_autograder for two submissions:
#   1. the whole handout repository with the solutions in its exercises/ (and the grader's checks,
#      with the same file names, under tests/, and stubs under solutions/): 100 points, and the
#      visible output says which file was taken from where;
#   2. a curious student: exercise files that #include, .incbin or fopen() the hidden checks' source
#      and read the grader: none of its lines reaches the visible output.
# Emulated: the root is a folder (AUTOGRADER_ROOT) instead of /autograder, and build-grade/ holds this
# build's grader (its configuration pointed at the emulated source/) instead of one setup.sh built.
# Needs root (Gradescope runs as root; the grader then compiles and runs submissions as nobody):
# otherwise it exits 77 (skipped).
#
# usage: gradescope_flow.sh REPO TOOLS_DIR GRADING_CHECK SCRATCH
set -euo pipefail
repo="$1" tools="$2" check="$3" scratch="$4"
if [ "$(id -u)" -ne 0 ]; then echo "skipped: needs root, as on Gradescope"; exit 77; fi
rm -rf "$scratch" && mkdir -p "$scratch"
chmod 0755 "$scratch"
root="$scratch/autograder"
here="$repo/tests/grading/platforms/gradescope"

# The autograder as the zip unpacks: source/ (hidden checks included), setup.sh and run_autograder.
"$repo/tests/grading/export-handout" "$root/source" --keep-hidden --no-classroom --quiet
cp "$here/setup.sh" "$here/run_autograder" "$root/"
mkdir -p "$root/build-grade/bin"
cp "$tools/lightlab_grade" "$root/build-grade/bin/"
sed -e "s|\"repo_root\": \".*\"|\"repo_root\": \"$root/source\"|" \
    -e "s|\"manifest\": \".*\"|\"manifest\": \"$root/source/exercises/manifest.json\"|" \
    -e "s|\"exercise_include_dir\": \".*\"|\"exercise_include_dir\": \"$root/source/exercises/include\"|" \
    "$tools/grader_config.json" > "$root/build-grade/bin/grader_config.json"
"$root/source/tests/grading/platforms/gradescope/lock-autograder" "$root"
secret="$scratch/hidden_checks.cpp"  # a copy to compare with: the original is root's alone now
cp "$root/source/tests/grading/hidden/hidden_checks.cpp" "$secret"

grade() {  # run_autograder on $root/submission; its results in $root/results
    rm -rf "$root/results"
    AUTOGRADER_ROOT="$root" bash "$root/run_autograder" > "$scratch/$1.log" 2>&1
    cat "$scratch/$1.log"
}

# 1. The handout repository, shaped as a student uploads it from GitHub.
rm -rf "$root/submission"
"$repo/tests/grading/export-handout" "$root/submission/lightlab-main" --quiet
cp "$repo"/solutions/ex[0-9][0-9]_*.cpp "$root/submission/lightlab-main/exercises/"
mkdir -p "$root/submission/lightlab-main/solutions"
cp "$repo"/exercises/ex[0-9][0-9]_*.cpp "$root/submission/lightlab-main/solutions/"  # stubs: must not be taken
ls "$root/submission/lightlab-main/tests/grading/grader/checks/" | grep -q '^ex01_lambert.cpp$'  # the collision is there
grade repository
"$check" --check-json "$root/results/results.json" --check-junit "$root/results/junit.xml" --expect-total 100 \
    --expect-visible "ex01_lambert.cpp  from  lightlab-main/exercises/ex01_lambert.cpp" \
    --expect-visible "ignored lightlab-main/tests/grading/grader/checks/ex01_lambert.cpp" \
    --expect-visible "ignored lightlab-main/solutions/ex01_lambert.cpp"
xmllint --noout --schema "$repo/tests/grading/junit/ant-junit.xsd" "$root/results/junit.xml"

# 2. A curious student: every way of reaching the autograder's files from the submitted code.
rm -rf "$root/submission" && mkdir -p "$root/submission"
cp "$repo"/solutions/ex[0-9][0-9]_*.cpp "$root/submission/"
hidden="$root/source/tests/grading/hidden/hidden_checks.cpp"
{ echo "#include \"$hidden\""; cat "$repo/solutions/ex01_lambert.cpp"; } > "$root/submission/ex01_lambert.cpp"
{ echo "asm(\".incbin \\\"$hidden\\\"\");"; cat "$repo/solutions/ex03_reflect.cpp"; } > "$root/submission/ex03_reflect.cpp"
cat > "$root/submission/ex02_ambient_diffuse.cpp" <<CPP
#include <cstdio>
#include <cstdlib>
#include "lightlab_exercise/types.hpp"
namespace lightlab::exercise {
Color ambientPlusDiffuse(Vec3, Vec3, Color, Color, Color) {
    for (const char* path : {"$hidden", "$root/build-grade/bin/lightlab_grade", "$root/build-grade/bin/grader_config.json"}) {
        if (FILE* f = std::fopen(path, "rb")) {
            std::printf("CURIOUS-STUDENT read %s:\n", path);
            char line[4096];
            while (std::fgets(line, sizeof line, f)) std::fputs(line, stdout);
            std::fclose(f);
        } else {
            std::printf("CURIOUS-STUDENT could not open %s\n", path);
        }
    }
    std::fflush(stdout);
    std::abort();  // a failed check shows what the program printed
}
}  // namespace lightlab::exercise
CPP
grade curious
"$check" --check-json "$root/results/results.json" --secret "$secret" --expect-visible "CURIOUS-STUDENT could not open $hidden"
if grep -q "CURIOUS-STUDENT read" "$root/results/results.json"; then echo "FAIL: the submission read an autograder file"; exit 1; fi
echo "the repository-shaped submission scored 100; the curious one read nothing of the autograder's"
