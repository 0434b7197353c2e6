#pragma once
// What the Phong (ex04) and Blinn-Phong (ex06) checks share: the input layout n l e rs I p, the
// reference, the tolerance and the misconceptions (each model's "the other model" among them).
#include <string>
#include <vector>

#include "lightlab_grading/checks.hpp"

namespace lightlab::grading {

enum class SpecularModel { Phong, BlinnPhong };

/// Random n, l, e, rs, I, exponent; n·l kept away from 0 (|n·l| ≥ 1e-3: the gate [n·l > 0] jumps
/// there, and float may decide differently from double) and l away from −e (|l + e| ≥ 0.05).
Case randomSpecularCase(Random&, SpecularModel);
Verdict judgeSpecular(const Case&, const std::vector<double>& got, SpecularModel, const std::string& fallbackHint);
std::string describeSpecularInput(const Case&, SpecularModel);

}  // namespace lightlab::grading
