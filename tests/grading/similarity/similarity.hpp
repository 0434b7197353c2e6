#pragma once
/// \file similarity.hpp
/// Copied code, for the instructor (docs/grading.md#similarity): every function body of a submission
/// is compared with the bodies of core's sources and of solutions/ after renaming (cpp_tokens.hpp).
/// A body equal token for token is flagged as a copy, one with a 4-gram Dice score of at least
/// kNearCopyScore as a near copy. The score of the submission does not change.
#include <iosfwd>
#include <string>
#include <vector>

#include "cpp_tokens.hpp"
#include "lightlab_grading/grade.hpp"

namespace lightlab::grading {

/// Shorter bodies are not compared: `return std::max(0.0, glm::dot(n, l));` is what everyone writes.
inline constexpr std::size_t kMinComparedTokens = 40;
inline constexpr double kNearCopyScore = 0.9;

struct SimilarityReferences {
    std::string root;                  ///< the repository the paths are relative to
    std::vector<FunctionBody> bodies;  ///< core/include, core/src and solutions/, relative paths
    bool coreAvailable = false, solutionsAvailable = false;
    bool available() const { return coreAvailable || solutionsAvailable; }
};

/// The bodies of repoRoot's core/ and solutions/ that exist in this copy (a student handout has neither).
SimilarityReferences loadSimilarityReferences(const std::string& repoRoot);

struct SimilarityFlag {
    std::string exercise, submissionFile, function;
    int line = 0;
    std::string referenceFile, referenceFunction;
    int referenceLine = 0;
    bool identical = false;  ///< token for token after renaming
    double score = 0;        ///< 4-gram Dice score, 1 when identical
};

/// The Dice coefficient of the two token sequences' sets of 4-grams, in [0, 1].
double similarityScore(const std::vector<std::string>& a, const std::vector<std::string>& b);

/// The flags of every graded file of `report` (its exercises' sources), best match per function.
/// A reference file that is the graded file itself (grading solutions/) is not compared with it.
/// Exact copies are found whatever the order of references; near copies keep the highest score.
std::vector<SimilarityFlag> findSimilarities(const SimilarityReferences&, const GradeReport&);

/// The instructor's section of the text report: what was compared, and every flag.
void printSimilarity(std::ostream&, const SimilarityReferences&, const std::vector<SimilarityFlag>&);

/// results.json with one more test, visible to the instructor only ("visibility": "hidden", 0 points),
/// listing the flags; unchanged when there was nothing to compare with.
std::string gradescopeJsonWithSimilarity(const std::string& json, const SimilarityReferences&,
                                         const std::vector<SimilarityFlag>&);

}  // namespace lightlab::grading
