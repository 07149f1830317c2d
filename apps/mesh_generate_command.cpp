// `hydrobem mesh generate KIND --panels N [parameters] -o FILE`: a generated body mesh
// (meshes/generators.hpp, meshes/tanker_hull.hpp), written by extension (meshes/mesh_io.hpp).
//
//   hydrobem mesh generate hemisphere --panels 1600 --radius 1 -o hemisphere.gdf
//   hydrobem mesh generate cylinder --panels 2000 --radius 0.35 --draft 0.63 --lid 0.05 -o cyl.gdf
//   hydrobem mesh generate esso-osaka --panels 6748 --half -o esso_osaka.gdf
//
// Parameters that do not belong to KIND are rejected. --lid SIZE adds lid panels of that size on
// the interior waterplane (meshes/lid.hpp).
#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "apps/command_registry.hpp"
#include "apps/output.hpp"
#include "core/error.hpp"
#include "meshes/generators.hpp"
#include "meshes/hydrostatics.hpp"
#include "meshes/lid.hpp"
#include "meshes/mesh_io.hpp"
#include "meshes/tanker_hull.hpp"

namespace hydrobem::app {
namespace {

using meshes::GeneratorKind;

struct GenerateArguments {
  std::string kind;
  std::size_t panels = 0;
  std::string output;
  bool half = false;
  double lid_size = 0.0;
  bool json = false;
  // Dimensions, by option name without the dashes; only those given are set.
  std::map<std::string, double> dimensions;
};

struct Generated {
  meshes::Mesh mesh;
  nlohmann::json parameters;
};

// A dimension option of a generator: its name on the command line and the member it sets.
template <typename Options>
using Dimension = std::pair<const char*, double Options::*>;

const Dimension<meshes::HemisphereOptions> kHemisphere[] = {{"radius", &meshes::HemisphereOptions::radius}};
const Dimension<meshes::CylinderOptions> kCylinder[] = {{"radius", &meshes::CylinderOptions::radius},
                                                        {"draft", &meshes::CylinderOptions::draft}};
const Dimension<meshes::BargeOptions> kBarge[] = {{"length", &meshes::BargeOptions::length},
                                                  {"beam", &meshes::BargeOptions::beam},
                                                  {"draft", &meshes::BargeOptions::draft}};
const Dimension<meshes::WigleyOptions> kWigley[] = {{"length", &meshes::WigleyOptions::length},
                                                    {"beam", &meshes::WigleyOptions::beam},
                                                    {"draft", &meshes::WigleyOptions::draft}};
const Dimension<meshes::TankerOptions> kTanker[] = {
    {"length", &meshes::TankerOptions::length},
    {"beam", &meshes::TankerOptions::beam},
    {"draft", &meshes::TankerOptions::draft},
    {"cb", &meshes::TankerOptions::block_coefficient},
    {"bilge-radius", &meshes::TankerOptions::bilge_radius},
    {"bow-length", &meshes::TankerOptions::bow_length},
    {"stern-length", &meshes::TankerOptions::stern_length},
    {"stern-fullness", &meshes::TankerOptions::stern_fullness}};

// Rejects a dimension given on the command line that is not one of `names`.
void require_dimensions_of(const GenerateArguments& args, const std::vector<std::string_view>& names) {
  for (const auto& [given, value] : args.dimensions) {
    if (std::find(names.begin(), names.end(), given) == names.end())
      throw InputError("", 0, "--" + given, "does not apply to " + args.kind);
  }
}

// The generator's defaults, then the dimensions given, the panel target and --half.
template <typename Options, std::size_t N>
Options options_from(const GenerateArguments& args, const Dimension<Options> (&dimensions)[N]) {
  std::vector<std::string_view> names;
  for (const auto& dimension : dimensions) names.push_back(dimension.first);
  require_dimensions_of(args, names);
  Options o;
  for (const auto& [name, member] : dimensions) {
    if (const auto found = args.dimensions.find(name); found != args.dimensions.end()) o.*member = found->second;
  }
  if (args.panels) o.panels = args.panels;
  o.half = args.half;
  return o;
}

// The body and the dimensions it was made with, named as in JSON ("bilge_radius" of --bilge-radius).
template <typename Options, std::size_t N>
Generated generate_body(const GenerateArguments& args, const Dimension<Options> (&dimensions)[N],
                        meshes::Mesh (*make)(const Options&)) {
  const Options o = options_from(args, dimensions);
  Generated out{make(o), nlohmann::json::object()};
  for (const auto& [name, member] : dimensions) {
    std::string key(name);
    std::replace(key.begin(), key.end(), '-', '_');
    out.parameters[key] = o.*member;
  }
  return out;
}

Generated generate(GeneratorKind kind, const GenerateArguments& args) {
  switch (kind) {
    case GeneratorKind::Hemisphere: return generate_body(args, kHemisphere, &meshes::generate_hemisphere);
    case GeneratorKind::Cylinder: return generate_body(args, kCylinder, &meshes::generate_cylinder);
    case GeneratorKind::Barge: return generate_body(args, kBarge, &meshes::generate_barge);
    case GeneratorKind::Wigley: return generate_body(args, kWigley, &meshes::generate_wigley);
    case GeneratorKind::Tanker: {
      Generated out = generate_body(args, kTanker, &meshes::generate_tanker);
      out.parameters["bow_exponent"] = meshes::tanker_bow_exponent(options_from(args, kTanker));
      return out;
    }
    case GeneratorKind::EssoOsaka: {
      require_dimensions_of(args, {});
      const meshes::EssoOsakaModel model = meshes::esso_osaka(args.panels ? args.panels : 6748, args.half);
      return {model.mesh,
              {{"length", model.hull.length}, {"beam", model.hull.beam}, {"draft", model.hull.draft},
               {"cb", model.hull.block_coefficient}, {"bilge_radius", model.hull.bilge_radius},
               {"rho", model.rho}, {"mass", model.mass.mass}}};
    }
  }
  throw InputError("", 0, "kind", "unknown generator");
}

void run_generate(const GenerateArguments& args) {
  Generated generated = generate(meshes::generator_kind_from_string(args.kind), args);
  if (args.lid_size > 0.0) generated.mesh = meshes::add_lid(generated.mesh, {args.lid_size});
  meshes::write_mesh(generated.mesh, args.output);

  const std::size_t body = generated.mesh.count(meshes::PanelKind::Body);
  const std::size_t lid = generated.mesh.count(meshes::PanelKind::Lid);
  if (args.json) {
    print_json({{"kind", args.kind},
                {"file", args.output},
                {"name", generated.mesh.name},
                {"body_panels", body},
                {"lid_panels", lid},
                {"full_body_panels", body * generated.mesh.symmetry.copies()},
                {"half", args.half},
                {"target_panels", args.panels},
                {"parameters", generated.parameters}});
    return;
  }
  std::cout << "wrote " << args.output << ": " << generated.mesh.name << "\n"
            << "  body panels " << body;
  if (generated.mesh.symmetry.y_plane) std::cout << " (half y >= 0; full body " << 2 * body << ")";
  std::cout << "\n";
  if (lid > 0) std::cout << "  lid panels  " << lid << " (size " << args.lid_size << " m)\n";
  for (const auto& [name, value] : generated.parameters.items()) {
    std::cout << "  " << name << " = " << value.dump() << "\n";
  }
}

void add_mesh_generate_command(CLI::App& app) {
  CLI::App* mesh = nullptr;
  try {
    mesh = app.get_subcommand("mesh");
  } catch (const CLI::OptionNotFound&) {
    mesh = app.add_subcommand("mesh", "Look at, convert and generate panel meshes");
    mesh->require_subcommand(1);
  }
  static GenerateArguments args;
  static double radius, draft, length, beam, cb, bilge, bow, stern, fullness;
  auto* cmd = mesh->add_subcommand(
      "generate", "Generate a body mesh (open at the waterline, normals out of the body)");
  cmd->add_option("kind", args.kind,
                  "hemisphere, cylinder, barge, wigley, tanker or esso-osaka")->required();
  cmd->add_option("--panels", args.panels, "Full-body panel count to aim at (within 2 %)");
  cmd->add_option("-o,--output", args.output, "Output file (.gdf, .vtk, .stl, .obj, .ply)")->required();
  cmd->add_flag("--half", args.half, "Only the half y >= 0, flagged symmetric (ISY = 1)");
  cmd->add_option("--lid", args.lid_size, "Add lid panels of this size (m) on the interior waterplane");
  cmd->add_flag("--json", args.json, "Print one JSON object on stdout");
  struct Dimension { const char* name; double* value; const char* help; };
  const Dimension dimensions[] = {
      {"radius", &radius, "Radius (m): hemisphere, cylinder"},
      {"draft", &draft, "Draft (m): cylinder, barge, wigley, tanker"},
      {"length", &length, "Length (m): barge, wigley, tanker"},
      {"beam", &beam, "Beam (m): barge, wigley, tanker"},
      {"cb", &cb, "Block coefficient: tanker"},
      {"bilge-radius", &bilge, "Bilge radius (m): tanker"},
      {"bow-length", &bow, "Entrance length / L: tanker"},
      {"stern-length", &stern, "Run length / L: tanker"},
      {"stern-fullness", &fullness, "Run exponent / entrance exponent: tanker"},
  };
  static std::vector<std::pair<Dimension, CLI::Option*>> given;
  for (const Dimension& d : dimensions) {
    given.emplace_back(d, cmd->add_option(std::string("--") + d.name, *d.value, d.help));
  }
  cmd->callback([] {
    for (const auto& [dimension, option] : given) {
      if (option->count() > 0) args.dimensions[dimension.name] = *dimension.value;
    }
    run_generate(args);
  });
}

const RegisterCommand registration{"mesh generate", 11, &add_mesh_generate_command};

}  // namespace
}  // namespace hydrobem::app
