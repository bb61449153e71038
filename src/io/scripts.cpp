#include "hydrofrac/io/scripts.hpp"

#include <filesystem>
#include <system_error>

// Where the scripts lie below a prefix; CMake copies and installs them there (see CMakeLists.txt).
#ifndef HYDROFRAC_SCRIPT_SUBDIR
#define HYDROFRAC_SCRIPT_SUBDIR "share/hydrofrac/python"
#endif

namespace hydrofrac {

namespace fs = std::filesystem;

std::vector<std::string> script_dirs() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);  // the binary itself, not a link to it
  if (error || exe.empty()) return {};
  const fs::path dir = exe.parent_path();
  // Installed (PREFIX/bin -> PREFIX/share/...) first, then the build tree's copy next to the binary.
  return {(dir.parent_path() / HYDROFRAC_SCRIPT_SUBDIR).lexically_normal().string(),
          (dir / HYDROFRAC_SCRIPT_SUBDIR).lexically_normal().string()};
}

std::string script_path(const std::string& name) {
  for (const std::string& dir : script_dirs()) {
    std::error_code error;
    const fs::path candidate = fs::path(dir) / name;
    if (fs::is_regular_file(candidate, error)) return candidate.string();
  }
  return "";
}

std::string script_dirs_text() {
  std::string text;
  for (const std::string& dir : script_dirs()) text += (text.empty() ? "" : ", ") + dir;
  return text.empty() ? "(executable not found)" : text;
}

}  // namespace hydrofrac
