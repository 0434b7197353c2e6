#pragma once
/// \file harness.hpp
/// The part of every exercise program that is not the student's: read the inputs, call the
/// student's function once per case, write the report (protocol/case_protocol.hpp). It sees the
/// exercise headers and GLM only, and is linked without core, so a submission cannot reach core.
#include <cstddef>
#include <vector>

#include "lightlab_exercise/types.hpp"

namespace lightlab::grading::harness {

/// Calls the student's function for one case: inputs in, outputs appended to `out`.
using CaseFunction = void (*)(const std::vector<double>& in, std::vector<double>& out);

/// main() of an exercise program: `PROGRAM INPUTS REPORT`. Returns only on a usage error; after a
/// complete report it ends the process at once (std::_Exit), so nothing the student registered to
/// run at exit can touch the report.
int runHarness(int argc, char** argv, const char* exerciseId, CaseFunction run);

/// Reads a case's numbers in order (the layouts are listed in adapters/*.cpp and in the grader's
/// checks, grader/checks/*.cpp).
class InputReader {
public:
    explicit InputReader(const std::vector<double>& in) : in_(in) {}
    float scalar() { return static_cast<float>(next()); }
    int integer() { return static_cast<int>(next()); }
    bool flag() { return next() != 0.0; }
    exercise::Vec3 vec3() {
        const float x = scalar(), y = scalar(), z = scalar();
        return {x, y, z};
    }
    std::vector<float> floats(std::size_t count) {
        std::vector<float> values(count);
        for (float& v : values) v = scalar();
        return values;
    }

private:
    double next();  // throws std::out_of_range when the case has fewer numbers than read
    const std::vector<double>& in_;
    std::size_t pos_ = 0;
};

inline void put(std::vector<double>& out, float v) { out.push_back(v); }
inline void put(std::vector<double>& out, const exercise::Vec3& v) {
    out.push_back(v.x);
    out.push_back(v.y);
    out.push_back(v.z);
}

}  // namespace lightlab::grading::harness
