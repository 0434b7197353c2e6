// lightlab render SCENE.json -o OUT.png [--size WxH] [--term ambient|diffuse|specular|total]
//                [--impl explained|fast|student] [--variant NAME]
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "lightlab/errors.hpp"
#include "lightlab/image_io.hpp"
#include "lightlab/render.hpp"
#include "scene_argument.hpp"

namespace lightlab::cli {

int renderCommand(const std::vector<std::string>& argv) {
    Arguments args(argv);
    const auto out = args.take("-o");
    const auto size = args.take("--size");
    const std::string termName = args.take("--term").value_or("total");
    const std::string implName = args.take("--impl").value_or("explained");
    const std::string variant = args.take("--variant").value_or("");
    const auto files = args.positionals("render");
    if (files.size() != 1) usageError("SCENE", "render takes exactly one scene (a file or a preset name)");
    if (!out) usageError("-o", "is missing: render needs -o OUT.png");
    const auto term = parseTerm(termName);
    if (!term) usageError("--term", "'" + termName + "' is not a term, expected ambient, diffuse, specular or total");
    const auto impl = parseShadingImpl(implName);
    if (!impl) usageError("--impl", "'" + implName + "' is not an implementation, expected explained, fast or student");
    int width = 0, height = 0;
    if (size) parseSize("--size", *size, width, height);  // a malformed size fails before the scene is read
    Scene scene = loadSceneArgument(files[0], variant);
    if (!size) width = scene.width, height = scene.height;
    const HitBuffer hits = traceHitBuffer(scene, width, height);
    const RenderedImage image = renderImage(scene, hits, *term, *impl);
    writePng(*out, width, height, image.rgba8);
    std::cout << "wrote " << *out << " (" << width << "x" << height << ", " << toString(*term) << ", "
              << toString(*impl) << ", " << hits.coveredPixels() << " covered pixels)\n";
    return 0;
}

}  // namespace lightlab::cli
