#include "app/ui/style.hpp"

#include <filesystem>
#include <sstream>
#include <string>

namespace lightlab::lab::ui {

ImVec4 vectorColorVec4(VectorTag v) {
    switch (v) {
        case VectorTag::N: return {0.95f, 0.95f, 0.95f, 1};
        case VectorTag::E: return {0.35f, 0.75f, 1.00f, 1};
        case VectorTag::L: return {1.00f, 0.75f, 0.15f, 1};
        case VectorTag::R: return {1.00f, 0.40f, 0.80f, 1};
        case VectorTag::H: return {0.45f, 0.95f, 0.45f, 1};
        case VectorTag::None: break;
    }
    return {0.7f, 0.7f, 0.7f, 1};
}

ImU32 vectorColor(VectorTag v, float alpha) {
    ImVec4 c = vectorColorVec4(v);
    c.w = alpha;
    return ImGui::ColorConvertFloat4ToU32(c);
}

ImU32 diffuseLobeColor() { return IM_COL32(120, 170, 255, 255); }
ImU32 specularLobeColor() { return IM_COL32(255, 110, 200, 255); }
ImU32 totalLobeColor() { return IM_COL32(255, 235, 120, 255); }
ImU32 highlightColor() { return IM_COL32(255, 210, 60, 255); }

namespace {
std::string findFont(const char* file) {
#ifdef LIGHTLAB_FONT_DIRS
    std::stringstream dirs(LIGHTLAB_FONT_DIRS);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        std::error_code ec;
        const auto path = std::filesystem::path(dir) / file;
        if (std::filesystem::exists(path, ec)) return path.string();
    }
#endif
    (void)file;
    return {};
}

const ImWchar* glyphRanges() {
    // Latin-1 (umlauts), Greek (φ θ α Θ), punctuation (…), super/subscripts, arrows, math (∘ Σ ≤ ∞ ·).
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2070, 0x209F,
                                     0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
    return ranges;
}
}  // namespace

namespace {
constexpr float kTextSize = 16, kMonoSize = 15, kTitleSize = 20;  // the title: presentation mode's only
}

float presentationZoom(ImVec2 display) { return display.y >= 850 ? kZoomLarge : kZoomSmall; }

void Fonts::useZoom(ImVec2 display) {
    zoom = presentationZoom(display);
    const ZoomedFonts& z = zoom == kZoomLarge ? zoomLarge : zoomSmall;
    medium = z.text;
    large = z.title;
    largeMono = z.mono;
}

Fonts loadFonts(ImGuiIO& io) {
    Fonts fonts;
    const std::string sans = findFont("DejaVuSans.ttf");
    const std::string monoFile = findFont("DejaVuSansMono.ttf");
    const std::string mono = monoFile.empty() ? sans : monoFile;
    if (sans.empty()) {
        fonts.normal = fonts.mono = io.Fonts->AddFontDefault();
        for (ZoomedFonts* z : {&fonts.zoomSmall, &fonts.zoomLarge}) {
            ImFontConfig big;
            big.SizePixels = 13 * (z == &fonts.zoomSmall ? kZoomSmall : kZoomLarge);
            z->text = z->mono = z->title = io.Fonts->AddFontDefault(&big);
        }
        fonts.useZoom(ImVec2(0, 0));
        return fonts;
    }
    fonts.hasUnicode = true;
    auto font = [&](const std::string& file, float size) {
        return io.Fonts->AddFontFromFileTTF(file.c_str(), size, nullptr, glyphRanges());
    };
    fonts.normal = font(sans, kTextSize);
    fonts.mono = font(mono, kMonoSize);
    for (const float zoom : {kZoomSmall, kZoomLarge}) {
        ZoomedFonts& z = zoom == kZoomSmall ? fonts.zoomSmall : fonts.zoomLarge;
        z.text = font(sans, kTextSize * zoom);
        z.mono = font(mono, kMonoSize * zoom);
        z.title = font(sans, kTitleSize * zoom);
    }
    fonts.useZoom(ImVec2(0, 0));
    return fonts;
}

void applyStyle() {
    ImGui::StyleColorsDark();
    ImGuiStyle& s = ImGui::GetStyle();
    s.WindowRounding = 0;
    s.FrameRounding = 3;
    s.WindowBorderSize = 1;
    s.ItemSpacing = ImVec2(8, 5);
    s.WindowPadding = ImVec2(8, 6);
    s.Colors[ImGuiCol_WindowBg] = ImVec4(0.09f, 0.09f, 0.10f, 1);  // = kPanelBackground (draw_helpers.hpp)
}

}  // namespace lightlab::lab::ui
