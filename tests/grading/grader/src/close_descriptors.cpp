#include "lightlab_grading/close_descriptors.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>

#ifndef SYS_close_range
#define SYS_close_range 436  // the same number on every Linux architecture
#endif

namespace lightlab::grading {

namespace {

/// The kernel's struct linux_dirent64, as getdents64 fills it.
struct DirEntry64 {
    unsigned long long ino;
    long long off;
    unsigned short reclen;
    unsigned char type;
    char name[1];
};

bool viaCloseRange(int first) {
    // The raw system call: glibc before 2.34 has no wrapper, and the kernel's answer is what counts.
    return syscall(SYS_close_range, unsigned(first), ~0u, 0u) == 0;
}

/// Reads /proc/self/fd with getdents64 (opendir would allocate, which is not safe after fork) and
/// closes what it lists, then reads again until a pass finds nothing more to close.
bool viaProcFs(int first) {
    const int dir = open("/proc/self/fd", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) return false;
    bool ok = true;
    for (bool closedSome = true; closedSome && ok;) {
        closedSome = false;
        if (lseek(dir, 0, SEEK_SET) != 0) {
            ok = false;
            break;
        }
        alignas(8) char buffer[4096];
        for (;;) {
            const long n = syscall(SYS_getdents64, dir, buffer, sizeof buffer);
            if (n < 0) {
                ok = false;
                break;
            }
            if (n == 0) break;
            for (long at = 0; at < n;) {
                const auto* entry = reinterpret_cast<const DirEntry64*>(buffer + at);
                at += entry->reclen;
                int fd = 0;
                bool number = entry->name[0] != '\0';
                for (const char* c = entry->name; *c; ++c) {
                    if (*c < '0' || *c > '9')
                        number = false;
                    else
                        fd = fd * 10 + (*c - '0');
                }
                if (!number || fd < first || fd == dir) continue;
                if (close(fd) != 0 && errno != EBADF && errno != EINTR) ok = false;
                closedSome = true;
            }
        }
    }
    close(dir);
    return ok;
}

bool upToLimit(int first, rlim_t limit) {
    for (rlim_t fd = rlim_t(first); fd < limit; ++fd) {
        if (close(int(fd)) != 0 && errno != EBADF && errno != EINTR) return false;
    }
    return true;
}

}  // namespace

rlim_t noFileLimit() {
    struct rlimit l {};
    if (getrlimit(RLIMIT_NOFILE, &l) != 0 || l.rlim_cur == RLIM_INFINITY || l.rlim_cur > (rlim_t(1) << 20))
        return rlim_t(1) << 20;
    return l.rlim_cur;
}

bool closeDescriptorsFrom(int first, rlim_t limit, CloseMethod method) {
    switch (method) {
        case CloseMethod::CloseRange: return viaCloseRange(first);
        case CloseMethod::ProcFs: return viaProcFs(first);
        case CloseMethod::UpToLimit: return upToLimit(first, limit);
        case CloseMethod::Best: break;
    }
    return viaCloseRange(first) || viaProcFs(first) || upToLimit(first, limit);
}

}  // namespace lightlab::grading
