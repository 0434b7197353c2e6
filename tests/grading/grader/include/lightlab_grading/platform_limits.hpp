#pragma once
/// \file platform_limits.hpp
/// The resource limits of one platform (tests/grading/platforms/limits.json): how many checks run at
/// once and what each exercise program may use. Gradescope's default container has 768 MB and half a
/// CPU, so there one check runs at a time; every platform gives a check 2 GiB of address space.
#include <cstddef>
#include <string>

namespace lightlab::grading {

struct PlatformLimits {
    std::string name = "local";
    int jobs = 2;
    std::size_t checkAddressSpaceBytes = std::size_t(2) << 30;
    std::size_t checkFileSizeBytes = std::size_t(64) << 20;
    std::size_t containerMemoryBytes = 0;  ///< 0: not known
    double cpus = 0;                       ///< 0: not known
};

/// The platform `name` of the file `path`. Throws std::invalid_argument for a platform the file does
/// not have (listing those it has), std::runtime_error naming the file, platform and field otherwise.
PlatformLimits loadPlatformLimits(const std::string& path, const std::string& name);

}  // namespace lightlab::grading
