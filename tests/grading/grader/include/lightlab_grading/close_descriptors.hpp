#pragma once
/// \file close_descriptors.hpp
/// Closing every file descriptor from a number on, in a child between fork and exec, so that nothing
/// of the grader's (the results file, the cache, pipes) reaches a student's program. close_range
/// exists from Linux 5.9 (and glibc 2.34) only; older kernels, such as some of the autograder
/// platforms', answer ENOSYS, so there are two fall-backs. Every step is async-signal-safe.
#include <sys/resource.h>

namespace lightlab::grading {

enum class CloseMethod {
    Best,        ///< close_range, else /proc/self/fd, else every number below the limit
    CloseRange,  ///< close_range(2) only
    ProcFs,      ///< the descriptors /proc/self/fd lists (read with getdents64)
    UpToLimit,   ///< close() on every number below `limit`
};

/// Closes every descriptor >= `first`. `limit` is RLIMIT_NOFILE's soft limit, read before fork
/// (noFileLimit()). Returns false when a method failed and no fall-back was left.
bool closeDescriptorsFrom(int first, rlim_t limit, CloseMethod method = CloseMethod::Best);

/// RLIMIT_NOFILE's soft limit, at most 1 << 20 (an unlimited one would take seconds to walk).
rlim_t noFileLimit();

}  // namespace lightlab::grading
