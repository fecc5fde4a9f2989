// The panels: display options, the selection's inspector and local operations,
// statistics, the message line and the key legend. The run and timeline panels are in
// panels_run.cpp. Each panel only calls App and Session actions, like the keys do.

#include <imgui.h>

#include "viewer/core/intersections.h"
#include "viewer/gl/app.h"

namespace dgp::viewer::gl {
namespace {

ImVec4 color_of(MessageLevel level) {
  switch (level) {
    case MessageLevel::Info: return ImVec4(0.5f, 0.8f, 0.5f, 1.0f);
    case MessageLevel::Warning: return ImVec4(0.95f, 0.75f, 0.2f, 1.0f);
    case MessageLevel::Error: return ImVec4(1.0f, 0.3f, 0.3f, 1.0f);
  }
  return ImVec4(1, 1, 1, 1);
}

void apply_style(bool presentation) {
  ImGui::GetIO().FontGlobalScale = presentation ? 1.6f : 1.0f;
  if (presentation) {
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.Colors[ImGuiCol_WindowBg] = ImVec4(0, 0, 0, 1);
    style.Colors[ImGuiCol_Text] = ImVec4(1, 1, 1, 1);
    style.Colors[ImGuiCol_Border] = ImVec4(1, 1, 1, 1);
  } else {
    ImGui::StyleColorsLight();
  }
}

const char* const kMapNames[] = {"none", "valence (deviation from 6/4)", "corner angle (min)",
                                 "scalar (height)"};

}  // namespace

void App::draw_panels() {
  apply_style(display_.presentation);
  if (display_.presentation) {
    if (ui_.legend) panel_legend();
  } else {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, 760), ImGuiCond_FirstUseEver);
    ImGui::Begin("dgp-view");
    ImGui::TextUnformatted(mesh_name_.c_str());
    if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) panel_display();
    if (ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) panel_selection();
    if (ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) panel_run();
    if (ImGui::CollapsingHeader("Statistics")) panel_statistics();
    ImGui::End();
  }
  panel_timeline();
}

void App::panel_display() {
  bool flat = display_.shading == Shading::Flat;
  if (ImGui::Checkbox("flat shading (1)", &flat))
    display_.shading = flat ? Shading::Flat : Shading::Smooth;
  ImGui::Checkbox("wireframe (2)", &display_.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("arrows (3)", &display_.arrows);
  ImGui::Checkbox("vertices (4)", &display_.vertices);
  ImGui::SameLine();
  ImGui::Checkbox("boundary (5)", &display_.boundary);
  int map = int(display_.color_map);
  if (ImGui::Combo("colour (6)", &map, kMapNames, 4)) display_.color_map = ColorMap(map);
  ImGui::Checkbox("presentation (P)", &display_.presentation);
  ImGui::Checkbox("intersections", &display_.intersections);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("faces that cross another face (away from what they share) in yellow");
  ImGui::SameLine();
  if (ImGui::Button("next step adding one")) seek_next_new_intersection(session());
  bool side = ui_.side_by_side;
  if (ImGui::Checkbox("student | reference side by side (7)", &side)) set_side_by_side(side);
  if (ImGui::Button("fit view (0)")) camera_.fit(bounding_box(session().mesh()));
}

void App::panel_selection() {
  Session& s = session();
  if (!s.selection) {
    ImGui::TextWrapped("Click a vertex, edge, face or halfedge (near an edge inside its face).");
  } else {
    ImGui::TextUnformatted(inspect(s.mesh(), *s.selection).c_str());
  }
  static const Walk walks[] = {Walk::Next, Walk::Prev, Walk::Twin, Walk::Vertex,
                               Walk::Tip,  Walk::Edge, Walk::Face, Walk::Halfedge};
  for (int i = 0; i < 8; ++i) {
    if (i % 4) ImGui::SameLine();
    if (ImGui::Button(walk_name(walks[i]))) s.walk_selection(walks[i]);
  }
  ImGui::Separator();
  ImGui::Text("operations on the %s track (Tab switches):", std::string(ui_.track->name).c_str());
  int shown = 0;
  for (const FunctionInfo& op : assignment_functions()) {
    if (op.kind != FunctionKind::LocalOperation) continue;
    if (shown++ % 4) ImGui::SameLine();
    if (ImGui::Button(std::string(short_name(op)).c_str())) s.apply(op, *ui_.track);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s (%s, handout %s)", std::string(op.name).c_str(),
                        std::string(op.element).c_str(), std::string(op.section).c_str());
  }
  if (ImGui::Button("undo (Z)")) s.undo();
  ImGui::SameLine();
  if (ImGui::Button("redo (Y)")) s.redo();
}

void App::panel_statistics() {
  Session& s = session();
  if (ui_.stats_cursor != int(s.cursor())) {  // once per step, not per frame
    ui_.stats = mesh_stats(s.mesh());
    ui_.stats_cursor = int(s.cursor());
  }
  const MeshStats& st = ui_.stats;
  ImGui::Text("V %zu  E %zu  F %zu", st.vertices, st.edges, st.faces);
  if (st.topology) {
    ImGui::Text("genus %ld  boundary loops %zu  components %zu", st.topology->genus,
                st.topology->boundary_loops, st.topology->components);
  } else {
    ImGui::TextColored(color_of(MessageLevel::Error), "invalid mesh: no genus");
  }
  const auto plot = [](const char* label, const Histogram& h) {
    ImGui::Text("%s  [%.3g, %.3g]", label, h.min, h.max);
    ImGui::PlotHistogram(label, h.counts.data(), int(h.counts.size()), 0, nullptr, 0.0f, FLT_MAX,
                         ImVec2(0, 60));
  };
  plot("valence 0..12", st.valence);
  plot("corner angle (deg)", st.angle);
  plot("edge length", st.edge_length);
}

void App::panel_legend() {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + viewport->Size.x - 8, viewport->Pos.y + 8),
                          ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("keys (L hides)", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
  std::string operations;  // "Shift+F flip  Shift+S split ...", four to a line
  int shown = 0;
  for (const FunctionInfo& op : assignment_functions()) {
    if (op.kind != FunctionKind::LocalOperation || !operation_key(op)) continue;
    operations += std::string(shown && shown % 4 == 0 ? "\n"
                              : shown                 ? "  "
                                                      : "") +
                  "Shift+" + char(operation_key(op) - 'a' + 'A') + " " +
                  std::string(short_name(op));
    ++shown;
  }
  ImGui::TextUnformatted(("mouse: drag orbit, shift/right-drag pan, wheel zoom, click select\n"
                          "N/M next/prev  T twin  V vertex  E edge  F face  H halfedge\n" +
                          operations + "  Tab track\n")
                             .c_str());
  ImGui::TextUnformatted(
      "Z undo  Y redo   Enter run  Esc cancel\n"
      "Left/Right step  Shift+Left/Right iteration  Up/Down phase\n"
      "Home/End  Space play  -/= speed\n"
      "1 flat  2 wire  3 arrows  4 vertices  5 boundary  6 colours\n"
      "7 side by side  0 fit  P presentation  L legend  Ctrl+Q quit");
  Session& s = session();
  ImGui::Text("track: %s", std::string(ui_.track->name).c_str());
  if (s.selection)
    ImGui::Text("selected: %s", element_name(s.selection->kind, s.selection->index).c_str());
  ImGui::End();
}

}  // namespace dgp::viewer::gl
