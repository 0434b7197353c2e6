#include "lab_process.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#define STBI_ONLY_PNG
#include <stb_image.h>

namespace lab_process {

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

int run(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

namespace {
std::string environment() { return "LIGHTLAB_SCENES=" + quote(LIGHTLAB_SOURCE_DIR "/scenes") + " "; }
int runOnScreen(const std::string& binary, const std::string& screen, const std::string& args,
                const std::string& stderrFile) {
    // xvfb-run -a takes the first free display number from 99 on; several test runs starting at the
    // same moment on one machine can collide there (Xvfb fails to start, or the display vanishes
    // under the lab). So each attempt starts its search somewhere else, and an attempt that failed
    // for want of a display -- not the lab's failure -- is repeated, a few times. SFML's own abort
    // ("Failed to open X11 display") is not among them: the lab holds its first connection open
    // (app/ui/x_display.cpp), so that abort would be the lab's failure.
    const std::string err = stderrFile.empty() ? tempPath("xvfb_run_stderr.txt") : stderrFile;
    int status = 0;
    for (int attempt = 0; attempt < 8; ++attempt) {
        const int firstDisplay = 100 + int((unsigned(getpid()) * 7u + unsigned(attempt) * 131u) % 800u);
        status = run(environment() + "xvfb-run -a -n " + std::to_string(firstDisplay) + " -s '-screen 0 " + screen +
                     "' " + quote(binary) + " " + args + " 2>" + quote(err) + " >/dev/null");
        if (status == 0) break;
        const std::string output = readText(err);
        const bool displayTrouble = output.find("Xvfb failed to start") != std::string::npos ||
                                    output.find("xvfb-run: error") != std::string::npos ||
                                    output.find("cannot open the X display") != std::string::npos;
        if (!displayTrouble) break;
        run("sleep " + std::to_string(2 * (attempt + 1)));
    }
    return status;
}
}  // namespace

int runLab(const std::string& args, const std::string& stderrFile) {
    return runLabWith(LIGHTLAB_BIN, args, stderrFile);
}

int runLabWith(const std::string& binary, const std::string& args, const std::string& stderrFile) {
    return runOnScreen(binary, "1600x900x24", args, stderrFile);
}

int runLabOnScreen(const std::string& screen, const std::string& args, const std::string& stderrFile) {
    return runOnScreen(LIGHTLAB_BIN, screen, args, stderrFile);
}

int runCli(const std::string& args, const std::string& stdoutFile) {
    return runCliWith(LIGHTLAB_BIN, args, stdoutFile);
}

int runCliWith(const std::string& binary, const std::string& args, const std::string& stdoutFile) {
    return run(environment() + quote(binary) + " " + args +
               (stdoutFile.empty() ? " >/dev/null" : " >" + quote(stdoutFile)) + " 2>/dev/null");
}

std::string tempPath(const std::string& name) { return std::string(LIGHTLAB_TEST_TMP) + "/" + name; }

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

nlohmann::json act(const std::string& action, nlohmann::json fields) {
    fields["action"] = action;
    return fields;
}

std::string writeScript(const std::string& name, const std::vector<nlohmann::json>& actions) {
    std::string text;
    for (const auto& a : actions) text += a.dump() + "\n";
    const std::string path = tempPath(name + ".jsonl");
    writeText(path, text);
    return path;
}

int runScript(const std::string& name, const std::vector<nlohmann::json>& actions, const std::string& extraArgs,
              const std::string& stderrFile) {
    return runLab("--script " + quote(writeScript(name, actions)) + " " + extraArgs, stderrFile);
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readText(path)); }

Image readPng(const std::string& path) {
    Image img;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &img.width, &img.height, &channels, 4);
    if (!data) throw std::runtime_error("cannot read the PNG " + path);
    img.rgba.assign(data, data + std::size_t(img.width) * std::size_t(img.height) * 4);
    stbi_image_free(data);
    return img;
}

double matchingFraction(const Image& screen, int x0, int y0, const Image& reference, int tolerance) {
    std::size_t same = 0, total = 0;
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            if (x0 + x >= screen.width || y0 + y >= screen.height) continue;
            const auto* a = screen.at(x0 + x, y0 + y);
            const auto* b = reference.at(x, y);
            ++total;
            if (std::abs(int(a[0]) - int(b[0])) <= tolerance && std::abs(int(a[1]) - int(b[1])) <= tolerance &&
                std::abs(int(a[2]) - int(b[2])) <= tolerance)
                ++same;
        }
    return total ? double(same) / double(total) : 0.0;
}

double changedFraction(const Image& a, const Image& b, int x0, int y0, int w, int h, int tolerance) {
    std::size_t changed = 0, total = 0;
    for (int y = y0; y < y0 + h && y < a.height && y < b.height; ++y)
        for (int x = x0; x < x0 + w && x < a.width && x < b.width; ++x) {
            const auto* p = a.at(x, y);
            const auto* q = b.at(x, y);
            ++total;
            if (std::abs(int(p[0]) - int(q[0])) > tolerance || std::abs(int(p[1]) - int(q[1])) > tolerance ||
                std::abs(int(p[2]) - int(q[2])) > tolerance)
                ++changed;
        }
    return total ? double(changed) / double(total) : 0.0;
}

}  // namespace lab_process
