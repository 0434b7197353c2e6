// runProcess: fork/exec with a pipe for the output, a poll loop for the time and output limits,
// and a kill of the whole process group at the end, so that no child of the student's code lingers.
#include "lightlab_grading/process.hpp"

#include "lightlab_grading/close_descriptors.hpp"

#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace lightlab::grading {

namespace {

/// Lowers a limit to `value` (or keeps a hard limit that is already lower: an unprivileged process
/// may not raise it).
bool setLimit(int resource, rlim_t value) {
    struct rlimit limit;
    if (getrlimit(resource, &limit) == 0 && limit.rlim_max != RLIM_INFINITY && limit.rlim_max < value)
        value = limit.rlim_max;
    limit.rlim_cur = value;
    limit.rlim_max = value;
    return setrlimit(resource, &limit) == 0;
}

constexpr char kSandboxFailed[] = "lightlab sandbox: could not set up the program's process: ";

/// In the child, after fork: says which step failed (on the captured output) and ends the child
/// without running the program.
[[noreturn]] void sandboxFailed(const char* step, std::size_t length) {
    if (write(1, kSandboxFailed, sizeof kSandboxFailed - 1) >= 0 && write(1, step, length) >= 0) {
    }
    _exit(125);
}
#define LIGHTLAB_SANDBOX_FAILED(step) sandboxFailed(step "\n", sizeof(step))

}  // namespace

std::mutex& processStartMutex() {
    static std::mutex m;
    return m;
}

void copyProgram(const std::string& from, const std::string& to) {
    std::lock_guard lock(processStartMutex());
    const int in = open(from.c_str(), O_RDONLY | O_CLOEXEC);
    if (in < 0) throw std::runtime_error("cannot read " + from + ": " + std::strerror(errno));
    const int out = open(to.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0755);
    if (out < 0) {
        close(in);
        throw std::runtime_error("cannot write " + to + ": " + std::strerror(errno));
    }
    char buffer[1 << 16];
    bool ok = true;
    for (ssize_t n; ok && (n = read(in, buffer, sizeof buffer)) > 0;) {
        for (ssize_t done = 0; done < n;) {
            const ssize_t w = write(out, buffer + done, std::size_t(n - done));
            if (w <= 0) {
                ok = false;
                break;
            }
            done += w;
        }
    }
    close(in);
    if (close(out) != 0 || !ok) throw std::runtime_error("cannot write " + to);
    chmod(to.c_str(), 0755);
}

std::string describeSignal(int signal) {
    switch (signal) {
        case SIGSEGV:
            return "SIGSEGV (segmentation fault: an invalid memory access, e.g. a null pointer or an index out of "
                   "range)";
        case SIGABRT:
            return "SIGABRT (abort: std::abort, a failed assert, or an exception that left a noexcept function)";
        case SIGFPE: return "SIGFPE (arithmetic error, e.g. an integer division by zero)";
        case SIGBUS: return "SIGBUS (bus error: a misaligned or unmapped memory access)";
        case SIGILL: return "SIGILL (illegal instruction, e.g. a function that returns nothing although it should)";
        case SIGKILL: return "SIGKILL (killed)";
        case SIGXCPU: return "SIGXCPU (used up its CPU time)";
        case SIGXFSZ: return "SIGXFSZ (wrote a file larger than allowed)";
        case SIGTERM: return "SIGTERM (terminated)";
        default: return std::string("signal ") + std::to_string(signal) + " (" + strsignal(signal) + ")";
    }
}

ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& workDir,
                         const ProcessLimits& limits) {
    ProcessResult result;
    // Everything the child needs is prepared before fork: after fork only async-signal-safe calls.
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const char* env[] = {"PATH=/usr/local/bin:/usr/bin:/bin", "LC_ALL=C", "LANG=C", nullptr};
    const bool dropPrivileges = limits.dropPrivileges && geteuid() == 0;
    const rlim_t descriptorLimit = noFileLimit();

    std::unique_lock startLock(processStartMutex());
    int pipeFds[2];
    if (pipe2(pipeFds, O_CLOEXEC) != 0) {
        result.startError = std::string("pipe: ") + std::strerror(errno);
        return result;
    }
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid < 0) {
        result.startError = std::string("fork: ") + std::strerror(errno);
        close(pipeFds[0]);
        close(pipeFds[1]);
        return result;
    }
    if (pid == 0) {
        setpgid(0, 0);
        const int devNull = open("/dev/null", O_RDONLY);
        if (devNull < 0 || dup2(devNull, 0) != 0) _exit(125);
        if (dup2(pipeFds[1], 1) != 1 || dup2(pipeFds[1], 2) != 2) _exit(125);
        // Nothing of the grader's reaches the program; if no way of closing worked, it does not run.
        if (!closeDescriptorsFrom(3, descriptorLimit)) LIGHTLAB_SANDBOX_FAILED("closing the grader's file descriptors");
        if (!workDir.empty() && chdir(workDir.c_str()) != 0) LIGHTLAB_SANDBOX_FAILED("chdir to its folder");
        bool limited = setLimit(RLIMIT_CORE, 0);
        if (limits.cpuSeconds > 0) limited = setLimit(RLIMIT_CPU, rlim_t(limits.cpuSeconds + 0.999)) && limited;
        if (limits.addressSpaceBytes > 0) limited = setLimit(RLIMIT_AS, rlim_t(limits.addressSpaceBytes)) && limited;
        if (limits.fileSizeBytes > 0) limited = setLimit(RLIMIT_FSIZE, rlim_t(limits.fileSizeBytes)) && limited;
        if (!limited) LIGHTLAB_SANDBOX_FAILED("setrlimit");
        if (dropPrivileges) {
            // Under a root autograder (Gradescope) the student's code runs as nobody: it cannot
            // write the results file, the grader, or anything else outside its own folder.
            if (!setLimit(RLIMIT_NPROC, 64)) LIGHTLAB_SANDBOX_FAILED("setrlimit RLIMIT_NPROC");
            if (setgroups(0, nullptr) != 0 || setgid(65534) != 0 || setuid(65534) != 0)
                LIGHTLAB_SANDBOX_FAILED("becoming nobody");
        }
        execve(args[0], args.data(), const_cast<char* const*>(env));
        _exit(127);
    }
    startLock.unlock();
    setpgid(pid, pid);  // also from the parent, so the group exists before we might kill it
    close(pipeFds[1]);
    result.started = true;

    bool childDone = false;
    int status = 0;
    char buffer[65536];
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    auto killGroup = [&] {
        kill(-pid, SIGKILL);
        kill(pid, SIGKILL);
    };
    bool pipeOpen = true;
    while (!childDone) {
        if (pipeOpen) {
            struct pollfd p {
                pipeFds[0], POLLIN, 0
            };
            const int ready = poll(&p, 1, 20);
            if (ready > 0) {
                const ssize_t n = read(pipeFds[0], buffer, sizeof buffer);
                if (n > 0) {
                    result.outputBytes += std::size_t(n);
                    if (result.output.size() < limits.outputKeepBytes)
                        result.output.append(buffer, std::min<std::size_t>(std::size_t(n), limits.outputKeepBytes -
                                                                                               result.output.size()));
                    if (limits.outputLimitBytes > 0 && result.outputBytes > limits.outputLimitBytes &&
                        !result.outputExceeded) {
                        result.outputExceeded = true;
                        killGroup();
                    }
                } else if (n == 0) {
                    pipeOpen = false;  // every writer closed it; the child may still be running
                }
            }
        } else {
            usleep(5000);
        }
        const pid_t waited = waitpid(pid, &status, WNOHANG);
        if (waited == pid) childDone = true;
        if (!childDone && elapsed() > limits.wallSeconds && !result.timedOut) {
            result.timedOut = true;
            killGroup();
        }
    }
    // Drain what is still in the pipe (briefly: a grandchild might hold it open), then make sure
    // nothing of the group survives.
    killGroup();
    if (pipeOpen) {
        const auto drainUntil = elapsed() + 0.2;
        while (elapsed() < drainUntil) {
            struct pollfd p {
                pipeFds[0], POLLIN, 0
            };
            if (poll(&p, 1, 10) <= 0) continue;
            const ssize_t n = read(pipeFds[0], buffer, sizeof buffer);
            if (n <= 0) break;
            result.outputBytes += std::size_t(n);
            if (result.output.size() < limits.outputKeepBytes)
                result.output.append(
                    buffer, std::min<std::size_t>(std::size_t(n), limits.outputKeepBytes - result.output.size()));
        }
    }
    close(pipeFds[0]);
    result.seconds = elapsed();
    if (WIFEXITED(status)) {
        result.exited = true;
        result.exitCode = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        result.signal = WTERMSIG(status);
    }
    if (result.exited && result.exitCode == 127 && result.outputBytes == 0)
        result.startError = "could not execute " + argv[0];
    if (result.exited && result.exitCode == 125 && result.output.rfind(kSandboxFailed, 0) == 0)
        result.startError = result.output.substr(0, result.output.find('\n'));
    return result;
}

}  // namespace lightlab::grading
