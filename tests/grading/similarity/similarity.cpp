// Comparing submissions with core and the solutions (similarity.hpp, docs/grading.md#similarity).
#include "similarity.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>
#include <system_error>

namespace lightlab::grading {
namespace fs = std::filesystem;
namespace {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void addBodies(SimilarityReferences& refs, const fs::path& root, const fs::path& file) {
    for (FunctionBody& b : functionBodies(readText(file), fs::relative(file, root).generic_string()))
        if (b.tokens.size() >= kMinComparedTokens) refs.bodies.push_back(std::move(b));
}

bool sourceFile(const fs::path& p) {
    const std::string ext = p.extension().string();
    return ext == ".cpp" || ext == ".hpp" || ext == ".h" || ext == ".cc";
}

std::set<std::uint64_t> fourGrams(const std::vector<std::string>& t) {
    std::set<std::uint64_t> grams;
    const std::hash<std::string> hash;
    for (std::size_t k = 0; k + 4 <= t.size(); ++k)
        grams.insert(hash(t[k] + ' ' + t[k + 1] + ' ' + t[k + 2] + ' ' + t[k + 3]));
    return grams;
}

std::string canonical(const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(p, ec);
    return ec ? p.lexically_normal().string() : c.string();
}

std::string describe(const SimilarityFlag& f) {
    std::ostringstream out;
    out << f.exercise << " " << fs::path(f.submissionFile).filename().string() << ":" << f.line << " " << f.function
        << (f.identical ? ": copy of " : ": near copy (score " + std::to_string(f.score).substr(0, 4) + ") of ")
        << f.referenceFile << ":" << f.referenceLine << " " << f.referenceFunction;
    return out.str();
}

}  // namespace

SimilarityReferences loadSimilarityReferences(const std::string& repoRoot) {
    SimilarityReferences refs;
    refs.root = canonical(repoRoot);
    const fs::path root(repoRoot);
    std::error_code ec;
    // core/src holds the formulas' sources; a handout's core/include holds declarations only.
    if (fs::is_directory(root / "core" / "src", ec)) {
        refs.coreAvailable = true;
        for (const char* part : {"include", "src"})
            for (auto it = fs::recursive_directory_iterator(root / "core" / part, ec);
                 !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
                if (it->is_regular_file(ec) && sourceFile(it->path())) addBodies(refs, root, it->path());
    }
    if (fs::is_directory(root / "solutions", ec)) {
        refs.solutionsAvailable = true;
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(root / "solutions", ec))
            if (entry.is_regular_file(ec) && sourceFile(entry.path())) files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) addBodies(refs, root, f);
    }
    return refs;
}

double similarityScore(const std::vector<std::string>& a, const std::vector<std::string>& b) {
    if (a == b) return 1;
    const std::set<std::uint64_t> ga = fourGrams(a), gb = fourGrams(b);
    if (ga.empty() || gb.empty()) return 0;
    std::size_t common = 0;
    for (std::uint64_t g : ga) common += gb.count(g);
    return 2.0 * double(common) / double(ga.size() + gb.size());
}

std::vector<SimilarityFlag> findSimilarities(const SimilarityReferences& refs, const GradeReport& report) {
    std::vector<SimilarityFlag> flags;
    for (const ExerciseResult& e : report.exercises) {
        std::error_code ec;
        if (e.source.empty() || !fs::is_regular_file(e.source, ec)) continue;
        const std::string self = canonical(e.source);
        for (const FunctionBody& body : functionBodies(readText(e.source), e.source)) {
            if (body.tokens.size() < kMinComparedTokens) continue;
            SimilarityFlag best;
            for (const FunctionBody& ref : refs.bodies) {
                if (best.identical) break;
                // The graded file itself, when it is a reference (grading solutions/), is no evidence.
                if ((fs::path(refs.root) / ref.file).string() == self) continue;
                const double score = similarityScore(body.tokens, ref.tokens);
                if (score < kNearCopyScore || score <= best.score) continue;
                best = {e.info.id, e.source, body.name, body.line, ref.file, ref.name, ref.line, score == 1.0, score};
            }
            if (best.score > 0) flags.push_back(best);
        }
    }
    return flags;
}

void printSimilarity(std::ostream& out, const SimilarityReferences& refs, const std::vector<SimilarityFlag>& flags) {
    if (!refs.available()) return;
    out << "\nSimilarity (for the instructor; the score above is unchanged): function bodies of at least "
        << kMinComparedTokens << " tokens compared with "
        << (refs.coreAvailable && refs.solutionsAvailable ? "core and solutions/"
            : refs.coreAvailable                          ? "core"
                                                          : "solutions/")
        << " after renaming: " << flags.size() << (flags.size() == 1 ? " flag" : " flags") << "\n";
    for (const SimilarityFlag& f : flags) out << "  " << describe(f) << "\n";
}

std::string gradescopeJsonWithSimilarity(const std::string& json, const SimilarityReferences& refs,
                                         const std::vector<SimilarityFlag>& flags) {
    if (!refs.available()) return json;
    nlohmann::json root = nlohmann::json::parse(json);
    std::ostringstream text;
    printSimilarity(text, refs, flags);
    nlohmann::json list = nlohmann::json::array();
    for (const SimilarityFlag& f : flags)
        list.push_back({{"exercise", f.exercise},
                        {"function", f.function},
                        {"line", f.line},
                        {"reference", f.referenceFile},
                        {"reference_function", f.referenceFunction},
                        {"reference_line", f.referenceLine},
                        {"identical", f.identical},
                        {"score", f.score}});
    root["tests"].push_back({{"name", "similarity to core and the solutions (instructor only)"},
                             {"score", 0},
                             {"max_score", 0},
                             {"status", flags.empty() ? "passed" : "failed"},
                             {"output", text.str().substr(1)},
                             {"visibility", "hidden"},
                             {"tags", nlohmann::json::array({"similarity"})}});
    root["extra_data"]["similarity"] = list;
    return root.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace lightlab::grading
