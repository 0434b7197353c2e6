#pragma once
/// \file process.hpp
/// Run one program in its own process group with limits, its output captured (POSIX).
/// Used for the compiler (time limit only) and for the exercise programs (every limit below).
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

namespace lightlab::grading {

struct ProcessLimits {
    double wallSeconds = 10;                  ///< killed (the whole process group) after this
    double cpuSeconds = 0;                    ///< RLIMIT_CPU; 0 = none
    std::size_t addressSpaceBytes = 0;        ///< RLIMIT_AS; 0 = none
    std::size_t fileSizeBytes = 0;            ///< RLIMIT_FSIZE, the largest file it may write; 0 = none
    std::size_t outputLimitBytes = 0;         ///< killed when stdout + stderr exceed this; 0 = none
    std::size_t outputKeepBytes = 64 * 1024;  ///< how much of the output is kept for messages
    bool dropPrivileges = false;              ///< when run as root: run as nobody (65534)
};

struct ProcessResult {
    bool started = false;
    std::string startError;  ///< why it could not start (fork/exec failed)
    bool exited = false;     ///< ended by exit (exitCode valid) rather than by a signal
    int exitCode = -1;
    int signal = 0;               ///< the signal that ended it, if any
    bool timedOut = false;        ///< killed by the wall-clock limit
    bool outputExceeded = false;  ///< killed for printing more than outputLimitBytes
    std::string output;           ///< the first outputKeepBytes of stdout and stderr, interleaved
    std::size_t outputBytes = 0;  ///< how much it printed in all
    double seconds = 0;
};

/// Held while a process is started (fork) and while the grader writes a program file it will run:
/// a child forked while another thread has that file open for writing would keep it open and make
/// its exec fail with "text file busy".
std::mutex& processStartMutex();

/// Copies a program file with descriptors that no child can inherit (under processStartMutex()).
void copyProgram(const std::string& from, const std::string& to);

/// Starts argv[0] (a path) with argv, in `workDir`, stdin from /dev/null, a minimal environment.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& workDir, const ProcessLimits& limits);

/// "SIGSEGV (segmentation fault: an invalid memory access, e.g. a null pointer or an index out of range)".
std::string describeSignal(int signal);

}  // namespace lightlab::grading
