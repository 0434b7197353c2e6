#pragma once
/// \file draw_helpers.hpp
/// Small drawing and projection helpers shared by the views.
#include <optional>
#include <string>

#include <imgui.h>

#include "app/ui/app_context.hpp"
#include "lightlab/camera.hpp"

namespace lightlab::lab::ui {

/// The fixed panels: not movable, and without a background of their own -- the window is cleared to
/// the panels' colour instead. Under llvmpipe every textured pixel costs (ImGui draws its rectangles
/// through the font texture), so not filling the screen a second time is measurably faster.
inline constexpr ImGuiWindowFlags kFixedPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                                ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                                ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground;
/// The colour the window is cleared to (= the panels' background).
inline constexpr float kPanelBackground[3] = {0.09f, 0.09f, 0.10f};

/// An arrow `thickness` wide; its head 6 · scale + 2 · thickness long (at most 35 % of the arrow).
void drawArrow(ImDrawList*, ImVec2 from, ImVec2 to, ImU32 color, float thickness, float scale = 1);
/// The head's length drawArrow gives a long arrow.
inline float arrowheadLength(float thickness, float scale = 1) { return 6 * scale + 2 * thickness; }
void drawDashedLine(ImDrawList*, ImVec2 from, ImVec2 to, ImU32 color, float thickness, float dash = 6);
/// Text on a translucent dark plate, readable on any image.
void drawLabel(ImDrawList*, ImVec2 at, ImU32 color, const std::string& text, float wrapWidth = 0);

/// A vector's label: its colour at full strength on an opaque dark plate (readable on any image and
/// on the panels, whatever the vector's colour), top-left corner at `at`.
void drawVectorLabel(ImDrawList*, ImVec2 at, ImU32 color, const std::string& text);

/// A world point on the screen, through the view's image rectangle; nullopt when behind the camera.
std::optional<ImVec2> projectToScreen(const Camera&, const Point3&, const ViewGeometry&);
/// The scene pixel (scene.width × scene.height) under a screen point of an image rectangle.
std::optional<std::pair<int, int>> scenePixelAt(const Scene&, const Rect& image, ImVec2 screen);
/// The screen point of the centre of a scene pixel in an image rectangle.
ImVec2 screenOfScenePixel(const Scene&, const Rect& image, double px, double py);

/// The largest rectangle of the scene's aspect ratio inside `area`, centred, on whole pixels.
Rect fitImage(const Rect& area, int sceneWidth, int sceneHeight);
/// An image of the bank, fitted into a box; a placeholder while it has no pixels yet. Returns the
/// rectangle drawn.
Rect drawBankImage(ManagedImage&, ImVec2 boxSize, int sceneWidth, int sceneHeight);

/// Where the 3D view draws light j's marker. A light outside the picture keeps a marker at the
/// image's edge (pointing outward), so it can still be seen and grabbed.
struct Gizmo {
    int light = -1;
    ImVec2 at;
    bool offscreen = false;
    ImVec2 outward{0, 0};
};
std::optional<Gizmo> gizmoOnScreen(const AppContext&, int lightIndex);

/// The colour a light is drawn with (its intensity scaled so the largest channel is 1).
ImU32 lightGizmoColor(const Light&);

/// A banner over the big area: its own undecorated window at `at`, `width` wide, in the given
/// background and border colours, so it lies above every panel. Close it with endBannerWindow().
void beginBannerWindow(const char* id, ImVec2 at, float width, ImVec4 background, ImVec4 border);
void endBannerWindow();

/// Text wrapped at spaces only, one item per line, `width` wide (0: the space left on the line):
/// ImGui::TextWrapped also breaks after '.', which splits a number ("0." / "633"; wrapAtSpaces in
/// views/steps.hpp).
void textWrappedAtSpaces(const std::string& text, float width = 0);
/// The same lines joined with '\n', for text drawn on a draw list (drawLabel).
std::string wrappedAtSpaces(const std::string& text, float width);

/// A (?) marker with a tooltip, e.g. the equation a widget edits.
void helpMarker(const char* text);
/// ImGui::SameLine() when an item `width` wide still fits beside the last one in the window's
/// content region; else the item starts the next line (a row of controls that wraps where narrow).
void sameLineIfRoom(float width);
/// The width a combo box needs to show the longest of `labels` whole.
float comboWidthFor(const std::vector<std::string>& labels);

/// The request for a scene image with the state's revisions (false colour only where asked: the 3D view).
RenderRequest sceneRequest(const LabState&, const Services&, int width, int height, Term term,
                           bool allowFalseColour = false);
/// The request for a variant's image (variants never change until another file is opened).
RenderRequest variantRequest(const DerivedImages&, const Scene& variant, int width, int height, Term term);

}  // namespace lightlab::lab::ui
