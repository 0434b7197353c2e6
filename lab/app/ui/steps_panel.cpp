// The step-through of the shown pixel (the hovered one or the selected pin, as in every panel):
// Next / Previous, the current step's sentence, and the whole list (click a step to jump there). The step's vector and terms are highlighted in the 3D view,
// the cross-section and the formula.
#include "app/ui/draw_helpers.hpp"
#include "app/ui/panels.hpp"
#include "app/views/inspection.hpp"

namespace lightlab::lab::ui {

void drawStepsTab(LabState& st, ViewState& view, const Services& ctx) {
    const auto steps = currentSteps(st, view, ctx.tr);
    if (steps.empty()) {
        ImGui::TextWrapped("%s", ctx.tr("steps.nothing"));
        return;
    }
    // The same pixel as the formula and the cross-section, named; the index is clamped for it here
    // (the pin keeps its own place while the mouse passes over other pixels).
    ImGui::TextDisabled("%s", inspectedCaption(st, view, ctx.tr).c_str());
    const int at = std::clamp(st.step, 0, int(steps.size()) - 1);
    if (ImGui::Button((std::string("◀ ") + ctx.tr("steps.previous")).c_str()) && at > 0) st.step = at - 1;
    ImGui::SameLine();
    if (ImGui::Button((std::string(ctx.tr("steps.next")) + " ▶").c_str()) && at + 1 < int(steps.size()))
        st.step = at + 1;
    ImGui::SameLine();
    ImGui::Text("%s", format(ctx.tr("steps.counter"), {std::to_string(at + 1), std::to_string(steps.size())}).c_str());
    helpMarker(ctx.tr("steps.keys"));

    const Step& step = steps[std::size_t(at)];
    ImGui::BeginChild("##current", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 4.2f), true);
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.85f, 0.35f, 1), "%s", ctx.tr("step.title." + step.id));
    ImGui::PopTextWrapPos();
    textWrappedAtSpaces(step.sentence, ImGui::GetContentRegionAvail().x);
    ImGui::EndChild();

    ImGui::BeginChild("##list");
    for (int i = 0; i < int(steps.size()); ++i) {
        const Step& s = steps[std::size_t(i)];
        std::string label = std::to_string(i + 1) + ". ";
        if (s.light >= 0) label += "[" + st.scene.lights[std::size_t(s.light)].name + "] ";
        label += ctx.tr("step.title." + s.id);
        if (s.vector != VectorTag::None) {
            ImGui::TextColored(vectorColorVec4(s.vector), "■");
            ImGui::SameLine();
        } else {
            ImGui::TextDisabled("·");
            ImGui::SameLine();
        }
        if (ImGui::Selectable((label + "##step" + std::to_string(i)).c_str(), i == at)) st.step = i;
        if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            textWrappedAtSpaces(s.sentence, ImGui::GetFontSize() * 30);
            ImGui::EndTooltip();
        }
        if (i == at && (ImGui::IsWindowAppearing() || view.stepScrolledTo != at)) {
            ImGui::SetScrollHereY();
            view.stepScrolledTo = at;
        }
    }
    ImGui::EndChild();
}

void drawPinsTab(LabState& st, const Services& ctx) {
    if (st.pins.empty()) {
        ImGui::TextWrapped("%s", ctx.tr("pins.none"));
        return;
    }
    if (ImGui::Button(ctx.tr("pins.clear"))) {
        st.pins.clear();
        st.selectedPin = -1;
        st.step = 0;
        return;
    }
    ImGui::SameLine();
    ImGui::PushTextWrapPos(0);  // beside the button, wrapping within the panel (German is longer)
    ImGui::TextDisabled("%s", ctx.tr("pins.hint"));
    ImGui::PopTextWrapPos();
    // One column per pin: the numbers that explain a colour, side by side.
    const int n = int(st.pins.size());
    if (!ImGui::BeginTable("##pins", n + 1,
                           ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollX |
                               ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit))
        return;
    ImGui::TableSetupScrollFreeze(1, 1);
    ImGui::TableSetupColumn(ctx.tr("values.quantity"));
    for (int i = 0; i < n; ++i) ImGui::TableSetupColumn((std::string("#") + std::to_string(i + 1)).c_str());
    ImGui::TableHeadersRow();
    std::vector<std::optional<ShadeResult>> results;
    for (const Pin& p : st.pins) results.push_back(inspectPin(st.scene, p));

    auto rowLabel = [&](const std::string& label) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(label.c_str());
    };
    rowLabel(ctx.tr("values.pixel"));
    for (int i = 0; i < n; ++i) {
        ImGui::TableSetColumnIndex(i + 1);
        const Pin& p = st.pins[std::size_t(i)];
        if (ImGui::Selectable(
                (std::to_string(p.px) + ", " + std::to_string(p.py) + "##sel" + std::to_string(i)).c_str(),
                i == st.selectedPin)) {
            st.selectedPin = i;
            st.step = 0;
        }
    }
    ImGui::PushFont(ctx.fonts.mono);
    auto colourRow = [&](const char* key, auto get) {
        rowLabel(ctx.tr(key));
        for (int i = 0; i < n; ++i) {
            ImGui::TableSetColumnIndex(i + 1);
            if (results[std::size_t(i)])
                ImGui::TextUnformatted(rgbText(get(*results[std::size_t(i)])).c_str());
            else
                ImGui::TextDisabled("%s", ctx.tr("inspector.no_object"));
        }
    };
    colourRow("values.ambient", [](const ShadeResult& r) { return r.ambient; });
    colourRow("values.diffuse_sum", [](const ShadeResult& r) { return r.diffuseSum; });
    colourRow("values.specular_sum", [](const ShadeResult& r) { return r.specularSum; });
    colourRow("values.total", [](const ShadeResult& r) { return r.total; });
    colourRow("values.display", [](const ShadeResult& r) { return r.displayed; });
    for (std::size_t j = 0; j < st.scene.lights.size(); ++j) {
        rowLabel(format(ctx.tr("pins.phi_of"), {st.scene.lights[j].name}));
        for (int i = 0; i < n; ++i) {
            ImGui::TableSetColumnIndex(i + 1);
            if (results[std::size_t(i)])
                ImGui::TextUnformatted(
                    degreesText(phiDegrees(*results[std::size_t(i)], results[std::size_t(i)]->lights[j])).c_str());
        }
        rowLabel(format(ctx.tr("pins.theta_of"), {st.scene.lights[j].name}));
        for (int i = 0; i < n; ++i) {
            ImGui::TableSetColumnIndex(i + 1);
            if (results[std::size_t(i)])
                ImGui::TextUnformatted(
                    degreesText(thetaDegrees(*results[std::size_t(i)], results[std::size_t(i)]->lights[j])).c_str());
        }
    }
    ImGui::PopFont();
    ImGui::EndTable();
}

}  // namespace lightlab::lab::ui
