#pragma once
// Running the built `lightlab` (under xvfb-run for the lab) and reading what it leaves behind:
// state dumps (JSON), screenshots (PNG, through stb_image), `lightlab shade` output.
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lab_process {

std::string quote(const std::string& s);
/// Run a shell command; returns its exit status.
int run(const std::string& command);
/// `lightlab ARGS` under xvfb-run (a 1600x900x24 screen); stderr goes to `stderrFile` if given.
int runLab(const std::string& args, const std::string& stderrFile = "");
/// The same on a screen of another size ("1920x1080x24"), for windows larger than 1600x900.
int runLabOnScreen(const std::string& screen, const std::string& args, const std::string& stderrFile = "");
/// The same with another build of the lab (student mode's test program with a wrong exercise).
int runLabWith(const std::string& binary, const std::string& args, const std::string& stderrFile = "");
/// `lightlab ARGS` without a display (render, shade, ...); stdout to `stdoutFile`.
int runCli(const std::string& args, const std::string& stdoutFile = "");
int runCliWith(const std::string& binary, const std::string& args, const std::string& stdoutFile = "");
/// A fresh file path in the test's temporary folder.
std::string tempPath(const std::string& name);
void writeText(const std::string& path, const std::string& text);
std::string readText(const std::string& path);
nlohmann::json readJson(const std::string& path);

/// One action of a lab script (docs/lab.md, "Scripts"): {"action": action, ...fields}.
nlohmann::json act(const std::string& action, nlohmann::json fields = nlohmann::json::object());
/// The actions as a script file (one JSON object per line) in the test's temporary folder; its path.
std::string writeScript(const std::string& name, const std::vector<nlohmann::json>& actions);
/// The lab run on that script (runLab with --script and `extraArgs`).
int runScript(const std::string& name, const std::vector<nlohmann::json>& actions, const std::string& extraArgs = "",
              const std::string& stderrFile = "");

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    const std::uint8_t* at(int x, int y) const {
        return &rgba[4 * (std::size_t(y) * std::size_t(width) + std::size_t(x))];
    }
};
Image readPng(const std::string& path);

/// The fraction of pixels of `crop` (x0, y0, w, h in `screen`) equal to `reference` (w × h) within
/// `tolerance` levels in every channel.
double matchingFraction(const Image& screen, int x0, int y0, const Image& reference, int tolerance);
/// The fraction of pixels in a rectangle of two screenshots that differ by more than `tolerance`.
double changedFraction(const Image& a, const Image& b, int x0, int y0, int w, int h, int tolerance);

}  // namespace lab_process
