#include "app/state/lab_options.hpp"

#include <charconv>

#include "lightlab/errors.hpp"

namespace lightlab::lab {

namespace {
int positiveInt(const std::string& option, const std::string& text) {
    int v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v <= 0)
        throw InputError("command line", option, "'" + text + "' is not a positive whole number");
    return v;
}
}  // namespace

LabOptions parseLabOptions(const std::vector<std::string>& args) {
    LabOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw InputError("command line", a, "needs a value");
            return args[++i];
        };
        if (a == "--preset")
            o.preset = value();
        else if (a == "--scene")
            o.sceneFile = value();
        else if (a == "--lang") {
            const std::string& v = value();
            const auto lang = parseLang(v);
            if (!lang) throw InputError("command line", "--lang", "'" + v + "' is not a language, expected en or de");
            o.lang = *lang;
        } else if (a == "--screenshot")
            o.screenshot = value();
        else if (a == "--frames")
            o.frames = positiveInt("--frames", value());
        else if (a == "--script")
            o.script = value();
        else if (a == "--window") {
            const std::string& v = value();
            const auto x = v.find('x');
            if (x == std::string::npos)
                throw InputError("command line", "--window", "'" + v + "' is not WxH, e.g. 1024x768");
            o.windowWidth = positiveInt("--window", v.substr(0, x));
            o.windowHeight = positiveInt("--window", v.substr(x + 1));
        } else if (a == "--presentation")
            o.presentation = true;
        else if (a == "--student")
            o.student = true;
        else
            throw InputError("command line", a,
                             "is not an option of the lab, expected --preset, --scene, --lang, --screenshot, "
                             "--frames, --script, --window, --presentation or --student (see `lightlab help`)");
    }
    if (!o.preset.empty() && !o.sceneFile.empty())
        throw InputError("command line", "--scene", "give either --preset or --scene, not both");
    if (!o.screenshot.empty() && o.frames < 0 && o.script.empty()) o.frames = 5;
    return o;
}

}  // namespace lightlab::lab
