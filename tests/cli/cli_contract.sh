#!/usr/bin/env bash
# The exit-code contract of every command, as scripts rely on it (README.md, "The `lightlab` command";
# docs/grading.md for the grading scripts): `--help` prints the usage on stdout and exits 0; wrong
# usage (an unknown command or option, a missing or malformed value) exits 2 with the usage on
# stderr and nothing on stdout; bad input (a scene that cannot be read, a preset that does not
# exist) exits 1 with a message on stderr and no usage.
#
# usage: cli_contract.sh LIGHTLAB REPO_ROOT SCRATCH_DIR [GRADER_TOOLS_DIR]
set -uo pipefail
lightlab="$1" repo="$2" scratch="$3" tools="${4:-}"
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
cd "$scratch" || exit 1
failures=0 cases=0
s1="$repo/bench/S1.json"
bad="$scratch/bad-cutoff.json"
printf '{"lights": [{"type": "spot", "position": [0,0,0], "axis": [0,0,-1], "cutoff_deg": 190}]}\n' > "$bad"

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect RC KIND COMMAND...: KIND is help (usage on stdout, stderr empty), usage (usage on stderr,
# stdout empty) or input (an error on stderr, no usage anywhere).
expect() {
    local rc_want="$1" kind="$2"
    shift 2
    cases=$((cases + 1))
    "$@" > out.txt 2> err.txt < /dev/null
    local rc=$?
    local what="$* (rc $rc, expected $rc_want)"
    [ "$rc" = "$rc_want" ] || { fail "$what"; sed 's/^/    stdout: /' out.txt | head -5; sed 's/^/    stderr: /' err.txt | head -5; return; }
    case "$kind" in
        help)
            grep -qi 'usage' out.txt || fail "$what: no usage on stdout"
            [ ! -s err.txt ] || fail "$what: stderr is not empty: $(head -c 200 err.txt)" ;;
        usage)
            grep -qi 'usage' err.txt || fail "$what: no usage on stderr"
            [ ! -s out.txt ] || fail "$what: stdout is not empty: $(head -c 200 out.txt)" ;;
        input)
            [ -s err.txt ] || fail "$what: no message on stderr"
            ! grep -qi 'usage' out.txt err.txt || fail "$what: bad input answered with the usage" ;;
    esac
}

# --- lightlab and the lab's options ---
expect 0 help  "$lightlab" --help
expect 0 help  "$lightlab" -h
expect 0 help  "$lightlab" help
expect 0 ""    "$lightlab" --version
grep -Eq '^lightlab [0-9]+\.[0-9]+\.[0-9]+' out.txt || fail "--version prints '$(cat out.txt)'"
"$lightlab" --help > usage.txt
for option in --scene --window --presentation --preset --lang --screenshot --frames --script --student --version; do
    grep -q -- "$option" usage.txt || fail "the usage does not list $option"
done
expect 2 usage "$lightlab" frobnicate
# A lightlab built with -DLIGHTLAB_BUILD_LAB=OFF has no window: whatever asks for the lab exits 2 and
# names the build option (README.md, "Build options"; docs/design.md#layering); the lab's own option and scene checks need the lab.
# (--lang fr: a usage error that the lab reports before it would open a window; exit 2 either way)
no_lab_reply=$("$lightlab" --lang fr 2>&1 </dev/null)
if grep -q 'LIGHTLAB_BUILD_LAB=OFF' <<<"$no_lab_reply"; then
    expect 2 "" "$lightlab" --preset phong-table
    grep -q 'LIGHTLAB_BUILD_LAB=OFF' err.txt || fail "asking a no-lab build for the lab does not name LIGHTLAB_BUILD_LAB=OFF"
else
    expect 2 usage "$lightlab" --frobnicate
    expect 2 usage "$lightlab" --preset
    expect 2 usage "$lightlab" --lang fr
    expect 2 usage "$lightlab" --frames abc
    expect 2 usage "$lightlab" --window 800
    # A scene that does not exist or is invalid fails before any window opens, and writes no screenshot.
    run_lab() { if command -v xvfb-run > /dev/null; then xvfb-run -a -s "-screen 0 1600x900x24" "$@"; else "$@"; fi; }
    expect 1 input run_lab "$lightlab" --preset nope --frames 2 --screenshot "$scratch/nope.png"
    [ ! -e "$scratch/nope.png" ] || fail "--preset nope wrote a screenshot"
    expect 1 input run_lab "$lightlab" --scene "$bad" --frames 2 --screenshot "$scratch/bad.png"
    [ ! -e "$scratch/bad.png" ] || fail "an invalid --scene wrote a screenshot"
    expect 1 input run_lab "$lightlab" --scene "$scratch/no-such.json" --screenshot "$scratch/missing.png"
    [ ! -e "$scratch/missing.png" ] || fail "a missing --scene wrote a screenshot"
fi

# --- render ---
expect 0 help  "$lightlab" render --help
expect 0 help  "$lightlab" render "$s1" -h
expect 2 usage "$lightlab" render "$s1"
expect 2 usage "$lightlab" render "$s1" -o
expect 2 usage "$lightlab" render -o x.png
expect 2 usage "$lightlab" render "$s1" -o x.png --term spec
expect 2 usage "$lightlab" render "$s1" -o x.png --impl gpu
expect 2 usage "$lightlab" render "$s1" -o x.png --size abc
expect 2 usage "$lightlab" render "$s1" -o x.png --colour red
expect 2 usage "$lightlab" render "$s1" -o --size 32x32
expect 1 input "$lightlab" render nope -o x.png
expect 1 input "$lightlab" render "$bad" -o x.png
expect 1 input "$lightlab" render "$scratch/no-such.json" -o x.png
expect 1 input "$lightlab" render "$s1" -o x.png --size 16x16 --variant nope
[ ! -e x.png ] || fail "render wrote x.png although every call above was an error"
expect 0 ""    "$lightlab" render "$s1" -o ok.png --size 16x16
[ -s ok.png ] || fail "render wrote no ok.png"

# --- shade ---
expect 0 help  "$lightlab" shade --help
expect 2 usage "$lightlab" shade "$s1"
expect 2 usage "$lightlab" shade "$s1" --pixel
expect 2 usage "$lightlab" shade "$s1" --pixel a,b
expect 2 usage "$lightlab" shade "$s1" --at 0,0,1
expect 2 usage "$lightlab" shade "$s1" --pixel 1,1 --at 0,0,1 --normal 0,0,1
expect 2 usage "$lightlab" shade "$s1" --pixel 1,1 --frobnicate
expect 1 input "$lightlab" shade nope --pixel 1,1
expect 1 input "$lightlab" shade "$bad" --pixel 1,1
expect 1 input "$lightlab" shade "$s1" --pixel 5000,1
expect 1 input "$lightlab" shade "$s1" --at 0,0,1 --normal 0,0,1 --object nope

# --- check ---
expect 0 help  "$lightlab" check --help
expect 2 usage "$lightlab" check
expect 2 usage "$lightlab" check --strict "$s1"
expect 1 input "$lightlab" check "$bad"
expect 1 input "$lightlab" check "$scratch/no-such.json"
expect 0 ""    "$lightlab" check "$s1"

# --- presets ---
expect 0 help  "$lightlab" presets --help
expect 2 usage "$lightlab" presets --lang fr
expect 2 usage "$lightlab" presets --lang
expect 2 usage "$lightlab" presets extra
expect 1 input env LIGHTLAB_SCENES="$scratch/no-such-folder" "$lightlab" presets
expect 0 ""    "$lightlab" presets --lang de

# --- bench (when this lightlab has it) ---
if "$lightlab" bench --help > /dev/null 2>&1; then
    expect 0 help  "$lightlab" bench --help
    expect 2 usage "$lightlab" bench --frobnicate
    expect 2 usage "$lightlab" bench --csv
    expect 2 usage "$lightlab" bench --threads abc
    expect 1 input "$lightlab" bench --smoke --no-growth "$scratch/no-such.json"
fi

# --- the grading scripts ---
grade="$repo/tests/grade"
if [ -n "$tools" ]; then
    expect 0 help  "$grade" --tools "$tools" --help
    expect 2 usage "$grade" --tools "$tools" --jobs abc
    expect 2 usage "$grade" --tools "$tools" --jobs 0
    expect 2 usage "$grade" --tools "$tools" --time-limit abc
    expect 2 usage "$grade" --tools "$tools" --time-limit -1
    expect 2 usage "$grade" --tools "$tools" --json
    expect 2 usage "$grade" --tools "$tools" --frobnicate
    expect 2 usage "$grade" --tools "$tools" --platform nope
    expect 1 input "$grade" --tools "$tools" "$scratch/no-such-folder"
fi
expect 2 usage "$grade" --tools
expect 2 usage "$grade" --build-dir --cache x

zip="$repo/tests/grading/platforms/gradescope/make-autograder-zip"
expect 0 help  "$zip" --help
[ ! -e ./--help ] || fail "make-autograder-zip --help wrote a file named --help"
expect 2 usage "$zip"
expect 2 usage "$zip" --frobnicate
expect 2 usage "$zip" a.zip b.zip
expect 1 input "$zip" "$scratch/no-such-folder/out.zip"

export="$repo/tests/grading/export-handout"
expect 0 help  "$export" --help
[ ! -e ./--help ] || fail "export-handout --help wrote something named --help"
expect 2 usage "$export"
expect 2 usage "$export" --frobnicate "$scratch/handout"
expect 2 usage "$export" "$scratch/a" "$scratch/b"
mkdir -p full && touch full/something
expect 1 input "$export" full

echo "$cases cases, $failures failed"
[ "$failures" = 0 ]
