#!/usr/bin/env bash
# The lab's frame rate while a light is dragged, preset by preset (docs/lab.md, "Measured speed").
# Not a test: run it by hand. One lab steps through every preset of scenes/: a pin in the middle of
# the picture, then light 0's marker dragged to (0.7 w, 0.3 h) over 120 frames, and prints per preset
# the median and 95th-percentile frame time of the drag and where the time went.
#   tests/lab/bench/drag_every_preset.sh [BUILD_DIR] [WxH] [presentation|normal] [field|nofield]
# (field: with the 3D view's vector field on)
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:-$root/build}
size=${2:-1024x768}
mode=${3:-presentation}
field=${4:-nofield}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$root/scenes" "$work" "$mode" "$field" > "$work/script.jsonl" <<'PY'
import json, pathlib, sys
scenes, work, mode, field = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
def act(**kw): print(json.dumps(kw))
act(action="presentation", on=(mode == "presentation"))
act(action="views", vector_field=(field == "field"))
for f in sorted(scenes.glob("*.json")):
    scene = json.loads(f.read_text())
    w, h = scene["image"]["width"], scene["image"]["height"]
    act(action="set_preset", name=f.stem)
    act(action="main_view", view="3d")
    act(action="pin", x=w // 2, y=h // 2)
    act(action="wait_frames", n=30)
    act(action="reset_frame_stats")
    act(action="drag_gizmo", light=0, to_pixel=[int(0.7 * w), int(0.3 * h)], frames=120)
    act(action="dump_state", file=f"{work}/{f.stem}.json")
act(action="quit")
PY

LIGHTLAB_SCENES="$root/scenes" xvfb-run -a -n $((300 + RANDOM % 500)) -s "-screen 0 1920x1080x24" "$build/bin/lightlab" --window "$size" \
    --script "$work/script.jsonl" > /dev/null
echo "# $size $mode $field, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$root/scenes" "$work" <<'PY'
import json, pathlib, sys
print("| preset | median frame | p95 | images / frame | drawing + swap / frame |")
print("| --- | --- | --- | --- | --- |")
for f in sorted(pathlib.Path(sys.argv[1]).glob("*.json")):
    d = json.loads((pathlib.Path(sys.argv[2]) / f.name).read_text())["frame"]
    med = d["session_median_ms"]
    print(f"| {f.stem} | {med:.1f} ms ({1000 / med:.0f} fps) | {d['session_p95_ms']:.1f} ms | "
          f"{d['session_images_ms_per_frame']:.1f} ms | {d['session_draw_ms_per_frame']:.1f} ms |")
PY
