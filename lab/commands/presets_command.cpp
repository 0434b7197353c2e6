// lightlab presets [--lang en|de]: the lecture presets with a one-line description each.
#include <iomanip>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "lightlab/presets.hpp"

namespace lightlab::cli {

int presetsCommand(const std::vector<std::string>& argv) {
    Arguments args(argv);
    const std::string lang = args.take("--lang").value_or("en");
    if (lang != "en" && lang != "de") usageError("--lang", "'" + lang + "' is not a language, expected en or de");
    if (!args.positionals("presets").empty())
        usageError(args.positionals("presets")[0], "presets takes no file or name");
    for (const auto& preset : listPresets()) {
        std::cout << std::left << std::setw(26) << preset.name << " " << preset.title.get(lang);
        const std::string& description = preset.description.get(lang);
        if (!description.empty()) std::cout << ": " << description;
        std::cout << "\n";
    }
    return 0;
}

}  // namespace lightlab::cli
