#pragma once
/// \file hashing.hpp
/// Content hashes for the grader's cache of compiled objects (not for security: a cache lives
/// inside one grading machine).
#include <cstdint>
#include <string>
#include <string_view>

namespace lightlab::grading {

/// Two 64-bit FNV-1a hashes with different seeds, as 32 hex digits.
class ContentHash {
public:
    void add(std::string_view bytes);
    void addFile(const std::string& path);  ///< the file's bytes, or a marker when it cannot be read
    std::string hex() const;

private:
    std::uint64_t a_ = 0xcbf29ce484222325ull, b_ = 0x84222325cbf29ce4ull;
};

/// The whole file, or nothing (and false) when it cannot be read.
bool readWholeFile(const std::string& path, std::string& contents);

}  // namespace lightlab::grading
