#pragma once
/// \file judge_tools.hpp
/// Shared pieces of the exercise checks: rounding inputs to float, packing and unpacking numbers,
/// the comparison with a tolerance, and the matching of known misconceptions.
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "lightlab_grading/checks.hpp"

namespace lightlab::grading {

using glm::dvec3;

/// The value the student's float sees. Out of line (judge_tools.cpp): GCC 12.2's SLP vectorizer
/// folds double(float(x)) away when it pairs two of them (x and y of a vector), so an inlined
/// f32(dvec3) rounded z alone and the reference saw inputs the student's float did not.
double f32(double v);
dvec3 f32(const dvec3& v);
/// Unit vector along v (in double), then rounded to float: the input of a direction parameter.
dvec3 unitF32(const dvec3& v);

/// v turned by `degrees` about the unit axis (Rodrigues), for edge cases at given angles.
dvec3 rotate(const dvec3& v, const dvec3& axis, double degrees);
/// The unit vector at `degrees` from the +z axis toward +x (in the xz-plane).
dvec3 fromZenith(double degrees);

/// Appends numbers to a case's inputs (or a reference's outputs).
void push(std::vector<double>& values, double v);
void push(std::vector<double>& values, const dvec3& v);

/// Reads a case's numbers in order.
class Unpack {
public:
    explicit Unpack(const std::vector<double>& values) : values_(values) {}
    double scalar();
    dvec3 vec3();
    int integer() { return int(scalar()); }

private:
    const std::vector<double>& values_;
    std::size_t pos_ = 0;
};

/// "(0.25, 0.5, 1)" and "0.25", with 7 significant digits.
std::string formatVec(const dvec3& v);
std::string formatScalar(double v);
std::string formatValues(const std::vector<double>& values);

/// A wrong formula a student is likely to have written, evaluated on the case, and what to say.
struct Misconception {
    std::string hint;
    std::vector<double> value;
};

/// Every output within its tolerance: pass. Otherwise the hint is that of the first misconception
/// whose value matches what the student got (and differs from the reference), with `diagnosed` set;
/// else `fallbackHint`, the case's note, with `diagnosed` false (the report says it is a fallback).
/// NaN or Inf in `got` always fails; unless a misconception gives NaN there too, its hint lists the
/// usual causes, undiagnosed.
Verdict compareOutputs(const std::vector<double>& expected, const std::vector<double>& tolerance,
                       const std::vector<double>& got,
                       const std::function<std::vector<Misconception>()>& misconceptions,
                       const std::string& fallbackHint);

/// Tolerance of a float computation of a value with the given magnitude: 2e-5 relative plus
/// 1e-6 of the inputs' scale. Float rounding is ~1e-7 relative, 100 times less; the misconceptions
/// the checks look for differ by 1e-2 and more.
double floatTolerance(double value, double scale);

/// The sensitivity of max(0, b)^p to an error db in the base b: |f(b + db) − f(b − db)| / 2 plus
/// its value's float rounding. Used for the specular and spot exponents, where a large p amplifies
/// the float error of the dot product.
double powerTolerance(double b, double p, double db);

}  // namespace lightlab::grading
