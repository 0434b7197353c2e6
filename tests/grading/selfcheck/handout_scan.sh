#!/usr/bin/env bash
# ctest `grading: export_handout`: the default handout (tests/grading/export-handout) holds no source
# of a graded formula (docs/grading.md#the-handout-without-core-source), and what it needs to build
# against the prebuilt core is there.
#   handout_scan.sh HANDOUT GRADING_CHECK CONFIG
set -uo pipefail
handout="$1" check="$2" config="$3"
failures=0
fail() { echo "handout_scan: $1" >&2; failures=$((failures + 1)); }

for gone in solutions tests/grading/hidden tests/grading/submissions core/src tests/unit bench fuzz; do
    [ ! -e "$handout/$gone" ] || fail "$gone is in the handout"
done
found=$(find "$handout" -name independent_model.hpp -o -name 'formula_instances.cpp' | head -1)
[ -z "$found" ] || fail "$found is in the handout"
prebuilt="$handout/core/lib"  # what the export installs: the library and the importing CMakeLists.txt
[ -f "$prebuilt/liblightlab_core.a" ] || fail "liblightlab_core.a is missing in $prebuilt"
for f in core/CMakeLists.txt core/include/lightlab/scene.hpp exercises/ex01_lambert.cpp tests/grade; do
    [ -f "$handout/$f" ] || fail "$f is missing"
done
# The declaration-only headers: a "{" after a ")" opens a body; the one allowed is Attenuation::isNone.
for h in lighting_terms.hpp display.hpp lights/incident.hpp; do
    bodies=$(grep -cE '\)( const)? *\{' "$handout/core/include/lightlab/$h" || true)
    allowed=0
    [ "$h" = lighting_terms.hpp ] && allowed=1  # isNone() const { ... }
    [ "$h" = display.hpp ] && allowed=2         # channelsOverRange, toLevel8: no graded formula
    [ "$bodies" -le "$allowed" ] || fail "core/include/lightlab/$h has $bodies function bodies (at most $allowed)"
done
grep -q 'template <class Real> Vec3T<Real> halfVector(const Vec3T<Real>& l, const Vec3T<Real>& e, const Vec3T<Real>& n);' \
    "$handout/core/include/lightlab/lighting_terms.hpp" || fail "lighting_terms.hpp does not declare halfVector"
# No body anywhere in it equal, after renaming, to one of core's formula sources or a solution.
"$check" --config "$config" --scan-handout "$handout" || failures=$((failures + 1))
[ "$failures" = 0 ] && echo "handout_scan: no formula source, no solution, and the prebuilt core is there"
[ "$failures" = 0 ]
