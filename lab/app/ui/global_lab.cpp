// The lab beyond the local model (docs/lab.md#beyond-the-local-model): the switch, the progressive
// global images of the 3D view and the comparison, the inspected pixel's estimate and the fitted
// ambient term. The numbers are core's (lightlab/global); this file asks for them and shows them.
#include "app/ui/global_lab.hpp"

#include <algorithm>
#include <stdexcept>

#include "app/state/scene_session.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/view3d_overlays.hpp"
#include "app/views/global_steps.hpp"
#include "app/views/image_ops.hpp"
#include "app/views/inspection.hpp"

namespace lightlab::lab::ui {

namespace {
using Json = nlohmann::ordered_json;

std::uint64_t mixKey(std::initializer_list<std::uint64_t> parts) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the parts' bytes
    for (std::uint64_t p : parts)
        for (int b = 0; b < 8; ++b) {
            h ^= (p >> (8 * b)) & 0xffu;
            h *= 1099511628211ull;
        }
    return h;
}

/// What a comparison side (-1: the scene as edited, k: variant k) or the 3D view is rendered from.
std::uint64_t sideKey(const AppContext& ctx, int side) {
    if (side >= 0) return mixKey({ctx.sceneGeneration, 2, std::uint64_t(side)});
    return mixKey({ctx.sceneGeneration, 1, ctx.state.revisions.lighting, ctx.state.revisions.geometry,
                   std::uint64_t(ctx.state.variant + 1)});
}

GlobalManagedImage& requestGlobal(AppContext& ctx, const std::string& name, const Scene& scene, int w, int h,
                                  std::uint64_t key) {
    GlobalManagedImage& m = ctx.global.images[name];
    m.request.scene = &scene;
    m.request.settings = labGlobalSettings(scene);
    m.request.width = w;
    m.request.height = h;
    m.request.key = key;
    m.request.targetPasses = ctx.global.completePasses > 0 ? ctx.global.completePasses : m.request.settings.passes;
    m.requested = true;
    return m;
}

std::string passesText(const AppContext& ctx, const GlobalImage& image) {
    std::string s = format(ctx.tr("global.passes"), {std::to_string(image.passes())});
    if (image.scale() > 1) {
        s += ' ';
        s += format(ctx.tr("global.preview"), {std::to_string(image.scale())});
    }
    return s;
}

Json colorJson(const Color& c) { return Json::array({c.r, c.g, c.b}); }

/// The 3D view's global image, if the switch is on and it was asked for this frame.
const GlobalManagedImage* mainImage(const AppContext& ctx) {
    auto it = ctx.global.images.find("main");
    return it == ctx.global.images.end() ? nullptr : &it->second;
}

void updatePixel(AppContext& ctx) {
    GlobalLab& g = ctx.global;
    const Pin* pin = ctx.inspected();
    if (!g.on || !pin || !pin->hit.hit()) {
        g.pixel.reset();
        return;
    }
    const std::uint64_t key =
        mixKey({sideKey(ctx, -1), std::uint64_t(pin->px), std::uint64_t(pin->py), std::uint64_t(g.pixelSamples)});
    if (g.pixel && g.pixel->key == key) return;
    GlobalPixelShown shown;
    shown.px = pin->px;
    shown.py = pin->py;
    shown.key = key;
    shown.value =
        global::estimatePixel(ctx.state.scene, labGlobalSettings(ctx.state.scene), pin->px, pin->py, g.pixelSamples);
    g.pixel = shown;
}

/// The fitted ambient of the 3D view's image: refitted at 1, 2, 4, 8, ... passes and when finished
/// (each fit renders the local image once).
void updateFit(AppContext& ctx) {
    GlobalLab& g = ctx.global;
    const GlobalManagedImage* m = mainImage(ctx);
    if (!g.on || !m || !m->requested || m->image.scale() != 1 || m->image.passes() == 0) {
        if (!g.on) g.fit.reset();
        return;
    }
    if (m->image.version() == g.fitVersion) return;
    const int passes = m->image.passes();
    const bool powerOfTwo = (passes & (passes - 1)) == 0;
    if (!powerOfTwo && !m->image.finished() && g.fit) return;
    Scene local = *m->image.renderedScene();
    local.global.reset();
    g.fit = global::fitAmbient(local, m->image.linear());
    g.fitVersion = m->image.version();
}

void updateComparisonDifference(AppContext& ctx, const std::vector<Color>* a, const std::vector<Color>* b,
                                std::uint64_t versionA, std::uint64_t versionB, int w, int h) {
    GlobalLab& g = ctx.global;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    ctx.compareReady = a && b && a->size() == n && b->size() == n;
    if (!ctx.compareReady) return;
    const float gain = ctx.state.compare.gain;
    if (versionA == g.diffVersionA && versionB == g.diffVersionB && gain == g.diffGain && g.diffTexture.valid()) return;
    const DifferenceImage d = differenceImage(*a, *b, gain);
    g.diffTexture.upload(w, h, d.rgba);
    ctx.compareMaxDiff = d.maxDifference;
    ctx.compareMeanDiff = d.meanDifference;
    g.diffVersionA = versionA;
    g.diffVersionB = versionB;
    g.diffGain = gain;
}
}  // namespace

namespace {
float switchWidth(const AppContext& ctx) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
           ImGui::CalcTextSize(ctx.tr("global.switch")).x;
}

/// Whether the switch goes on a line of its own below the overlay switches (which start 6 pixels in),
/// because it does not fit after them.
bool switchOnOwnLine(const AppContext& ctx, float lineWidth) {
    return 6 + overlaySwitchesWidth(ctx) + switchWidth(ctx) + 4 > lineWidth;
}
}  // namespace

float globalSwitchExtraHeight(const AppContext& ctx, float lineWidth) {
    return switchOnOwnLine(ctx, lineWidth) ? ImGui::GetFrameHeightWithSpacing() : 0.0f;
}

void drawGlobalSwitch(AppContext& ctx, float lineWidth) {
    if (switchOnOwnLine(ctx, lineWidth)) {
        ImGui::NewLine();
        ImGui::SetCursorPosX(ImGui::GetCursorPosX() + 6);
    }
    ImGui::Checkbox(ctx.tr("global.switch"), &ctx.global.on);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ctx.tr("global.switch_tip"));
}

bool drawGlobalView(AppContext& ctx, const Rect& image) {
    GlobalLab& g = ctx.global;
    if (g.openedGeneration != ctx.sceneGeneration) {
        // A file with a `global` object opens beyond the local model: that is what it is about.
        g.on = ctx.state.scene.global.has_value();
        g.openedGeneration = ctx.sceneGeneration;
        g.fit.reset();
        g.pixel.reset();
    }
    if (!g.on) return false;
    GlobalManagedImage& m =
        requestGlobal(ctx, "main", ctx.state.scene, ctx.view.renderWidth, ctx.view.renderHeight, sideKey(ctx, -1));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (m.texture.valid())
        dl->AddImage(m.texture.id(), image.min, image.max());
    else
        dl->AddRectFilled(image.min, image.max(), IM_COL32(20, 20, 24, 255));
    return true;
}

/// The caption over the global image (passes, standard error, the fitted ambient): in the first
/// corner of the visible image that nothing in `taken` uses (pins, markers, arrows, the inset), its
/// box then added to `taken`. Where no corner has room for it all, its first line alone; where none
/// has room for that, it is left out (the state dump's `global.view` holds the same figures).
void drawGlobalCaption(AppContext& ctx, const Rect& image, std::vector<ScreenBox>& taken) {
    const GlobalLab& g = ctx.global;
    const GlobalManagedImage* m = mainImage(ctx);
    if (!g.on || !m) return;
    std::string first = ctx.tr("global.caption");
    first += ": ";
    first += passesText(ctx, m->image);
    if (m->image.passes() >= 2) {
        first += ", ";
        first += format(ctx.tr("global.std_error"), {num(m->image.meanStandardError())});
    }
    std::string text = first;
    if (g.fit) {
        text += '\n';
        text += format(ctx.tr("global.fit"),
                       {rgbText(g.fit->ambient), num(g.fit->rmsError), num(g.fit->rmsErrorWithoutAmbient)});
    }
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 clipMin = dl->GetClipRectMin(), clipMax = dl->GetClipRectMax();
    const ScreenBox bounds{{std::max(image.min.x, clipMin.x), std::max(image.min.y, clipMin.y)},
                           {std::min(image.max().x, clipMax.x), std::min(image.max().y, clipMax.y)}};
    for (const std::string& candidate : {text, first}) {
        // Broken at spaces only, so that no number is split.
        const std::string wrapped = wrappedAtSpaces(candidate, bounds.max.x - bounds.min.x - 20);
        const ImVec2 size = ImGui::CalcTextSize(wrapped.c_str());
        const auto corners = cornerBoxes(bounds, {size.x, size.y}, 6, {3, 2},
                                         {Corner::BottomLeft, Corner::BottomRight, Corner::TopLeft, Corner::TopRight});
        if (const int i = firstFreeBox(corners, taken, bounds); i >= 0) {
            const ScreenBox& box = corners[std::size_t(i)];
            drawLabel(dl, ImVec2(box.min.x + 3, box.min.y + 2), IM_COL32(190, 230, 255, 255), wrapped);
            taken.push_back(box);
            return;
        }
    }
}

bool drawGlobalComparison(AppContext& ctx, ImVec2 box, int w, int h) {
    LabState& st = ctx.state;
    const CompareSelection& sel = st.compare;
    const Scene& sceneA = compareScene(st, sel.a);
    const Scene& sceneB = compareScene(st, sel.b);
    ctx.global.comparing = sceneA.global.has_value() || sceneB.global.has_value();
    if (!ctx.global.comparing) return false;

    struct Side {
        const std::vector<Color>* linear = nullptr;
        std::uint64_t version = 0;
    };
    auto side = [&](int which, const Scene& scene, const char* name, const std::string& label) {
        Side s;
        ImGui::BeginGroup();
        if (scene.global) {
            GlobalManagedImage& m = requestGlobal(ctx, name, scene, w, h, sideKey(ctx, which));
            textWrappedAtSpaces(label, box.x);
            const ImVec2 cursor = ImGui::GetCursorScreenPos();
            const Rect drawn = fitImage({cursor, box}, scene.width, scene.height);
            if (m.texture.valid())
                ImGui::GetWindowDrawList()->AddImage(m.texture.id(), drawn.min, drawn.max());
            else
                ImGui::GetWindowDrawList()->AddRectFilled(drawn.min, drawn.max(), IM_COL32(30, 30, 34, 255));
            // Its passes inside the image, so that the row of three keeps its width.
            // Wrapped within the image, its last line at the image's bottom edge; where the image is
            // too small to hold it (the bottom panel at 1024×768), in the image's tooltip.
            const std::string passes = passesText(ctx, m.image);
            const float passesHeight = ImGui::CalcTextSize(passes.c_str(), nullptr, false, drawn.size.x - 8).y;
            const bool passesFit = passesHeight <= drawn.size.y * 0.5f;
            if (passesFit)
                drawLabel(ImGui::GetWindowDrawList(), ImVec2(drawn.min.x + 4, drawn.max().y - passesHeight - 4),
                          IM_COL32(190, 230, 255, 255), passes, drawn.size.x - 8);
            ImGui::Dummy(box);
            if (!passesFit && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", passes.c_str());
            if (m.image.scale() == 1 && m.image.passes() > 0 && m.image.width() == w && m.image.height() == h) {
                s.linear = &m.image.linear();
                s.version = m.image.version();
            }
        } else {
            textWrappedAtSpaces(label, box.x);
            RenderRequest r = which < 0 ? sceneRequest(ctx.state, ctx, w, h, Term::Total)
                                        : variantRequest(ctx, scene, w, h, Term::Total);
            r.falseColour = false;
            r.impl.reset();  // both sides from core, also in student mode
            ManagedImage& m = ctx.images.request(name, r, 20);
            drawBankImage(m, box, scene.width, scene.height);
            if (m.image.refined() && m.image.matches(m.request)) {
                s.linear = &m.image.linear();
                s.version = m.image.version();
            }
        }
        ImGui::EndGroup();
        return s;
    };
    const Side a = side(sel.a, sceneA, "compare.global.a", "A: " + variantLabel(st, sel.a, ctx.tr));
    ImGui::SameLine();
    const Side b = side(sel.b, sceneB, "compare.global.b", "B: " + variantLabel(st, sel.b, ctx.tr));
    ImGui::SameLine();
    updateComparisonDifference(ctx, a.linear, b.linear, a.version, b.version, w, h);
    ctx.overlays.differenceShown = DifferenceStage::Linear;
    ImGui::BeginGroup();
    textWrappedAtSpaces(format(ctx.tr("compare.difference_linear"), {numShort(sel.gain)}), box.x);
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const Rect drawn = fitImage({cursor, box}, sceneA.width, sceneA.height);
    if (ctx.compareReady && ctx.global.diffTexture.valid())
        ImGui::GetWindowDrawList()->AddImage(ctx.global.diffTexture.id(), drawn.min, drawn.max());
    else
        ImGui::GetWindowDrawList()->AddRectFilled(drawn.min, drawn.max(), IM_COL32(30, 30, 34, 255));
    ImGui::Dummy(box);
    ImGui::EndGroup();
    if (ctx.compareReady)
        textWrappedAtSpaces(
            format(ctx.tr("compare.stats_linear"), {num(ctx.compareMaxDiff), num(ctx.compareMeanDiff)}));
    else
        ImGui::TextDisabled("%s", ctx.tr("compare.rendering"));
    return true;
}

void processGlobal(AppContext& ctx, bool interacting, double budgetMs, bool complete) {
    GlobalLab& g = ctx.global;
    int requested = 0;
    for (auto& [name, m] : g.images) requested += m.requested ? 1 : 0;
    for (auto& [name, m] : g.images) {
        if (!m.requested) continue;
        // The 3D view first; the comparison's sides share what a frame allows.
        const double budget = name == "main" ? budgetMs : budgetMs / std::max(1, requested);
        if (m.image.update(m.request, interacting, budget, complete) || (!m.texture.valid() && m.image.width() > 0))
            m.texture.upload(m.image.width(), m.image.height(), m.image.rgba());
    }
    updatePixel(ctx);
    updateFit(ctx);
    for (auto& [name, m] : g.images) m.requested = false;
}

void drawGlobalValues(const AppContext& ctx) {
    const GlobalLab& g = ctx.global;
    const Pin* pin = ctx.inspected();
    if (!g.on || !g.pixel || !pin || g.pixel->px != pin->px || g.pixel->py != pin->py) return;
    const global::GlobalPixel& p = g.pixel->value;
    const Scene& scene = ctx.state.scene;
    ImGui::TextColored(ImVec4(0.75f, 0.9f, 1, 1), "%s", ctx.tr("global.values_heading"));
    for (std::size_t j = 0; j < p.visibility.size() && j < scene.lights.size(); ++j)
        textWrappedAtSpaces(format(ctx.tr("global.visibility_row"), {scene.lights[j].name, num(p.visibility[j])}));
    textWrappedAtSpaces(format(ctx.tr("global.direct_row"), {rgbText(p.direct), rgbText(p.directShadowed)}));
    textWrappedAtSpaces(format(ctx.tr("global.indirect_row"),
                               {rgbText(p.indirect), rgbText(p.indirectStdError), std::to_string(p.samples)})
                            .c_str());
    textWrappedAtSpaces(format(ctx.tr("global.ambient_row"), {rgbText(p.ambient)}));
    if (const auto local = inspectPin(scene, *pin)) {
        textWrappedAtSpaces(format(ctx.tr("global.total_row"), {rgbText(p.total), rgbText(local->total)}));
    }
    ImGui::Separator();
}

void addGlobalSteps(const LabState& st, const ViewState& view, const Translator& tr, std::vector<Step>& steps) {
    const GlobalLab& g = view.global;
    const Pin* pin = inspectedPin(st, view);
    if (!g.on || !g.pixel || !pin || g.pixel->px != pin->px || g.pixel->py != pin->py) return;
    const auto local = inspectPin(st.scene, *pin);
    if (!local) return;
    for (Step& s : globalSteps(st.scene, *local, g.pixel->value, labGlobalSettings(st.scene), tr))
        steps.push_back(std::move(s));
}

Json globalDump(const AppContext& ctx) {
    const GlobalLab& g = ctx.global;
    Json j;
    j["on"] = g.on;
    const global::GlobalSettings s = labGlobalSettings(ctx.state.scene);
    j["settings"] = {{"from_scene", ctx.state.scene.global.has_value()},
                     {"shadows", s.shadows},
                     {"bounces", s.bounces},
                     {"samples", s.samples},
                     {"ambient", s.ambient}};
    j["target_passes"] = g.completePasses > 0 ? g.completePasses : s.passes;
    auto imageJson = [](const GlobalManagedImage& m) {
        return Json{{"passes", m.image.passes()},
                    {"scale", m.image.scale()},
                    {"finished", m.image.finished()},
                    {"size", Json::array({m.image.width(), m.image.height()})},
                    {"mean_std_error", m.image.meanStandardError()},
                    {"pass_ms", m.image.passMilliseconds()}};
    };
    const GlobalManagedImage* main = mainImage(ctx);
    j["view"] = g.on && main ? imageJson(*main) : Json(nullptr);
    if (g.pixel) {
        const global::GlobalPixel& p = g.pixel->value;
        Json pj;
        pj["pixel"] = Json::array({g.pixel->px, g.pixel->py});
        pj["visibility"] = p.visibility;
        pj["direct"] = colorJson(p.direct);
        pj["direct_shadowed"] = colorJson(p.directShadowed);
        pj["indirect"] = colorJson(p.indirect);
        pj["indirect_std_error"] = colorJson(p.indirectStdError);
        pj["ambient"] = colorJson(p.ambient);
        pj["total"] = colorJson(p.total);
        pj["total_std_error"] = colorJson(p.totalStdError);
        pj["samples"] = p.samples;
        if (const Pin* pin = ctx.inspected())
            if (const auto local = inspectPin(ctx.state.scene, *pin)) {
                pj["local_total"] = colorJson(local->total);
            }
        j["pixel"] = pj;
    } else {
        j["pixel"] = nullptr;
    }
    j["fit"] = g.fit ? Json{{"ambient", colorJson(g.fit->ambient)},
                            {"rms_error", g.fit->rmsError},
                            {"rms_error_without_ambient", g.fit->rmsErrorWithoutAmbient},
                            {"pixels", g.fit->pixels}}
                     : Json(nullptr);
    Json cj;
    cj["active"] = g.comparing;
    for (const char* side : {"a", "b"}) {
        auto it = g.images.find(std::string("compare.global.") + side);
        cj[side] = g.comparing && it != g.images.end() ? imageJson(it->second) : Json(nullptr);
    }
    j["compare"] = cj;
    return j;
}

void globalAction(AppContext& ctx, const nlohmann::json& args) {
    GlobalLab& g = ctx.global;
    if (args.contains("on")) {
        if (!args["on"].is_boolean()) throw std::invalid_argument("\"on\" must be true or false");
        g.on = args["on"].get<bool>();
        g.openedGeneration = ctx.sceneGeneration;  // the script's choice holds for this file
    }
    auto count = [&](const char* field, int& into, int most) {
        if (!args.contains(field)) return;
        const auto& v = args[field];
        if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > most)
            throw std::invalid_argument(std::string("\"") + field + "\" must be a whole number in 1…" +
                                        std::to_string(most) + ", not " + v.dump());
        into = v.get<int>();
    };
    count("passes", g.completePasses, 4096);
    count("pixel_samples", g.pixelSamples, 1 << 20);
}

}  // namespace lightlab::lab::ui
