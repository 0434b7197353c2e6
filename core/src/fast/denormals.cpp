// Flush-to-zero while the kernels run (kernel_interface.hpp, DenormalsAreZero).
#include "kernel_interface.hpp"

#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#include <xmmintrin.h>
#define LIGHTLAB_X86 1
#endif

namespace lightlab::fast::kernel {

DenormalsAreZero::DenormalsAreZero() {
#if defined(LIGHTLAB_X86)
    saved_ = _mm_getcsr();
    _mm_setcsr(saved_ | 0x8040u);  // FTZ (bit 15): denormal results become 0; DAZ (bit 6): denormal inputs read as 0
#elif defined(__aarch64__)
    std::uint64_t fpcr = 0;
    __asm__ volatile("mrs %0, fpcr" : "=r"(fpcr));
    saved_ = std::uint32_t(fpcr);
    fpcr |= (1u << 24);  // FZ
    __asm__ volatile("msr fpcr, %0" : : "r"(fpcr));
#endif
}

DenormalsAreZero::~DenormalsAreZero() {
#if defined(LIGHTLAB_X86)
    _mm_setcsr(saved_);
#elif defined(__aarch64__)
    const std::uint64_t fpcr = saved_;
    __asm__ volatile("msr fpcr, %0" : : "r"(fpcr));
#endif
}

}  // namespace lightlab::fast::kernel
