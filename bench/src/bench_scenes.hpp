#pragma once
// Where the benchmark's scenes are, and the scenes it derives for the growth curves.
#include <string>
#include <vector>

#include "lightlab/scene.hpp"

namespace lightlab::bench {

/// bench/ of the source tree: $LIGHTLAB_BENCH_DIR, else the folder this program was built from.
/// Throws InputError naming what was tried when S1.json is not there.
std::string benchDirectory();

/// One scene of the main table: the file stem is its name in the CSV.
struct BenchScene {
    std::string name;  ///< file stem: "S1", "S1-matte", "01-point-vs-directional", ...
    std::string path;
    std::string why;  ///< what it measures
};

/// S1 and the scenes that exercise each skip of the shading plan (bench/README.md).
std::vector<BenchScene> benchmarkScenes();

/// S1's geometry and camera at width × height with `count` lights: S1's seven lights repeated, each
/// copy turned about the view axis so that no two coincide.
Scene withLights(const Scene& s1, int count);

}  // namespace lightlab::bench
