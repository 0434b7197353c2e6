#pragma once
/// \file grade.hpp
/// Grading a submission: for every exercise, build its program, run each of its checks in a
/// process of its own, and judge the report. Nothing one exercise does affects another's points.
#include <cstddef>
#include <string>
#include <vector>

#include "lightlab_grading/config.hpp"
#include "lightlab_grading/manifest.hpp"

namespace lightlab::grading {

enum class CheckKind { EdgeCases, RandomInputs, Hidden };

struct CheckResult {
    CheckKind kind = CheckKind::EdgeCases;
    std::string name;  ///< "edge cases", "random inputs", "hidden checks"
    double score = 0, maxScore = 0;
    bool passed = false;
    bool ran = false;     ///< false: hidden checks not in this copy, or --visible-only
    std::string summary;  ///< one line: "9 of 9 cases right", "crashed (SIGSEGV) in case ..."
    std::string details;  ///< the failing cases: input, expected, got, hint
    int cases = 0, wrong = 0;
    double seconds = 0;
    std::string likely;  ///< the diagnosis of most wrong cases (hints.hpp); empty when none was recognised
    bool visibleBeforeDueDate() const { return kind != CheckKind::Hidden; }
};

struct ExerciseResult {
    ExerciseInfo info;
    std::string source;   ///< the file graded
    std::string problem;  ///< why no check could run ("not implemented yet", "does not compile", ...), else empty
    std::string problemDetails;  ///< the compiler's messages and the like
    std::string compilerWarnings;
    std::vector<CheckResult> checks;
    double buildSeconds = 0;
    bool objectFromCache = false;
    double score() const;
    double maxScore() const;  ///< of the checks that ran
};

struct GradeReport {
    std::string studentDir;
    std::string course;
    bool hiddenAvailable = false;  ///< the hidden checks are built into this grader
    bool hiddenIncluded = false;   ///< and were run
    std::vector<ExerciseResult> exercises;
    std::string submissionNote;  ///< which file was taken from where (--note), shown to the student first
    double seconds = 0;
    double score() const;
    double maxScore() const;       ///< of the checks that ran
    double possibleScore() const;  ///< of all checks, hidden ones included
};

struct GradeOptions {
    std::string studentDir;                 ///< holds exNN_*.cpp
    std::vector<std::string> replacements;  ///< files that replace the same-named file of studentDir
    std::vector<std::string> only;          ///< exercise ids to grade; empty = all
    bool visibleOnly = false;
    double timeLimitSeconds = 0;  ///< per check run; 0 = the manifest's
    int jobs = 2;                 ///< checks at once (tests/grade: the platform's, or --jobs)
    std::size_t checkAddressSpaceBytes = std::size_t(2) << 30;  ///< RLIMIT_AS of each exercise program
    std::size_t checkFileSizeBytes = std::size_t(64) << 20;     ///< RLIMIT_FSIZE of each exercise program
    std::string cacheDir;                                       ///< compiled objects and programs, kept between runs
    std::string workDir;  ///< inputs and reports; empty = a fresh folder under $TMPDIR
    bool keepWorkDir = false;
    bool dropPrivileges = true;  ///< under root, run the exercise programs as nobody
};

/// Throws std::runtime_error only for the grader's own failures (no manifest, no cache folder);
/// everything a submission does ends up in the report.
GradeReport gradeSubmission(const GraderConfig&, const Manifest&, const GradeOptions&);

}  // namespace lightlab::grading
