#pragma once
// Shared by the photometry tests: where the data live, and small builders of synthetic IES text.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace lightlab::test {

inline std::string iesDir() { return std::string(LIGHTLAB_SOURCE_DIR) + "/data/ies"; }
inline std::string iesPath(const std::string& name) { return iesDir() + "/" + name; }

/// A fresh, empty folder under the system's temp folder for the files a test writes, removed again
/// when it goes out of scope; the process id keeps tests that ctest runs in parallel (one process
/// each) out of each other's way.
struct ScratchDir : std::filesystem::path {
    explicit ScratchDir(const std::string& name)
        : std::filesystem::path(std::filesystem::temp_directory_path() /
                                ("lightlab-photometry-" + name + "-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(*this);
        std::filesystem::create_directories(*this);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(*this, ignored);
    }
};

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
