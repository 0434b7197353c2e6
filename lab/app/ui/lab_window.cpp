#include "app/ui/lab_window.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <thread>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <SFML/Graphics/RenderWindow.hpp>
#include <SFML/Graphics/Texture.hpp>
#include <SFML/OpenGL.hpp>

#include "app/ui/app_context.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/imgui_sfml_adapter.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/preset_actions.hpp"
#include "app/ui/script_runner.hpp"
#include "app/ui/student_panel.hpp"
#include "app/ui/x_display.hpp"

namespace lightlab::lab {

namespace {
using Clock = std::chrono::steady_clock;

// Per-frame render budgets (ms). While the user drags, the images get what is left of a 28 ms frame
// (above 30 fps) after drawing the UI and swapping, which under llvmpipe grows with the window's
// pixels and the machine's load -- so the budget follows the measured overhead. When still, the
// refinement takes a fixed share so the UI stays responsive while the image sharpens.
constexpr double kTargetFrameMs = 28;
constexpr double kMinInteractiveBudgetMs = 3, kMaxInteractiveBudgetMs = 16;
constexpr double kRefineBudgetMs = 16;

/// When no preset can be found (no scenes/ folder): one ball and one light, so the lab still opens.
Scene fallbackScene() {
    Scene s;
    s.title = {"Built-in scene (no presets found; set $LIGHTLAB_SCENES)",
               "Eingebaute Szene (keine Presets gefunden; $LIGHTLAB_SCENES setzen)"};
    s.width = 640;
    s.height = 480;
    s.camera.position = {0, 0, 6};
    s.camera.fovDeg = 30;
    s.ambient = {0.05, 0.05, 0.05};
    Light key;
    key.name = "key";
    key.source = PointLight{{2, 2, 3}, {1, 1, 1}, {}};
    s.lights.push_back(key);
    SceneObject ball;
    ball.name = "ball";
    ball.shape = Sphere{};
    ball.material.diffuse = {0.7, 0.5, 0.4};
    ball.material.specular = {0.5, 0.5, 0.5};
    s.objects.push_back(ball);
    return s;
}

void openInitialScene(AppContext& ctx, const LabOptions& opt) {
    try {
        ctx.presets = listPresets();
    } catch (const std::exception& e) {
        std::cerr << "warning: " << e.what() << "\n";
    }
    bool ok = false;
    if (!opt.sceneFile.empty())
        ok = openFile(ctx, opt.sceneFile);
    else if (!opt.preset.empty())
        ok = openPresetNamed(ctx, opt.preset);
    if (!ok) {
        const std::string error = ctx.state.error;
        if (!error.empty()) std::cerr << "error: " << error << "\n";
        if (!ctx.presets.empty() && openPresetAt(ctx, 0)) {
        } else {
            ctx.state.scene = ctx.state.loaded = fallbackScene();
            ctx.state.revisions.geometryChanged();
        }
        ctx.state.error = error;  // shown in the banner: the lab runs, the message stays visible
    }
}

void buildUi(AppContext& ctx) {
    ctx.state.hover.reset();
    ctx.student.bannerRect = ctx.student.heatRect = {};  // set again by whatever draws them this frame
    ui::handleShortcuts(ctx);
    ctx.fonts.useZoom(ImGui::GetIO().DisplaySize);
    if (!ctx.state.presentation) ui::drawMenuBar(ctx);
    ctx.layout = computeLayout(ImGui::GetIO().DisplaySize, ctx.layout.menuHeight, ctx.state.presentation);
    ui::drawMainArea(ctx);
    if (!ctx.state.presentation) {
        ui::drawBottomPanel(ctx);
        ui::drawInspector(ctx);
        ui::drawCrossSection(ctx.state, ctx, ctx, ctx);  // the document, the view, the interaction, the services
    }
    if (const auto path = ui::drawFileDialogs(ctx.state, ctx, ctx)) openFile(ctx, *path);
    ui::drawHelpWindow(ctx, ctx);
    // The step index stays within the selected pin's steps (a pixel passed over by the mouse may
    // have fewer; currentStep() clamps for it without losing the pin's place).
    if (!ctx.inspectingHover()) {
        const auto steps = ui::currentSteps(ctx);
        ctx.state.step = steps.empty() ? 0 : std::clamp(ctx.state.step, 0, int(steps.size()) - 1);
    }
}

/// ImGui samples its font atlas for every rectangle and glyph; glyphs are drawn 1:1 on whole pixels,
/// so nearest filtering looks the same and is cheaper per pixel under llvmpipe.
void useNearestFilteringForFonts() {
    const auto texture = static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
    if (texture == 0) return;
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

bool saveWindow(sf::RenderWindow& window, const std::string& path) {
    sf::Texture capture;
    if (!capture.create(window.getSize().x, window.getSize().y)) return false;
    capture.update(window);
    return capture.copyToImage().saveToFile(path);
}
}  // namespace

int runLabWindow(const LabOptions& opt, std::vector<ScriptAction> script) {
    if (const auto problem = ui::xDisplayProblem()) {
        std::cerr << *problem << "\n";
        return 1;
    }
    const sf::VideoMode desktop = sf::VideoMode::getDesktopMode();
    const unsigned width = opt.windowWidth > 0 ? unsigned(opt.windowWidth) : std::min(1600u, desktop.width);
    const unsigned height = opt.windowHeight > 0 ? unsigned(opt.windowHeight) : std::min(900u, desktop.height);
    // Default context settings: a compatibility profile, which SFML's fixed-function drawing needs
    // (docs/design.md#lab: never ask for a Core profile).
    sf::RenderWindow window(sf::VideoMode(width, height), "LightLab", sf::Style::Default);
    window.setPosition({0, 0});  // SFML 2.5 places new windows half off-screen on a screen without WM
    window.setVerticalSyncEnabled(false);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; no imgui.ini next to the user's files
    ImGuiSfmlAdapter adapter(io);

    AppContext ctx;
    ctx.tr.setLang(opt.lang);
    ctx.fonts = ui::loadFonts(io);
    ui::applyStyle();
    if (!ImGui_ImplOpenGL3_Init("#version 130")) {
        std::cerr << "error: the OpenGL renderer of Dear ImGui could not start (is there an OpenGL 3 context?)\n";
        return 1;
    }
    ctx.state.presentation = opt.presentation;
    openInitialScene(ctx, opt);
    StudentSession::attach();
    if (opt.student && !ui::setStudentMode(ctx, true))
        std::cerr << "warning: --student: this lightlab was built without the student library (exercises/)\n";

    const bool scripted = !script.empty();
    ScriptRunner runner(std::move(script), opt.script,
                        [&window](const std::string& path) { return saveWindow(window, path); });
    const bool headless = scripted || opt.frames > 0;
    int exitCode = 0;
    auto last = Clock::now();
    const auto start = last;
    for (long frame = 0; window.isOpen(); ++frame) {
        const auto frameStart = Clock::now();
        sf::Event event;
        while (window.pollEvent(event)) {
            if (event.type == sf::Event::Closed) ctx.requestQuit = true;
            if (event.type == sf::Event::Resized)
                window.setView(sf::View(sf::FloatRect(0, 0, float(event.size.width), float(event.size.height))));
            adapter.handleEvent(event);
        }
        FramePlan plan;
        if (scripted) runner.beginFrame(ctx, plan);
        for (const auto& e : plan.events) adapter.handleEvent(e);
        // --frames N: the last frame is finished at full resolution and saved (after the script).
        const bool lastFrame = opt.frames > 0 && runner.finished() && frame >= opt.frames - 1;
        const bool complete = plan.complete || lastFrame;

        const float dt = std::chrono::duration<float>(frameStart - last).count();
        last = frameStart;
        ctx.timeSeconds = std::chrono::duration<double>(frameStart - start).count();
        // A frame that must show finished images (screenshot, state dump) is built twice: the first
        // pass tells which images the panels show and finishes them; the second draws them, with
        // every label (preview, refining) telling the truth.
        Clock::duration uiTime{};
        // A frame that must be complete has its student check before the UI is built, so both passes
        // lay the banner out with the same text.
        if (complete) ctx.student.update(ctx.state, true, true);
        for (int pass = complete ? 0 : 1; pass < 2; ++pass) {
            adapter.newFrame(window.getSize(), pass == 0 ? dt : 1e-4f);
            ImGui_ImplOpenGL3_NewFrame();
            if (frame == 0 && pass == (complete ? 0 : 1)) useNearestFilteringForFonts();  // the atlas exists now
            ImGui::NewFrame();
            const auto uiStart = Clock::now();
            buildUi(ctx);
            const auto imagesStart = Clock::now();
            uiTime = imagesStart - uiStart;
            ctx.frames.sessionUiMs += std::chrono::duration<double, std::milli>(imagesStart - uiStart).count();
            if (ctx.state.revisions.lighting != ctx.lastSeenLighting ||
                ctx.state.revisions.geometry != ctx.lastSeenGeometry) {
                ctx.lastChangeSeconds = ctx.timeSeconds;
                ctx.lastSeenLighting = ctx.state.revisions.lighting;
                ctx.lastSeenGeometry = ctx.state.revisions.geometry;
            }
            const double interactiveBudget =
                std::clamp(kTargetFrameMs - ctx.frames.overheadMs, kMinInteractiveBudgetMs, kMaxInteractiveBudgetMs);
            ctx.images.process(ctx.interacting(), ctx.interacting() ? interactiveBudget : kRefineBudgetMs, complete);
            ui::processGlobal(ctx, ctx.interacting(), ctx.interacting() ? interactiveBudget : kRefineBudgetMs,
                              complete);
            ui::updateDifferenceImage(ctx);
            // Student mode checks the whole image once everything shown is finished (it costs a full
            // student and reference render), or at once for a screenshot or state dump.
            ctx.student.update(ctx.state, !ctx.interacting() && ctx.images.allRefined(), complete);
            ctx.images.endFrame();
            ctx.frames.sessionImagesMs += std::chrono::duration<double, std::milli>(Clock::now() - imagesStart).count();
            if (pass == 0) ImGui::EndFrame();
        }
        const auto drawStart = Clock::now();
        ImGui::Render();

        window.clear(sf::Color(sf::Uint8(255 * ui::kPanelBackground[0]), sf::Uint8(255 * ui::kPanelBackground[1]),
                               sf::Uint8(255 * ui::kPanelBackground[2])));
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        window.resetGLStates();
        for (auto& hook : plan.afterRender) hook();
        if (lastFrame && !opt.screenshot.empty() && !saveWindow(window, opt.screenshot)) {
            std::cerr << "error: cannot write the screenshot " << opt.screenshot << "\n";
            exitCode = 1;
        }
        window.display();
        const double drawMs = std::chrono::duration<double, std::milli>(Clock::now() - drawStart).count();
        ctx.frames.sessionDrawMs += drawMs;
        if (!complete) ctx.frames.learnOverhead(drawMs + std::chrono::duration<double, std::milli>(uiTime).count());
        ctx.frames.add(std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count());

        if (ctx.requestQuit || lastFrame) window.close();
        if (!headless && window.isOpen()) {
            // Interactive and idle: about 60 frames per second is plenty; leave the cores to shading.
            const auto spent = Clock::now() - frameStart;
            if (spent < std::chrono::milliseconds(16) && ctx.images.allRefined())
                std::this_thread::sleep_for(std::chrono::milliseconds(16) - spent);
        }
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
    if (runner.failures() > 0) exitCode = 1;
    return exitCode;
}

}  // namespace lightlab::lab
