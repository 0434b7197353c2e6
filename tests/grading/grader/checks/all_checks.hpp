#pragma once
// The fourteen exercise checks, one file each; checksFor() (src/checks_registry.cpp) lists them.
#include <memory>

#include "lightlab_grading/checks.hpp"

namespace lightlab::grading {

std::unique_ptr<ExerciseChecks> makeLambertChecks();         // ex01
std::unique_ptr<ExerciseChecks> makeAmbientDiffuseChecks();  // ex02
std::unique_ptr<ExerciseChecks> makeReflectionChecks();      // ex03
std::unique_ptr<ExerciseChecks> makePhongChecks();           // ex04
std::unique_ptr<ExerciseChecks> makeHalfVectorChecks();      // ex05
std::unique_ptr<ExerciseChecks> makeBlinnPhongChecks();      // ex06
std::unique_ptr<ExerciseChecks> makePointLightChecks();      // ex07
std::unique_ptr<ExerciseChecks> makeSpotChecks();            // ex08
std::unique_ptr<ExerciseChecks> makeTableChecks();           // ex09
std::unique_ptr<ExerciseChecks> makeFullModelChecks();       // ex10
std::unique_ptr<ExerciseChecks> makeDisplayChecks();         // ex11
std::unique_ptr<ExerciseChecks> makeMatchExponentChecks();   // ex12
std::unique_ptr<ExerciseChecks> makeAreaLightChecks();       // ex13
std::unique_ptr<ExerciseChecks> makeSpectralColourChecks();  // ex14

}  // namespace lightlab::grading
