// Student mode's UI (docs/exercises.md). What it shows comes from the student library through
// student_session.cpp: the lab computes no lighting of its own here.
#include "app/ui/student_panel.hpp"

#include <algorithm>
#include <cmath>

#include "app/i18n/labels.hpp"
#include "app/state/scene_session.hpp"
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/views/inspection.hpp"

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

std::string exerciseList(const std::vector<const StudentExercise*>& list, const Translator& tr) {
    std::string s;
    for (const StudentExercise* e : list)
        s += (s.empty() ? "" : ", ") + e->id + " " + exerciseTitle(e->id, e->title, tr);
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
    if (ImGui::MenuItem(ctx.tr("menu.student"), "S", ctx.student.on(), available))
        setStudentMode(ctx, !ctx.student.on());
    if (!available && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", ctx.tr("menu.student_unavailable"));
    if (ImGui::MenuItem(ctx.tr("menu.main_student_diff"), nullptr, ctx.mainView == MainView::StudentDifference,
                        available)) {
        ctx.mainView = ctx.mainView == MainView::StudentDifference ? MainView::Scene3D : MainView::StudentDifference;
        if (ctx.mainView == MainView::StudentDifference) setStudentMode(ctx, true);
    }
}

// ---------------------------------------------------------------------------------------------------
// Without the student library: student mode says it is not there.
#ifndef LIGHTLAB_HAVE_STUDENT

float drawStudentBanner(AppContext&, const Rect&) { return 0; }
std::vector<StudentBannerLine> studentBannerLines(const AppContext&) { return {}; }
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
        label = format(ctx.tr("student.light_heading"),
                       {std::to_string(v.lightIndex + 1), ctx.state.scene.lights[std::size_t(v.lightIndex)].name}) +
                ": " + label;
    return label;
}

/// The first difference, in words: what, which exercise, both values, a hint.
void drawFirstDifference(AppContext& ctx, const student::PointComparison& c) {
    const auto& v = c.values[std::size_t(c.firstDifference)];
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(kFirstColour, "%s", format(ctx.tr("student.first_difference"), {fullLabel(ctx, v)}).c_str());
    if (const StudentExercise* e = ctx.student.find(v.exercise))
        ImGui::TextUnformatted(format(ctx.tr("student.computed_by"),
                                      {e->id, exerciseTitle(e->id, e->title, ctx.tr), "exercises/" + e->file})
                                   .c_str());
    ImGui::PushFont(ctx.fonts.mono);
    ImGui::TextUnformatted(
        format(ctx.tr("student.yours_core"), {valueText(v, v.student), valueText(v, v.reference)}).c_str());
    ImGui::PopFont();
    if (!v.note.empty()) ImGui::TextColored(kIssueColour, "%s", v.note.c_str());
    ImGui::TextUnformatted(format(ctx.tr("student.hint"), {ctx.tr("student.hint." + v.quantity)}).c_str());
    ImGui::TextDisabled("%s", ctx.tr("student.later"));
    ImGui::PopTextWrapPos();
}

void drawComparisonTable(AppContext& ctx, const student::PointComparison& c) {
    if (!ImGui::BeginTable("##student", 4,
                           ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp |
                               ImGuiTableFlags_ScrollY))
        return;
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn(ctx.tr("student.col_quantity"), ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn(ctx.tr("student.col_exercise"), ImGuiTableColumnFlags_WidthFixed,
                            ImGui::CalcTextSize("ex00 core ").x);
    ImGui::TableSetupColumn(ctx.tr("student.col_yours"), ImGuiTableColumnFlags_WidthStretch, 1.4f);
    ImGui::TableSetupColumn(ctx.tr("student.col_core"), ImGuiTableColumnFlags_WidthStretch, 1.4f);
    ImGui::TableHeadersRow();
    int light = -2;
    for (std::size_t i = 0; i < c.values.size(); ++i) {
        const auto& v = c.values[i];
        if (v.lightIndex != light) {
            // One heading per light, and one for the point's own values (ambient, total, displayed).
            light = v.lightIndex;
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            const std::string heading =
                light >= 0 && light < int(ctx.state.scene.lights.size())
                    ? format(ctx.tr("student.light_heading"),
                             {std::to_string(light + 1), ctx.state.scene.lights[std::size_t(light)].name})
                    : std::string(ctx.tr("student.point_heading"));
            ImGui::TextColored(ImVec4(1, 0.85f, 0.4f, 1), "%s", heading.c_str());
        }
        const bool first = int(i) == c.firstDifference;
        ImGui::TableNextRow();
        if (first) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(110, 32, 28, 255));
        const ImVec4 colour = first            ? kFirstColour
                              : v.differs      ? kDiffersColour
                              : !v.implemented ? ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled)
                                               : ImGui::GetStyleColorVec4(ImGuiCol_Text);
        ImGui::TableSetColumnIndex(0);
        ImGui::TextColored(colour, "%s", quantityLabel(ctx, v).c_str());
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ctx.tr("student.hint." + v.quantity));
        ImGui::TableSetColumnIndex(1);
        ImGui::TextColored(colour, "%s", v.exercise.c_str());
        if (!v.implemented) {
            // Core computed this value (the exercise is missing, failed here, or does not cover this light).
            ImGui::SameLine(0, 4);
            ImGui::TextDisabled("%s", ctx.tr("student.core_tag"));
        }
        if (!v.note.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.note.c_str());
        ImGui::TableSetColumnIndex(2);
        ImGui::PushFont(ctx.fonts.mono);
        ImGui::TextColored(colour, "%s", valueText(v, v.student).c_str());
        ImGui::PopFont();
        if (!v.note.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.note.c_str());
        if (first)
            ImGui::TextColored(kFirstColour, "%s", ctx.tr("student.first_marker"));
        else if (v.implemented && !v.note.empty())
            ImGui::TextColored(kIssueColour, "%s", v.note.c_str());  // NaN
        ImGui::TableSetColumnIndex(3);
        ImGui::PushFont(ctx.fonts.mono);
        ImGui::TextUnformatted(valueText(v, v.reference).c_str());
        ImGui::PopFont();
    }
    ImGui::EndTable();
}

}  // namespace

std::vector<StudentBannerLine> studentBannerLines(const AppContext& ctx) {
    using K = StudentBannerLine::Kind;
    std::vector<StudentBannerLine> lines;
    if (!ctx.student.on()) return lines;
    const StudentCheck& check = ctx.student.check();
    const auto missing = ctx.student.missing();
    lines.push_back({K::Title, ctx.tr("student.banner_title"), ""});
    if (missing.empty()) {
        lines.push_back({K::Plain, ctx.tr("student.banner_all"), ""});
    } else if (missing.size() <= 4) {
        lines.push_back({K::Plain, format(ctx.tr("student.banner_missing"), {exerciseList(missing, ctx.tr)}), ""});
    } else {
        // Many still missing (the stubs): the ids keep the banner to one line; their names on hover.
        std::string ids, names;
        for (const StudentExercise* e : missing) {
            ids += (ids.empty() ? "" : ", ") + e->id;
            names += e->id + "  " + exerciseTitle(e->id, e->title, ctx.tr) + "  (exercises/" + e->file + ")\n";
        }
        lines.push_back({K::Plain, format(ctx.tr("student.banner_missing"), {ids}), names});
    }
    // Finite differences here; NaN pixels get their own line below, with the problems.
    if (!check.ready)
        lines.push_back({K::Disabled, ctx.tr("student.banner_checking"), ""});
    else if (check.differingPixels + check.nonFinitePixels == 0)
        lines.push_back({K::Good, format(ctx.tr("student.banner_same"), {ctx.tr(termKey(check.term))}), ""});
    else if (check.differingPixels > 0)
        lines.push_back(
            {K::Warn,
             format(ctx.tr("student.banner_differs"),
                    {std::to_string(check.differingPixels), ctx.tr(termKey(check.term)), num(check.maxDifference)}),
             ""});
    if (check.ready && !check.issues.empty()) {
        lines.push_back({K::Warn, ctx.tr("student.banner_issues"), ""});
        for (const auto& line : check.issues) lines.push_back({K::Bullet, line, ""});
        if (check.nonFinitePixels > 0) lines.push_back({K::Warn, ctx.tr("student.banner_magenta"), ""});
    }
    return lines;
}

float drawStudentBanner(AppContext& ctx, const Rect& area) {
    // Over the 3D view only: the term table and the comparison show core's images of the variants,
    // and the heat map view shows the same numbers itself.
    if (!ctx.student.on() || ctx.mainView != MainView::Scene3D) return 0;
    using K = StudentBannerLine::Kind;
    // In presentation mode one line, below the preset's title and description (which fill the top).
    const bool presentation = ctx.state.presentation;
    bool& collapsed = ctx.student.bannerCollapsed;
    const bool oneLine = collapsed || presentation;
    const StudentCheck& check = ctx.student.check();
    beginBannerWindow("##studentbanner", ImVec2(area.min.x + 8, area.min.y + (presentation ? 110 : 8)),
                      area.size.x - 16, ImVec4(0.08f, 0.17f, 0.32f, 0.92f), ImVec4(0.45f, 0.65f, 1.0f, 1));
    ImGui::PushTextWrapPos(ImGui::GetWindowContentRegionMax().x - 70);
    const ImVec4 title(0.75f, 0.85f, 1, 1);
    if (oneLine) {
        const std::size_t differing = check.differingPixels + check.nonFinitePixels;
        const std::string pixels = !check.ready ? std::string(ctx.tr("student.diff_checking"))
                                   : differing == 0
                                       ? std::string(ctx.tr("student.short_same"))
                                       : format(ctx.tr("student.short_differs"), {std::to_string(differing)});
        ImGui::TextColored(
            title, "%s",
            format(ctx.tr("student.banner_short"), {std::to_string(ctx.student.missing().size()),
                                                    std::to_string(ctx.student.exercises().size()), pixels})
                .c_str());
    } else {
        for (const auto& line : studentBannerLines(ctx)) {
            switch (line.kind) {
                case K::Title: ImGui::TextColored(title, "%s", line.text.c_str()); break;
                case K::Plain: ImGui::TextUnformatted(line.text.c_str()); break;
                case K::Good: ImGui::TextColored(kSameColour, "%s", line.text.c_str()); break;
                case K::Warn: ImGui::TextColored(kDiffersColour, "%s", line.text.c_str()); break;
                case K::Bullet: ImGui::BulletText("%s", line.text.c_str()); break;
                case K::Disabled: ImGui::TextDisabled("%s", line.text.c_str()); break;
            }
            if (!line.tooltip.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", line.tooltip.c_str());
        }
    }
    ImGui::PopTextWrapPos();
    if (!presentation) {
        ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 60);
        ImGui::SetCursorPosY(ImGui::GetStyle().WindowPadding.y);
        if (ImGui::SmallButton(
                (std::string(ctx.tr(collapsed ? "student.expand" : "student.collapse")) + "##studentbanner").c_str()))
            collapsed = !collapsed;
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    ctx.student.bannerRect = {pos.x, pos.y, size.x, size.y};
    endBannerWindow();
    return size.y + 6;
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
        ImGui::TextWrapped(
            "%s", format(ctx.tr("inspector.background"), {std::to_string(pin->px), std::to_string(pin->py)}).c_str());
        return;
    }
    const auto& c = *comparison;
    if (c.firstDifference >= 0) {
        drawFirstDifference(ctx, c);
    } else {
        const bool anyMine = std::any_of(c.values.begin(), c.values.end(), [](const auto& v) { return v.implemented; });
        if (anyMine)
            ImGui::TextColored(kSameColour, "%s", ctx.tr("student.all_same"));
        else
            ImGui::TextDisabled("%s", ctx.tr("student.all_core"));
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
    ImGui::AlignTextToFramePadding();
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
    const float top = ImGui::GetCursorScreenPos().y;
    const ImVec2 avail(size.x, std::max(16.0f, size.y - ImGui::GetFrameHeightWithSpacing()));
    // Wide and low (the Images panel): the legend and the numbers beside the image; else below it.
    const bool beside = avail.x > 2.2f * avail.y;
    const float legendBlock = lineHeight * 5.5f;
    const ImVec2 box =
        beside
            ? ImVec2(std::min(avail.x * 0.55f, avail.y * float(st.scene.width) / float(std::max(1, st.scene.height))),
                     avail.y)
            : ImVec2(avail.x, std::max(16.0f, avail.y - legendBlock));
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const Rect drawn = fitImage({cursor, box}, st.scene.width, st.scene.height);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImGui::SetCursorScreenPos(drawn.min);
    ImGui::InvisibleButton("##heatmap", drawn.size);
    const bool hovered = ImGui::IsItemHovered(), clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
    session.heatRect = {drawn.min.x, drawn.min.y, drawn.size.x, drawn.size.y};
    if (session.heatTexture().valid()) {
        dl->AddImage(session.heatTexture().id(), drawn.min, drawn.max());
        if (!check.ready)
            dl->AddRectFilled(drawn.min, drawn.max(), IM_COL32(0, 0, 0, 120));  // stale: dimmed until checked again
    } else {
        dl->AddRectFilled(drawn.min, drawn.max(), IM_COL32(30, 30, 34, 255));
    }
    if (!check.ready)
        drawLabel(dl, ImVec2(drawn.min.x + 6, drawn.min.y + 6), IM_COL32(255, 230, 150, 255),
                  ctx.tr("student.diff_checking"));

    // Hover inspects the pixel (the inspector follows), a click pins it: as in the 3D view.
    if (hovered) {
        if (auto p = scenePixelAt(st.scene, drawn, ImGui::GetIO().MousePos)) {
            const Pin hover{p->first, p->second,
                            tracePixel(st.scene, p->first, p->second, st.scene.width, st.scene.height)};
            if (hover.hit.hit()) st.hover = hover;
            ImGui::BeginTooltip();
            if (check.ready && p->first < check.width && p->second < check.height) {
                const float d =
                    check.difference[std::size_t(p->second) * std::size_t(check.width) + std::size_t(p->first)];
                ImGui::Text("%s",
                            format(ctx.tr("student.diff_tooltip"), {std::to_string(p->first), std::to_string(p->second),
                                                                    std::isfinite(d) ? num(d) : std::string("NaN")})
                                .c_str());
            }
            if (hover.hit.hit())
                if (const auto c = session.compare(st.scene, hover); c && c->firstDifference >= 0) {
                    const auto& v = c->values[std::size_t(c->firstDifference)];
                    ImGui::TextColored(
                        kFirstColour, "%s",
                        format(ctx.tr("student.diff_tooltip_first"), {fullLabel(ctx, v), v.exercise}).c_str());
                }
            ImGui::TextDisabled("%s", ctx.tr("student.diff_hint"));
            ImGui::EndTooltip();
            if (clicked) pinPixel(st, p->first, p->second, ImGui::GetIO().KeyShift);
        }
    }

    // The pins, numbered as in the 3D view.
    for (int i = 0; i < int(st.pins.size()); ++i) {
        const Pin& pin = st.pins[std::size_t(i)];
        const ImVec2 c = screenOfScenePixel(st.scene, drawn, pin.px, pin.py);
        const ImU32 colour = i == st.selectedPin ? highlightColor() : IM_COL32(255, 255, 255, 230);
        dl->AddCircle(c, 6, colour, 0, 2);
        // std::string("#").append(...), not "#" + std::to_string(...): GCC 12 warns falsely (-Wrestrict) on the latter.
        drawLabel(dl, ImVec2(c.x + 7, c.y + 1), colour, std::string("#").append(std::to_string(i + 1)));
    }

    // The legend: heatColor's scale, one decade per step, then NaN and background; the numbers.
    const float columnX = beside ? drawn.max().x + 16 : cursor.x;
    const float columnWidth = beside ? cursor.x + size.x - columnX : size.x;
    ImGui::SetCursorScreenPos(ImVec2(columnX, beside ? top : drawn.max().y + 6));
    ImGui::BeginGroup();
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + columnWidth);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float barWidth = std::min(300.0f, columnWidth - 8), barHeight = 12;
    constexpr int kSteps = 60;
    for (int k = 0; k < kSteps; ++k) {
        const double d = std::pow(10.0, -5.0 + 5.0 * (k + 0.5) / kSteps);
        const auto c = student::heatColor(d);
        dl->AddRectFilled(ImVec2(at.x + barWidth * float(k) / kSteps, at.y),
                          ImVec2(at.x + barWidth * float(k + 1) / kSteps + 0.5f, at.y + barHeight),
                          IM_COL32(c[0], c[1], c[2], 255));
    }
    const char* decades[6] = {"1e-5", "1e-4", "1e-3", "1e-2", "1e-1", "≥1"};
    for (int k = 0; k <= 5; ++k) {
        const float x = at.x + barWidth * float(k) / 5;
        const float w = ImGui::CalcTextSize(decades[k]).x;
        dl->AddText(ImVec2(std::clamp(x - w / 2, at.x, at.x + barWidth - w), at.y + barHeight + 1),
                    ImGui::GetColorU32(ImGuiCol_Text), decades[k]);
    }
    ImGui::Dummy(ImVec2(barWidth, barHeight + lineHeight));
    auto swatch = [&](std::array<std::uint8_t, 3> c, const char* label) {
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const float h = ImGui::GetTextLineHeight();
        dl->AddRectFilled(ImVec2(p.x, p.y + 2), ImVec2(p.x + 14, p.y + h - 2), IM_COL32(c[0], c[1], c[2], 255));
        ImGui::Dummy(ImVec2(18, h));
        ImGui::SameLine(0, 2);
        ImGui::TextUnformatted(label);
    };
    swatch(student::heatColor(std::nan("")), ctx.tr("student.legend_nan"));
    ImGui::SameLine(0, 16);
    swatch({40, 40, 40}, ctx.tr("student.legend_background"));
    if (check.ready)
        ImGui::TextWrapped("%s", format(ctx.tr("student.diff_stats"),
                                        {num(check.maxDifference), std::to_string(check.differingPixels),
                                         std::to_string(check.coveredPixels), std::to_string(check.nonFinitePixels)})
                                     .c_str());
    else
        ImGui::TextDisabled("%s", ctx.tr("student.diff_checking"));
    ImGui::TextDisabled("%s", ctx.tr("student.diff_hint"));
    ImGui::PopTextWrapPos();
    ImGui::EndGroup();
}

std::vector<ValueRow> studentValueRows(const AppContext& ctx, const Pin& pin) {
    std::vector<ValueRow> rows;
    if (!ctx.student.on()) return rows;
    const auto c = ctx.student.compare(ctx.state.scene, pin);
    if (!c) return rows;
    for (std::size_t i = 0; i < c->values.size(); ++i) {
        const auto& v = c->values[i];
        // The key of the same number in valueRows() (the keys of `lightlab shade`).
        static const std::pair<const char*, const char*> keys[] = {{"l", "l"},
                                                                   {"r", "r"},
                                                                   {"h", "h"},
                                                                   {"distance", "distance"},
                                                                   {"attenuation", "attenuation"},
                                                                   {"spot", "spot"},
                                                                   {"table", "spot"},
                                                                   {"delivered", "delivered"},
                                                                   {"diffuse", "diffuse"},
                                                                   {"specular", "specular"},
                                                                   {"ambient", "ambient"},
                                                                   {"total", "total"},
                                                                   {"displayed", "display"}};
        const char* key = nullptr;
        for (const auto& [quantity, k] : keys)
            if (v.quantity == quantity) key = k;
        if (!key) continue;
        ValueRow row;
        row.key = v.lightIndex >= 0 ? "lights[" + std::to_string(v.lightIndex) + "]." + key : std::string(key);
        row.label = quantityLabel(ctx, v);
        const bool vector = v.quantity == "l" || v.quantity == "r" || v.quantity == "h";
        row.kind = v.components == 1 ? ValueRow::Kind::Scalar
                   : vector          ? ValueRow::Kind::Vector
                                     : ValueRow::Kind::Colour;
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
