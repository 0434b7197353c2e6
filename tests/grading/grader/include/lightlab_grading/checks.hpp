#pragma once
/// \file checks.hpp
/// What the grader checks for each exercise: fixed edge cases, seeded random inputs, and how one
/// output is judged against core's reference (the double-precision explained path).
/// One implementation per exercise in grader/checks/exNN_*.cpp.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace lightlab::grading {

/// One input of an exercise: its numbers in the layout of the exercise's adapter
/// (harness/adapters/exNN.cpp). Every number is exactly representable as a float, so the student's
/// function and the reference see the same input.
struct Case {
    std::string name;  ///< "light behind the surface", "random #12"
    std::vector<double> in;
    std::string hint;  ///< edge cases: what the case is about, shown when it fails
};

/// The judgement of one output.
struct Verdict {
    bool pass = false;
    std::vector<double> expected;  ///< the reference's outputs (what the message shows)
    std::string hint;              ///< the likely misconception, when it fails
    /// The hint names a mistake the checks recognised in the numbers (a misconception whose value
    /// matches, or a property the output lacks). False: the hint is the case's note, a fallback that
    /// the report must present as one (hints.hpp), never as a diagnosis.
    bool diagnosed = false;
};

/// Deterministic random numbers: the same sequence on every machine and compiler (std::
/// distributions are not), so a seed names the same inputs everywhere.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next();                  ///< splitmix64
    double uniform();                      ///< [0, 1)
    double uniform(double lo, double hi);  ///< [lo, hi)
    int integer(int lo, int hi);           ///< lo..hi inclusive
    bool chance(double probability);
    glm::dvec3 unitVector();                       ///< uniform on the sphere
    glm::dvec3 inHemisphere(const glm::dvec3& n);  ///< uniform unit vector with n·v > 0
    glm::dvec3 color(double lo, double hi);        ///< each channel uniform in [lo, hi)
    glm::dvec3 point(double extent);               ///< each coordinate uniform in [−extent, extent)

private:
    std::uint64_t state_;
};

class ExerciseChecks {
public:
    virtual ~ExerciseChecks() = default;
    virtual std::string id() const = 0;
    /// The visible edge cases (the hidden ones are in hidden/hidden_checks.cpp).
    virtual std::vector<Case> edgeCases() const = 0;
    /// One random input, kept away from the model's discontinuities (see each file for how), where
    /// float and double may legitimately decide differently.
    virtual Case randomCase(Random&) const = 0;
    virtual Verdict judge(const Case&, const std::vector<double>& got) const = 0;
    /// "n = (0, 0, 1), l = (0.6, 0, 0.8), ..." for the failure message.
    virtual std::string describeInput(const Case&) const = 0;
    /// The outputs as the student sees them ("(0.1, 0.2, 0.3)"; ex07: "l = (...), distance = ...").
    virtual std::string describeOutput(const std::vector<double>& values) const;
    /// A stub that fails should say what the exercise is about: shown when no case-specific hint fits.
    virtual std::string generalHint() const = 0;
};

/// The checks of an exercise id, or nullptr.
const ExerciseChecks* checksFor(const std::string& id);

/// The hidden checks: more edge cases and more seeds. In the course's repository they live in
/// tests/grading/hidden/; a student handout has none (hiddenChecksAvailable() is false).
bool hiddenChecksAvailable();
std::vector<Case> hiddenEdgeCases(const std::string& id);
std::vector<std::uint64_t> hiddenSeeds();

inline constexpr std::uint64_t kVisibleSeed = 20240415;  ///< the seed of the visible random inputs
inline constexpr int kVisibleRandomCases = 120;
inline constexpr int kHiddenRandomCasesPerSeed = 150;

}  // namespace lightlab::grading
