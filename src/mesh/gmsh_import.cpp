// Meshing and mesh import through the gmsh C++ API.
#include <gmsh.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <unordered_map>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "gmsh_grains.hpp"
#include "gmsh_model.hpp"
#include "jitter.hpp"

namespace hydrofrac {

namespace {
PetscErrorCode read_options_block(MPI_Comm comm, MeshOptions& o) {
  char file[PETSC_MAX_PATH_LEN] = "", save[PETSC_MAX_PATH_LEN] = "";
  char* groups[64] = {nullptr};
  PetscInt group_count = 64;
  PetscBool have_groups = PETSC_FALSE;
  char surface[256] = "", name[256] = "dfn", grain_surface[256] = "";
  PetscInt seed = static_cast<PetscInt>(o.dfn.seed), grain_seed = static_cast<PetscInt>(o.grains.seed);
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "mesh_", "Mesh (gmsh) options", "mesh");
  PetscCall(PetscOptionsString("-file", "Geometry .geo (meshed with gmsh) or mesh .msh (format 4.1)", "", file, file,
                               sizeof file, nullptr));
  PetscCall(PetscOptionsReal("-size", "Target element size (m)", "", o.size, &o.size, nullptr));
  PetscCall(PetscOptionsStringArray("-refine",
                                    "Physical surfaces (refined all through), curves and points (refined near) to "
                                    "refine (comma list)",
                                    "", groups, &group_count, &have_groups));
  PetscCall(PetscOptionsReal("-refine_size", "Element size at the refined groups (m)", "", o.refine_size,
                             &o.refine_size, nullptr));
  PetscCall(PetscOptionsReal("-refine_distance", "Distance over which the size grows back to -mesh_size (m)", "",
                             o.refine_distance, &o.refine_distance, nullptr));
  PetscCall(PetscOptionsInt("-algorithm", "gmsh 2D algorithm: 5 Delaunay, 6 Frontal-Delaunay (unstructured)", "",
                            o.algorithm, &o.algorithm, nullptr));
  PetscCall(PetscOptionsString("-save", "Write the generated mesh to this .msh file (format 4.1)", "", save, save,
                               sizeof save, nullptr));
  PetscCall(PetscOptionsInt("-verbosity", "gmsh messages: 0 none, 1 warnings, 2 progress", "", o.verbosity,
                            &o.verbosity, nullptr));
  PetscCall(PetscOptionsReal("-jitter",
                             "Move each interior node by a random vector of up to this fraction of its shortest "
                             "edge (boundaries and curves keep theirs): a mesh without rows, and realisations by "
                             "seed; 0 = off (-)",
                             "", o.jitter, &o.jitter, nullptr));
  PetscCall(PetscOptionsInt("-jitter_seed", "Seed of -mesh_jitter (-)", "", o.jitter_seed, &o.jitter_seed, nullptr));
  PetscCall(PetscOptionsInt("-dfn_count", "Number of DFN segments to generate; 0 = none (-)", "", o.dfn.count,
                            &o.dfn.count, nullptr));
  PetscCall(PetscOptionsString("-dfn_surface", "Physical surface to place them in (default: the first)", "", surface,
                               surface, sizeof surface, nullptr));
  PetscCall(PetscOptionsString("-dfn_name", "Physical curve name of the DFN", "", name, name, sizeof name, nullptr));
  PetscCall(PetscOptionsReal("-dfn_length_mean", "Mean segment length, log-normal (m)", "", o.dfn.length_mean,
                             &o.dfn.length_mean, nullptr));
  PetscCall(PetscOptionsReal("-dfn_length_std", "Standard deviation of the length (m); 0 = constant", "",
                             o.dfn.length_std, &o.dfn.length_std, nullptr));
  PetscCall(PetscOptionsReal("-dfn_orientation_mean", "Mean orientation from the x axis (degrees)", "",
                             o.dfn.orientation_mean, &o.dfn.orientation_mean, nullptr));
  PetscCall(PetscOptionsReal("-dfn_orientation_std", "Standard deviation of the orientation, normal (degrees)", "",
                             o.dfn.orientation_std, &o.dfn.orientation_std, nullptr));
  PetscCall(PetscOptionsInt("-dfn_seed", "Seed of the DFN generator (-)", "", seed, &seed, nullptr));
  PetscCall(PetscOptionsInt("-grains",
                            "Conforming Voronoi grains cut into the surface: straight grain edges the mesh "
                            "follows (OpenCASCADE .geo); 0 = none (-)",
                            "", o.grains.count, &o.grains.count, nullptr));
  PetscCall(PetscOptionsString("-grain_surface", "Physical surface the grains fill (default: the first)", "",
                               grain_surface, grain_surface, sizeof grain_surface, nullptr));
  PetscCall(PetscOptionsInt("-grain_seed", "Seed of the grain generator (-)", "", grain_seed, &grain_seed, nullptr));
  PetscCall(PetscOptionsReal("-grain_elements_across",
                             "Elements across the narrowest grain: the element size inside the grains is the "
                             "seed spacing (0.7 of the mean) over this (-)",
                             "", o.grains.elements_across, &o.grains.elements_across, nullptr));
  PetscOptionsEnd();
  o.grains.surface = grain_surface;
  o.grains.seed = grain_seed;
  o.dfn.surface = surface;
  o.dfn.name = name;
  o.dfn.seed = seed;
  o.file = file;
  o.save_file = save;
  o.refine_groups.clear();
  if (have_groups)
    for (PetscInt i = 0; i < group_count; ++i) {
      o.refine_groups.emplace_back(groups[i]);
      PetscCall(PetscFree(groups[i]));
    }
  PetscFunctionReturn(PETSC_SUCCESS);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && std::equal(tail.rbegin(), tail.rend(), s.rbegin());
}

// gmsh keeps process-wide state: initialise it for exactly the span of one import. Its messages go to
// its logger (the terminal only at -mesh_verbosity 2): a failure then becomes one line of ours, and
// the warnings are printed as such.
struct GmshSession {
  explicit GmshSession(int verbosity) : verbosity_(verbosity) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", verbosity >= 2 ? 1 : 0);
    gmsh::option::setNumber("General.Verbosity", verbosity >= 2 ? 4 : (verbosity == 1 ? 2 : 1));
    gmsh::logger::start();
  }
  std::string last_error() const {
    std::string error;
    gmsh::logger::getLastError(error);
    return error;
  }
  void print_warnings() const {
    if (verbosity_ != 1) return;
    std::vector<std::string> log;
    gmsh::logger::get(log);
    for (const std::string& line : log)
      if (line.rfind("Warning", 0) == 0) std::printf("warning: gmsh: %s\n", line.c_str());
  }
  ~GmshSession() {
    gmsh::logger::stop();
    gmsh::finalize();
  }
  int verbosity_;
};

// glibc keeps freed small blocks (gmsh's model, the edge map) in the heap, where the large arrays
// that follow, mapped on their own, cannot use them: hand them back, so that the resident memory
// of a run is its state and not the mesher's leftovers (benchmarks/README.md, memory).
void return_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}
}  // namespace

MeshOptions read_mesh_options(MPI_Comm comm) {
  MeshOptions o;
  HF_PETSC(read_options_block(comm, o));
  require_file_readable("mesh_file", o.file);
  if (!ends_with(o.file, ".geo") && !ends_with(o.file, ".msh"))
    throw InputError("option -mesh_file = " + o.file + ": unknown mesh format; give a .geo or a .msh file");
  if (ends_with(o.file, ".geo")) require_positive("mesh_size", o.size, "m");
  if (!o.refine_groups.empty()) {
    require_positive("mesh_refine_size", o.refine_size, "m");
    require_positive("mesh_refine_distance", o.refine_distance, "m");
    if (o.refine_size > o.size)
      throw InputError("option -mesh_refine_size = " + format_number(o.refine_size) +
                       " m is out of range: it must not exceed -mesh_size = " + format_number(o.size) + " m");
  }
  if (o.dfn.count < 0) throw InputError("option -mesh_dfn_count = " + std::to_string(o.dfn.count) + " must be >= 0");
  if (o.dfn.count > 0) {
    if (!ends_with(o.file, ".geo"))
      throw InputError("option -mesh_dfn_count: a DFN is generated into a .geo geometry, not into a .msh mesh");
    require_positive("mesh_dfn_length_mean", o.dfn.length_mean, "m");
    require_nonnegative("mesh_dfn_length_std", o.dfn.length_std, "m");
    require_nonnegative("mesh_dfn_orientation_std", o.dfn.orientation_std, "degrees");
    o.dfn.clearance = 0.5 * o.size;
  }
  if (o.grains.count < 0)
    throw InputError("option -mesh_grains = " + std::to_string(o.grains.count) + " must be >= 0");
  if (o.grains.count > 0 && !ends_with(o.file, ".geo"))
    throw InputError("option -mesh_grains: grains are cut into a .geo geometry, not into a .msh mesh");
  if (!(o.grains.elements_across >= 1.0))
    throw InputError("option -mesh_grain_elements_across = " + format_number(o.grains.elements_across) +
                     " is out of range: at least 1 element across a grain");
  if (!(o.jitter >= 0.0 && o.jitter <= 0.4))
    throw InputError("option -mesh_jitter = " + format_number(o.jitter) +
                     " is out of range: a fraction of the shortest edge at a node, from 0 to 0.4");
  if (o.algorithm < 1 || o.algorithm > 9)
    throw InputError("option -mesh_algorithm = " + std::to_string(o.algorithm) + " is out of range: use 5 or 6");
  return o;
}

namespace {
// The curves that bound the surfaces or lie embedded in them (a notch, a well).
std::vector<double> curves_of(const std::vector<double>& surfaces) {
  std::vector<double> curves;
  for (double s : surfaces) {
    gmsh::vectorpair boundary;
    gmsh::model::getBoundary({{2, static_cast<int>(s)}}, boundary, false, false, false);
    for (auto [dim, tag] : boundary) curves.push_back(std::abs(tag));
    gmsh::vectorpair embedded;  // a notch or a well inside the surface takes its size too
    gmsh::model::mesh::getEmbedded(2, static_cast<int>(s), embedded);
    for (auto [dim, tag] : embedded)
      if (dim == 1) curves.push_back(tag);
  }
  return curves;
}

// A size all through the surfaces (and on their boundaries); nothing set elsewhere.
int restricted_size(const std::vector<double>& surfaces, const std::vector<double>& their_curves, double size) {
  int inside = gmsh::model::mesh::field::add("MathEval");
  gmsh::model::mesh::field::setString(inside, "F", format_number(size));
  int restrict = gmsh::model::mesh::field::add("Restrict");
  gmsh::model::mesh::field::setNumber(restrict, "InField", inside);
  gmsh::model::mesh::field::setNumbers(restrict, "SurfacesList", surfaces);
  gmsh::model::mesh::field::setNumbers(restrict, "CurvesList", their_curves);
  return restrict;
}

// The refined size all through the surfaces, the smaller of it and `outside`.
int refine_inside(const std::vector<double>& surfaces, const std::vector<double>& their_curves, double size,
                  int outside) {
  int smallest = gmsh::model::mesh::field::add("Min");
  gmsh::model::mesh::field::setNumbers(
      smallest, "FieldsList",
      {static_cast<double>(outside), static_cast<double>(restricted_size(surfaces, their_curves, size))});
  return smallest;
}

// The -mesh_refine field, or -1 when nothing is refined.
int refine_field(const MeshOptions& o, const std::string& source) {
  if (o.refine_groups.empty()) return -1;
  std::vector<double> curves, points, surfaces;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const std::string& wanted : o.refine_groups) {
    bool found = false;
    for (auto [dim, tag] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(dim, tag, name);
      if (name != wanted) continue;
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
      for (int e : entities) (dim == 2 ? surfaces : dim == 1 ? curves : points).push_back(e);
      found = true;
    }
    if (!found)
      throw InputError("option -mesh_refine: no physical surface, curve or point named '" + wanted + "' in " + source);
  }
  // A surface is meshed at the refined size all through (a band the fracture may take any path in),
  // and the size grows back from its boundary.
  const std::vector<double> surface_curves = curves_of(surfaces);
  curves.insert(curves.end(), surface_curves.begin(), surface_curves.end());
  int distance = gmsh::model::mesh::field::add("Distance");
  if (!curves.empty()) gmsh::model::mesh::field::setNumbers(distance, "CurvesList", curves);
  if (!points.empty()) gmsh::model::mesh::field::setNumbers(distance, "PointsList", points);
  gmsh::model::mesh::field::setNumber(distance, "NumPointsPerCurve", 200);  // gmsh 4.8 name
  int threshold = gmsh::model::mesh::field::add("Threshold");
  gmsh::model::mesh::field::setNumber(threshold, "InField", distance);
  gmsh::model::mesh::field::setNumber(threshold, "SizeMin", o.refine_size);
  gmsh::model::mesh::field::setNumber(threshold, "SizeMax", o.size);
  gmsh::model::mesh::field::setNumber(threshold, "DistMin", 0.0);
  gmsh::model::mesh::field::setNumber(threshold, "DistMax", o.refine_distance);
  return surfaces.empty() ? threshold : refine_inside(surfaces, surface_curves, o.refine_size, threshold);
}

// The grains take their element size all through (when finer than -mesh_size).
void set_size_fields(const MeshOptions& o, const std::string& source, const GrainPieces& grains) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", o.size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.Algorithm", o.algorithm);
  int field = refine_field(o, source);
  if (!grains.surfaces.empty() && grains.element_size < o.size) {
    const std::vector<double> surfaces(grains.surfaces.begin(), grains.surfaces.end());
    field = field < 0 ? restricted_size(surfaces, curves_of(surfaces), grains.element_size)
                      : refine_inside(surfaces, curves_of(surfaces), grains.element_size, field);
  }
  if (field >= 0) gmsh::model::mesh::field::setAsBackgroundMesh(field);
}

// Places the DFN inside its surface and embeds it, split where segments cross (built-in kernel).
void add_dfn(const MeshOptions& o) {
  const int surface = model_surface(o.dfn.surface, "mesh_dfn_surface", o.file);
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(2, surface, x0, y0, z0, x1, y1, z1);
  const BoundaryPolyline boundary = sample_boundary(surface);
  auto inside = [&boundary](double x, double y) { return boundary.inside(x, y); };
  const std::vector<double> pieces = split_at_crossings(sample_dfn(o.dfn, x0, y0, x1, y1, inside));
  std::map<std::pair<double, double>, int> points;
  auto point = [&points](double x, double y) {
    auto [it, inserted] = points.emplace(std::pair{x, y}, 0);
    if (inserted) it->second = gmsh::model::geo::addPoint(x, y, 0.0);
    return it->second;
  };
  std::vector<int> lines;
  for (size_t k = 0; k < pieces.size(); k += 4)
    lines.push_back(gmsh::model::geo::addLine(point(pieces[k], pieces[k + 1]), point(pieces[k + 2], pieces[k + 3])));
  gmsh::model::geo::synchronize();
  gmsh::model::mesh::embed(1, lines, 2, surface);
  const int group = gmsh::model::addPhysicalGroup(1, lines);
  gmsh::model::setPhysicalName(1, group, o.dfn.name);
}

std::string group_name(int dim, int tag) {
  std::string name;
  gmsh::model::getPhysicalName(dim, tag, name);
  return name.empty() ? (dim == 2 ? "region" : dim == 1 ? "curve" : "point") + std::to_string(tag) : name;
}

constexpr int kNoGrains = -2;  // the model has no grains: no triangle_grain at all

// Vertex index for a gmsh node tag, creating it on first use.
struct VertexMap {
  std::unordered_map<std::size_t, std::pair<double, double>> coordinates;
  std::unordered_map<std::size_t, int> index;
  int get(std::size_t tag, ContinuumMesh& mesh) {
    auto [it, inserted] = index.emplace(tag, mesh.vertex_count());
    if (inserted) {
      auto c = coordinates.at(tag);
      mesh.vertex_x.push_back(c.first);
      mesh.vertex_y.push_back(c.second);
    }
    return it->second;
  }
};

void extract_surface(int entity, int region, int grain, ContinuumMesh& mesh, VertexMap& vertices) {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 2, entity);
  for (int type : types)
    if (type != 2)
      throw InputError("mesh " + mesh.source + ": surface " + std::to_string(entity) +
                       " has elements other than 3-node triangles (gmsh type " + std::to_string(type) + ")");
  std::vector<std::size_t> element_tags, node_tags;
  gmsh::model::mesh::getElementsByType(2, element_tags, node_tags, entity);
  size_t first = mesh.triangle_region.size(), negative = 0;
  for (size_t i = 0; i < element_tags.size(); ++i) {
    int v[3];
    for (int k = 0; k < 3; ++k) v[k] = vertices.get(node_tags[3 * i + k], mesh);
    double twice_area = (mesh.vertex_x[v[1]] - mesh.vertex_x[v[0]]) * (mesh.vertex_y[v[2]] - mesh.vertex_y[v[0]]) -
                        (mesh.vertex_y[v[1]] - mesh.vertex_y[v[0]]) * (mesh.vertex_x[v[2]] - mesh.vertex_x[v[0]]);
    negative += twice_area < 0;
    mesh.triangle_vertices.insert(mesh.triangle_vertices.end(), {v[0], v[1], v[2]});
    mesh.triangle_region.push_back(region);
    if (grain != kNoGrains) mesh.triangle_grain.push_back(grain);
  }
  // A surface meshed clockwise is a convention, not an error: flip it whole.
  // Mixed orientation inside one surface is an inverted triangle; finish_mesh reports it.
  if (negative * 2 > element_tags.size())
    for (size_t t = first; t < mesh.triangle_region.size(); ++t)
      std::swap(mesh.triangle_vertices[3 * t + 1], mesh.triangle_vertices[3 * t + 2]);
}

void extract_mesh(ContinuumMesh& mesh, const GrainPieces& grains) {
  VertexMap vertices;
  {
    std::vector<std::size_t> tags;
    std::vector<double> coord, param;
    gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
    for (size_t i = 0; i < tags.size(); ++i) vertices.coordinates[tags[i]] = {coord[3 * i], coord[3 * i + 1]};
  }
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  std::unordered_map<int, int> surface_region;
  for (auto [dim, tag] : groups) {
    if (dim != 2) continue;
    mesh.region_names.push_back(group_name(dim, tag));
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int e : entities)
      if (!surface_region.emplace(e, static_cast<int>(mesh.region_names.size()) - 1).second)
        throw InputError("mesh " + mesh.source + ": surface " + std::to_string(e) +
                         " belongs to two physical surfaces; a triangle needs one material region");
  }
  if (surface_region.empty()) {  // no physical surfaces: every surface is one region
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    mesh.region_names.push_back("rock");
    for (auto [dim, tag] : surfaces) surface_region[tag] = 0;
  }
  std::vector<std::pair<int, int>> ordered(surface_region.begin(), surface_region.end());
  std::sort(ordered.begin(), ordered.end());
  for (auto [entity, region] : ordered) {
    const auto grain = grains.grain_of_surface.find(entity);
    extract_surface(entity, region,
                    grains.count == 0 ? kNoGrains : grain == grains.grain_of_surface.end() ? -1 : grain->second, mesh,
                    vertices);
  }
  mesh.grain_count = grains.count;

  for (auto [dim, tag] : groups) {
    if (dim == 1) {
      CurveGroup group;
      group.name = group_name(dim, tag);
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
      for (int e : entities) {
        std::vector<std::size_t> element_tags, node_tags;
        gmsh::model::mesh::getElementsByType(1, element_tags, node_tags, e);
        for (std::size_t n : node_tags) group.segment_vertices.push_back(vertices.get(n, mesh));
      }
      mesh.curve_groups.push_back(std::move(group));
    } else if (dim == 0) {
      PointGroup group;
      group.name = group_name(dim, tag);
      std::vector<std::size_t> tags;
      std::vector<double> coord;
      gmsh::model::mesh::getNodesForPhysicalGroup(dim, tag, tags, coord);
      for (std::size_t n : tags) group.vertices.push_back(vertices.get(n, mesh));
      mesh.point_groups.push_back(std::move(group));
    }
  }
}
}  // namespace

ContinuumMesh load_mesh(const MeshOptions& options) {
  LogEvents events = log_events();
  ContinuumMesh mesh;
  mesh.source = options.file;
  if (!std::ifstream(options.file).good())
    throw InputError("mesh " + options.file + ": file not found or not readable");
  std::unique_ptr<GmshSession> session;
  GrainPieces grains;
  try {
    session = std::make_unique<GmshSession>(options.verbosity);
    {
      LogEventScope scope(events.mesh_generate);
      gmsh::open(options.file);
      if (ends_with(options.file, ".geo")) {
        if (options.dfn.count > 0) add_dfn(options);
        if (options.grains.count > 0) grains = add_grains(options.grains, options.file);
        set_size_fields(options, options.file, grains);
        gmsh::model::mesh::generate(2);
      }
      if (options.jitter > 0.0) jitter_surface_nodes(options.jitter, options.jitter_seed);
      if (!options.save_file.empty()) {
        gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
        gmsh::write(options.save_file);
      }
    }
    LogEventScope scope(events.mesh_extract);
    extract_mesh(mesh, grains);
    session->print_warnings();
  } catch (const Error&) {
    throw;
  } catch (...) {  // gmsh throws std::exception or its own types; its log holds the reason
    std::string message = session ? session->last_error() : "";
    std::replace(message.begin(), message.end(), '\n', ' ');
    throw InputError("mesh " + options.file + ": gmsh failed" + (message.empty() ? "" : ": " + message) +
                     " (run with -mesh_verbosity 2 to see its log)");
  }
  session.reset();  // gmsh's model goes before the mesh is finished: the two would add up
  finish_mesh(mesh);
  return_freed_memory();
  if (grains.count > 0)
    PetscPrintf(PETSC_COMM_WORLD,
                "mesh: %d conforming grains in %zu pieces (%d cut off by the boundary joined a neighbour); seed "
                "spacing %.3g m, elements %.3g m inside them\n",
                grains.count, grains.surfaces.size(), grains.joined, grains.spacing,
                std::min(grains.element_size, options.size));
  return mesh;
}

}  // namespace hydrofrac
