#include "app/views/view_overlays.hpp"

namespace lightlab::lab {

const char* differenceStageName(DifferenceStage s) {
    switch (s) {
        case DifferenceStage::Auto: return "auto";
        case DifferenceStage::Displayed: return "displayed";
        case DifferenceStage::Linear: return "linear";
    }
    return "linear";
}

}  // namespace lightlab::lab
