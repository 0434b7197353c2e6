#include "app/ui/preset_actions.hpp"

#include "app/state/scene_session.hpp"

namespace lightlab::lab {

namespace {
/// After a new file: its images are new (variants are keyed by generation); the Phong table preset
/// shows its table (in presentation mode as the main view).
void afterOpen(AppContext& ctx) {
    ++ctx.sceneGeneration;
    ctx.filePath = ctx.state.scenePath;
    ctx.state.status.clear();
    const bool table = ctx.state.presetName == "phong-table";
    if (table) {
        ctx.bottomTab = BottomTab::Table;
        ctx.bottomTabForced = true;
    }
    if (ctx.state.presentation)
        ctx.mainView = table ? MainView::TermTable : MainView::Scene3D;
    else if (ctx.mainView != MainView::Scene3D && ctx.state.loaded.variants.empty())
        ctx.mainView = MainView::Scene3D;
}
}  // namespace

bool openPresetNamed(AppContext& ctx, const std::string& name) {
    if (!openPreset(ctx.state, name)) return false;
    // Use the name without the order prefix, as `lightlab presets` lists it.
    for (const auto& p : ctx.presets)
        if (p.path == ctx.state.scenePath) ctx.state.presetName = p.name;
    afterOpen(ctx);
    return true;
}

bool openPresetAt(AppContext& ctx, int index) {
    if (index < 0 || index >= int(ctx.presets.size())) return false;
    if (!openSceneFile(ctx.state, ctx.presets[std::size_t(index)].path, ctx.presets[std::size_t(index)].name))
        return false;
    afterOpen(ctx);
    return true;
}

bool openFile(AppContext& ctx, const std::string& path) {
    std::string preset;
    for (const auto& p : ctx.presets)
        if (p.path == path) preset = p.name;
    if (!openSceneFile(ctx.state, path, preset)) return false;
    afterOpen(ctx);
    return true;
}

int presetIndexOf(const std::vector<PresetInfo>& presets, const std::string& name) {
    for (int i = 0; i < int(presets.size()); ++i)
        if (presets[std::size_t(i)].name == name) return i;
    return -1;
}

int currentPresetIndex(const AppContext& ctx) { return presetIndexOf(ctx.presets, ctx.state.presetName); }

void stepPreset(AppContext& ctx, int delta) {
    const int n = int(ctx.presets.size());
    if (n == 0) return;
    const int current = currentPresetIndex(ctx);
    const int next = current < 0 ? (delta > 0 ? 0 : n - 1) : ((current + delta) % n + n) % n;
    openPresetAt(ctx, next);
}

void stepVariant(AppContext& ctx, int delta) {
    const int n = int(ctx.state.loaded.variants.size());
    if (n == 0) return;
    // -1 (base), 0 .. n-1, wrapping.
    const int next = ((ctx.state.variant + 1 + delta) % (n + 1) + (n + 1)) % (n + 1) - 1;
    selectVariant(ctx.state, next);
}

}  // namespace lightlab::lab
