// The inspector: for the hovered or pinned pixel, the model's formula with its numbers, then tabs:
// the step-through, every value of ShadeResult, the pins side by side, the scene editor.
#include <cstdio>

#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/ui/preset_actions.hpp"
#include "app/ui/student_panel.hpp"
#include "app/ui/value_rows.hpp"
#include "app/views/inspection.hpp"
#include "lightlab/spectral/spectral_shading.hpp"

namespace lightlab::lab::ui {

namespace {
constexpr ImGuiWindowFlags kFixed = kFixedPanel;

void valueCell(const ValueRow& row) {
    char buf[160];
    switch (row.kind) {
        case ValueRow::Kind::Scalar:
            if (row.values.size() == 2)
                std::snprintf(buf, sizeof buf, "%d, %d", int(row.values[0]), int(row.values[1]));
            else
                std::snprintf(buf, sizeof buf, "%s", num(row.values[0]).c_str());
            ImGui::TextUnformatted(buf);
            break;
        case ValueRow::Kind::Angle: ImGui::TextUnformatted(degreesText(row.values[0]).c_str()); break;
        case ValueRow::Kind::Vector:
        case ValueRow::Kind::Colour:
            ImGui::TextUnformatted(vec3Text(row.values[0], row.values[1], row.values[2]).c_str());
            if (row.kind == ValueRow::Kind::Colour && row.key.find("8bit") == std::string::npos) {
                ImGui::SameLine();
                const ImVec4 c(float(std::min(1.0, std::max(0.0, row.values[0]))),
                               float(std::min(1.0, std::max(0.0, row.values[1]))),
                               float(std::min(1.0, std::max(0.0, row.values[2]))), 1);
                ImGui::ColorButton(("##sw" + row.key).c_str(), c, ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
                if (row.values[0] > 1 || row.values[1] > 1 || row.values[2] > 1) {
                    ImGui::SameLine();
                    ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), ">1");
                }
            }
            break;
        case ValueRow::Kind::Text: textWrappedAtSpaces(row.text); break;
        case ValueRow::Kind::Heading: break;
    }
}
}  // namespace

/// The value table; `second` (student mode, later) adds a column matched by key.
void drawValueTable(const Services& ctx, const std::vector<ValueRow>& rows, const std::vector<ValueRow>* second,
                    const char* secondTitle) {
    const int columns = second ? 3 : 2;
    if (!ImGui::BeginTable("##values", columns,
                           ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp |
                               ImGuiTableFlags_ScrollY))
        return;
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn(ctx.tr("values.quantity"), ImGuiTableColumnFlags_WidthStretch, 0.9f);
    // Next to the student's column (student mode) these are core's values: say so.
    ImGui::TableSetupColumn(second ? ctx.tr("student.col_core") : ctx.tr("values.value"),
                            ImGuiTableColumnFlags_WidthStretch, 1.6f);
    if (second) ImGui::TableSetupColumn(secondTitle, ImGuiTableColumnFlags_WidthStretch, 1.6f);
    ImGui::TableHeadersRow();
    ImGui::PushFont(ctx.fonts.mono);
    for (const auto& row : rows) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        if (row.kind == ValueRow::Kind::Heading) {
            ImGui::PopFont();
            ImGui::PushTextWrapPos(0.0f);  // within the column: a light's name and type can be long
            ImGui::TextColored(ImVec4(1, 0.85f, 0.4f, 1), "%s", row.label.c_str());
            ImGui::PopTextWrapPos();
            ImGui::PushFont(ctx.fonts.mono);
            continue;
        }
        if (row.vector != VectorTag::None)
            ImGui::TextColored(vectorColorVec4(row.vector), "%s", row.label.c_str());
        else
            ImGui::TextUnformatted(row.label.c_str());
        if (!row.tooltip.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", row.tooltip.c_str());
        ImGui::TableSetColumnIndex(1);
        valueCell(row);
        if (second) {
            ImGui::TableSetColumnIndex(2);
            for (const auto& other : *second)
                if (other.key == row.key && other.kind == row.kind) {
                    // Student mode: the first difference stands out, later differences are orange,
                    // values still computed by core are grey.
                    using M = ValueRow::Mark;
                    if (other.mark == M::FirstDifference)
                        ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(110, 32, 28, 255));
                    const bool tinted =
                        other.mark == M::Differs || other.mark == M::FirstDifference || other.mark == M::Core;
                    if (tinted)
                        ImGui::PushStyleColor(ImGuiCol_Text, other.mark == M::Core
                                                                 ? ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled)
                                                             : other.mark == M::Differs ? ImVec4(1.0f, 0.75f, 0.35f, 1)
                                                                                        : ImVec4(1.0f, 0.6f, 0.5f, 1));
                    valueCell(other);
                    if (other.mark == M::FirstDifference) ImGui::TextUnformatted(ctx.tr("student.first_marker"));
                    if (other.mark == M::Core) ImGui::TextUnformatted(ctx.tr("student.core_marker"));
                    if (tinted) ImGui::PopStyleColor();
                    if (!other.tooltip.empty() && ImGui::IsItemHovered())
                        ImGui::SetTooltip("%s", other.tooltip.c_str());
                    break;
                }
        }
    }
    ImGui::PopFont();
    ImGui::EndTable();
}

void drawValuesTab(const AppContext& ctx) {
    const Pin* pin = ctx.inspected();
    if (!pin) {
        ImGui::TextWrapped("%s", ctx.tr("inspector.nothing"));
        return;
    }
    ImGui::TextDisabled("%s", ctx.inspectedCaption().c_str());  // the pixel of the formula and the steps
    const auto result = inspectPin(ctx.state.scene, *pin);
    if (!result) {
        ImGui::TextWrapped(
            "%s", format(ctx.tr("inspector.background"), {std::to_string(pin->px), std::to_string(pin->py)}).c_str());
        return;
    }
    drawGlobalValues(ctx);  // visibility and indirect light above the local terms (global_lab.cpp)
    const auto rows = valueRows(ctx.state.scene, *pin, *result, ctx.tr);
    if (ctx.student.on()) {
        // Student mode: your value of each vector and term in a third column (student_panel.cpp).
        const auto yours = studentValueRows(ctx, *pin);
        drawValueTable(ctx, rows, &yours, ctx.tr("student.col_yours"));
    } else {
        drawValueTable(ctx, rows, nullptr, nullptr);
    }
}

std::vector<Step> currentSteps(const LabState& st, const ViewState& view, const Translator& tr) {
    const Pin* pin = inspectedPin(st, view);
    if (!pin) return {};
    const auto result = inspectPin(st.scene, *pin);
    auto steps = buildSteps(st.scene, *pin, result ? &*result : nullptr, tr);
    addGlobalSteps(st, view, tr, steps);  // beyond the local model, when its switch is on (global_lab.cpp)
    return steps;
}

std::vector<Step> currentSteps(const AppContext& ctx) { return currentSteps(ctx.state, ctx, ctx.tr); }

const Step* currentStep(const LabState& st, const std::vector<Step>& steps) {
    if (steps.empty()) return nullptr;
    return &steps[std::size_t(std::clamp(st.step, 0, int(steps.size()) - 1))];
}

const Step* currentStep(const AppContext& ctx, const std::vector<Step>& steps) { return currentStep(ctx.state, steps); }

void drawInspector(AppContext& ctx) {
    const Rect& area = ctx.layout.inspector;
    if (area.size.x <= 0) return;
    LabState& st = ctx.state;
    ImGui::SetNextWindowPos(area.min);
    ImGui::SetNextWindowSize(area.size);
    ImGui::Begin((std::string(ctx.tr("panel.inspector")) + "###inspector").c_str(), nullptr, kFixed);

    // Which pixel, and the formula with its numbers.
    const Pin* pin = ctx.inspected();
    const bool hover = ctx.inspectingHover();
    if (!pin) {
        ImGui::TextWrapped("%s", ctx.tr("inspector.nothing"));
    } else {
        const std::string object = pin->hit.hit() ? st.scene.objects[std::size_t(pin->hit.object)].name
                                                  : std::string(ctx.tr("inspector.no_object"));
        const std::string which = hover ? std::string(ctx.tr("inspector.hovered"))
                                        : format(ctx.tr("inspector.pinned"), {std::to_string(st.selectedPin + 1)});
        ImGui::Text("%s", format(ctx.tr("inspector.header"),
                                 {which, std::to_string(pin->px), std::to_string(pin->py),
                                  std::to_string(st.scene.width), std::to_string(st.scene.height), object})
                              .c_str());
        if (auto r = inspectPin(st.scene, *pin)) {
            const auto steps = currentSteps(ctx);
            const Step* step = hover ? nullptr : currentStep(ctx, steps);
            const Formula f =
                buildFormula(st.scene, st.scene.objects[std::size_t(pin->hit.object)].material, *r, ctx.tr);
            ImGui::BeginChild("##formula",
                              ImVec2(0, std::min(area.size.y * 0.36f,
                                                 ImGui::GetTextLineHeightWithSpacing() * float(f.lines.size() + 3))),
                              true);
            drawFormula(ctx, f, step, false);
            ImGui::EndChild();
        }
    }
    ImGui::Checkbox(ctx.tr("inspector.follow_mouse"), &ctx.followMouse);
    helpMarker(ctx.tr("inspector.follow_mouse_tip"));
    if (isSpectral(st.scene)) {
        // A scene with spectra: the numbers are E34's, the formula's colours the file's RGB values.
        // Beside the switch where it fits, else on a line of its own.
        const ImGuiStyle& style = ImGui::GetStyle();
        const float needed = 16 + ImGui::CalcTextSize(ctx.tr("spectrum.inspector_badge")).x + style.ItemSpacing.x +
                             ImGui::CalcTextSize("(?)").x;
        const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
        if (ImGui::GetItemRectMax().x + needed <= right) ImGui::SameLine(0, 16);
        ImGui::TextDisabled("%s", ctx.tr("spectrum.inspector_badge"));
        helpMarker(ctx.tr("spectrum.inspector_note"));
    }

    if (ImGui::BeginTabBar("##sidetabs")) {
        auto tab = [&](SideTab which, const char* key, void (*draw)(AppContext&)) {
            const ImGuiTabItemFlags flags =
                ctx.sideTabForced && ctx.sideTab == which ? ImGuiTabItemFlags_SetSelected : 0;
            if (ImGui::BeginTabItem((std::string(ctx.tr(key)) + "###" + key).c_str(), nullptr, flags)) {
                if (!ctx.sideTabForced) ctx.sideTab = which;
                draw(ctx);
                ImGui::EndTabItem();
            }
        };
        // Each tab gets the parts of the context it uses.
        tab(SideTab::Steps, "tab.steps", [](AppContext& c) { drawStepsTab(c.state, c, c); });
        tab(SideTab::Values, "tab.values", [](AppContext& c) { drawValuesTab(c); });
        tab(SideTab::Pins, "tab.pins", [](AppContext& c) { drawPinsTab(c.state, c); });
        tab(SideTab::Editor, "tab.editor", [](AppContext& c) {
            if (const auto path = drawSceneEditor(c.state, c, c)) openFile(c, *path);
        });
        if (StudentSession::available()) tab(SideTab::Student, "tab.student", drawStudentTab);
        ctx.sideTabForced = false;
        ImGui::EndTabBar();
    }
    ImGui::End();
}

}  // namespace lightlab::lab::ui
