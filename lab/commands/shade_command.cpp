// lightlab shade SCENE.json --pixel X,Y
// lightlab shade SCENE.json --at X,Y,Z --normal X,Y,Z [--object NAME]
// Prints every vector and term of the explained double path as JSON (README.md, "The `lightlab` command").
#include <algorithm>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "lightlab/display.hpp"
#include "lightlab/errors.hpp"
#include "lightlab/global/global_json.hpp"
#include "lightlab/hit_buffer.hpp"
#include "lightlab/shade_explained.hpp"
#include "lightlab/shade_json.hpp"
#include "scene_argument.hpp"

namespace lightlab::cli {

namespace {
/// The paths of a headless render of the pixel (passes × samples), at most global::kMaxSamples.
int pathsOf(const global::GlobalSettings& s) {
    return int(std::min<long long>(global::kMaxSamples, (long long)s.passes * s.samples));
}
}  // namespace

int shadeCommand(const std::vector<std::string>& argv) {
    Arguments args(argv);
    const auto pixel = args.take("--pixel");
    const auto at = args.take("--at");
    const auto normal = args.take("--normal");
    const auto objectName = args.take("--object");
    const auto size = args.take("--size");
    const std::string variant = args.take("--variant").value_or("");
    const auto files = args.positionals("shade");
    if (files.size() != 1) usageError("SCENE", "shade takes exactly one scene (a file or a preset name)");
    if (pixel.has_value() == at.has_value())
        usageError("--pixel", "give either --pixel X,Y or --at X,Y,Z --normal X,Y,Z");
    if (at.has_value() != normal.has_value()) usageError(at ? "--normal" : "--at", "--at and --normal go together");
    const Scene scene = loadSceneArgument(files[0], variant);
    ShadeOrigin origin;
    SurfacePointT<double> point;
    if (pixel) {
        int width = scene.width, height = scene.height;
        if (size) parseSize("--size", *size, width, height);
        parsePixel("--pixel", *pixel, origin.pixelX, origin.pixelY);
        if (origin.pixelX < 0 || origin.pixelY < 0 || origin.pixelX >= width || origin.pixelY >= height)
            throw InputError(
                scene.sourceFile, "--pixel",
                "'" + *pixel + "' lies outside the " + std::to_string(width) + "x" + std::to_string(height) + " image");
        const PixelHit hit = tracePixel(scene, origin.pixelX, origin.pixelY, width, height);
        if (!hit.hit()) {
            const Color bg = applyDisplay(DisplayMode::Clamp, scene.background);
            std::cout << "{\n  \"pixel\": [" << origin.pixelX << ", " << origin.pixelY
                      << "],\n  \"hit\": false,\n  \"display\": [" << bg.r << ", " << bg.g << ", " << bg.b << "]\n}\n";
            return 0;
        }
        origin.object = hit.object;
        point = {hit.position, hit.normal, scene.objects[std::size_t(hit.object)].material};
    } else {
        point.x = parseTriple("--at", *at);
        point.n = parseTriple("--normal", *normal);
        if (!tryNormalize(point.n)) usageError("--normal", "'" + *normal + "' has no direction (length 0)");
        if (objectName) {
            origin.object = scene.findObject(*objectName);
            if (origin.object < 0)
                throw InputError(scene.sourceFile, "--object", "no object named '" + *objectName + "'");
        } else if (!scene.objects.empty()) {
            origin.object = 0;
        }
        if (origin.object >= 0) point.material = scene.objects[std::size_t(origin.object)].material;
    }
    const ShadeResult result = shadeExplained(scene, point);
    if (scene.global && pixel) {  // the terms beyond the local model (docs/global.md#shade)
        const global::GlobalSettings& settings = *scene.global;
        int width = scene.width, height = scene.height;
        if (size) parseSize("--size", *size, width, height);
        const global::GlobalPixel g =
            global::estimatePixel(scene, settings, origin.pixelX, origin.pixelY, pathsOf(settings), width, height);
        std::cout << global::shadeJsonWithGlobal(scene, result, origin, settings, g) << "\n";
        return 0;
    }
    std::cout << shadeResultToJson(scene, result, origin) << "\n";
    return 0;
}

}  // namespace lightlab::cli
