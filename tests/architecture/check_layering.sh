#!/usr/bin/env bash
# The parts' include rules (docs/design.md), checked on every #include of the tree:
#   core/                     no SFML, ImGui or OpenGL, nothing of lab/ (app/, commands/, student mode),
#                             exercises/, solutions/ or bench/
#   exercises/, solutions/    the standard library, GLM and the exercises' own header
#                             (lightlab_exercise/...) only: what the grader compiles them with
#   lab/commands/, lab/student/, and lab/app/ outside ui/
#                             no SFML, ImGui or OpenGL, nothing of lab/app/ui/: they build and run
#                             without a window (LIGHTLAB_BUILD_LAB=OFF)
# Usage: check_layering.sh [ROOT]   (default: this repository). Prints each broken rule as
# FILE:LINE: the include, and why; exit 1 when there is one, 0 otherwise.
#        check_layering.sh --self-test   shows on a scratch tree that each rule can fail.
set -euo pipefail

ui='SFML/|(^|/)imgui|(^|/)GL/|(^|/)backends/imgui'
lab_parts='(^|/)(lab|app|commands|student|lightlab_student|lightlab_exercise|exercises|solutions|bench)/'

check() {
    local root=$1 broken=0
    # rule FOLDER PATTERN WHY [ALLOWED]: each #include in FOLDER matching PATTERN (and not ALLOWED) breaks it
    rule() {
        local folder=$1 pattern=$2 why=$3 allowed=${4:-}
        [ -d "$root/$folder" ] || return 0
        while IFS= read -r hit; do
            local file=${hit%%:*} rest=${hit#*:}
            local line=${rest%%:*} text=${rest#*:}
            local target=$text
            [[ $text =~ include[[:space:]]*[\<\"]([^\>\"]*) ]] && target=${BASH_REMATCH[1]}
            if [[ $target =~ $pattern ]] && { [ -z "$allowed" ] || ! [[ $target =~ $allowed ]]; }; then
                echo "${file#"$root"/}:$line: #include \"$target\": $why"
                broken=1
            fi
        done < <(grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.inc' \
                      '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]' "$root/$folder" || true)
    }
    rule core "$ui" "core has no UI (SFML, ImGui, OpenGL)"
    rule core "$lab_parts" "core depends on no other part (lab, student mode, exercises, solutions, bench)"
    local exercise_ok='^(glm/[A-Za-z0-9_/.]+|[a-z_0-9]+|lightlab_exercise/[A-Za-z0-9_]+\.hpp)$'
    rule exercises '.' "an exercise sees only the standard library, GLM and lightlab_exercise/" "$exercise_ok"
    rule solutions '.' "a solution sees only the standard library, GLM and lightlab_exercise/" "$exercise_ok"
    for headless in lab/commands lab/student lab/app/state lab/app/views lab/app/script lab/app/i18n; do
        rule "$headless" "$ui" "$headless builds without a window: no SFML, ImGui or OpenGL"
        rule "$headless" '(^|/)ui/' "$headless builds without a window: nothing of lab/app/ui/"
    done
    return $broken
}

self_test() {
    local scratch
    scratch=$(mktemp -d)
    trap 'rm -rf "$scratch"' RETURN
    mkdir -p "$scratch"/{core/src,exercises/include/lightlab_exercise,solutions,lab/app/views,lab/app/ui}
    printf '#include <vector>\n#include "lightlab/scene.hpp"\n' >"$scratch/core/src/a.cpp"
    printf '#include <cmath>\n#include <glm/geometric.hpp>\n#include "lightlab_exercise/types.hpp"\n' >"$scratch/exercises/ex01.cpp"
    cp "$scratch/exercises/ex01.cpp" "$scratch/solutions/ex01.cpp"
    printf '#include "app/views/steps.hpp"\n' >"$scratch/lab/app/views/a.cpp"
    printf '#include <imgui.h>\n#include "app/views/steps.hpp"\n' >"$scratch/lab/app/ui/a.cpp"
    local failures=0
    expect() {  # expect pass|FILE:LINE: the checker's verdict on the scratch tree as it is now
        local out status=0
        out=$(check "$scratch") || status=$?
        if [ "$1" = pass ]; then
            [ $status -eq 0 ] || { echo "self-test: a clean tree was rejected: $out"; failures=$((failures + 1)); }
        elif [ $status -eq 0 ] || ! grep -q "^$1: " <<<"$out"; then
            echo "self-test: expected a report at $1, got: ${out:-nothing}"; failures=$((failures + 1))
        fi
    }
    expect pass
    for bad in 'core/src/a.cpp:<SFML/Graphics.hpp>' 'core/src/a.cpp:<imgui.h>' 'core/src/a.cpp:"../../lab/app/ui/panels.hpp"' \
               'core/src/a.cpp:"lightlab_student/student_mode.hpp"' 'core/src/a.cpp:"lightlab_exercise/types.hpp"' \
               'exercises/ex01.cpp:"lightlab/lighting_terms.hpp"' 'exercises/ex01.cpp:<nlohmann/json.hpp>' \
               'solutions/ex01.cpp:"../core/include/lightlab/lights.hpp"' 'lab/app/views/a.cpp:"app/ui/panels.hpp"' \
               'lab/app/views/a.cpp:<SFML/Window/Event.hpp>'; do
        local file=${bad%%:*} include=${bad#*:}
        cp "$scratch/$file" "$scratch/$file.orig"
        printf '#include %s\n' "$include" >>"$scratch/$file"
        expect "$file:$(wc -l <"$scratch/$file")"
        mv "$scratch/$file.orig" "$scratch/$file"
    done
    expect pass
    [ $failures -eq 0 ] && echo "self-test: every rule rejects its forbidden include, a clean tree passes"
    return $failures
}

if [ "${1:-}" = --self-test ]; then
    self_test
else
    root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
    if check "$root"; then echo "layering: every include keeps to its part's rules"; else exit 1; fi
fi
