// comparisonJson: the inspector's comparison as JSON, for the command line.
#include <nlohmann/json.hpp>

#include "lightlab_student/student_mode.hpp"

namespace lightlab::student {

std::string comparisonJson(const PointComparison& c) {
    auto value = [](const ComparedValue& v, const std::array<double, 3>& x) -> nlohmann::json {
        if (v.components == 1) return x[0];
        return nlohmann::json::array({x[0], x[1], x[2]});
    };
    nlohmann::json values = nlohmann::json::array();
    for (const ComparedValue& v : c.values) {
        values.push_back({{"label", v.label},
                          {"quantity", v.quantity},
                          {"exercise", v.exercise},
                          {"light", v.lightIndex >= 0 ? nlohmann::json(v.lightIndex) : nlohmann::json(nullptr)},
                          {"student", value(v, v.student)},
                          {"reference", value(v, v.reference)},
                          {"implemented", v.implemented},
                          {"differs", v.differs},
                          {"note", v.note}});
    }
    nlohmann::json root = {
        {"first_difference", c.firstDifference >= 0 ? nlohmann::json(c.values[std::size_t(c.firstDifference)].label)
                                                    : nlohmann::json(nullptr)},
        {"missing", c.missingExercises},
        {"issues", c.issues.lines},
        {"values", values},
    };
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace lightlab::student
