// lightlab render SCENE.json -o OUT.png [--size WxH] [--term ambient|diffuse|specular|total]
//                [--impl explained|fast|student] [--variant NAME] [--passes N]
// A scene with `global` (docs/global.md) renders its total beyond the local model with the explained
// path: `passes` passes of the progressive estimator (E38), --passes overriding.
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "lightlab/errors.hpp"
#include "lightlab/global/progressive_render.hpp"
#include "lightlab/image_io.hpp"
#include "lightlab/render.hpp"
#include "scene_argument.hpp"

namespace lightlab::cli {

namespace {
int parsePasses(const std::string& option, const std::string& text) {
    std::size_t used = 0;
    long long n = 0;
    try {
        n = std::stoll(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || n < 1 || n > global::kMaxPasses)
        usageError(option, "'" + text + "' is not allowed, expected a whole number from 1 to " +
                               std::to_string(global::kMaxPasses));
    return int(n);
}

/// The global estimate's mean after the passes, through the scene's display step (E18, E19).
int renderGlobal(const Scene& scene, const std::string& out, int width, int height, int passes, Term term,
                 ShadingImpl impl) {
    if (term != Term::Total)
        usageError("--term",
                   "a scene with `global` renders its total only (the light beyond the local model has "
                   "no separate terms)");
    if (impl != ShadingImpl::Explained)
        usageError("--impl", "a scene with `global` is rendered by the explained path only");
    global::ProgressiveRender render(scene, *scene.global, width, height);
    render.addPasses(passes > 0 ? passes : scene.global->passes);
    writePng(out, width, height, toRgba8(scene, render.hits(), render.mean(), Term::Total));
    std::cout << "wrote " << out << " (" << width << "x" << height << ", global, " << render.passes() << " passes x "
              << scene.global->samples << " paths, " << render.hits().coveredPixels() << " covered pixels)\n";
    return 0;
}
}  // namespace

int renderCommand(const std::vector<std::string>& argv) {
    Arguments args(argv);
    auto out = args.take("-o");
    if (const auto longForm = args.take("--out"); longForm && !out) out = longForm;  // docs/global.md#headless
    const auto size = args.take("--size");
    const std::string termName = args.take("--term").value_or("total");
    const std::string implName = args.take("--impl").value_or("explained");
    const std::string variant = args.take("--variant").value_or("");
    const auto passesText = args.take("--passes");
    const auto files = args.positionals("render");
    if (files.size() != 1) usageError("SCENE", "render takes exactly one scene (a file or a preset name)");
    if (!out) usageError("-o", "is missing: render needs -o OUT.png");
    const auto term = parseTerm(termName);
    if (!term) usageError("--term", "'" + termName + "' is not a term, expected ambient, diffuse, specular or total");
    const auto impl = parseShadingImpl(implName);
    if (!impl) usageError("--impl", "'" + implName + "' is not an implementation, expected explained, fast or student");
    int width = 0, height = 0;
    if (size) parseSize("--size", *size, width, height);  // a malformed size fails before the scene is read
    int passes = 0;
    if (passesText) passes = parsePasses("--passes", *passesText);
    Scene scene = loadSceneArgument(files[0], variant);
    if (!size) width = scene.width, height = scene.height;
    if (passesText && !scene.global)
        throw InputError(scene.sourceFile, "global",
                         "--passes needs a scene with a `global` object (docs/global.md); this one has none");
    if (scene.global) return renderGlobal(scene, *out, width, height, passes, *term, *impl);
    const HitBuffer hits = traceHitBuffer(scene, width, height);
    const RenderedImage image = renderImage(scene, hits, *term, *impl);
    writePng(*out, width, height, image.rgba8);
    std::cout << "wrote " << *out << " (" << width << "x" << height << ", " << toString(*term) << ", "
              << toString(*impl) << ", " << hits.coveredPixels() << " covered pixels)\n";
    return 0;
}

}  // namespace lightlab::cli
