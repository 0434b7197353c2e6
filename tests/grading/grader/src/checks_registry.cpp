#include <map>

#include "../checks/all_checks.hpp"

namespace lightlab::grading {

const ExerciseChecks* checksFor(const std::string& id) {
    static const std::map<std::string, std::unique_ptr<ExerciseChecks>> all = [] {
        std::map<std::string, std::unique_ptr<ExerciseChecks>> m;
        for (auto make :
             {makeLambertChecks, makeAmbientDiffuseChecks, makeReflectionChecks, makePhongChecks, makeHalfVectorChecks,
              makeBlinnPhongChecks, makePointLightChecks, makeSpotChecks, makeTableChecks, makeFullModelChecks,
              makeDisplayChecks, makeMatchExponentChecks, makeAreaLightChecks, makeSpectralColourChecks}) {
            auto checks = make();
            const std::string id = checks->id();
            m.emplace(id, std::move(checks));
        }
        return m;
    }();
    const auto it = all.find(id);
    return it == all.end() ? nullptr : it->second.get();
}

}  // namespace lightlab::grading
