#pragma once
// Shared by the photometry tests: where the data live, and small builders of synthetic IES text.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace lightlab::test {

inline std::string iesDir() { return std::string(LIGHTLAB_SOURCE_DIR) + "/data/ies"; }
inline std::string iesPath(const std::string& name) { return iesDir() + "/" + name; }

/// A fresh, empty folder under the system's temp folder for files a test writes.
inline std::filesystem::path scratchDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("lightlab-photometry-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void writeFile(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

/// The message of the InputError thrown by f, or "" if none is thrown.
template <class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace lightlab::test
