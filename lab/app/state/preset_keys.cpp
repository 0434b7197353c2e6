#include "app/state/preset_keys.hpp"

#include <algorithm>

namespace lightlab::lab {

int presetIndexForKey(int digit, bool shift) {
    if (digit < 0 || digit > 9) return -1;
    if (shift) return digit == 0 ? -1 : 9 + digit;
    return digit == 0 ? 9 : digit - 1;
}

std::string presetKeyName(int index, const Translator& tr) {
    if (index < 0 || index >= kPresetKeyCount) return "";
    if (index < 9) return std::to_string(index + 1);
    if (index == 9) return "0";
    return std::string(tr("key.shift")) + "+" + std::to_string(index - 9);
}

namespace {
/// "1, 2, 3: presets 1 to 3": every key named, so a reader finds the one they look for.
std::string keyGroup(int first, int last, const Translator& tr) {
    std::string keys;
    for (int i = first; i <= last; ++i) keys += (i == first ? "" : ", ") + presetKeyName(i, tr);
    return format(tr("help.preset_keys"), {keys, std::to_string(first + 1), std::to_string(last + 1)});
}
}  // namespace

std::string presetKeysHelp(int count, const Translator& tr) {
    const int plain = std::min(count, 10), withShift = std::clamp(count - 10, 0, kPresetKeyCount - 10);
    std::string s;
    if (plain > 0) s = keyGroup(0, plain - 1, tr);
    if (withShift > 0) s += "   " + keyGroup(10, 9 + withShift, tr);
    if (count > kPresetKeyCount)
        s += "   " + format(tr("help.preset_menu_only"), {std::to_string(kPresetKeyCount + 1), std::to_string(count)});
    return s;
}

}  // namespace lightlab::lab
