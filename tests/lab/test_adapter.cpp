// The SFML -> ImGui input adapter (no display needed: ImGui's context without a renderer).
#include <imgui.h>
#include <catch2/catch.hpp>

#include "app/ui/imgui_sfml_adapter.hpp"

using lightlab::lab::ImGuiSfmlAdapter;

namespace {
struct ImGuiContextGuard {
    ImGuiContextGuard() { ImGui::CreateContext(); }
    ~ImGuiContextGuard() { ImGui::DestroyContext(); }
};

sf::Event button(bool down, int x, int y, sf::Mouse::Button b = sf::Mouse::Left) {
    sf::Event e;
    e.type = down ? sf::Event::MouseButtonPressed : sf::Event::MouseButtonReleased;
    e.mouseButton.button = b;
    e.mouseButton.x = x;
    e.mouseButton.y = y;
    return e;
}
sf::Event key(bool down, sf::Keyboard::Key code, bool shift = false) {
    sf::Event e;
    e.type = down ? sf::Event::KeyPressed : sf::Event::KeyReleased;
    e.key.code = code;
    e.key.alt = e.key.control = e.key.system = false;
    e.key.shift = shift;
    return e;
}
}  // namespace

TEST_CASE("a click pressed and released within one frame is seen down for exactly that frame", "[lab][adapter]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    adapter.handleEvent(button(true, 10, 20));
    adapter.handleEvent(button(false, 10, 20));
    adapter.newFrame({800, 600}, 0.016f);
    CHECK(io.MouseDown[0]);
    CHECK(io.MousePos.x == 10);
    CHECK(io.MousePos.y == 20);
    adapter.newFrame({800, 600}, 0.016f);
    CHECK_FALSE(io.MouseDown[0]);
}

TEST_CASE("a held button stays down across frames until released", "[lab][adapter]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    adapter.handleEvent(button(true, 5, 5, sf::Mouse::Right));
    adapter.newFrame({800, 600}, 0.016f);
    adapter.newFrame({800, 600}, 0.016f);
    CHECK(io.MouseDown[1]);  // SFML's Right is ImGui's 1
    CHECK_FALSE(io.MouseDown[0]);
    adapter.handleEvent(button(false, 5, 5, sf::Mouse::Right));
    adapter.newFrame({800, 600}, 0.016f);
    CHECK_FALSE(io.MouseDown[1]);
}

TEST_CASE("keys are latched like buttons and carry their modifiers", "[lab][adapter]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    CHECK(io.KeyMap[ImGuiKey_LeftArrow] == sf::Keyboard::Left);
    adapter.handleEvent(key(true, sf::Keyboard::Right, true));
    adapter.handleEvent(key(false, sf::Keyboard::Right, true));
    adapter.newFrame({800, 600}, 0.016f);
    CHECK(io.KeysDown[sf::Keyboard::Right]);
    CHECK(io.KeyShift);
    adapter.newFrame({800, 600}, 0.016f);
    CHECK_FALSE(io.KeysDown[sf::Keyboard::Right]);
}

TEST_CASE("the wheel adds up within a frame and resets after it and size and time are passed on", "[lab][adapter]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    sf::Event wheel;
    wheel.type = sf::Event::MouseWheelScrolled;
    wheel.mouseWheelScroll.wheel = sf::Mouse::VerticalWheel;
    wheel.mouseWheelScroll.delta = 1.5f;
    wheel.mouseWheelScroll.x = wheel.mouseWheelScroll.y = 0;
    adapter.handleEvent(wheel);
    adapter.handleEvent(wheel);
    adapter.newFrame({1024, 768}, 0.02f);
    CHECK(io.MouseWheel == Approx(3.0f));
    CHECK(io.DisplaySize.x == 1024);
    CHECK(io.DisplaySize.y == 768);
    CHECK(io.DeltaTime == Approx(0.02f));
    adapter.newFrame({1024, 768}, 0.0f);
    CHECK(io.MouseWheel == 0);
    CHECK(io.DeltaTime > 0);  // ImGui asserts a positive time step
}

TEST_CASE("text input passes printable characters and drops control characters", "[lab][adapter]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    sf::Event text;
    text.type = sf::Event::TextEntered;
    for (sf::Uint32 c : {sf::Uint32('a'), sf::Uint32(8), sf::Uint32(0x00FC), sf::Uint32(127)}) {
        text.text.unicode = c;
        adapter.handleEvent(text);
    }
    REQUIRE(io.InputQueueCharacters.Size == 2);
    CHECK(io.InputQueueCharacters[0] == 'a');
    CHECK(io.InputQueueCharacters[1] == 0x00FC);  // ü
}

TEST_CASE("losing focus releases held buttons", "[lab][adapter]") {
    ImGuiContextGuard guard;
    ImGuiIO& io = ImGui::GetIO();
    ImGuiSfmlAdapter adapter(io);
    adapter.handleEvent(button(true, 1, 1));
    adapter.newFrame({100, 100}, 0.016f);
    sf::Event lost;
    lost.type = sf::Event::LostFocus;
    adapter.handleEvent(lost);
    adapter.newFrame({100, 100}, 0.016f);
    CHECK_FALSE(io.MouseDown[0]);
    CHECK_FALSE(adapter.focused());
}
