#pragma once
/// \file config.hpp
/// How the grader builds an exercise program: compiler, flags, the prebuilt harness libraries.
/// Written by CMake at configure time (grader_config.json next to the lightlab_grade program).
#include <map>
#include <string>
#include <vector>

namespace lightlab::grading {

struct GraderConfig {
    std::string configFile;
    std::string repoRoot;            ///< the course repository (core/ lives under it)
    std::string manifest;            ///< exercises/manifest.json
    std::string exerciseIncludeDir;  ///< exercises/include: the only project headers a submission sees
    std::string compiler;            ///< the C++ compiler CMake found
    std::vector<std::string> compileFlags;
    std::vector<std::string> linkFlags;
    std::string harnessLibrary;                          ///< the harness's main loop (no core)
    std::map<std::string, std::string> harnessAdapters;  ///< per exercise id: its adapter library
    std::string nm;                                      ///< binutils nm, to list what an object file calls
};

/// Throws std::runtime_error naming the file and the field.
GraderConfig loadConfig(const std::string& path);

}  // namespace lightlab::grading
