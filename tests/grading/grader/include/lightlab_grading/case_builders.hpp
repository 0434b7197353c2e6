#pragma once
/// \file case_builders.hpp
/// One builder per exercise: a named case from the exercise's inputs, in its adapter's layout.
/// Directions are normalised, then every number is rounded to float. The checks' edge cases, their
/// random cases and the hidden checks (hidden/hidden_checks.cpp) all build cases with these.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "lightlab_grading/judge_tools.hpp"

namespace lightlab::grading::cases {

Case lambert(std::string name, dvec3 n, dvec3 l, dvec3 rd, dvec3 I, std::string hint = "");
Case ambientDiffuse(std::string name, dvec3 n, dvec3 l, dvec3 rd, dvec3 Ia, dvec3 I, std::string hint = "");
Case reflection(std::string name, dvec3 n, dvec3 l, std::string hint = "");
Case phong(std::string name, dvec3 n, dvec3 l, dvec3 e, dvec3 rs, dvec3 I, double p, std::string hint = "");
Case halfVector(std::string name, dvec3 l, dvec3 e, dvec3 n, std::string hint = "");
/// Like halfVector, but e is exactly −l after rounding (the degenerate case).
Case halfVectorOpposite(std::string name, dvec3 l, dvec3 n, std::string hint = "");
Case blinnPhong(std::string name, dvec3 n, dvec3 l, dvec3 e, dvec3 rs, dvec3 I, double q, std::string hint = "");
Case pointLight(std::string name, dvec3 position, dvec3 I, dvec3 attenuation, dvec3 x, std::string hint = "");
Case spot(std::string name, dvec3 axis, dvec3 l, double cutoffDeg, double exponent, std::string hint = "");
/// values[iPhi * thetas.size() + iTheta]
Case table(std::string name, std::vector<double> thetas, std::vector<double> phis, std::vector<double> values,
           double theta, double phi, std::string hint = "");
/// model: 0 Lambert, 1 Phong, 2 Blinn-Phong; lights: (l, f) pairs.
Case fullModel(std::string name, dvec3 n, dvec3 e, dvec3 rd, dvec3 rs, double shininess, int model, dvec3 Ia,
               std::vector<std::pair<dvec3, dvec3>> lights, std::string hint = "");
Case display(std::string name, dvec3 c, std::string hint = "");
Case matchExponent(std::string name, double p, std::string hint = "");
/// jitter: 2 k² numbers in [0, 1) (u, v per stratum, i-major); empty: every sample at its stratum's centre.
Case areaLight(std::string name, dvec3 center, dvec3 edgeU, dvec3 edgeV, dvec3 radiance, bool twoSided, int k,
               std::vector<double> jitter, dvec3 x, dvec3 n, dvec3 rd, std::string hint = "");
/// A smooth analytic stand-in for the CIE 1931 2° colour-matching functions (Wyman, Sloan and Shirley's
/// multi-lobe fit, 2013), clamped at 0: ex14's cases need no data files.
dvec3 cieLikeCmf(double nm);
/// ex14 on the grid λ_i = 380 + i Δλ up to 780 nm: the light and the reflectance as functions of λ,
/// the colour-matching functions cieLikeCmf; xyzIn is the input of xyzToLinearSrgb.
Case spectralColour(std::string name, double bandNm, const std::function<double(double)>& light,
                    const std::function<double(double)>& reflectance, dvec3 xyzIn, std::string hint = "");
/// ex14 with every sample given, any count n >= 1 (cmf: x̄, ȳ, z̄ per sample).
Case spectralColourSamples(std::string name, double bandNm, const std::vector<double>& light,
                           const std::vector<double>& reflectance, const std::vector<dvec3>& cmf, dvec3 xyzIn,
                           std::string hint = "");

}  // namespace lightlab::grading::cases
