// The run panel (algorithm, parameters, track, checked mode, run and cancel) and the
// timeline (steps, phases, iterations, play, scrub, the step's label and the message).

#include <charconv>
#include <imgui.h>

#include "viewer/gl/app.h"

namespace dgp::viewer::gl {
namespace {

// One parameter as its schema says: an int slider (a drag over a wide range), a double
// drag, a checkbox or a combo of the choices; the value stays the canonical text.
void parameter_widget(Parameter& p) {
  const OptionSpec& spec = p.option.spec;
  const std::string label(spec.name);
  std::string value = p.value;
  bool changed = false;
  switch (spec.type) {
    case OptionType::Int: {
      int x = 0;
      std::from_chars(p.value.data(), p.value.data() + p.value.size(), x);
      const int low = int(spec.min), high = int(spec.max);
      changed = high - low <= 100 ? ImGui::SliderInt(label.c_str(), &x, low, high)
                                  : ImGui::DragInt(label.c_str(), &x, 1.0f, low, high, "%d",
                                                   ImGuiSliderFlags_AlwaysClamp);
      value = std::to_string(x);
      break;
    }
    case OptionType::Double: {
      double x = 0;
      std::from_chars(p.value.data(), p.value.data() + p.value.size(), x);
      changed = ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &x,
                                  float((spec.max - spec.min) / 200), &spec.min, &spec.max, "%.4g",
                                  ImGuiSliderFlags_AlwaysClamp);
      value = options_detail::format_double(x);
      break;
    }
    case OptionType::Bool: {
      bool on = p.value == "true";
      changed = ImGui::Checkbox(label.c_str(), &on);
      value = on ? "true" : "false";
      break;
    }
    case OptionType::Enum:
      if (ImGui::BeginCombo(label.c_str(), p.value.c_str())) {
        for (std::string_view choice : spec.choices) {
          if (ImGui::Selectable(std::string(choice).c_str(), choice == p.value)) {
            value = std::string(choice);
            changed = true;
          }
        }
        ImGui::EndCombo();
      }
      break;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s (default %s)", std::string(spec.help).c_str(),
                      p.option.default_value.c_str());
  if (changed) {
    try {
      p.value = canonical_value(spec, value);
    } catch (const InvalidInput&) {
      // the widgets keep within the schema; a value outside it is not taken
    }
  }
}

}  // namespace

void App::panel_run() {
  const auto& list = algorithms();
  if (ImGui::BeginCombo("algorithm", list[std::size_t(ui_.algorithm)].name.c_str())) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].test_only) continue;
      if (ImGui::Selectable(list[i].name.c_str(), int(i) == ui_.algorithm)) {
        ui_.algorithm = int(i);
        ui_.parameters = list[i].parameters;
      }
    }
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", list[std::size_t(ui_.algorithm)].description.c_str());
  for (Parameter& p : ui_.parameters) parameter_widget(p);
  for (std::string_view name : linked_tracks()) {
    if (ImGui::RadioButton(std::string(name).c_str(), ui_.track->name == name))
      ui_.track = &track_named(name);
    ImGui::SameLine();
  }
  ImGui::NewLine();
  // An algorithm may call another side's local operations (A2 on the reference's A1).
  const std::string ops_label = ui_.ops_track ? std::string(ui_.ops_track->name) : "same track";
  if (ImGui::BeginCombo("local operations", ops_label.c_str())) {
    if (ImGui::Selectable("same track", !ui_.ops_track)) ui_.ops_track = nullptr;
    for (std::string_view name : linked_tracks())
      if (ImGui::Selectable(std::string(name).c_str(),
                            ui_.ops_track && ui_.ops_track->name == name))
        ui_.ops_track = &track_named(name);
    ImGui::EndCombo();
  }
  ImGui::Checkbox("checked", &ui_.checked);
  const bool running = session().running();
  ImGui::BeginDisabled(running);
  if (ImGui::Button("run (Enter)")) start_run();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!running);
  if (ImGui::Button("cancel (Esc)")) {
    for (auto& v : views_) {
      if (v) v->session->cancel_run();
    }
  }
  ImGui::EndDisabled();
  if (const Run* run = session().run()) {
    const RunOutcome outcome = run->outcome();
    ImGui::Text("%s: %s, %zu steps", run->request().algorithm->name.c_str(),
                run_status_name(outcome.status), run->journal().size());
  }
}

void App::panel_timeline() {
  Session& s = session();
  const float scale = display_.presentation ? 2.0f : 1.0f;
  ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(
      ImVec2(viewport->Pos.x, viewport->Pos.y + viewport->Size.y - timeline_height()),
      ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(viewport->Size.x, timeline_height()), ImGuiCond_Always);
  ImGui::Begin("timeline", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
  const auto button = [](const char* label) {
    ImGui::SameLine();
    return ImGui::Button(label);
  };
  if (ImGui::Button("|<")) seek_all(0);
  if (button("<< phase")) move_all(StepKind::Phase, false);
  if (button("< iteration")) move_all(StepKind::Iteration, false);
  if (button("< step")) step_all(-1);
  if (button(ui_.playing ? "pause" : "play")) ui_.playing = !ui_.playing;
  if (button("step >")) step_all(1);
  if (button("iteration >")) move_all(StepKind::Iteration, true);
  if (button("phase >>")) move_all(StepKind::Phase, true);
  if (button(">|")) seek_all(s.steps());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(160 * scale);
  float speed = float(ui_.speed);
  if (ImGui::SliderFloat("steps/s", &speed, 0.25f, 10000.0f, "%.1f", ImGuiSliderFlags_Logarithmic))
    ui_.speed = speed;
  int cursor = int(s.cursor());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##scrub", &cursor, 0, int(s.steps()))) seek_all(std::size_t(cursor));
  ImGui::TextUnformatted(s.step_label().c_str());
  if (ui_.divergence) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "  | student and reference diverge at step %zu",
                       *ui_.divergence);
    ImGui::SameLine();
    if (ImGui::SmallButton("go")) seek_all(*ui_.divergence);
  }
  const Message& m = s.message();
  const ImVec4 color = m.level == MessageLevel::Error     ? ImVec4(1, 0.25f, 0.25f, 1)
                       : m.level == MessageLevel::Warning ? ImVec4(0.9f, 0.6f, 0.1f, 1)
                                                          : ImVec4(0.3f, 0.6f, 0.3f, 1);
  ImGui::TextColored(color, "%s", m.text.c_str());
  ImGui::End();
}

}  // namespace dgp::viewer::gl
