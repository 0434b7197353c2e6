#pragma once
/// \file hints.hpp
/// What a report says about wrong cases: a diagnosis where a check recognised the mistake in the
/// numbers, and otherwise a fallback that says it is one (docs/grading.md#hints). The summary's
/// "most likely" names only recognised mistakes.
#include <map>
#include <string>

namespace lightlab::grading {

/// The hint of a wrong case whose value no known mistake reproduces: it says so, states the input,
/// the expected and the returned value, and gives the case's note (what the case is about, or the
/// exercise's formula) as a reminder, not as a diagnosis.
std::string fallbackHint(const std::string& note, const std::string& input, const std::string& expected,
                         const std::string& got);

/// Counts the hints of a check's wrong cases and writes the summary's tail.
class HintTally {
public:
    /// One wrong case: its hint, and whether that hint is a diagnosis (Verdict::diagnosed).
    void add(const std::string& hint, bool diagnosed);
    /// The diagnosis of most wrong cases (ties: the first in text order), empty when none was recognised.
    const std::string& likely() const { return likely_; }
    int likelyCount() const { return likelyCount_; }
    /// "; most likely: HINT (k of n wrong cases)" or, with no diagnosis at all, a sentence saying
    /// that the hints are fallbacks.
    std::string summaryTail() const;

private:
    std::map<std::string, int> diagnoses_;
    int wrong_ = 0, undiagnosed_ = 0;
    std::string likely_;
    int likelyCount_ = 0;
};

}  // namespace lightlab::grading
