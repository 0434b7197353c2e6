#include "lightlab_grading/manifest.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

namespace lightlab::grading {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& problem) {
    throw std::runtime_error(file + ": " + field + ": " + problem);
}

const json& member(const json& object, const char* key, const std::string& file, const std::string& path) {
    if (!object.is_object() || !object.contains(key)) fail(file, path + key, "missing");
    return object.at(key);
}

std::string text(const json& object, const char* key, const std::string& file, const std::string& path) {
    const json& v = member(object, key, file, path);
    if (!v.is_string() || v.get<std::string>().empty()) fail(file, path + key, "expected a non-empty string");
    return v.get<std::string>();
}

double number(const json& object, const char* key, const std::string& file, const std::string& path) {
    const json& v = member(object, key, file, path);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0)
        fail(file, path + key, "expected a number >= 0, got " + v.dump());
    return v.get<double>();
}

}  // namespace

const ExerciseInfo* Manifest::find(const std::string& id) const {
    for (const ExerciseInfo& e : exercises)
        if (e.id == id) return &e;
    return nullptr;
}

const ExerciseInfo* Manifest::findByFile(const std::string& fileName) const {
    for (const ExerciseInfo& e : exercises)
        if (e.file == fileName) return &e;
    return nullptr;
}

Manifest loadManifest(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read the exercise manifest");
    json root;
    try {
        root = json::parse(in);
    } catch (const json::parse_error& e) {
        throw std::runtime_error(path + ": not valid JSON: " + e.what());
    }
    Manifest m;
    m.course = text(root, "course", path, "");
    m.totalPoints = number(root, "total_points", path, "");
    m.timeLimitSeconds = number(root, "time_limit_seconds", path, "");
    const json& list = member(root, "exercises", path, "");
    if (!list.is_array() || list.empty()) fail(path, "exercises", "expected a non-empty array");
    std::set<std::string> ids, files;
    double sum = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string at = "exercises[" + std::to_string(i) + "].";
        ExerciseInfo e;
        e.id = text(list[i], "id", path, at);
        e.file = text(list[i], "file", path, at);
        e.function = text(list[i], "function", path, at);
        e.title = text(list[i], "title", path, at);
        const json& points = member(list[i], "points", path, at);
        e.points.edge = number(points, "edge", path, at + "points.");
        e.points.random = number(points, "random", path, at + "points.");
        e.points.hidden = number(points, "hidden", path, at + "points.");
        if (!ids.insert(e.id).second) fail(path, at + "id", "'" + e.id + "' appears twice");
        if (!files.insert(e.file).second) fail(path, at + "file", "'" + e.file + "' appears twice");
        sum += e.points.total();
        m.exercises.push_back(e);
    }
    if (std::abs(sum - m.totalPoints) > 1e-9)
        fail(path, "total_points",
             std::to_string(m.totalPoints) + " but the exercises' points sum to " + std::to_string(sum));
    return m;
}

}  // namespace lightlab::grading
