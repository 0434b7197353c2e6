#!/usr/bin/env bash
# `cmake --install` gives a program that runs on its own (cmake/install.cmake): installs BUILD_DIR to
# a scratch prefix, copies that prefix elsewhere (so no path baked in at build time points at it) and
# runs the copy's bin/lightlab with the source tree hidden: a tmpfs mounted over SOURCE_DIR in a
# private mount namespace where unshare(1) allows it; otherwise the copy's presets are changed so
# that only a program reading the copy's share/lightlab/scenes lists what it lists.
# Usage: install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
build_dir=$(cd "$2" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

cmake --install "$build_dir" --prefix "$scratch/staged" >/dev/null
for f in bin/lightlab share/lightlab/scenes share/lightlab/data/ies share/lightlab/docs/scene-format.md share/lightlab/README.md; do
    [ -e "$scratch/staged/$f" ] || { echo "install: $f is missing from the installed tree"; exit 1; }
done
cp -a "$scratch/staged" "$scratch/copy"
rm -rf "$scratch/staged"
copy=$scratch/copy
# A preset only the copy has, and one the copy lacks: the listing shows which folder was read.
cp "$copy/share/lightlab/scenes/01-point-vs-directional.json" "$copy/share/lightlab/scenes/99-installed-copy-only.json"
rm "$copy/share/lightlab/scenes/11-superposition.json"
ies=$(ls "$copy/share/lightlab/data/ies/"*.ies | head -n 1)

cat >"$scratch/run.sh" <<SCRIPT
set -euo pipefail
cd "$scratch"
unset LIGHTLAB_SCENES
"$copy/bin/lightlab" presets >"$scratch/presets.txt"
grep -q "^installed-copy-only " "$scratch/presets.txt" || { echo "presets: the copy's own preset is not listed"; cat "$scratch/presets.txt"; exit 1; }
! grep -q "^superposition " "$scratch/presets.txt" || { echo "presets: a preset the copy lacks is listed (read from elsewhere)"; exit 1; }
"$copy/bin/lightlab" render phong-table --variant phi-25 --size 64x48 -o "$scratch/phong.png"
[ -s "$scratch/phong.png" ] || { echo "render: no image"; exit 1; }
"$copy/bin/lightlab" render ies-profiles --size 64x48 -o "$scratch/ies.png"
"$copy/bin/lightlab" check "$ies"
echo "install: the installed copy lists its own presets, renders them and checks its IES files"
SCRIPT

if unshare -rm true 2>/dev/null; then
    echo "install: the source tree ($source_dir) is hidden under a tmpfs for this run"
    unshare -rm bash -c "mount -t tmpfs none '$source_dir' && bash '$scratch/run.sh'"
else
    echo "install: unshare is not allowed here; the source tree stays visible, the changed presets show which is read"
    bash "$scratch/run.sh"
fi
