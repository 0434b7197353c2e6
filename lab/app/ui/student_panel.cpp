// Student mode's UI (issue 4). What it shows comes from the student library through
// student_session.cpp: the lab computes no lighting of its own here.
#include "student_panel.hpp"

#include <algorithm>
#include <cmath>

#include "../inspection.hpp"
#include "../scene_session.hpp"
#include "draw_helpers.hpp"
#include "panels.hpp"

namespace lightlab::lab::ui {

namespace {

const ImVec4 kFirstColour(1.0f, 0.55f, 0.45f, 1);
const ImVec4 kDiffersColour(1.0f, 0.75f, 0.35f, 1);
const ImVec4 kSameColour(0.55f, 0.85f, 0.55f, 1);
const ImVec4 kIssueColour(1.0f, 0.72f, 0.30f, 1);

const Term kTerms[4] = {Term::Ambient, Term::Diffuse, Term::Specular, Term::Total};
const char* kTermKeys[4] = {"term.ambient", "term.diffuse", "term.specular", "term.total"};

const char* termKey(Term t) { return kTermKeys[int(t)]; }

void offMessage(AppContext& ctx) {
    ImGui::PushTextWrapPos(0);
    if (!StudentSession::available()) {
        ImGui::TextDisabled("%s", ctx.tr("menu.student_unavailable"));
    } else {
        ImGui::TextUnformatted(ctx.tr("student.off"));
        if (ImGui::Button(ctx.tr("student.turn_on"))) setStudentMode(ctx, true);
    }
    ImGui::PopTextWrapPos();
}

std::string exerciseList(const std::vector<const StudentExercise*>& list) {
    std::string s;
    for (const StudentExercise* e : list) s += (s.empty() ? "" : ", ") + e->id + " " + e->title;
    return s;
}

}  // namespace

bool setStudentMode(AppContext& ctx, bool on) {
    const bool ok = ctx.student.setOn(on);
    if (ctx.student.on()) {
        ctx.sideTab = SideTab::Student;
        ctx.sideTabForced = true;
    }
    return ok;
}

void drawStudentMenuItems(AppContext& ctx) {
    const bool available = StudentSession::available();
    if (ImGui::MenuItem(ctx.tr("menu.student"), "S", ctx.student.on(), available)) setStudentMode(ctx, !ctx.student.on());
    if (!available && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", ctx.tr("menu.student_unavailable"));
    if (ImGui::MenuItem(ctx.tr("menu.main_student_diff"), nullptr, ctx.mainView == MainView::StudentDifference, available)) {
        ctx.mainView = ctx.mainView == MainView::StudentDifference ? MainView::Scene3D : MainView::StudentDifference;
        if (ctx.mainView == MainView::StudentDifference) setStudentMode(ctx, true);
    }
}

// ---------------------------------------------------------------------------------------------------
// Without the student library: student mode says it is not there.
#ifndef LIGHTLAB_HAVE_STUDENT

float drawStudentBanner(AppContext&, const Rect&) { return 0; }
void drawStudentTab(AppContext& ctx) { offMessage(ctx); }
void drawStudentDifference(AppContext& ctx, ImVec2) { offMessage(ctx); }
std::vector<ValueRow> studentValueRows(const AppContext&, const Pin&) { return {}; }

#else

namespace {

std::string valueText(const student::ComparedValue& v, const std::array<double, 3>& value) {
    if (v.components == 1) return num(value[0]);
    return vec3Text(value[0], value[1], value[2]);
}

std::string quantityLabel(const AppContext& ctx, const student::ComparedValue& v) {
    return ctx.tr("student.q." + v.quantity);
}

/// "lights[0] 'spot': spot factor" in the current language.
std::string fullLabel(const AppContext& ctx, const student::ComparedValue& v) {
    std::string label = quantityLabel(ctx, v);
    if (v.lightIndex >= 0 && v.lightIndex < int(ctx.state.scene.lights.size()))
        label = format(ctx.tr("student.light_heading"), {std::to_string(v.lightIndex + 1), ctx.state.scene.lights[std::size_t(v.lightIndex)].name}) +
                ": " + label;
    return label;
}

/// The first difference, in words: what, which exercise, both values, a hint.
void drawFirstDifference(AppContext& ctx, const student::PointComparison& c) {
    const auto& v = c.values[std::size_t(c.firstDifference)];
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(kFirstColour, "%s", format(ctx.tr("student.first_difference"), {fullLabel(ctx, v)}).c_str());
    if (const StudentExercise* e = ctx.student.find(v.exercise))
        ImGui::TextUnformatted(format(ctx.tr("student.computed_by"), {e->id, e->title, "exercises/" + e->file}).c_str());
    ImGui::PushFont(ctx.fonts.mono);
    ImGui::TextUnformatted(format(ctx.tr("student.yours_core"), {valueText(v, v.student), valueText(v, v.reference)}).c_str());
    ImGui::PopFont();
    if (!v.note.empty()) ImGui::TextColored(kIssueColour, "%s", v.note.c_str());
    ImGui::TextUnformatted(format(ctx.tr("student.hint"), {ctx.tr("student.hint." + v.quantity)}).c_str());
    ImGui::TextDisabled("%s", ctx.tr("student.later"));
    ImGui::PopTextWrapPos();
}

void drawComparisonTable(AppContext& ctx, const student::PointComparison& c) {
    if (!ImGui::BeginTable("##student", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp |
                                               ImGuiTableFlags_ScrollY))
        return;
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn(ctx.tr("student.col_quantity"), ImGuiTableColumnFlags_WidthStretch, 1.1f);
    ImGui::TableSetupColumn(ctx.tr("student.col_exercise"), ImGuiTableColumnFlags_WidthStretch, 0.35f);
    ImGui::TableSetupColumn(ctx.tr("student.col_yours"), ImGuiTableColumnFlags_WidthStretch, 1.5f);
    ImGui::TableSetupColumn(ctx.tr("student.col_core"), ImGuiTableColumnFlags_WidthStretch, 1.5f);
    ImGui::TableHeadersRow();
    int light = -2;
    for (std::size_t i = 0; i < c.values.size(); ++i) {
        const auto& v = c.values[i];
        if (v.lightIndex != light) {
            // One heading per light, and one for the point's own values (ambient, total, displayed).
            light = v.lightIndex;
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            const std::string heading = light >= 0 && light < int(ctx.state.scene.lights.size())
                                            ? format(ctx.tr("student.light_heading"), {std::to_string(light + 1), ctx.state.scene.lights[std::size_t(light)].name})
                                            : std::string(ctx.tr("student.point_heading"));
            ImGui::TextColored(ImVec4(1, 0.85f, 0.4f, 1), "%s", heading.c_str());
        }
        const bool first = int(i) == c.firstDifference;
        ImGui::TableNextRow();
        if (first) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(110, 32, 28, 255));
        const ImVec4 colour = first ? kFirstColour : v.differs ? kDiffersColour : !v.implemented ? ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled)
                                                                                                  : ImGui::GetStyleColorVec4(ImGuiCol_Text);
        ImGui::TableSetColumnIndex(0);
        ImGui::TextColored(colour, "%s", quantityLabel(ctx, v).c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ctx.tr("student.hint." + v.quantity));
        ImGui::TableSetColumnIndex(1);
        ImGui::TextColored(colour, "%s", v.exercise.c_str());
        ImGui::TableSetColumnIndex(2);
        ImGui::PushFont(ctx.fonts.mono);
        ImGui::TextColored(colour, "%s", valueText(v, v.student).c_str());
        ImGui::PopFont();
        if (first) ImGui::TextColored(kFirstColour, "%s", ctx.tr("student.first_marker"));
        else if (!v.implemented) ImGui::TextDisabled("%s", v.note.empty() ? ctx.tr("student.core_marker") : v.note.c_str());
        else if (!v.note.empty()) ImGui::TextColored(kIssueColour, "%s", v.note.c_str());
        ImGui::TableSetColumnIndex(3);
        ImGui::PushFont(ctx.fonts.mono);
        ImGui::TextUnformatted(valueText(v, v.reference).c_str());
        ImGui::PopFont();
    }
    ImGui::EndTable();
}

}  // namespace

float drawStudentBanner(AppContext& ctx, const Rect& area) {
    static bool collapsed = false;  // one banner per window; the user's choice lasts the session
    if (!ctx.student.on()) return 0;
    const StudentCheck& check = ctx.student.check();
    const auto missing = ctx.student.missing();
    ImGui::SetNextWindowPos(ImVec2(area.min.x + 8, area.min.y + 8));
    ImGui::SetNextWindowSize(ImVec2(area.size.x - 16, 0));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.08f, 0.17f, 0.32f, 0.92f));
    ImGui::PushStyleColor(ImGuiCol_Border, ImVec4(0.45f, 0.65f, 1.0f, 1));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 4);
    ImGui::Begin("##studentbanner", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    const std::string pixels = !check.ready ? std::string(ctx.tr("student.diff_checking"))
                               : check.differingPixels + check.nonFinitePixels == 0
                                   ? std::string(ctx.tr("student.short_same"))
                                   : format(ctx.tr("student.short_differs"), {std::to_string(check.differingPixels + check.nonFinitePixels)});
    ImGui::PushTextWrapPos(ImGui::GetWindowContentRegionMax().x - 70);
    if (collapsed) {
        ImGui::TextColored(ImVec4(0.75f, 0.85f, 1, 1), "%s",
                           format(ctx.tr("student.banner_short"), {std::to_string(missing.size()), std::to_string(ctx.student.exercises().size()), pixels}).c_str());
    } else {
        ImGui::TextColored(ImVec4(0.75f, 0.85f, 1, 1), "%s", ctx.tr("student.banner_title"));
        if (missing.empty()) ImGui::TextUnformatted(ctx.tr("student.banner_all"));
        else ImGui::TextUnformatted(format(ctx.tr("student.banner_missing"), {exerciseList(missing)}).c_str());
        if (!check.ready) {
            ImGui::TextDisabled("%s", ctx.tr("student.banner_checking"));
        } else if (check.differingPixels + check.nonFinitePixels == 0) {
            ImGui::TextColored(kSameColour, "%s", format(ctx.tr("student.banner_same"), {ctx.tr(termKey(check.term))}).c_str());
        } else {
            ImGui::TextColored(kDiffersColour, "%s", format(ctx.tr("student.banner_differs"),
                                                            {std::to_string(check.differingPixels + check.nonFinitePixels),
                                                             ctx.tr(termKey(check.term)), num(check.maxDifference)}).c_str());
        }
        if (check.ready && !check.issues.empty()) {
            ImGui::TextColored(kIssueColour, "%s", ctx.tr("student.banner_issues"));
            for (const auto& line : check.issues) ImGui::BulletText("%s", line.c_str());
            if (check.nonFinitePixels > 0) ImGui::TextColored(kIssueColour, "%s", ctx.tr("student.banner_magenta"));
        }
    }
    ImGui::PopTextWrapPos();
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 60);
    ImGui::SetCursorPosY(ImGui::GetStyle().WindowPadding.y);
    if (ImGui::SmallButton((std::string(ctx.tr(collapsed ? "student.expand" : "student.collapse")) + "##studentbanner").c_str())) collapsed = !collapsed;
    const float height = ImGui::GetWindowSize().y;
    ImGui::End();
    ImGui::PopStyleVar();
    ImGui::PopStyleColor(2);
    return height + 6;
}

void drawStudentTab(AppContext& ctx) {
    if (!ctx.student.on()) {
        offMessage(ctx);
        return;
    }
    const Pin* pin = ctx.inspected();
    if (!pin) {
        ImGui::TextWrapped("%s", ctx.tr("student.nothing"));
        return;
    }
    const auto comparison = ctx.student.compare(ctx.state.scene, *pin);
    if (!comparison) {
        ImGui::TextWrapped("%s", format(ctx.tr("inspector.background"), {std::to_string(pin->px), std::to_string(pin->py)}).c_str());
        return;
    }
    const auto& c = *comparison;
    if (c.firstDifference >= 0) {
        drawFirstDifference(ctx, c);
    } else {
        const bool anyMine = std::any_of(c.values.begin(), c.values.end(), [](const auto& v) { return v.implemented; });
        if (anyMine) ImGui::TextColored(kSameColour, "%s", ctx.tr("student.all_same"));
        else ImGui::TextDisabled("%s", ctx.tr("student.all_core"));
    }
    if (!c.issues.lines.empty()) {
        ImGui::TextColored(kIssueColour, "%s", ctx.tr("student.issues"));
        for (const auto& line : c.issues.lines) ImGui::BulletText("%s", line.c_str());
    }
    drawComparisonTable(ctx, c);
}

void drawStudentDifference(AppContext& ctx, ImVec2 size) {
    if (!ctx.student.on()) {
        offMessage(ctx);
        return;
    }
    LabState& st = ctx.state;
    StudentSession& session = ctx.student;
    const StudentCheck& check = session.check();
    // Which term's difference: ex10 computes the total on its own, so a wrong ex01 shows only in
    // the diffuse term's map.
    ImGui::TextUnformatted(ctx.tr("student.term"));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    if (ImGui::BeginCombo("##heatterm", ctx.tr(termKey(session.heatTerm)))) {
        for (int k = 0; k < 4; ++k)
            if (ImGui::Selectable(ctx.tr(kTermKeys[k]), session.heatTerm == kTerms[k])) session.heatTerm = kTerms[k];
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%s", ctx.tr("student.diff_title"));

    const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
    const float legendHeight = lineHeight * 2.4f;
    const ImVec2 box(size.x, std::max(16.0f, size.y - ImGui::GetFrameHeightWithSpacing() - legendHeight - lineHeight));
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const Rect drawn = fitImage({cursor, box}, st.scene.width, st.scene.height);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImGui::SetCursorScreenPos(drawn.min);
    ImGui::InvisibleButton("##heatmap", drawn.size);
    const bool hovered = ImGui::IsItemHovered(), clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
    if (session.heatTexture().valid()) {
        dl->AddImage(session.heatTexture().id(), drawn.min, drawn.max());
        if (!check.ready) dl->AddRectFilled(drawn.min, drawn.max(), IM_COL32(0, 0, 0, 120));  // stale: dimmed until checked again
    } else {
        dl->AddRectFilled(drawn.min, drawn.max(), IM_COL32(30, 30, 34, 255));
    }
    if (!check.ready) drawLabel(dl, ImVec2(drawn.min.x + 6, drawn.min.y + 6), IM_COL32(255, 230, 150, 255), ctx.tr("student.diff_checking"));

    // Hover inspects the pixel (the inspector follows), a click pins it: as in the 3D view.
    if (hovered) {
        if (auto p = scenePixelAt(st.scene, drawn, ImGui::GetIO().MousePos)) {
            const Pin hover{p->first, p->second, tracePixel(st.scene, p->first, p->second, st.scene.width, st.scene.height)};
            if (hover.hit.hit()) st.hover = hover;
            ImGui::BeginTooltip();
            if (check.ready && p->first < check.width && p->second < check.height) {
                const float d = check.difference[std::size_t(p->second) * std::size_t(check.width) + std::size_t(p->first)];
                ImGui::Text("%s", format(ctx.tr("student.diff_tooltip"), {std::to_string(p->first), std::to_string(p->second),
                                                                         std::isfinite(d) ? num(d) : std::string("NaN")}).c_str());
            }
            if (hover.hit.hit())
                if (const auto c = session.compare(st.scene, hover); c && c->firstDifference >= 0) {
                    const auto& v = c->values[std::size_t(c->firstDifference)];
                    ImGui::TextColored(kFirstColour, "%s", format(ctx.tr("student.diff_tooltip_first"), {fullLabel(ctx, v), v.exercise}).c_str());
                }
            ImGui::TextDisabled("%s", ctx.tr("student.diff_hint"));
            ImGui::EndTooltip();
            if (clicked) pinPixel(st, p->first, p->second, ImGui::GetIO().KeyShift);
        }
    }
    ImGui::SetCursorScreenPos(ImVec2(cursor.x, drawn.max().y + 4));

    // The legend: heatColor's scale, one decade per step, then NaN and background.
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float barWidth = std::min(360.0f, size.x * 0.5f), barHeight = 10;
    constexpr int kSteps = 60;
    for (int k = 0; k < kSteps; ++k) {
        const double d = std::pow(10.0, -5.0 + 5.0 * (k + 0.5) / kSteps);
        const auto c = student::heatColor(d);
        dl->AddRectFilled(ImVec2(at.x + barWidth * float(k) / kSteps, at.y), ImVec2(at.x + barWidth * float(k + 1) / kSteps + 0.5f, at.y + barHeight),
                          IM_COL32(c[0], c[1], c[2], 255));
    }
    const char* decades[6] = {"≤1e-5", "1e-4", "1e-3", "1e-2", "1e-1", "≥1"};
    for (int k = 0; k <= 5; ++k) {
        const float x = at.x + barWidth * float(k) / 5;
        const float w = ImGui::CalcTextSize(decades[k]).x;
        dl->AddText(ImVec2(std::clamp(x - w / 2, at.x, at.x + barWidth - w), at.y + barHeight + 1), ImGui::GetColorU32(ImGuiCol_Text), decades[k]);
    }
    auto swatch = [&](float x, std::array<std::uint8_t, 3> c, const char* label) {
        dl->AddRectFilled(ImVec2(x, at.y), ImVec2(x + 14, at.y + barHeight), IM_COL32(c[0], c[1], c[2], 255));
        dl->AddText(ImVec2(x + 18, at.y - 3), ImGui::GetColorU32(ImGuiCol_Text), label);
    };
    swatch(at.x + barWidth + 16, student::heatColor(std::nan("")), ctx.tr("student.legend_nan"));
    swatch(at.x + barWidth + 90, {40, 40, 40}, ctx.tr("student.legend_background"));
    ImGui::Dummy(ImVec2(size.x, legendHeight - lineHeight * 0.6f));
    if (check.ready)
        ImGui::TextWrapped("%s", format(ctx.tr("student.diff_stats"), {num(check.maxDifference), std::to_string(check.differingPixels),
                                                                       std::to_string(check.coveredPixels), std::to_string(check.nonFinitePixels)}).c_str());
    else
        ImGui::TextDisabled("%s", ctx.tr("student.diff_checking"));
}

std::vector<ValueRow> studentValueRows(const AppContext& ctx, const Pin& pin) {
    std::vector<ValueRow> rows;
    if (!ctx.student.on()) return rows;
    const auto c = ctx.student.compare(ctx.state.scene, pin);
    if (!c) return rows;
    for (std::size_t i = 0; i < c->values.size(); ++i) {
        const auto& v = c->values[i];
        // The key of the same number in valueRows() (the keys of `lightlab shade`).
        static const std::pair<const char*, const char*> keys[] = {
            {"l", "l"}, {"r", "r"}, {"h", "h"}, {"distance", "distance"}, {"attenuation", "attenuation"}, {"spot", "spot"},
            {"table", "spot"}, {"delivered", "delivered"}, {"diffuse", "diffuse"}, {"specular", "specular"},
            {"ambient", "ambient"}, {"total", "total"}, {"displayed", "display"}};
        const char* key = nullptr;
        for (const auto& [quantity, k] : keys)
            if (v.quantity == quantity) key = k;
        if (!key) continue;
        ValueRow row;
        row.key = v.lightIndex >= 0 ? "lights[" + std::to_string(v.lightIndex) + "]." + key : std::string(key);
        row.label = quantityLabel(ctx, v);
        const bool vector = v.quantity == "l" || v.quantity == "r" || v.quantity == "h";
        row.kind = v.components == 1 ? ValueRow::Kind::Scalar : vector ? ValueRow::Kind::Vector : ValueRow::Kind::Colour;
        row.values.assign(v.student.begin(), v.student.begin() + v.components);
        row.light = v.lightIndex;
        row.text = v.exercise;
        row.tooltip = v.note;
        row.mark = int(i) == c->firstDifference ? ValueRow::Mark::FirstDifference
                   : v.differs                  ? ValueRow::Mark::Differs
                   : !v.implemented             ? ValueRow::Mark::Core
                                                : ValueRow::Mark::Same;
        rows.push_back(std::move(row));
    }
    return rows;
}

#endif

}  // namespace lightlab::lab::ui
