// The instruction sets of the fast path (simd_targets.hpp).
#include "lightlab/fast/simd_targets.hpp"

#include <cstdint>

#include "kernel_interface.hpp"

namespace lightlab::fast {

namespace {

std::string labelFor(const std::string& name, int lanes) {
    std::string what = name == "avx3" || name == "avx3_dl" ? "AVX-512" : name == "emu128" ? "portable C++" : name;
    if (what == name)
        for (char& c : what) c = char(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    return what + " (" + std::to_string(lanes) + (lanes == 1 ? " float)" : " floats)");
}

SimdTargetInfo infoFor(const kernel::Target& t) {
    SimdTargetInfo info;
    info.name = kernel::targetName(t.hwyTarget);
    info.floatLanes = kernel::floatLanes(t);
    info.label = labelFor(info.name, info.floatLanes);
    return info;
}

}  // namespace

std::vector<SimdTargetInfo> availableSimdTargets() {
    std::vector<SimdTargetInfo> out;
    const std::int64_t mask = kernel::supportedTargetsMask();
    for (std::int64_t rest = mask; rest != 0; rest &= rest - 1) {
        const std::int64_t bit = rest & -rest;  // lowest bit first: the widest target
        out.push_back(infoFor(kernel::chooseTarget(bit)));
    }
    return out;
}

SimdTargetInfo resolveSimdTarget(const std::string& request) { return infoFor(kernel::chooseTarget(request)); }

}  // namespace lightlab::fast
