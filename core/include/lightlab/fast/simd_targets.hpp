#pragma once
/// \file simd_targets.hpp
/// Which SIMD instruction sets the fast path was compiled for and which this CPU runs.
/// The fast path is compiled once per instruction set (Google Highway's foreach_target) and picks the
/// widest one at run time, so one release binary runs on every x86-64 and ARM64 machine.
#include <string>
#include <vector>

namespace lightlab::fast {

struct SimdTargetInfo {
    std::string name;    ///< lower case: "avx3" (AVX-512), "avx2", "sse4", "neon", "sve", "emu128", ...
    std::string label;   ///< for people: "AVX-512 (16 floats)"
    int floatLanes = 1;  ///< floats per vector on this machine (capped at 16, see kMaxLanes)
};

/// The most floats one SIMD step of the fast path processes (a span's data is padded to it).
inline constexpr int kMaxLanes = 16;

/// The compiled instruction sets this CPU supports, widest first. Never empty: the portable
/// "emu128" (plain C++) is always there.
std::vector<SimdTargetInfo> availableSimdTargets();
/// The one a given request resolves to: "" = the widest; otherwise the named one (a cap: asking for
/// "avx2" on a CPU without it gives the next narrower). Throws InputError for an unknown name.
SimdTargetInfo resolveSimdTarget(const std::string& request);

}  // namespace lightlab::fast
