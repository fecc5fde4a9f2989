// dgp apply OP FILE (--edge N | --between A B | --face N) [--track T] [--checked] -o OUT:
// runs one A1 local operation through a track, reports what it returned, validates the
// result and writes it. Exit 0 applied (and valid), 1 refused (OUT holds the unchanged
// mesh), broken result or NotImplemented (OUT not written), 2 bad input or usage.

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "assignment/functions.h"
#include "assignment/ops.h"
#include "cli/commands.h"
#include "mesh/compare.h"
#include "mesh/io.h"
#include "mesh/validate.h"

namespace dgp::cli {
namespace {

struct ApplyArgs {
  std::string op;
  std::string file;
  std::string out;
  std::string track;  // empty: default_track()
  long long edge = -1;
  long long face = -1;
  std::vector<long long> between;
  bool has_edge = false;
  bool has_face = false;
  bool checked = false;
};

Index checked_id(long long id, std::size_t slots, const char* option, const char* plural) {
  if (id < 0 || std::size_t(id) >= slots) {
    throw InvalidInput(std::string(option) + " " + std::to_string(id) +
                       " is out of range (the mesh has " + std::to_string(slots) + " " + plural +
                       ")");
  }
  return Index(id);
}

// The edge joining --between A B. \throw InvalidInput when there is none.
Edge edge_between(const Mesh& mesh, long long a, long long b) {
  const Vertex va = mesh.vertex(checked_id(a, mesh.vertex_slots(), "--between", "vertices"));
  const Vertex vb = mesh.vertex(checked_id(b, mesh.vertex_slots(), "--between", "vertices"));
  if (!va.is_isolated()) {
    for (Halfedge h : va.outgoing()) {
      if (h.tip() == vb) return h.edge();
    }
  }
  throw InvalidInput("--between " + std::to_string(a) + " " + std::to_string(b) +
                     ": no edge joins v" + std::to_string(a) + " and v" + std::to_string(b));
}

// The element the operation runs on: an edge or a face index, checked against the mesh.
Index target_index(const ApplyArgs& args, const FunctionInfo& info, const Mesh& mesh) {
  const std::string op(short_name(info));
  if (info.element == "face") {
    if (!args.has_face) throw InvalidInput(op + " needs --face N");
    return checked_id(args.face, mesh.face_slots(), "--face", "faces");
  }
  if (args.has_face) {
    throw InvalidInput(op +
                       " takes an edge (--edge N or --between A B), "
                       "not --face");
  }
  if (args.has_edge) return checked_id(args.edge, mesh.edge_slots(), "--edge", "edges");
  if (args.between.size() == 2) return edge_between(mesh, args.between[0], args.between[1]).index();
  throw InvalidInput(op + " needs --edge N or --between A B");
}

// Runs the track's function through Ops (unchecked: --checked is judged here, on the whole
// mesh); the returned element's name, or nullopt for a refusal.
std::optional<std::string> run_op(const Track& track, const FunctionInfo& info, Mesh& mesh,
                                  Index i) {
  Ops ops(mesh, {.track = &track});
  const ElementKind kind = info.element == "face" ? ElementKind::Face : ElementKind::Edge;
  const std::optional<ElementRef> result = ops.apply(info.name, {kind, i});
  if (!result) return std::nullopt;
  return element_name(result->kind, result->index);
}

// A reason the contract gives for refusing, when one is cheap to see; "" otherwise.
std::string refusal_reason(std::string_view op, const Mesh& mesh, Index i) {
  if (op == "flip_edge" || op == "dissolve_edge") {
    const Edge e = mesh.edge(i);
    if (e.is_boundary()) return to_string(e) + " is a boundary edge";
    if (op == "flip_edge") {
      const Vertex c = e.halfedge().next().tip();
      const Vertex d = e.halfedge().twin().next().tip();
      for (Vertex w : c.neighbors()) {
        if (w == d) return to_string(c) + " and " + to_string(d) + " are already joined by an edge";
      }
    }
  }
  if (op == "collapse_face") {
    for (Vertex v : mesh.face(i).vertices()) {
      if (v.is_boundary()) return "corner " + to_string(v) + " is on the boundary";
    }
  }
  return "";
}

bool has_isolated_vertex(const Mesh& mesh) {
  for (Vertex v : mesh.vertices()) {
    if (v.is_isolated()) return true;
  }
  return false;
}

int report_broken(const ApplyArgs& args, const std::string& call, const ValidationReport& report) {
  for (const Violation& violation : report.violations) {
    std::cout << call << ": " << violation.to_string() << '\n';
  }
  print_error(args.file + ": " + call + " broke the mesh (" + std::to_string(report.total) +
              (report.total == 1 ? " violation" : " violations") + "); " + args.out +
              " was not written");
  return kInvalid;
}

void write_result(const ApplyArgs& args, const Mesh& mesh) {
  const MeshFormat format = format_from_path(args.out);  // the temporary's name has no extension
  write_atomically(args.out, [&](const std::string& path) { write_mesh(mesh, path, format); });
}

int run_apply(const ApplyArgs& args) {
  format_from_path(args.out);  // an unknown output extension fails before any work
  const FunctionInfo& info = local_operation(args.op);
  const Track& track = args.track.empty() ? default_track() : track_named(args.track);
  Mesh mesh = load_mesh(args.file);
  const Index i = target_index(args, info, mesh);
  const std::string call =
      std::string(short_name(info)) + " " +
      element_name(info.element == "face" ? ElementKind::Face : ElementKind::Edge, i);
  const bool isolated = has_isolated_vertex(mesh);
  const std::optional<Mesh> before = args.checked ? std::optional<Mesh>(mesh) : std::nullopt;
  std::optional<std::string> result;
  try {
    result = run_op(track, info, mesh, i);
  } catch (const NotImplemented& error) {
    print_error(error.what());
    return kInvalid;
  } catch (const std::exception& error) {
    print_error(args.file + ": " + std::string(info.name) + " threw: " + error.what() + "; " +
                args.out + " was not written");
    return kInvalid;
  }
  if (!result) {
    if (before && !identical_records(*before, mesh)) {
      print_error(args.file + ": " + call +
                  " refused but changed the mesh (a refusal must leave "
                  "it unchanged, bit for bit); " +
                  args.out + " was not written");
      return kInvalid;
    }
    std::string reason = track.name == "reference" ? refusal_reason(info.name, mesh, i) : "";
    std::cout << call << ": refused (the operation returned nullopt; the mesh is unchanged)"
              << (reason.empty() ? "" : ": " + reason) << '\n';
    write_result(args, mesh);
    return kInvalid;
  }
  ValidateOptions options;
  options.allow_isolated_vertices = isolated;
  if (const ValidationReport report = validate(mesh, options); !report.ok()) {
    return report_broken(args, std::string(info.name) + "(" + call.substr(call.find(' ') + 1) + ")",
                         report);
  }
  write_result(args, mesh);
  std::cout << call << ": returned " << *result << " (" << count_summary(mesh) << ") -> "
            << args.out << '\n';
  return kSuccess;
}

}  // namespace

Command add_apply_command(CLI::App& app) {
  auto args = std::make_shared<ApplyArgs>();
  CLI::App* sub = app.add_subcommand("apply", "Run one local operation (A1) on a mesh file.");
  std::vector<std::string> names;  // short names ("flip"), and full ones ("flip_edge")
  std::string listed;
  for (const FunctionInfo& info : assignment_functions()) {
    if (info.kind != FunctionKind::LocalOperation) continue;
    names.emplace_back(short_name(info));
    if (info.name != short_name(info)) names.emplace_back(info.name);
    listed += (listed.empty() ? "" : ", ") + std::string(short_name(info)) + " (" +
              std::string(info.element) + ")";
  }
  sub->add_option("OP", args->op, "the operation: " + listed)
      ->required()
      ->check(CLI::IsMember(names));
  sub->add_option("FILE", args->file, "input mesh file (.obj, .off or .ply)")->required();
  CLI::Option* edge = sub->add_option("--edge", args->edge, "the edge to operate on, by index");
  CLI::Option* between =
      sub->add_option("--between", args->between, "the edge joining vertices A and B")->expected(2);
  CLI::Option* face = sub->add_option("--face", args->face, "the face to operate on, by index");
  edge->excludes(between)->excludes(face);
  between->excludes(face);
  sub->add_option("--track", args->track, "student or reference (default: the build's)")
      ->check(CLI::IsMember({"student", "reference"}));
  sub->add_flag("--checked", args->checked, "also check that a refusal left the mesh unchanged");
  sub->add_option("-o,--out", args->out, "output mesh file")->required();
  sub->footer(
      "Prints the element returned, e.g. 'split e5: returned v40'. Element ids are those of\n"
      "the mesh in memory: OUT is written packed, so after an operation that erases elements\n"
      "its ids may differ. The result is validated before it is written.\n"
      "Exit status: 0 applied and valid; 1 refused (OUT holds the unchanged mesh), the result\n"
      "is invalid or the operation is not implemented (OUT not written); 2 bad input or usage\n"
      "(unreadable FILE, an id out of range, no edge between A and B).");
  return {sub, [args, edge, face] {
            args->has_edge = edge->count() > 0;
            args->has_face = face->count() > 0;
            return run_guarded(args->file, [&] { return run_apply(*args); });
          }};
}

}  // namespace dgp::cli
