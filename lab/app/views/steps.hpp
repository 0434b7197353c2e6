#pragma once
/// \file steps.hpp
/// The step-through: the computation of one pixel as a sequence of small steps, in the lecture's
/// order (hit point and n; e; ambient; per light: l, attenuation, spot factor, n·l and its clamp,
/// diffuse, r or h, the specular power, specular; the sum; the display step). Each step names the
/// vector and the formula terms it is about and says in one sentence, with the pixel's numbers,
/// what happens. The numbers are core's (ShadeResult); nothing is recomputed here.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "app/i18n/i18n.hpp"
#include "app/state/lab_state.hpp"
#include "app/views/explain_tags.hpp"
#include "lightlab/shade_result.hpp"

namespace lightlab::lab {

struct Step {
    std::string id;  ///< "hit", "eye", "ambient", "light", "attenuation", "spot", "n_dot_l",
                     ///< "diffuse", "reflect", "half", "specular_power", "specular", "sum", "display"
    int light = -1;  ///< the light the step is about (index into Scene::lights), -1: none
    VectorTag vector = VectorTag::None;
    std::vector<TermTag> terms;  ///< formula terms to highlight
    std::string sentence;        ///< one sentence, in the translator's language
};

/// The steps for a pin. `result` is nullptr for a background pixel (one step then).
std::vector<Step> buildSteps(const Scene&, const Pin&, const ShadeResult* result, const Translator&);

/// "(0.700, 0.550, 0.450)"
std::string rgbText(const Color&);
std::string vecText(const Vec3&);
/// A skip reason in the translator's language ("the light is behind the surface (n·l ≤ 0)").
std::string skipText(SkipReason, const Translator&);

/// A sentence broken into lines of at most `width` (as `measure` measures text), at spaces only:
/// ImGui's own wrapping also breaks after '.' and ',', which splits a number ("0." / "916^64"). A
/// word wider than the line gets a line of its own. Explicit newlines are kept.
std::vector<std::string> wrapAtSpaces(const std::string& text, float width,
                                      const std::function<float(std::string_view)>& measure);

}  // namespace lightlab::lab
