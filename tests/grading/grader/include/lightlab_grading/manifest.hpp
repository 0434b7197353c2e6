#pragma once
/// \file manifest.hpp
/// exercises/manifest.json: the exercises, their files and functions, and their points.
/// The grader always reads the course's own manifest, never one from the submission.
#include <string>
#include <vector>

namespace lightlab::grading {

/// Points of the three checks of one exercise.
struct CheckPoints {
    double edge = 0;    ///< fixed edge cases (visible)
    double random = 0;  ///< seeded random inputs (visible)
    double hidden = 0;  ///< more edge cases and seeds (shown after the due date)
    double total() const { return edge + random + hidden; }
};

struct ExerciseInfo {
    std::string id;        ///< "ex04"
    std::string file;      ///< "ex04_phong_specular.cpp"
    std::string function;  ///< "phongSpecular"
    std::string title;     ///< "Phong specular"
    CheckPoints points;
};

struct Manifest {
    std::string course;
    double totalPoints = 0;
    double timeLimitSeconds = 10;
    std::vector<ExerciseInfo> exercises;
    const ExerciseInfo* find(const std::string& id) const;
    const ExerciseInfo* findByFile(const std::string& fileName) const;
};

/// Reads and checks the manifest (ids unique, points ≥ 0 and summing to total_points).
/// Throws std::runtime_error naming the file, the field and the problem.
Manifest loadManifest(const std::string& path);

}  // namespace lightlab::grading
