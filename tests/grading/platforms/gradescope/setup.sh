#!/usr/bin/env bash
# Gradescope autograder setup (docs/grading.md, "Gradescope"): runs once, as root, when the
# autograder image is built. /autograder/source holds this course repository (with the hidden
# checks, without the solutions), as make-autograder-zip packed it.
# Base image: Ubuntu 24.04 is recommended (CMake ≥ 3.25, GCC ≥ 12); on 22.04 this script adds a
# newer CMake from PyPI.
# AUTOGRADER_ROOT (default /autograder) lets you try it outside Gradescope.
set -euo pipefail
root="${AUTOGRADER_ROOT:-/autograder}"
export DEBIAN_FRONTEND=noninteractive
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -q
# Why each: compiler and CMake; GLM, nlohmann-json and stb for core; Highway if core's fast path is
# configured; binutils (nm) comes with build-essential.
$sudo apt-get install -y -q --no-install-recommends build-essential cmake pkg-config libglm-dev nlohmann-json3-dev libstb-dev \
    libhwy-dev

need="3.25"
have="$(cmake --version | head -n1 | awk '{print $3}')"
if [ "$(printf '%s\n%s\n' "$need" "$have" | sort -V | head -n1)" != "$need" ]; then
    echo "setup.sh: CMake $have is older than $need; installing a newer one from PyPI"
    $sudo apt-get install -y -q --no-install-recommends python3-pip
    $sudo pip3 install --break-system-packages "cmake>=3.25" 2>/dev/null || $sudo pip3 install "cmake>=3.25"
    hash -r
fi

# Build the grader once (core, the harness, lightlab_grade): each submission then compiles only its
# own exercise files.
cd "$root/source"
LIGHTLAB_GRADE_BUILD="$root/build-grade" tests/grade --help > /dev/null
echo "setup.sh: the grader is built in $root/build-grade"
# The hidden checks stay hidden: source/ and build-grade/ become root's alone; the grader compiles
# and runs each submission as nobody in folders of its own.
$sudo tests/grading/platforms/gradescope/lock-autograder "$root"
