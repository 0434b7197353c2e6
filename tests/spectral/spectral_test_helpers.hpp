#pragma once
// Shared by the spectral tests: the colord data, scratch folders, and the message of an error.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "lightlab/spectral/colord_data.hpp"

namespace lightlab::test {

/// The data of the installed colord-data package, read once per test process.
inline const ColordData& colord() {
    static const ColordData data = ColordData::open();
    return data;
}

/// A fresh, empty folder under the system's temp folder, removed when it goes out of scope.
struct ScratchDir : std::filesystem::path {
    explicit ScratchDir(const std::string& name)
        : std::filesystem::path(std::filesystem::temp_directory_path() /
                                ("lightlab-spectral-" + name + "-" + std::to_string(::getpid()))) {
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

/// Sets an environment variable for the life of the object and restores it afterwards.
struct ScopedEnv {
    ScopedEnv(const char* name, const std::string& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (old_)
            ::setenv(name_, old_->c_str(), 1);
        else
            ::unsetenv(name_);
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

/// The message of the exception thrown by f, or "" if none is thrown.
template <class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace lightlab::test
