#!/usr/bin/env bash
# CI stage (run by tests/run_all.sh after the Release ctest): a short run of each libFuzzer target
# (docs/numerics.md, "Fuzzing"). Builds fuzz/ with clang in build-fuzz/, then runs
#   fuzz_scene    scene files          seeds: scenes/*.json, fuzz/corpus/scene/ (bad-*.json: broken files)
#   fuzz_ies      IES LM-63 files      seeds: data/ies/*.ies, fuzz/corpus/ies/
#   fuzz_shading  the explained path   seeds: fuzz/corpus/shading/
#   fuzz_fast     the fast path        seeds: fuzz/corpus/fast/
#   fuzz_spectrum CGATS spectral files seeds: colord-data's CIE tables, fuzz/corpus/spectrum/
# two at a time (2 cores). In CI each run is reproducible: a fixed random seed (LIGHTLAB_FUZZ_SEED,
# default 1) and a fixed number of inputs per target (about 40 s each on the 2-core development machine),
# capped at LIGHTLAB_FUZZ_SECONDS (default 60) on a slower one. So a CI failure is a real finding that the
# same command reproduces, never the luck of the day; random seeds and long runs are for the hunts by hand
# below (LIGHTLAB_FUZZ_SEED=0 lets libFuzzer pick a seed, LIGHTLAB_FUZZ_RUNS=-1 runs until the time is up).
# The seeds are copied to a scratch
# folder first: libFuzzer adds what it finds to its corpus folder, and CI must not change the tree.
# A crash fails the stage; its input is kept in build-fuzz/artifacts/ -- add it to
# fuzz/regressions/<target>/ so that ctest replays it from then on (tests/stress/test_fuzz_replay.cpp).
#
# Longer runs by hand, e.g. an hour for the scene parser on all cores, keeping what it finds:
#   LIGHTLAB_FUZZ_SECONDS=3600 LIGHTLAB_FUZZ_RUNS=-1 LIGHTLAB_FUZZ_SEED=0 LIGHTLAB_FUZZ_TARGETS=scene bash tests/stages/fuzz.sh
#   build-fuzz/fuzz_scene -jobs=8 -max_total_time=3600 -dict=fuzz/dictionaries/scene.dict fuzz/corpus/scene scenes
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds=${LIGHTLAB_FUZZ_SECONDS:-60}
fuzz_seed=${LIGHTLAB_FUZZ_SEED:-1}
declare -A inputs=([scene]=80000 [ies]=45000 [shading]=600000 [fast]=40000 [spectrum]=40000)
targets=(${LIGHTLAB_FUZZ_TARGETS:-scene ies shading fast spectrum})
build=build-fuzz
start=$SECONDS

if ! command -v clang++ >/dev/null; then
    echo "fuzz: clang++ is not installed (run.sh installs clang and libclang-rt-14-dev)"
    exit 1
fi
cmake -S fuzz -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j2 --target $(printf 'fuzz_%s ' "${targets[@]}")
built=$SECONDS

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$build/artifacts"

seed() {  # seed TARGET FOLDER...: copy the files of the folders that exist into TARGET's scratch corpus
    local target=$1; shift
    mkdir -p "$scratch/$target"
    for folder in "$@"; do
        [ -d "$folder" ] && find "$folder" -maxdepth 1 -type f ! -name '*.md' -exec cp {} "$scratch/$target/" \;
    done
    return 0
}
seed scene scenes fuzz/corpus/scene fuzz/regressions/scene
seed ies data/ies fuzz/corpus/ies fuzz/regressions/ies
seed shading fuzz/corpus/shading fuzz/regressions/shading
seed fast fuzz/corpus/fast fuzz/regressions/fast
seed spectrum /usr/share/colord/cmf /usr/share/colord/illuminant /usr/share/colord/ref fuzz/corpus/spectrum fuzz/regressions/spectrum

run() {  # run TARGET: one libFuzzer run; its log in the scratch folder
    local target=$1 dict=()
    [ -f "fuzz/dictionaries/$target.dict" ] && dict=("-dict=fuzz/dictionaries/$target.dict")
    "$build/fuzz_$target" "$scratch/$target" "${dict[@]}" -max_total_time="$seconds" -timeout=20 \
        -seed="$fuzz_seed" -runs="${LIGHTLAB_FUZZ_RUNS:-${inputs[$target]:--1}}" \
        -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
        >"$scratch/$target.log" 2>&1
}

failed=()
report() {  # report TARGET STATUS
    local target=$1 status=$2
    local runs
    runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$scratch/$target.log" | awk '{print $2}')
    if [ "$status" -eq 0 ]; then
        echo "fuzz_$target: ${runs:-?} inputs (seed $fuzz_seed), no property broken"
    else
        failed+=("$target")
        echo "fuzz_$target: FAILED (exit $status) -- the log's end:"
        tail -n 40 "$scratch/$target.log"
        echo "fuzz_$target: the input is in $build/artifacts/; copy it to fuzz/regressions/$target/"
    fi
}

# Two at a time: one per core.
for ((i = 0; i < ${#targets[@]}; i += 2)); do
    pids=()
    for t in "${targets[@]:i:2}"; do
        run "$t" &
        pids+=("$!:$t")
    done
    for entry in "${pids[@]}"; do
        status=0
        wait "${entry%%:*}" || status=$?
        report "${entry#*:}" "$status"
    done
done

echo "fuzz: build $((built - start)) s, runs $((SECONDS - built)) s"
[ ${#failed[@]} -eq 0 ]
