#include "lightlab_grading/config.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace lightlab::grading {

GraderConfig loadConfig(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path +
                                 ": cannot read the grader configuration (build the grader first: tests/grade does)");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(path + ": not valid JSON: " + e.what());
    }
    auto field = [&](const char* key) -> const nlohmann::json& {
        if (!j.contains(key)) throw std::runtime_error(path + ": " + key + ": missing");
        return j.at(key);
    };
    GraderConfig c;
    c.configFile = path;
    c.repoRoot = field("repo_root").get<std::string>();
    c.manifest = field("manifest").get<std::string>();
    c.exerciseIncludeDir = field("exercise_include_dir").get<std::string>();
    c.compiler = field("compiler").get<std::string>();
    c.compileFlags = field("compile_flags").get<std::vector<std::string>>();
    c.linkFlags = field("link_flags").get<std::vector<std::string>>();
    c.harnessLibrary = field("harness_library").get<std::string>();
    c.harnessAdapters = field("harness_adapters").get<std::map<std::string, std::string>>();
    c.nm = field("nm").get<std::string>();
    return c;
}

}  // namespace lightlab::grading
