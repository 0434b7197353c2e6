#pragma once
/// \file imgui_sfml_adapter.hpp
/// SFML 2.5 window events -> Dear ImGui 1.86 input (there is no ImGui-SFML package in Debian).
/// ImGui 1.86 has the old input API (io.KeysDown, io.MouseDown) and no event queue, so a button that
/// is pressed and released within one frame would be lost; the adapter latches such presses until the
/// next newFrame() so ImGui sees them down for exactly one frame (unit-tested in tests/lab). The
/// modifiers ImGui sees with a latched key are the ones held when that key went down: Shift+3 pressed
/// and released within one frame is Shift+3, not 3 (the shortcuts open preset 13 on it).
#include <array>
#include <optional>

#include <SFML/System/Vector2.hpp>
#include <SFML/Window/Event.hpp>
#include <SFML/Window/Keyboard.hpp>

struct ImGuiIO;

namespace lightlab::lab {

class ImGuiSfmlAdapter {
public:
    /// Sets io.KeyMap (ImGui's keys to SFML key codes) and the backend name.
    explicit ImGuiSfmlAdapter(ImGuiIO& io);

    /// Feed one SFML event. Returns true when it was an input event ImGui cares about.
    bool handleEvent(const sf::Event& event);

    /// Before ImGui::NewFrame(): display size, delta time, and the mouse/key state of this frame.
    void newFrame(sf::Vector2u windowSize, float deltaSeconds);

    /// Whether the window has focus (ImGui ignores nothing either way; the lab pauses refinement).
    bool focused() const { return focused_; }

private:
    static constexpr int kMouseButtons = 3;
    static constexpr int kKeys = sf::Keyboard::KeyCount;
    ImGuiIO& io_;
    std::array<bool, kMouseButtons> mouseHeld_{};     // current physical state
    std::array<bool, kMouseButtons> mouseLatched_{};  // pressed since the last frame
    std::array<bool, kKeys> keyHeld_{};
    std::array<bool, kKeys> keyLatched_{};
    struct Modifiers {
        bool ctrl = false, shift = false, alt = false, super = false;
    };
    Modifiers held_;                        // as of the last key event
    std::optional<Modifiers> pressedWith_;  // at the last non-modifier key press since the last frame
    sf::Vector2i mousePosition_{-1, -1};
    bool mouseInside_ = true;
    float wheel_ = 0, wheelH_ = 0;
    bool focused_ = true;
};

}  // namespace lightlab::lab
