#pragma once
/// \file lighting_model.hpp
/// Which specular term the scene uses, and how the result is shown.
#include <optional>
#include <string>
#include <string_view>

namespace lightlab {

/// The three models of the lecture: Lambert (ambient + diffuse), Phong ((r·e)^p), Blinn-Phong ((h·n)^q).
enum class LightingModel { Lambert, Phong, BlinnPhong };

/// The display step: how a linear colour that may exceed 1 becomes a displayable one
/// (E18 clamping, E19 keeping hue and saturation).
enum class DisplayMode {
    Clamp,        ///< each channel to [0, 1]; bright colours drift toward white or yellow
    PreserveHue,  ///< negatives to 0, then divide by the largest channel when it exceeds 1
};

/// Where the viewer is: e from each point to the camera, or one fixed direction (the camera's backward axis).
enum class ViewerMode { Local, Infinite };

std::string_view toString(LightingModel);
std::string_view toString(DisplayMode);
std::string_view toString(ViewerMode);
std::optional<LightingModel> parseLightingModel(std::string_view);
std::optional<DisplayMode> parseDisplayMode(std::string_view);
std::optional<ViewerMode> parseViewerMode(std::string_view);

}  // namespace lightlab
