#include "lightlab_grading/platform_limits.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace lightlab::grading {

PlatformLimits loadPlatformLimits(const std::string& path, const std::string& name) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read the platform limits");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(path + ": not valid JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains(name) || !j[name].is_object() || name == "about") {
        std::string known;
        for (const auto& [key, value] : j.items())
            if (value.is_object()) known += (known.empty() ? "" : ", ") + key;
        throw std::invalid_argument(path + ": no platform '" + name + "' (expected one of: " + known + ")");
    }
    const nlohmann::json& p = j[name];
    auto number = [&](const char* field, double lo, double hi) {
        if (!p.contains(field) || !p[field].is_number())
            throw std::runtime_error(path + ": " + name + "." + field + ": missing or not a number");
        const double v = p[field].get<double>();
        if (!std::isfinite(v) || v < lo || v > hi)
            throw std::runtime_error(path + ": " + name + "." + field + ": " + std::to_string(v) + " is outside [" +
                                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return v;
    };
    PlatformLimits limits;
    limits.name = name;
    limits.jobs = int(number("jobs", 1, 256));
    constexpr double kMiB = 1024.0 * 1024.0;
    limits.checkAddressSpaceBytes = std::size_t(number("check_address_space_mib", 64, 1 << 20) * kMiB);
    limits.checkFileSizeBytes = std::size_t(number("check_file_size_mib", 1, 1 << 20) * kMiB);
    limits.containerMemoryBytes = std::size_t(number("container_memory_mib", 0, 1 << 24) * kMiB);
    limits.cpus = number("cpus", 0, 4096);
    return limits;
}

}  // namespace lightlab::grading
