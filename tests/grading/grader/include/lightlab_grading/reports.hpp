#pragma once
/// \file reports.hpp
/// The three outputs of a grading run: the score table on the terminal, Gradescope's results.json,
/// and JUnit XML (GitHub Classroom, CI).
#include <ostream>
#include <string>

#include "lightlab_grading/grade.hpp"

namespace lightlab::grading {

struct TableOptions {
    bool details = true;    ///< the failing cases, input, expected, got, hint
    bool warnings = false;  ///< the compiler's warnings of exercises that passed
};

void printScoreTable(std::ostream&, const GradeReport&, const TableOptions& = {});

/// Gradescope's format (https://gradescope-autograders.readthedocs.io/en/latest/specs/): one test
/// per check with score, max_score, status, output, visibility ("after_due_date" for the hidden
/// checks). There is no top-level score, so Gradescope sums the tests and the hidden ones stay hidden.
std::string gradescopeJson(const GradeReport&);

/// One <testsuite> per exercise, one <testcase> per check; checks that did not run are <skipped>.
std::string junitXml(const GradeReport&);

/// results.json for a grading run that could not happen at all (the grader's own failure).
std::string gradescopeErrorJson(const std::string& message);

/// Write `text` to `path` (the folders are created); throws std::runtime_error naming the file.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace lightlab::grading
