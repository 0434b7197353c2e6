#!/usr/bin/env bash
# LightLab's one entry point for people and CI (README "Quick start"):
#   bash run.sh lab [LAB OPTIONS]   install what is missing, build, open the lab
#   bash run.sh test                install what is missing, build (warnings are errors), run every test
#   bash run.sh build               install what is missing, build (Release, build/)
#   bash run.sh deps                only install the Debian packages
set -euo pipefail
cd "$(dirname "$0")"

# Why each package is here: README "Dependencies".
PACKAGES=(build-essential cmake pkg-config git
          libglm-dev nlohmann-json3-dev libstb-dev libhwy-dev
          libsfml-dev libimgui-dev libgl1-mesa-dri fonts-dejavu-core
          catch2 xvfb xauth clang libclang-rt-14-dev clang-format ccache
          colord-data    # the CIE tables (colour-matching functions, illuminants, test-colour samples)
          libxml2-utils) # xmllint: the JUnit report against tests/grading/junit/ant-junit.xsd

deps() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "== installing: ${missing[*]}"
        local sudo=""
        [ "$(id -u)" -ne 0 ] && sudo="sudo"
        $sudo apt-get update -q
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
    fi
}

build() {  # build [PRESET]: release for people, ci (warnings are errors) for `run.sh test`
    local preset=${1:-release} launcher=()
    deps
    # ccache, where installed: a rebuild, and the stages' second build of the same files, reuse objects.
    command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
    cmake --preset "$preset" "${launcher[@]}" >/dev/null
    cmake --build --preset "$preset"
}

case "${1:-}" in
    deps) deps ;;
    build) build ;;
    lab)
        shift
        build
        if [ -z "${DISPLAY:-}" ]; then
            echo "No display (\$DISPLAY is empty): the lab needs a window. Under a headless machine try"
            echo "  xvfb-run -a -s '-screen 0 1600x900x24' build/bin/lightlab --screenshot lab.png --frames 10"
            exit 1
        fi
        exec build/bin/lightlab "$@"
        ;;
    test)
        build ci
        exec tests/run_all.sh
        ;;
    *)
        sed -n '2,7p' "$0"
        exit 2
        ;;
esac
