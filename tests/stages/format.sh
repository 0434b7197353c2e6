#!/usr/bin/env bash
# CI stage (run by tests/run_all.sh): the C++ sources follow .clang-format (clang-format 14).
#   bash tests/stages/format.sh         list every file clang-format would change; fail if there is one
#   bash tests/stages/format.sh --fix   format those files in place
# Left out: the graders' sample submissions (tests/grading/submissions/), which stand for students'
# code as students write it, and the fuzzers' inputs.
set -uo pipefail
cd "$(dirname "$0")/../.."

formatter=$(command -v clang-format-14 || command -v clang-format) || {
    echo "format: clang-format is not installed (Debian package clang-format; run.sh deps installs it)"
    exit 1
}
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' | grep -vE '^(tests/grading/submissions/|fuzz/corpus/|fuzz/regressions/)')
[ ${#files[@]} -gt 0 ] || { echo "format: no C++ files found (not a git checkout?)"; exit 1; }

if [ "${1:-}" = --fix ]; then
    "$formatter" -i --style=file "${files[@]}"
    echo "format: formatted ${#files[@]} files"
    exit 0
fi
unformatted=()
for f in "${files[@]}"; do
    "$formatter" --style=file --dry-run --Werror "$f" >/dev/null 2>&1 || unformatted+=("$f")
done
if [ ${#unformatted[@]} -gt 0 ]; then
    echo "format: ${#unformatted[@]} of ${#files[@]} files differ from .clang-format (bash tests/stages/format.sh --fix):"
    printf '  %s\n' "${unformatted[@]}"
    exit 1
fi
echo "format: all ${#files[@]} C++ files follow .clang-format"
