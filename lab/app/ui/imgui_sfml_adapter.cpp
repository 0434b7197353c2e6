#include "app/ui/imgui_sfml_adapter.hpp"

#include <imgui.h>

namespace lightlab::lab {

namespace {
bool isModifier(sf::Keyboard::Key k) {
    using K = sf::Keyboard;
    return k == K::LShift || k == K::RShift || k == K::LControl || k == K::RControl || k == K::LAlt || k == K::RAlt ||
           k == K::LSystem || k == K::RSystem;
}
}  // namespace

ImGuiSfmlAdapter::ImGuiSfmlAdapter(ImGuiIO& io) : io_(io) {
    io_.BackendPlatformName = "lightlab_sfml_adapter";
    using K = sf::Keyboard;
    io_.KeyMap[ImGuiKey_Tab] = K::Tab;
    io_.KeyMap[ImGuiKey_LeftArrow] = K::Left;
    io_.KeyMap[ImGuiKey_RightArrow] = K::Right;
    io_.KeyMap[ImGuiKey_UpArrow] = K::Up;
    io_.KeyMap[ImGuiKey_DownArrow] = K::Down;
    io_.KeyMap[ImGuiKey_PageUp] = K::PageUp;
    io_.KeyMap[ImGuiKey_PageDown] = K::PageDown;
    io_.KeyMap[ImGuiKey_Home] = K::Home;
    io_.KeyMap[ImGuiKey_End] = K::End;
    io_.KeyMap[ImGuiKey_Insert] = K::Insert;
    io_.KeyMap[ImGuiKey_Delete] = K::Delete;
    io_.KeyMap[ImGuiKey_Backspace] = K::BackSpace;
    io_.KeyMap[ImGuiKey_Space] = K::Space;
    io_.KeyMap[ImGuiKey_Enter] = K::Return;
    io_.KeyMap[ImGuiKey_Escape] = K::Escape;
    io_.KeyMap[ImGuiKey_KeyPadEnter] = K::Return;
    io_.KeyMap[ImGuiKey_A] = K::A;
    io_.KeyMap[ImGuiKey_C] = K::C;
    io_.KeyMap[ImGuiKey_V] = K::V;
    io_.KeyMap[ImGuiKey_X] = K::X;
    io_.KeyMap[ImGuiKey_Y] = K::Y;
    io_.KeyMap[ImGuiKey_Z] = K::Z;
}

bool ImGuiSfmlAdapter::handleEvent(const sf::Event& event) {
    switch (event.type) {
        case sf::Event::MouseMoved:
            mousePosition_ = {event.mouseMove.x, event.mouseMove.y};
            mouseInside_ = true;
            return true;
        case sf::Event::MouseButtonPressed:
        case sf::Event::MouseButtonReleased: {
            // SFML's Left, Right, Middle are 0, 1, 2: the order of ImGui's MouseDown[].
            const int b = int(event.mouseButton.button);
            if (b < 0 || b >= kMouseButtons) return false;
            mousePosition_ = {event.mouseButton.x, event.mouseButton.y};
            const bool down = event.type == sf::Event::MouseButtonPressed;
            mouseHeld_[std::size_t(b)] = down;
            if (down) mouseLatched_[std::size_t(b)] = true;
            return true;
        }
        case sf::Event::MouseWheelScrolled:
            if (event.mouseWheelScroll.wheel == sf::Mouse::VerticalWheel)
                wheel_ += event.mouseWheelScroll.delta;
            else
                wheelH_ += event.mouseWheelScroll.delta;
            return true;
        case sf::Event::MouseLeft: mouseInside_ = false; return true;
        case sf::Event::MouseEntered: mouseInside_ = true; return true;
        case sf::Event::KeyPressed:
        case sf::Event::KeyReleased: {
            const int code = int(event.key.code);
            const bool down = event.type == sf::Event::KeyPressed;
            if (code >= 0 && code < kKeys) {
                keyHeld_[std::size_t(code)] = down;
                if (down) keyLatched_[std::size_t(code)] = true;
            }
            held_ = {event.key.control, event.key.shift, event.key.alt, event.key.system};
            if (down && !isModifier(event.key.code)) pressedWith_ = held_;
            return true;
        }
        case sf::Event::TextEntered:
            // Control characters (below 32, and DEL) arrive as key events instead.
            if (event.text.unicode >= 32 && event.text.unicode != 127) io_.AddInputCharacter(event.text.unicode);
            return true;
        case sf::Event::GainedFocus:
            focused_ = true;
            io_.AddFocusEvent(true);
            return false;
        case sf::Event::LostFocus:
            focused_ = false;
            io_.AddFocusEvent(false);
            // A button held while focus left would otherwise stay down forever.
            mouseHeld_.fill(false);
            keyHeld_.fill(false);
            held_ = {};
            return false;
        default: return false;
    }
}

void ImGuiSfmlAdapter::newFrame(sf::Vector2u windowSize, float deltaSeconds) {
    io_.DisplaySize = ImVec2(float(windowSize.x), float(windowSize.y));
    io_.DisplayFramebufferScale = ImVec2(1, 1);
    io_.DeltaTime = deltaSeconds > 0 ? deltaSeconds : 1e-4f;  // ImGui asserts DeltaTime > 0
    io_.MousePos = mouseInside_ ? ImVec2(float(mousePosition_.x), float(mousePosition_.y)) : ImVec2(-FLT_MAX, -FLT_MAX);
    for (int b = 0; b < kMouseButtons; ++b) {
        io_.MouseDown[b] = mouseHeld_[std::size_t(b)] || mouseLatched_[std::size_t(b)];
        mouseLatched_[std::size_t(b)] = false;
    }
    for (int k = 0; k < kKeys; ++k) {
        io_.KeysDown[k] = keyHeld_[std::size_t(k)] || keyLatched_[std::size_t(k)];
        keyLatched_[std::size_t(k)] = false;
    }
    // A key latched this frame comes with the modifiers it was pressed with; the held state after the
    // frame's last event would lose a Shift released before the frame began.
    const Modifiers m = pressedWith_.value_or(held_);
    pressedWith_.reset();
    io_.KeyCtrl = m.ctrl;
    io_.KeyShift = m.shift;
    io_.KeyAlt = m.alt;
    io_.KeySuper = m.super;
    io_.MouseWheel = wheel_;
    io_.MouseWheelH = wheelH_;
    wheel_ = wheelH_ = 0;
}

}  // namespace lightlab::lab
