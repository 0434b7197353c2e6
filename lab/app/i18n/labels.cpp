#include "app/i18n/labels.hpp"

#include <algorithm>

namespace lightlab::lab {

std::string label(AreaShape s, const Translator& tr) {
    switch (s) {
        case AreaShape::Rectangle: return tr("editor.shape_rectangle");
        case AreaShape::Disk: return tr("editor.shape_disk");
        case AreaShape::Polygon: return tr("editor.shape_polygon");
    }
    return std::string(toString(s));
}

std::string label(AreaEstimator e, const Translator& tr) {
    switch (e) {
        case AreaEstimator::ClosedForm: return tr("estimator.closed_form");
        case AreaEstimator::Stratified: return tr("estimator.stratified");
        case AreaEstimator::UniformArea: return tr("estimator.uniform");
        case AreaEstimator::SolidAngle: return tr("estimator.solid_angle");
    }
    return std::string(toString(e));
}

std::string label(TableInterpolation i, const Translator& tr) {
    switch (i) {
        case TableInterpolation::Nearest: return tr("photometry.nearest");
        case TableInterpolation::Bilinear: return tr("photometry.bilinear");
        case TableInterpolation::CatmullRom: return tr("photometry.catmull_rom");
    }
    return std::string(toString(i));
}

std::string exerciseTitle(const std::string& id, const std::string& fallback, const Translator& tr) {
    const std::string key = "exercise." + id;
    const auto& table = translationTable();
    const bool known = std::any_of(table.begin(), table.end(), [&](const TranslationEntry& e) { return key == e.key; });
    return known ? tr(key) : fallback;
}

}  // namespace lightlab::lab
