#!/usr/bin/env bash
# check_references_selftest.sh CHECKER: the reference check must catch each kind of broken reference.
# Builds a tiny tree with one clean file and one file holding a dangling path, a dangling anchor, a
# bare source name that exists nowhere, an undefined equation number and a forbidden citation; the
# checker must report each of them with its file and line, pass the clean tree, and fail the broken one.
set -u
checker=${1:?usage: check_references_selftest.sh CHECKER}
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/docs" "$tree/core/src/lights"
touch "$tree/core/src/lights/point_light.cpp" "$tree/core/src/lights/spot_light.cpp"
cat >"$tree/docs/equations.md" <<'MD'
# Equations
<a id="e1"></a>
## E1 Superposition
MD
cat >"$tree/docs/guide.md" <<'MD'
# A guide
## Two words: here
Cites (E1), docs/equations.md#e1, docs/guide.md#two-words-here, [this](#a-guide) and
[that](equations.md#e1); names core/src/lights/point_light.cpp, core/src/lights/<type>.cpp,
core/src/lights/*_light.cpp, point_light.cpp and ../data/elsewhere.ies.
MD
failed=0
fail() { echo "self-test: $1"; failed=1; }

out=$(bash "$checker" "$tree"); rc=$?
[ $rc -eq 0 ] || fail "the clean tree fails (exit $rc):"$'\n'"$out"

# The forbidden phrase is assembled here so that this file does not contain it.
phrase="DESIGN"" section 4"
cat >"$tree/core/src/lights/spot_light.cpp" <<CPP
// line 1: fine
// line 2: see core/src/lights/missing_light.cpp
// line 3: see docs/guide.md#no-such-heading
// line 4: (${phrase})
// line 5: computes (E7)
// line 6: the panel in bottom_panel.cpp
// line 7: core/src/lights/<type>_lamp.cpp
CPP
out=$(bash "$checker" "$tree"); rc=$?
[ $rc -eq 1 ] || fail "the broken tree exits $rc, not 1"
expect() {  # line, text that the report of that line must contain
    grep -qF "core/src/lights/spot_light.cpp:$1: " <<<"$out" && grep "core/src/lights/spot_light.cpp:$1: " <<<"$out" | grep -qF -- "$2" ||
        fail "no report of line $1 containing \"$2\" in:"$'\n'"$out"
}
expect 2 "core/src/lights/missing_light.cpp"
expect 3 "no-such-heading"
expect 4 "cites what a clone does not contain"
expect 5 "(E7)"
expect 6 "bottom_panel.cpp"
expect 7 "matches no path"
! grep -q "spot_light.cpp:1: " <<<"$out" || fail "a clean line is reported: $out"
! grep -q "^docs/guide.md:" <<<"$out" || fail "the clean file is reported: $out"
[ $failed -eq 0 ] && echo "self-test: every broken reference reported, the clean tree passes"
exit $failed
