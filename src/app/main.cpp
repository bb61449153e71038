// hydrofrac: fluid-driven fracture of rock, explicit FDEM + implicit flow. Driven by PETSc options.
#include <petscsys.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/couple/driver.hpp"

namespace {

const char kHelp[] =
    "hydrofrac: 2D plane-strain hydraulic fracturing (explicit FDEM + implicit PETSc flow).\n"
    "Usage: hydrofrac -scene input/<name>.yaml [-option value ...]\n"
    "A scene is a YAML file of PETSc options (nested keys join with '_'); the command line overrides it.\n"
    "A scene with 'based_on: other.yaml' starts from that scene (in its folder) and overrides it;\n"
    "its 'unset: a,b' removes the base's options a and b (names without the dash).\n";

struct CommandLine {
  std::string scene;
  std::vector<char*> argv;  // what PETSc sees: everything but -scene FILE
  bool version = false, help = false;
};

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine c;
  c.argv.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-scene" || a == "--scene") {
      if (i + 1 >= argc) throw hydrofrac::InputError("option -scene needs a file name");
      c.scene = argv[++i];
      continue;
    }
    if (a == "--version" || a == "-version") c.version = true;
    if (a == "-help" || a == "--help" || a == "-h") c.help = true;
    c.argv.push_back(argv[i]);
  }
  c.argv.push_back(nullptr);
  return c;
}

// PETSc says "Input string abc has no numeric value" without naming the option: find it.
std::string name_the_option(const std::string& message) {
  const std::string head = "Input string ", tail = " has no numeric value";
  if (message.rfind(head, 0) != 0 || message.find(tail) == std::string::npos) return message;
  const std::string value = message.substr(head.size(), message.find(tail) - head.size());
  char* all = nullptr;
  if (PetscOptionsGetAll(nullptr, &all) != PETSC_SUCCESS || !all) return message;
  std::istringstream words(all);
  PetscFree(all);
  std::string previous, word;
  while (words >> word) {
    if (word == value && previous.size() > 1 && previous[0] == '-')
      return "option " + previous + " = " + value + ": not a number";
    previous = word;
  }
  return message;
}

std::string petsc_message(const hydrofrac::PetscErrorCapture& capture, const std::exception& e) {
  std::string m = capture.first_message.empty() ? e.what() : capture.first_message;
  for (char& ch : m)
    if (ch == '\n') ch = ' ';
  return name_the_option(m);
}

// File names inside a scene are relative to the scene's folder; on the command line, to the cwd.
// A base scene's are made absolute, so that the scene built on it does not resolve them again.
void resolve_scene_paths(const std::string& scene, bool absolute = false) {
  const std::string folder = std::filesystem::path(scene).parent_path().string();
  for (const char* option : {"-mesh_file"}) {
    char value[PETSC_MAX_PATH_LEN];
    PetscBool set = PETSC_FALSE;
    HF_PETSC(PetscOptionsGetString(nullptr, nullptr, option, value, sizeof value, &set));
    if (!set || value[0] == '/' || (folder.empty() && !absolute)) continue;
    std::filesystem::path path = std::filesystem::path(folder) / value;
    if (absolute) path = std::filesystem::absolute(path);
    HF_PETSC(PetscOptionsSetValue(nullptr, option, path.string().c_str()));
  }
}

// A variant's 'unset: name,name' removes options its base sets that do not apply to it (a curve its mesh
// lacks); a name the base does not set is a misspelling.
void unset_base_options(const std::string& scene, const std::string& base, const std::string& names) {
  std::stringstream list(names);
  for (std::string name; std::getline(list, name, ',');) {
    name.erase(0, name.find_first_not_of(" -"));
    name.erase(name.find_last_not_of(' ') + 1);
    if (name.empty()) continue;
    PetscBool set = PETSC_FALSE;
    HF_PETSC(PetscOptionsHasName(nullptr, nullptr, ("-" + name).c_str(), &set));
    if (!set)
      throw hydrofrac::InputError("scene " + scene + ": unset = " + name + ": its base " + base +
                                  " does not set that option (allowed: options the base sets, without the dash)");
    HF_PETSC(PetscOptionsClearValue(nullptr, ("-" + name).c_str()));
  }
}

// A scene's options over those of the scene it is based on ('based_on: FILE', relative to its folder):
// the scene, then its base, then the scene again, so that the scene wins. Options that only a base sets
// are marked used: a variant that turns an effect off leaves the base's block for it unread, and that
// is no misspelling.
void insert_scene(MPI_Comm comm, const std::string& scene, int depth = 0) {
  using hydrofrac::InputError;
  HF_PETSC(PetscOptionsInsertFileYAML(comm, nullptr, scene.c_str(), PETSC_TRUE));
  char base[PETSC_MAX_PATH_LEN], unset[4096] = "";
  PetscBool based = PETSC_FALSE, has_unset = PETSC_FALSE;
  HF_PETSC(PetscOptionsGetString(nullptr, nullptr, "-based_on", base, sizeof base, &based));
  HF_PETSC(PetscOptionsGetString(nullptr, nullptr, "-unset", unset, sizeof unset, &has_unset));
  HF_PETSC(PetscOptionsClearValue(nullptr, "-unset"));  // before the base's own is read
  if (has_unset && !based) throw InputError("scene " + scene + ": unset = " + unset + " needs based_on (a base to unset from)");
  if (based) {
    HF_PETSC(PetscOptionsClearValue(nullptr, "-based_on"));
    std::filesystem::path path = base;
    if (path.is_relative()) path = std::filesystem::path(scene).parent_path() / path;
    if (depth >= 8) throw InputError("scene " + scene + ": 'based_on' is nested more than 8 deep (a cycle?)");
    if (!std::ifstream(path).good())
      throw InputError("scene " + scene + ": based_on = " + base + ": " + path.string() + " not found or not readable");
    const std::vector<std::string> own = hydrofrac::all_option_names();
    insert_scene(comm, path.string(), depth + 1);
    for (const std::string& name : hydrofrac::all_option_names()) {
      if (std::find(own.begin(), own.end(), name) != own.end()) continue;
      PetscBool set = PETSC_FALSE;  // reading it marks it used
      HF_PETSC(PetscOptionsHasName(nullptr, nullptr, ("-" + name).c_str(), &set));
    }
    if (has_unset) unset_base_options(scene, path.string(), unset);
    HF_PETSC(PetscOptionsInsertFileYAML(comm, nullptr, scene.c_str(), PETSC_TRUE));
    HF_PETSC(PetscOptionsClearValue(nullptr, "-based_on"));
    HF_PETSC(PetscOptionsClearValue(nullptr, "-unset"));
  }
  resolve_scene_paths(scene, depth > 0);
}

int run(const CommandLine& command, hydrofrac::PetscErrorCapture& capture) {
  using namespace hydrofrac;
  MPI_Comm comm = PETSC_COMM_WORLD;
  if (!command.scene.empty()) {
    insert_scene(comm, command.scene);
    // The command line overrides the scene.
    HF_PETSC(PetscOptionsInsertArgs(nullptr, static_cast<int>(command.argv.size()) - 2,
                                    const_cast<char**>(command.argv.data()) + 1));
  }
  if (command.help) {
    print_option_help(comm);
    return 0;
  }
  Driver simulation(comm, command.scene);
  bool set_up = false;
  try {
    simulation.setup();
    set_up = true;
    simulation.run();
  } catch (const PetscFailure& e) {
    const std::string message = petsc_message(capture, e);
    simulation.fail(message);
    if (set_up) throw std::runtime_error("PETSc failed during the run: " + message);  // not bad input: exit 4
    throw;
  } catch (const Error& e) {
    simulation.fail(e.what());
    throw;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hydrofrac;
  CommandLine command;
  try {
    command = parse_command_line(argc, argv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "hydrofrac: error: %s\n", e.what());
    return 2;
  }
  if (command.version) {
    std::printf("hydrofrac %s (PETSc %d.%d.%d)\n", HYDROFRAC_VERSION, PETSC_VERSION_MAJOR, PETSC_VERSION_MINOR,
                PETSC_VERSION_SUBMINOR);
    return 0;
  }
  if (argc == 1) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  if (!command.scene.empty() && !std::ifstream(command.scene).good()) {
    std::fprintf(stderr, "hydrofrac: error: option -scene = %s: file not found or not readable\n",
                 command.scene.c_str());
    return 2;
  }
  int petsc_argc = static_cast<int>(command.argv.size()) - 1;
  char** petsc_argv = command.argv.data();
  if (PetscInitialize(&petsc_argc, &petsc_argv, nullptr, kHelp) != PETSC_SUCCESS) return 4;
  PetscErrorCapture capture;
  capture.push();
  int status = 0;
  try {
    status = run(command, capture);
  } catch (const Interrupted& e) {
    PetscFPrintf(PETSC_COMM_WORLD, stderr, "hydrofrac: %s\n", e.what());
    status = 128 + e.signal();
  } catch (const InputError& e) {
    PetscFPrintf(PETSC_COMM_WORLD, stderr, "hydrofrac: error: %s\n", e.what());
    status = 2;
  } catch (const InstabilityError& e) {
    PetscFPrintf(PETSC_COMM_WORLD, stderr, "hydrofrac: error: %s\n", e.what());
    status = 3;
  } catch (const PetscFailure& e) {
    std::string message = petsc_message(capture, e);
    if (!command.scene.empty() && message.find("YAML") != std::string::npos)
      message = "scene " + command.scene + " is not valid YAML: " + message;
    PetscFPrintf(PETSC_COMM_WORLD, stderr, "hydrofrac: error: %s\n", message.c_str());
    status = 2;
  } catch (const std::exception& e) {
    PetscFPrintf(PETSC_COMM_WORLD, stderr, "hydrofrac: error: %s\n", e.what());
    status = 4;
  }
  capture.pop();
  PetscFinalize();
  return status;
}
