#pragma once
// The scene-file fields of goniometric and area lights (docs/photometry.md, "Scene fields"), read by
// scene_io.cpp's readLight. Same strict rules as every scene field: errors name file, field and value.
#include "lightlab/lights/area_light.hpp"
#include "lightlab/lights/goniometric_light.hpp"
#include "scene/field_reader.hpp"

namespace lightlab::detail {

/// The fields of a "goniometric" light after type/name/enabled (position, axis, phi_zero, intensity,
/// attenuation, ies | table, interpolation, tilt_deg); `sceneFile` locates a relative "ies" path.
/// `finishFields` is the list for FieldReader::finish.
GoniometricLight readGoniometricLight(FieldReader& r, const std::string& sceneFile, std::string& finishFields);
/// The fields of an "area" light after type/name/enabled.
AreaLight readAreaLight(FieldReader& r, std::string& finishFields);
/// An inline table {theta_deg, phi_deg, values, interpolation, system}.
GoniometricTable readTable(FieldReader& r);

}  // namespace lightlab::detail
