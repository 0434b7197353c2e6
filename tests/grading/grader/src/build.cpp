// buildExercise: scan, compile (or take from the cache), inspect the object's symbols, link.
// Each step that fails says why in the student's words; none of them stops the other exercises.
#include "lightlab_grading/build.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>

#include "lightlab_grading/hashing.hpp"
#include "lightlab_grading/process.hpp"

namespace lightlab::grading {

namespace fs = std::filesystem;

namespace {

constexpr double kCompileSeconds = 120;

std::string firstLines(const std::string& text, int maxLines) {
    std::istringstream in(text);
    std::string line, out;
    int count = 0;
    while (std::getline(in, line)) {
        if (count++ == maxLines) {
            out += "... (" + std::string("more lines cut)\n");
            break;
        }
        out += line + "\n";
    }
    return out;
}

bool isUnder(const fs::path& path, const fs::path& dir) {
    const std::string p = fs::weakly_canonical(path).string(), d = fs::weakly_canonical(dir).string();
    return p.size() > d.size() && p.compare(0, d.size(), d) == 0 && p[d.size()] == '/';
}

/// Core's headers live in a folder called lightlab/ (lightlab/lighting_terms.hpp, ...); the
/// exercise headers in lightlab_exercise/. Anything under a lightlab/ folder is core's.
bool looksLikeCoreHeader(const std::string& includePath) {
    return includePath.rfind("lightlab/", 0) == 0 || includePath.find("/lightlab/") != std::string::npos ||
           includePath.find("core/include") != std::string::npos || includePath.find("core/src") != std::string::npos;
}

const char* kOnlyAllowed =
    "An exercise may include only the C++ standard library, GLM and \"lightlab_exercise/types.hpp\": "
    "core's implementation is the reference your function is compared with, so using it earns no points. "
    "Write the formula yourself (you may copy your own code from earlier exercises).";

/// `#include` lines that reach for core, as "line N: #include ...".
std::vector<std::string> coreIncludes(const std::string& source) {
    static const std::regex include(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
    std::vector<std::string> found;
    std::istringstream in(source);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        std::smatch m;
        if (std::regex_search(line, m, include) && looksLikeCoreHeader(m[1].str()))
            found.push_back("line " + std::to_string(number) + ": " + line);
    }
    return found;
}

/// The files a make-style dependency file lists (after the target's colon).
std::vector<std::string> parseDepFile(const std::string& text) {
    std::vector<std::string> files;
    const std::size_t colon = text.find(": ");
    std::string current;
    for (std::size_t i = colon == std::string::npos ? 0 : colon + 2; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
            ++i;
            continue;
        }
        if (c == '\\' && i + 1 < text.size() && text[i + 1] == ' ') {
            current += ' ';
            ++i;
            continue;
        }
        if (c == ' ' || c == '\n' || c == '\t') {
            if (!current.empty()) files.push_back(current);
            current.clear();
            continue;
        }
        current += c;
    }
    if (!current.empty()) files.push_back(current);
    return files;
}

bool isSystemFile(const std::string& path) { return path.rfind("/usr/", 0) == 0; }

std::string uniqueTemp(const fs::path& finalPath) {
    return finalPath.string() + ".tmp" + std::to_string(getpid()) + "-" +
           std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
}

void writeText(const fs::path& path, const std::string& text) {
    const std::string tmp = uniqueTemp(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
    }
    fs::rename(tmp, path);
}

struct Symbol {
    char type = '?';
    std::string name;
};

/// The object's symbols (nm -C), kept next to the cached object so each object is listed once.
std::vector<Symbol> listSymbols(const GraderConfig& config, const std::string& object, std::string& error) {
    std::vector<Symbol> symbols;
    const std::string record = object + ".nm";
    std::string listing;
    if (!readWholeFile(record, listing)) {
        ProcessLimits limits;
        limits.wallSeconds = 30;
        limits.outputKeepBytes = 16 * 1024 * 1024;
        const ProcessResult r = runProcess({config.nm, "-C", object}, "", limits);
        if (!r.started || !r.exited || r.exitCode != 0) {
            error = "nm failed: " + r.startError + r.output;
            return symbols;
        }
        listing = r.output;
        writeText(record, listing);
    }
    std::istringstream in(listing);
    std::string line;
    while (std::getline(in, line)) {
        // "0000000000000000 T name(args)" or "                 U name(args)"
        if (line.size() < 19) continue;
        Symbol s;
        s.type = line[17];
        s.name = line.substr(19);
        symbols.push_back(s);
    }
    return symbols;
}

/// The reason to refuse the object, given the functions it calls and defines; empty when it is fine.
BuildOutcome inspectSymbols(const std::vector<Symbol>& symbols, const Manifest& manifest, const ExerciseInfo& info) {
    BuildOutcome outcome;
    outcome.stage = BuildStage::Ok;
    bool definesFunction = false;
    const std::string own = "lightlab::exercise::" + info.function + "(";
    for (Symbol s : symbols) {
        for (const char* prefix :
             {"vtable for ", "typeinfo for ", "typeinfo name for ", "VTT for ", "guard variable for "})
            if (s.name.rfind(prefix, 0) == 0) s.name = s.name.substr(std::string(prefix).size());
        if (s.type != 'U') {
            if (s.name.rfind(own, 0) == 0) definesFunction = true;
            continue;
        }
        if (s.name.rfind("lightlab::exercise::", 0) == 0) {
            for (const ExerciseInfo& other : manifest.exercises) {
                if (other.id == info.id) continue;
                if (s.name.rfind("lightlab::exercise::" + other.function + "(", 0) == 0) {
                    outcome.stage = BuildStage::CallsOtherExercise;
                    outcome.message = "your " + info.id + " calls " + other.function + "(), the function of " +
                                      other.id + " (" + other.file +
                                      "). Each exercise is built and graded on its own, so it cannot "
                                      "call another file's function: copy what you need into the unnamed namespace at "
                                      "the top of " +
                                      info.file + ".";
                    return outcome;
                }
            }
            continue;
        }
        if (s.name.rfind("lightlab::", 0) == 0) {
            outcome.stage = BuildStage::UsesCore;
            outcome.message = "your " + info.id + " calls core's " + s.name + ". " + kOnlyAllowed;
            return outcome;
        }
    }
    if (!definesFunction) {
        outcome.stage = BuildStage::LinkError;
        outcome.message = info.file + " does not define lightlab::exercise::" + info.function +
                          "(...). Keep the function's name, its parameters and the namespace lightlab::exercise as the "
                          "stub has them (see lightlab_exercise/exercises.hpp).";
    }
    return outcome;
}

/// What the compiler is (its path and version), so that a new compiler does not reuse old objects.
std::string compilerIdentity(const GraderConfig& config) {
    // The exercises are built on several threads at once, and they share this cache.
    static std::mutex mutex;
    static std::string identity;
    static std::string forCompiler;
    const std::lock_guard<std::mutex> lock(mutex);
    if (forCompiler != config.compiler) {
        ProcessLimits limits;
        limits.wallSeconds = 30;
        const ProcessResult r = runProcess({config.compiler, "--version"}, "", limits);
        identity = config.compiler + "\n" + r.output;
        forCompiler = config.compiler;
    }
    return identity;
}

}  // namespace

namespace {

constexpr uid_t kNobody = 65534;

/// Makes `dir` nobody's (the compiler writes its object there), readable by all.
void giveToNobody(const fs::path& dir) {
    chmod(dir.c_str(), 0755);
    if (chown(dir.c_str(), kNobody, kNobody) != 0)
        throw std::runtime_error("cannot hand " + dir.string() + " to nobody");
}

/// Copies the regular files directly in `from` (a submission's folder: its exercise files and the
/// headers they include), root-owned and read-only, into `to`.
void copySubmissionFiles(const fs::path& from, const fs::path& to) {
    constexpr std::uintmax_t kMaxFileBytes = 4u << 20;
    constexpr int kMaxFiles = 256;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(from)) {
        // A link is not followed: root would read what it points to on the student's behalf.
        if (entry.is_symlink() || !entry.is_regular_file() || entry.file_size() > kMaxFileBytes || ++count > kMaxFiles)
            continue;
        const fs::path target = to / entry.path().filename();
        fs::copy_file(entry.path(), target, fs::copy_options::overwrite_existing);
        chmod(target.c_str(), 0644);
    }
}

}  // namespace

std::optional<CompileSandbox> prepareCompileSandbox(const GraderConfig& config, const std::string& workDir,
                                                    bool dropPrivileges) {
    if (geteuid() != 0 || !dropPrivileges) return std::nullopt;
    CompileSandbox sandbox;
    sandbox.root = (fs::path(workDir) / "compile").string();
    sandbox.includeDir = (fs::path(workDir) / "compile-include").string();
    fs::create_directories(sandbox.root);
    chmod(sandbox.root.c_str(), 0755);
    fs::copy(config.exerciseIncludeDir, sandbox.includeDir,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    for (const auto& entry : fs::recursive_directory_iterator(sandbox.includeDir))
        chmod(entry.path().c_str(), entry.is_directory() ? 0755 : 0644);
    chmod(sandbox.includeDir.c_str(), 0755);
    return sandbox;
}

BuildOutcome buildExercise(const GraderConfig& config, const Manifest& manifest, const ExerciseInfo& info,
                           const std::string& source, const std::string& cacheDir, const CompileSandbox* sandbox) {
    const auto start = std::chrono::steady_clock::now();
    BuildOutcome outcome;
    auto finish = [&](BuildOutcome o) {
        o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return o;
    };
    std::string text;
    if (!fs::is_regular_file(source) || !readWholeFile(source, text)) {
        outcome.stage = BuildStage::MissingFile;
        outcome.message = "no file " + info.file + " in the submission (expected " + source + ")";
        return finish(outcome);
    }
    if (const auto found = coreIncludes(text); !found.empty()) {
        outcome.stage = BuildStage::UsesCore;
        outcome.message = info.file + " includes core's implementation:\n";
        for (const std::string& f : found) outcome.message += "    " + f + "\n";
        outcome.message += kOnlyAllowed;
        return finish(outcome);
    }

    // The cache key: compiler, flags, the exercise headers, the file, and any header next to it.
    ContentHash key;
    key.add(compilerIdentity(config));
    for (const std::string& flag : config.compileFlags) key.add(flag);
    for (const auto& entry : fs::recursive_directory_iterator(config.exerciseIncludeDir)) {
        if (entry.is_regular_file()) {
            key.add(entry.path().string());
            key.addFile(entry.path().string());
        }
    }
    key.add(text);
    key.add(fs::absolute(source).parent_path().string());  // relative includes resolve from here
    const fs::path sourceDir = fs::path(source).parent_path();
    const fs::path objDir = fs::path(cacheDir) / "objects", binDir = fs::path(cacheDir) / "programs";
    fs::create_directories(objDir);
    fs::create_directories(binDir);
    const std::string objectKey = key.hex();
    const fs::path object = objDir / (info.id + "-" + objectKey + ".o");
    const fs::path depsRecord = objDir / (info.id + "-" + objectKey + ".deps");
    const fs::path logRecord = objDir / (info.id + "-" + objectKey + ".log");

    // A cached object is valid while every project file it was built from is unchanged.
    bool cached = false;
    std::string deps;
    if (fs::exists(object) && readWholeFile(depsRecord, deps)) {
        cached = true;
        std::istringstream lines(deps);
        std::string hash, path;
        while (lines >> hash && std::getline(lines >> std::ws, path)) {
            ContentHash h;
            h.addFile(path);
            if (h.hex() != hash) cached = false;
        }
        if (cached) readWholeFile(logRecord, outcome.compilerOutput);
    }
    if (!cached) {
        const std::string tmpObject = uniqueTemp(object), depFile = tmpObject + ".d";
        // Where the compiler works: the files in place, or (as root) a copy of them compiled as nobody.
        fs::path compileDir = sourceDir, compileSource = source, compileObject = tmpObject, compileDeps = depFile;
        fs::path includeDir = config.exerciseIncludeDir;
        if (sandbox) {
            compileDir = fs::path(sandbox->root) / info.id;
            fs::remove_all(compileDir);
            fs::create_directories(compileDir);
            copySubmissionFiles(sourceDir, compileDir);
            giveToNobody(compileDir);
            compileSource = compileDir / fs::path(source).filename();
            compileObject = compileDir / "object.o";
            compileDeps = compileDir / "object.d";
            includeDir = sandbox->includeDir;
        }
        // A path the compiler names, as the file it stands for (the original of a sandbox copy).
        auto original = [&](const fs::path& path) {
            if (!sandbox) return path;
            const fs::path p = fs::weakly_canonical(path);
            if (isUnder(p, compileDir)) return sourceDir / fs::relative(p, fs::weakly_canonical(compileDir));
            if (isUnder(p, includeDir))
                return fs::path(config.exerciseIncludeDir) / fs::relative(p, fs::weakly_canonical(includeDir));
            return path;
        };
        std::vector<std::string> command{config.compiler};
        command.insert(command.end(), config.compileFlags.begin(), config.compileFlags.end());
        command.insert(command.end(), {"-I" + includeDir.string(), "-MD", "-MF", compileDeps.string(), "-c",
                                       compileSource.string(), "-o", compileObject.string()});
        ProcessLimits limits;
        limits.wallSeconds = kCompileSeconds;
        limits.outputKeepBytes = 256 * 1024;
        limits.dropPrivileges = sandbox != nullptr;
        const ProcessResult r = runProcess(command, compileDir.string(), limits);
        outcome.compilerOutput = r.output;
        if (!r.started || (r.exited && r.exitCode == 127 && !r.startError.empty())) {
            outcome.stage = BuildStage::InternalError;
            outcome.message = "the grader could not run the compiler " + config.compiler + ": " + r.startError;
            return finish(outcome);
        }
        if (r.timedOut || !r.exited || r.exitCode != 0) {
            std::error_code ignored;
            fs::remove(tmpObject, ignored);
            fs::remove(depFile, ignored);
            outcome.stage = BuildStage::CompileError;
            outcome.message = r.timedOut
                                  ? info.file + " did not compile within " + std::to_string(int(kCompileSeconds)) + " s"
                                  : info.file + " does not compile:\n" + firstLines(r.output, 40);
            return finish(outcome);
        }
        if (sandbox) fs::copy_file(compileObject, tmpObject, fs::copy_options::overwrite_existing);
        std::string depText;
        readWholeFile(compileDeps.string(), depText);
        std::error_code ignored;
        fs::remove(compileDeps, ignored);
        std::string record;
        for (const std::string& dep : parseDepFile(depText)) {
            const fs::path depPath = original(compileDir / dep);  // relative paths are relative to the compile folder
            const bool exerciseHeader = isUnder(depPath, config.exerciseIncludeDir);
            if (!exerciseHeader && (looksLikeCoreHeader(dep) || isUnder(depPath, fs::path(config.repoRoot) / "core"))) {
                fs::remove(tmpObject, ignored);
                outcome.stage = BuildStage::UsesCore;
                outcome.message = info.file + " reaches core's implementation through " + dep + ". " + kOnlyAllowed;
                return finish(outcome);
            }
            if (isSystemFile(dep)) continue;
            ContentHash h;
            h.addFile(fs::weakly_canonical(depPath).string());
            record += h.hex() + " " + fs::weakly_canonical(depPath).string() + "\n";
        }
        writeText(logRecord, outcome.compilerOutput);
        writeText(depsRecord, record);
        fs::rename(tmpObject, object);
    }
    outcome.objectFromCache = cached;

    std::string nmError;
    const std::vector<Symbol> symbols = listSymbols(config, object.string(), nmError);
    if (!nmError.empty()) {
        outcome.stage = BuildStage::InternalError;
        outcome.message = nmError;
        return finish(outcome);
    }
    BuildOutcome inspected = inspectSymbols(symbols, manifest, info);
    if (inspected.stage != BuildStage::Ok) {
        inspected.compilerOutput = outcome.compilerOutput;
        return finish(inspected);
    }

    const auto adapter = config.harnessAdapters.find(info.id);
    if (adapter == config.harnessAdapters.end()) {
        outcome.stage = BuildStage::InternalError;
        outcome.message = "the grader has no harness for " + info.id + " (" + config.configFile + ")";
        return finish(outcome);
    }
    ContentHash programKey;
    programKey.add(objectKey);
    programKey.addFile(adapter->second);
    programKey.addFile(config.harnessLibrary);
    for (const std::string& flag : config.linkFlags) programKey.add(flag);
    const fs::path program = binDir / (info.id + "-" + programKey.hex());
    if (!fs::exists(program)) {
        const std::string tmpProgram = uniqueTemp(program);
        std::vector<std::string> command{config.compiler, object.string(), adapter->second, config.harnessLibrary};
        command.insert(command.end(), config.linkFlags.begin(), config.linkFlags.end());
        command.insert(command.end(), {"-o", tmpProgram});
        ProcessLimits limits;
        limits.wallSeconds = kCompileSeconds;
        const ProcessResult r = runProcess(command, "", limits);
        if (!r.exited || r.exitCode != 0) {
            std::error_code ignored;
            fs::remove(tmpProgram, ignored);
            outcome.stage = BuildStage::LinkError;
            outcome.message = info.file + " does not link:\n" + firstLines(r.output, 30);
            if (r.output.find("undefined reference to `lightlab::exercise::" + info.function) != std::string::npos)
                outcome.message += "Your " + info.function +
                                   " exists but its parameters differ from the stub's: keep "
                                   "the signature exactly as in lightlab_exercise/exercises.hpp.\n";
            return finish(outcome);
        }
        fs::rename(tmpProgram, program);
    }
    outcome.stage = BuildStage::Ok;
    outcome.executable = program.string();
    return finish(outcome);
}

}  // namespace lightlab::grading
