#include "app/views/explain_tags.hpp"

namespace lightlab::lab {

std::string_view vectorName(VectorTag v) {
    switch (v) {
        case VectorTag::N: return "n";
        case VectorTag::E: return "e";
        case VectorTag::L: return "l";
        case VectorTag::R: return "r";
        case VectorTag::H: return "h";
        case VectorTag::None: break;
    }
    return "";
}

std::string_view termName(TermTag t) {
    switch (t) {
        case TermTag::None: return "";
        case TermTag::Point: return "point";
        case TermTag::Eye: return "eye";
        case TermTag::Ambient: return "ambient";
        case TermTag::Intensity: return "intensity";
        case TermTag::Attenuation: return "attenuation";
        case TermTag::Spot: return "spot";
        case TermTag::NDotL: return "n_dot_l";
        case TermTag::Diffuse: return "diffuse";
        case TermTag::SpecularBase: return "specular_base";
        case TermTag::SpecularPower: return "specular_power";
        case TermTag::Specular: return "specular";
        case TermTag::Sum: return "sum";
        case TermTag::Display: return "display";
    }
    return "";
}

}  // namespace lightlab::lab
