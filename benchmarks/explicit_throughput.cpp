// Throughput of the explicit FDEM step on one thread: a unit square meshed at several triangle
// counts, elastic, fixed on the left, moving freely. Reports triangle-steps and crack-element-steps
// per second and the bytes of FDEM state per triangle; writes a table and a CSV.
#include <petscsys.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"
#include "vibrating_block.hpp"

namespace {

const char kHelp[] =
    "bench_explicit_throughput: explicit FDEM step throughput on one thread.\n"
    "  -sizes 1e4,1e5,1e6   target triangle counts (at most 16)\n"
    "  -steps N             timed steps per repeat (default: enough for about -seconds)\n"
    "  -seconds S           target seconds per timed repeat when -steps is not given (default 3)\n"
    "  -repeats R           timed repeats per size; the fastest is reported (default 3)\n"
    "  -warmup N            untimed steps before timing (default 20)\n"
    "  -output FILE         CSV file (default benchmarks/results/explicit_throughput.csv)\n"
    "  -mesh_file FILE      run on this .msh (or .geo) instead of the meshed square: one size\n"
    "  -fixed_curve NAME    the mesh's physical curve held fixed (default left)\n"
    "  -fracturing          evaluate the Y-Geo crack law on every crack element (none breaks)\n"
    "  -contact             contact between non-neighbours on (-effects_contact full)\n";

constexpr int kMaxSizes = 16;

struct BenchOptions {
  std::vector<double> target_triangles{1e4, 1e5, 1e6};
  long steps = 0;  // 0: choose per size from target_seconds
  double target_seconds = 3.0;
  long repeats = 3;  // best of several: other processes on a small machine only ever slow a run down
  long warmup_steps = 20;
  std::string output = "benchmarks/results/explicit_throughput.csv";
  bool fracturing = false;  // -fracturing: the Y-Geo crack law on every element (strong enough not to break)
  bool contact = false;     // -contact: contact between non-neighbours on (broad phase every step)
  std::string mesh_file;    // -mesh_file: a mesh of the user's instead of the square
  std::string fixed_curve = "left";
};

struct Result {
  int triangles = 0, cracks = 0, nodes = 0;
  long steps = 0, repeats = 0;
  double seconds = 0.0, mesh_seconds = 0.0, setup_seconds = 0.0;
  std::size_t state_bytes = 0;
  std::size_t resident_after_mesh = 0, peak_resident = 0;  // bytes of this process (VmRSS, VmHWM)
  double final_kinetic = 0.0;  // J/m: proof that something moved
  double triangle_steps_per_second() const { return triangles * static_cast<double>(steps) / seconds; }
  double crack_steps_per_second() const { return cracks * static_cast<double>(steps) / seconds; }
  double ns_per_triangle_step() const { return 1e9 / triangle_steps_per_second(); }
  double bytes_per_triangle() const { return static_cast<double>(state_bytes) / triangles; }
};

PetscErrorCode read_options(BenchOptions& o) {
  PetscReal sizes[kMaxSizes];
  PetscInt size_count = kMaxSizes, steps = 0, warmup = o.warmup_steps, repeats = o.repeats;
  PetscBool have_sizes = PETSC_FALSE, have_steps = PETSC_FALSE;
  char output[PETSC_MAX_PATH_LEN] = "";
  PetscBool have_output = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetRealArray(nullptr, nullptr, "-sizes", sizes, &size_count, &have_sizes));
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-steps", &steps, &have_steps));
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-warmup", &warmup, nullptr));
  PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-repeats", &repeats, nullptr));
  PetscCall(PetscOptionsGetReal(nullptr, nullptr, "-seconds", &o.target_seconds, nullptr));
  PetscCall(PetscOptionsGetString(nullptr, nullptr, "-output", output, sizeof output, &have_output));
  PetscBool fracturing = PETSC_FALSE;
  PetscCall(PetscOptionsGetBool(nullptr, nullptr, "-fracturing", &fracturing, nullptr));
  o.fracturing = fracturing;
  PetscBool contact = PETSC_FALSE;
  PetscCall(PetscOptionsGetBool(nullptr, nullptr, "-contact", &contact, nullptr));
  o.contact = contact;
  char mesh_file[PETSC_MAX_PATH_LEN] = "";
  PetscBool have_mesh = PETSC_FALSE;
  PetscCall(PetscOptionsGetString(nullptr, nullptr, "-mesh_file", mesh_file, sizeof mesh_file, &have_mesh));
  if (have_mesh) o.mesh_file = mesh_file, o.target_triangles = {0.0};  // the file's own count
  char fixed_curve[256] = "";
  PetscBool have_fixed = PETSC_FALSE;
  PetscCall(PetscOptionsGetString(nullptr, nullptr, "-fixed_curve", fixed_curve, sizeof fixed_curve, &have_fixed));
  if (have_fixed) o.fixed_curve = fixed_curve;
  if (have_sizes) o.target_triangles.assign(sizes, sizes + size_count);
  if (have_steps) o.steps = steps;
  if (have_output) o.output = output;
  o.warmup_steps = warmup;
  o.repeats = repeats;
  PetscFunctionReturn(PETSC_SUCCESS);
}

void validate(const BenchOptions& o) {
  if (o.target_triangles.empty()) throw hydrofrac::InputError("option -sizes: give at least one triangle count");
  if (!o.mesh_file.empty() && o.target_triangles.size() != 1)
    throw hydrofrac::InputError("option -mesh_file: the file sets the size; give no -sizes list with it");
  for (double n : o.target_triangles)
    if (o.mesh_file.empty() && !(n >= 10))
      throw hydrofrac::InputError("option -sizes: every triangle count must be at least 10");
  if (o.steps < 0 || o.warmup_steps < 0) throw hydrofrac::InputError("options -steps and -warmup must be >= 0");
  if (o.repeats < 1) throw hydrofrac::InputError("option -repeats must be at least 1");
  if (!(o.target_seconds > 0)) throw hydrofrac::InputError("option -seconds must be positive");
}

struct Stopwatch {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
  double lap() {  // seconds since the previous lap (or construction)
    const double seconds = elapsed();
    start = std::chrono::steady_clock::now();
    return seconds;
  }
};

// Frontal-Delaunay on a unit square gives about kTrianglesTimesSizeSquared / size^2 triangles.
// Calibrated with gmsh 4.8.4: 10066 triangles for 1e4, 100188 for 1e5, 1000432 for 1e6 (the
// boundary adds a few per mille on small meshes).
constexpr double kTrianglesTimesSizeSquared = 2.31;

double element_size_for(double target_triangles) { return std::sqrt(kTrianglesTimesSizeSquared / target_triangles); }

const char kUnitSquareGeo[] =
    "Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0};\nPoint(3) = {1, 1, 0};\nPoint(4) = {0, 1, 0};\n"
    "Line(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\nLine(4) = {4, 1};\n"
    "Curve Loop(1) = {1, 2, 3, 4};\nPlane Surface(1) = {1};\n"
    "Physical Curve(\"bottom\") = {1};\nPhysical Curve(\"right\") = {2};\n"
    "Physical Curve(\"top\") = {3};\nPhysical Curve(\"left\") = {4};\n"
    "Physical Surface(\"rock\") = {1};\n";

// A private temporary folder, removed however the meshing ends.
struct TempFolder {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("hydrofrac_bench_" + std::to_string(getpid()));
  TempFolder() { std::filesystem::create_directories(path); }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
};

// The library meshes from a file, so the .geo goes into a temporary folder.
// A line of /proc/self/status ("VmRSS:", "VmHWM:") in bytes; 0 where the system has none.
std::size_t status_bytes(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string word;
  while (status >> word)
    if (word == key) {
      std::size_t kilobytes = 0;
      status >> kilobytes;
      return kilobytes * 1024;
    }
  return 0;
}

hydrofrac::ContinuumMesh mesh_file(const std::string& path) {
  hydrofrac::MeshOptions options;
  options.file = path;
  options.verbosity = 0;
  return hydrofrac::load_mesh(options);
}

hydrofrac::ContinuumMesh mesh_unit_square(double element_size) {
  const TempFolder folder;
  const std::filesystem::path geo = folder.path / "unit_square.geo";
  std::ofstream(geo) << kUnitSquareGeo;
  hydrofrac::MeshOptions options;
  options.file = geo.string();
  options.size = element_size;
  options.verbosity = 0;
  return hydrofrac::load_mesh(options);
}

// Enough steps for about target_seconds per repeat, from the cost of probe steps. The probe runs
// for a tenth of the target (at least 3 steps) so that one slow step does not skew the count.
long steps_for(const BenchOptions& o, hydrofrac::FdemSolver& solver) {
  if (o.steps > 0) return o.steps;
  const Stopwatch clock;
  long probe_steps = 0;
  do {
    solver.step();
    ++probe_steps;
  } while (probe_steps < 3 || clock.elapsed() < 0.1 * o.target_seconds);
  const double per_step = clock.elapsed() / probe_steps;
  return std::max(10L, static_cast<long>(std::ceil(o.target_seconds / per_step)));
}

// The fastest of `repeats` runs of `steps` steps, in seconds.
double best_time(hydrofrac::FdemSolver& solver, long steps, long repeats) {
  double best = INFINITY;
  for (long r = 0; r < repeats; ++r) {
    const Stopwatch clock;
    for (long k = 0; k < steps; ++k) solver.step();
    best = std::min(best, clock.elapsed());
  }
  return best;
}

// Times the steps of one size: warm-up, step count, best of the repeats, a last step for the energy.
void time_steps(const BenchOptions& o, hydrofrac::FdemSolver& solver, Result& r) {
  for (long k = 0; k < o.warmup_steps; ++k) solver.step();  // page in the arrays, settle the caches
  r.steps = steps_for(o, solver);
  r.repeats = o.repeats;
  r.seconds = best_time(solver, r.steps, r.repeats);
  solver.request_energy();
  solver.step();
  r.final_kinetic = solver.energies().kinetic;
}

Result run_size(const BenchOptions& o, double target_triangles) {
  Result r;
  Stopwatch clock;
  const hydrofrac::ContinuumMesh mesh =
      o.mesh_file.empty() ? mesh_unit_square(element_size_for(target_triangles)) : mesh_file(o.mesh_file);
  r.mesh_seconds = clock.lap();
  r.resident_after_mesh = status_bytes("VmRSS:");
  const hydrofrac::FdemTopology topology = hydrofrac::build_fdem_topology(mesh);
  hydrofrac::FdemSolver solver(PETSC_COMM_SELF, mesh, topology, hydrofrac::vibrating_rock(mesh, o.fixed_curve, o.fracturing, o.contact));
  hydrofrac::start_vibrating(mesh, solver.nodes_mutable());
  r.setup_seconds = clock.lap();  // topology, per-element constants and the Lanczos stable step

  time_steps(o, solver, r);
  r.triangles = topology.triangle_count;
  r.cracks = topology.crack_count();
  r.nodes = topology.node_count();
  r.state_bytes = solver.state_bytes();
  r.peak_resident = status_bytes("VmHWM:");  // of the process so far: run one size per process to read it
  return r;
}

void print_table(const std::vector<Result>& results) {
  std::printf("\n%10s %10s %10s %8s %9s %12s %12s %8s %9s %8s %8s %11s %8s\n", "triangles", "cracks", "nodes",
              "steps", "wall_s", "Mtri-st/s", "Mcrack-st/s", "ns/tri", "bytes/tri", "mesh_s", "setup_s", "kinetic",
              "peak_MB");
  for (const Result& r : results)
    std::printf("%10d %10d %10d %8ld %9.3f %12.3f %12.3f %8.2f %9.1f %8.2f %8.2f %11.3e %8.1f\n", r.triangles,
                r.cracks, r.nodes, r.steps, r.seconds, r.triangle_steps_per_second() / 1e6,
                r.crack_steps_per_second() / 1e6, r.ns_per_triangle_step(), r.bytes_per_triangle(), r.mesh_seconds,
                r.setup_seconds, r.final_kinetic, r.peak_resident / 1e6);
  std::printf("wall_s: fastest of %ld repeats of `steps` steps, one thread; kinetic: J/m at the end (non-zero: "
              "it moved)\n", results.front().repeats);
}

// Opened before the first mesh, so that a bad path fails at once rather than after minutes of work.
std::ofstream open_csv(const std::string& path) {
  const std::filesystem::path file(path);
  std::error_code error;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), error);
  std::ofstream out(file);
  if (!out) throw hydrofrac::InputError("option -output = " + path + ": cannot create the file or its folder");
  return out;
}

void write_csv(std::ofstream& out, const std::vector<Result>& results) {
  out << "triangles,crack_elements,fdem_nodes,steps,wall_seconds,triangle_steps_per_second,"
         "crack_element_steps_per_second,ns_per_triangle_step,bytes_per_triangle,mesh_seconds,setup_seconds,repeats,"
         "resident_after_mesh_bytes,peak_resident_bytes\n";
  char row[512];
  for (const Result& r : results) {
    std::snprintf(row, sizeof row, "%d,%d,%d,%ld,%.6f,%.6e,%.6e,%.4f,%.2f,%.4f,%.4f,%ld,%zu,%zu\n", r.triangles,
                  r.cracks, r.nodes, r.steps, r.seconds, r.triangle_steps_per_second(), r.crack_steps_per_second(),
                  r.ns_per_triangle_step(), r.bytes_per_triangle(), r.mesh_seconds, r.setup_seconds, r.repeats,
                  r.resident_after_mesh, r.peak_resident);
    out << row;
  }
}

void run_benchmark() {
  PetscBool help = PETSC_FALSE;
  HF_PETSC(PetscOptionsHasHelp(nullptr, &help));
  if (help) return;  // PetscInitialize has printed the usage
  BenchOptions options;
  HF_PETSC(read_options(options));
  validate(options);
  std::ofstream csv = open_csv(options.output);
  std::vector<Result> results;
  for (double target : options.target_triangles) {
    if (options.mesh_file.empty())
      std::printf("target %.3g triangles (element size %.5f m) ...\n", target, element_size_for(target));
    else
      std::printf("mesh %s ...\n", options.mesh_file.c_str());
    std::fflush(stdout);
    results.push_back(run_size(options, target));
  }
  print_table(results);
  write_csv(csv, results);
  std::printf("\nwrote %s\n", options.output.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (PetscInitialize(&argc, &argv, nullptr, kHelp) != PETSC_SUCCESS) return 4;
  int status = 0;
  hydrofrac::PetscErrorCapture capture;
  capture.push();
  try {
    run_benchmark();
  } catch (const hydrofrac::PetscFailure& e) {
    const std::string message = capture.first_message.empty() ? e.what() : capture.first_message;
    std::fprintf(stderr, "bench_explicit_throughput: error: %s\n", message.c_str());
    status = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_explicit_throughput: error: %s\n", e.what());
    status = 2;
  }
  capture.pop();
  PetscFinalize();
  return status;
}
