#pragma once
/// \file script_runner.hpp
/// Plays a script (script.hpp) frame by frame: state actions call the same functions as the UI;
/// mouse and key actions inject SFML events into the input adapter, so they travel the same path as
/// a real user's input; dump_state and screenshot run after the frame is drawn, with every image
/// finished at full resolution first.
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <SFML/Window/Event.hpp>

#include "app/script/script.hpp"
#include "app/ui/app_context.hpp"

namespace lightlab::lab {

/// What the runner asks of the current frame.
struct FramePlan {
    std::vector<sf::Event> events;                   ///< injected before ImGui's frame starts
    bool complete = false;                           ///< finish every image at full resolution
    std::vector<std::function<void()>> afterRender;  ///< after drawing, before the frame is shown
};

class ScriptRunner {
public:
    /// `capture` saves the current frame as PNG (false on failure).
    ScriptRunner(std::vector<ScriptAction> actions, std::string file, std::function<bool(const std::string&)> capture);
    void beginFrame(AppContext&, FramePlan&);
    bool finished() const { return next_ >= actions_.size() && pending_.empty() && wait_ == 0; }
    int failures() const { return failures_; }

private:
    using MicroStep = std::function<void(AppContext&, FramePlan&)>;
    void run(const ScriptAction&, AppContext&, FramePlan&);
    // One function per family of actions (docs/lab.md#scripts---script-file); each returns whether
    // the action was one of its own.
    bool runDocumentAction(const ScriptAction&, AppContext&, FramePlan&);
    bool runViewAction(const ScriptAction&, AppContext&, FramePlan&);
    bool runInspectionAction(const ScriptAction&, AppContext&, FramePlan&);
    bool runEditAction(const ScriptAction&, AppContext&, FramePlan&);
    bool runInputAction(const ScriptAction&, AppContext&, FramePlan&);
    bool runControlAction(const ScriptAction&, AppContext&, FramePlan&);
    void fail(AppContext&, const ScriptAction&, const std::string& problem);
    void queueClick(ImVec2 at, bool shift);
    void queueDrag(ImVec2 from, ImVec2 to, int frames);

    std::vector<ScriptAction> actions_;
    std::string file_;
    std::function<bool(const std::string&)> capture_;
    std::size_t next_ = 0;
    std::deque<MicroStep> pending_;
    int wait_ = 0;
    int failures_ = 0;
};

}  // namespace lightlab::lab
