// Built instead of tests/grading/hidden/ when that folder is absent (a student handout): the grader
// then runs the visible checks only and says that the hidden ones are not in this copy.
#include "lightlab_grading/checks.hpp"

namespace lightlab::grading {

bool hiddenChecksAvailable() { return false; }
std::vector<std::uint64_t> hiddenSeeds() { return {}; }
std::vector<Case> hiddenEdgeCases(const std::string&) { return {}; }

}  // namespace lightlab::grading
