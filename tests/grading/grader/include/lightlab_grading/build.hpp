#pragma once
/// \file build.hpp
/// Building one exercise program: the student's file alone, compiled with only the exercise headers
/// and GLM on the include path, linked with the prebuilt harness and without core. Objects are kept
/// in a cache by content hash, so an unchanged file is not compiled again.
#include <string>
#include <vector>

#include "lightlab_grading/config.hpp"
#include "lightlab_grading/manifest.hpp"

namespace lightlab::grading {

enum class BuildStage {
    Ok,
    MissingFile,    ///< the exercise's file is not in the submission
    UsesCore,       ///< includes core's headers or calls core's functions: 0 points
    CallsOtherExercise,  ///< calls another exercise's function (each is graded alone)
    CompileError,
    LinkError,
    InternalError,  ///< the grader could not run the compiler (not the student's fault)
};

struct BuildOutcome {
    BuildStage stage = BuildStage::InternalError;
    std::string message;          ///< what went wrong, for the student (empty when Ok)
    std::string compilerOutput;   ///< warnings or errors, as the compiler printed them
    std::string executable;       ///< the exercise program (Ok only)
    bool objectFromCache = false;
    double seconds = 0;
};

/// Build the program of one exercise from `source`. `cacheDir` holds objects and programs across
/// runs (safe to share between concurrent graders: files appear by atomic rename).
BuildOutcome buildExercise(const GraderConfig&, const Manifest&, const ExerciseInfo&, const std::string& source,
                           const std::string& cacheDir);

}  // namespace lightlab::grading
