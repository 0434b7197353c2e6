// The sandbox closes every descriptor of the grader's before a student's program runs, also on a
// kernel without close_range (Linux before 5.9, emulated here with a seccomp filter that answers
// ENOSYS for it, as such a kernel does): a program started by runProcess must not see a file the
// grader has open. Each of the three ways of closing is checked alone too.
// Exit 0 when all hold; else 1 naming what failed.
#include <fcntl.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lightlab_grading/close_descriptors.hpp"
#include "lightlab_grading/process.hpp"

#ifndef SYS_close_range
#define SYS_close_range 436
#endif

namespace {

using namespace lightlab::grading;

/// Makes close_range fail with ENOSYS in this process and its children, as on Linux < 5.9.
bool withoutCloseRange() {
    struct sock_filter filter[] = {
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(struct seccomp_data, nr)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, SYS_close_range, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | (ENOSYS & SECCOMP_RET_DATA)),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
    };
    struct sock_fprog program = {static_cast<unsigned short>(sizeof filter / sizeof filter[0]), filter};
    return prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 && prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program) == 0;
}

/// Descriptors the grader might hold: low, in the middle, near the limit; none close-on-exec.
bool openSecrets(int (&fds)[3], rlim_t limit) {
    const int base = open("/etc/hostname", O_RDONLY);
    if (base < 0) return false;
    const int targets[3] = {base, 57, int(limit) - 1};
    for (int i = 0; i < 3; ++i) fds[i] = i == 0 ? base : dup2(base, targets[i]);
    return fds[1] == 57 && fds[2] == targets[2];
}

bool allClosed(const int (&fds)[3]) {
    for (int fd : fds)
        if (fcntl(fd, F_GETFD) != -1 || errno != EBADF) return false;
    return true;
}

/// In a child: `method` must close every descriptor from 3 on (and report success).
bool methodCloses(CloseMethod method, bool blockCloseRange, bool expectSuccess) {
    const pid_t pid = fork();
    if (pid == 0) {
        if (blockCloseRange && !withoutCloseRange()) _exit(3);
        const rlim_t limit = noFileLimit() < 4096 ? noFileLimit() : 4096;
        int fds[3];
        if (!openSecrets(fds, limit)) _exit(4);
        const bool ok = closeDescriptorsFrom(3, limit, method);
        if (!expectSuccess) _exit(ok ? 5 : 0);
        _exit(ok && allClosed(fds) ? 0 : 6);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// Through runProcess, with close_range answering ENOSYS: the program must not reach a grader's
/// file. readlink prints what /proc/self/fd/N points to, and nothing when N is closed.
bool programSeesNothing(std::string& seen) {
    const char* readlink = access("/usr/bin/readlink", X_OK) == 0 ? "/usr/bin/readlink" : "/bin/readlink";
    int pipeFds[2];
    if (pipe(pipeFds) != 0) return false;
    const pid_t pid = fork();
    if (pid == 0) {
        close(pipeFds[0]);
        if (!withoutCloseRange()) _exit(3);
        const int secret = open("/etc/hostname", O_RDONLY);  // not close-on-exec, as a careless grader's
        ProcessLimits limits;
        limits.wallSeconds = 10;
        const ProcessResult r = runProcess({readlink, "/proc/self/fd/" + std::to_string(secret)}, "", limits);
        const std::string out = r.output + (r.startError.empty() ? "" : "start error: " + r.startError);
        if (write(pipeFds[1], out.data(), out.size()) < 0) _exit(4);
        _exit(r.started && r.exited ? 0 : 5);
    }
    close(pipeFds[1]);
    char buffer[4096];
    for (ssize_t n; (n = read(pipeFds[0], buffer, sizeof buffer)) > 0;) seen.append(buffer, std::size_t(n));
    close(pipeFds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 && seen.find("hostname") == std::string::npos;
}

}  // namespace

int main() {
    int failures = 0;
    auto check = [&](bool ok, const char* what) {
        std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what);
        failures += ok ? 0 : 1;
    };
    check(methodCloses(CloseMethod::CloseRange, true, false),
          "the seccomp filter makes close_range fail (as before Linux 5.9)");
    check(methodCloses(CloseMethod::ProcFs, false, true), "/proc/self/fd closes every descriptor");
    check(methodCloses(CloseMethod::UpToLimit, false, true), "closing up to RLIMIT_NOFILE closes every descriptor");
    check(methodCloses(CloseMethod::Best, true, true), "without close_range the fall-back closes every descriptor");
    check(methodCloses(CloseMethod::Best, false, true), "with close_range every descriptor is closed");
    std::string seen;
    check(programSeesNothing(seen), "a program started without close_range sees none of the grader's files");
    if (!seen.empty()) std::printf("  the program printed: %s\n", seen.c_str());
    return failures ? 1 : 0;
}
