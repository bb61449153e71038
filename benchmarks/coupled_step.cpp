// Cost of one coupling step of the staggered loop, split into flow, exchange (crack-face pressures)
// and mechanics, against the mesh size: water injected into a pre-existing crack in a 40 m block,
// quasi-static mechanics (one implicit solve per step). Writes a table and a CSV.
#include <petscsys.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/couple/coupling.hpp"

using namespace hydrofrac;

namespace {
ContinuumMesh crack_mesh(int segments) {
  const double h = 2.0 / segments;
  char geo[2048];
  std::snprintf(geo, sizeof geo,
                "W = 20; a = 1;\n"
                "Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};\n"
                "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                "Point(5) = {-a, 0, 0}; Point(6) = {0, 0, 0}; Point(7) = {a, 0, 0}; Line(5) = {5, 6}; Line(6) = {6, 7};\n"
                "Curve{5, 6} In Surface{1}; Point{6} In Surface{1}; Transfinite Curve{5, 6} = %d;\n"
                "Field[1] = Distance; Field[1].CurvesList = {5, 6}; Field[1].NumPointsPerCurve = 400;\n"
                "Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = %.6g; Field[2].SizeMax = %.6g;\n"
                "Field[2].DistMin = 1; Field[2].DistMax = 12; Background Field = 2;\n"
                "Mesh.CharacteristicLengthExtendFromBoundary = 0;\n"
                "Physical Curve(\"crack\") = {5, 6}; Physical Point(\"well\") = {6}; Physical Curve(\"outer\") = {1, 2, 3, 4};\n"
                "Physical Surface(\"rock\") = {1};\n",
                segments / 2 + 1, h, 20 * h);
  const std::string path = std::filesystem::temp_directory_path() / ("hydrofrac_bench_" + std::to_string(getpid()) + ".geo");
  std::ofstream(path) << geo;
  MeshOptions options;
  options.file = path;
  options.size = 20 * h;
  options.verbosity = 0;
  ContinuumMesh mesh = load_mesh(options);
  std::filesystem::remove(path);
  return mesh;
}
}  // namespace

int main(int argc, char** argv) {
  if (PetscInitialize(&argc, &argv, nullptr, "bench_coupled_step: -segments 20,40,80 -steps 10\n")) return 1;
  PetscInt segments[8] = {20, 40, 80}, count = 8, steps = 10;
  PetscBool set = PETSC_FALSE;
  PetscOptionsGetIntArray(nullptr, nullptr, "-segments", segments, &count, &set);
  if (!set) count = 3;
  PetscOptionsGetInt(nullptr, nullptr, "-steps", &steps, nullptr);
  std::ofstream csv("benchmarks/results/coupled_step.csv", std::ios::app);
  if (csv.tellp() == 0)
    csv << "crack_segments,triangles,fdem_dofs,flow_unknowns,steps,flow_s_per_step,exchange_s_per_step,"
           "mechanics_s_per_step,total_s_per_step\n";
  std::printf("%9s %9s %10s %8s | %12s %12s %12s %12s\n", "segments", "triangles", "FDEM dofs", "flow unk", "flow s/step",
              "exchange", "mechanics", "total");
  try {
    for (PetscInt k = 0; k < count; ++k) {
      ContinuumMesh mesh = crack_mesh(static_cast<int>(segments[k]));
      FdemTopology topology = build_fdem_topology(mesh);
      MechOptions m;
      Material rock;
      rock.youngs_modulus = 25e9, rock.poisson_ratio = 0.25, rock.density = 2700;
      rock.tensile_strength = 1e8, rock.cohesion = 3e8, rock.fracture_energy_mode1 = 1e5, rock.fracture_energy_mode2 = 1e6;
      m.materials = {rock};
      m.fracturing = true;
      m.softening.prepare();
      m.residual_aperture = 1e-5;
      m.boundary_conditions.push_back(parse_boundary_condition("outer", "fixed", mesh));
      resolve_mech_options(m, mesh);
      FdemSolver mechanics(PETSC_COMM_WORLD, mesh, topology, m);
      FlowOptions f;
      f.fluid_compressibility = 5e-10;
      f.fracture_curves = {"crack"};
      f.aperture = Expression::parse("1e-5", "-flow_aperture");
      FlowWell well;
      well.name = "well", well.schedule_time = {0.0}, well.schedule_rate = {1e-5};
      f.wells = {well};
      f.dt = 1.0;
      resolve_flow_options(f, mesh);
      FlowSolver flow(PETSC_COMM_WORLD, mesh, f, static_cast<double>(steps));
      CouplingOptions c;
      c.dt = 1.0;
      CoupledLoop loop(mechanics, flow, mesh, topology, c);
      for (PetscInt s = 0; s < steps; ++s) loop.step();
      const CoupledLoop::Timings& t = loop.timings();
      const double n = static_cast<double>(steps), total = (t.flow + t.exchange + t.mechanics) / n;
      std::printf("%9d %9d %10d %8d | %12.4f %12.6f %12.4f %12.4f\n", int(segments[k]), mesh.triangle_count(),
                  2 * topology.node_count(), flow.unknowns(), t.flow / n, t.exchange / n, t.mechanics / n, total);
      csv << segments[k] << ',' << mesh.triangle_count() << ',' << 2 * topology.node_count() << ',' << flow.unknowns()
          << ',' << steps << ',' << t.flow / n << ',' << t.exchange / n << ',' << t.mechanics / n << ',' << total << '\n';
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_coupled_step: %s\n", e.what());
    PetscFinalize();
    return 1;
  }
  PetscFinalize();
  return 0;
}
