// Meshing and mesh import through the gmsh C++ API.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <unordered_map>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

namespace {
PetscErrorCode read_options_block(MPI_Comm comm, MeshOptions& o) {
  char file[PETSC_MAX_PATH_LEN] = "", save[PETSC_MAX_PATH_LEN] = "";
  char* groups[64] = {nullptr};
  PetscInt group_count = 64;
  PetscBool have_groups = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "mesh_", "Mesh (gmsh) options", "mesh");
  PetscCall(PetscOptionsString("-file", "Geometry .geo (meshed with gmsh) or mesh .msh (format 4.1)", "", file, file,
                               sizeof file, nullptr));
  PetscCall(PetscOptionsReal("-size", "Target element size (m)", "", o.size, &o.size, nullptr));
  PetscCall(PetscOptionsStringArray("-refine", "Physical curves/points to refine near (comma list)", "", groups,
                                    &group_count, &have_groups));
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
  PetscOptionsEnd();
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

// gmsh keeps process-wide state: initialise it for exactly the span of one import.
struct GmshSession {
  explicit GmshSession(int verbosity) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", verbosity > 0 ? 1 : 0);
    gmsh::option::setNumber("General.Verbosity", verbosity >= 2 ? 4 : (verbosity == 1 ? 2 : 0));
  }
  ~GmshSession() { gmsh::finalize(); }
};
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
  if (o.algorithm < 1 || o.algorithm > 9)
    throw InputError("option -mesh_algorithm = " + std::to_string(o.algorithm) + " is out of range: use 5 or 6");
  return o;
}

namespace {
void set_size_fields(const MeshOptions& o, const std::string& source) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", o.size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.Algorithm", o.algorithm);
  if (o.refine_groups.empty()) return;
  std::vector<double> curves, points;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const std::string& wanted : o.refine_groups) {
    bool found = false;
    for (auto [dim, tag] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(dim, tag, name);
      if (name != wanted || dim > 1) continue;
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
      for (int e : entities) (dim == 1 ? curves : points).push_back(e);
      found = true;
    }
    if (!found)
      throw InputError("option -mesh_refine: no physical curve or point named '" + wanted + "' in " + source);
  }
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
  gmsh::model::mesh::field::setAsBackgroundMesh(threshold);
}

std::string group_name(int dim, int tag) {
  std::string name;
  gmsh::model::getPhysicalName(dim, tag, name);
  return name.empty() ? (dim == 2 ? "region" : dim == 1 ? "curve" : "point") + std::to_string(tag) : name;
}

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

void extract_surface(int entity, int region, ContinuumMesh& mesh, VertexMap& vertices) {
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
  }
  // A surface meshed clockwise is a convention, not an error: flip it whole.
  // Mixed orientation inside one surface is an inverted triangle; finish_mesh reports it.
  if (negative * 2 > element_tags.size())
    for (size_t t = first; t < mesh.triangle_region.size(); ++t)
      std::swap(mesh.triangle_vertices[3 * t + 1], mesh.triangle_vertices[3 * t + 2]);
}

void extract_mesh(ContinuumMesh& mesh) {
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
  for (auto [entity, region] : ordered) extract_surface(entity, region, mesh, vertices);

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
  try {
    GmshSession session(options.verbosity);
    {
      LogEventScope scope(events.mesh_generate);
      gmsh::open(options.file);
      if (ends_with(options.file, ".geo")) {
        set_size_fields(options, options.file);
        gmsh::model::mesh::generate(2);
      }
      if (!options.save_file.empty()) {
        gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
        gmsh::write(options.save_file);
      }
    }
    LogEventScope scope(events.mesh_extract);
    extract_mesh(mesh);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    std::string message = e.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    throw InputError("mesh " + options.file + ": gmsh failed: " + message);
  } catch (...) {  // gmsh may throw non-standard types; its log holds the reason
    throw InputError("mesh " + options.file + ": gmsh failed (run with -mesh_verbosity 2 to see why)");
  }
  finish_mesh(mesh);
  return mesh;
}

}  // namespace hydrofrac
