#pragma once
/// \file build.hpp
/// Building one exercise program: the student's file alone, compiled with only the exercise headers
/// and GLM on the include path, linked with the prebuilt harness and without core. Objects are kept
/// in a cache by content hash, so an unchanged file is not compiled again.
#include <optional>
#include <string>
#include <vector>

#include "lightlab_grading/config.hpp"
#include "lightlab_grading/manifest.hpp"

namespace lightlab::grading {

enum class BuildStage {
    Ok,
    MissingFile,         ///< the exercise's file is not in the submission
    UsesCore,            ///< includes core's headers or calls core's functions: 0 points
    CallsOtherExercise,  ///< calls another exercise's function (each is graded alone)
    CompileError,
    LinkError,
    InternalError,  ///< the grader could not run the compiler (not the student's fault)
};

struct BuildOutcome {
    BuildStage stage = BuildStage::InternalError;
    std::string message;         ///< what went wrong, for the student (empty when Ok)
    std::string compilerOutput;  ///< warnings or errors, as the compiler printed them
    std::string executable;      ///< the exercise program (Ok only)
    bool objectFromCache = false;
    double seconds = 0;
};

/// Where a submission is compiled when the grader runs as root (Gradescope): the compiler runs as
/// nobody, in a folder that holds a copy of the submission's files and of the exercise headers and
/// nothing else, so that neither `#include` nor `.incbin` reaches a file of the autograder's (its
/// folders are root's alone, see platforms/gradescope/lock-autograder).
struct CompileSandbox {
    std::string root;        ///< one folder per exercise under it
    std::string includeDir;  ///< the copy of the exercise headers
};

/// The sandbox under `workDir` when this process is root and privileges are dropped; empty
/// otherwise (the compiler then runs as the grader's user, on the files in place).
std::optional<CompileSandbox> prepareCompileSandbox(const GraderConfig&, const std::string& workDir,
                                                    bool dropPrivileges);

/// Build the program of one exercise from `source`. `cacheDir` holds objects and programs across
/// runs (safe to share between concurrent graders: files appear by atomic rename).
BuildOutcome buildExercise(const GraderConfig&, const Manifest&, const ExerciseInfo&, const std::string& source,
                           const std::string& cacheDir, const CompileSandbox* sandbox = nullptr);

}  // namespace lightlab::grading
