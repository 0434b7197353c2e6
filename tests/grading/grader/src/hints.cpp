#include "lightlab_grading/hints.hpp"

namespace lightlab::grading {

std::string fallbackHint(const std::string& note, const std::string& input, const std::string& expected,
                         const std::string& got) {
    std::string s = "fallback, not a diagnosis: no known mistake reproduces your value. For input " + input +
                    " the reference gives " + expected + ", your function returned " + got + ".";
    if (!note.empty()) s += " For reference: " + note;
    return s;
}

void HintTally::add(const std::string& hint, bool diagnosed) {
    ++wrong_;
    if (!diagnosed || hint.empty()) {
        ++undiagnosed_;
        return;
    }
    const int count = ++diagnoses_[hint];
    if (count > likelyCount_ || (count == likelyCount_ && hint < likely_)) {
        likelyCount_ = count;
        likely_ = hint;
    }
}

std::string HintTally::summaryTail() const {
    if (wrong_ == 0) return "";
    if (likely_.empty())
        return "; no known mistake reproduces these values (the hints below are fallbacks, not diagnoses)";
    return "; most likely: " + likely_ + " (" + std::to_string(likelyCount_) + " of " + std::to_string(wrong_) +
           " wrong cases)";
}

}  // namespace lightlab::grading
