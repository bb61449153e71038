// The Python scripts shipped with hydrofrac (tools/python: plot_run.py, study.py), found next to the
// running binary: installed (PREFIX/bin/hydrofrac, PREFIX/share/hydrofrac/python) or in the build
// tree (build/hydrofrac, build/share/hydrofrac/python), so no source path is compiled in.
#pragma once
#include <string>
#include <vector>

namespace hydrofrac {

// The folders looked in, in order; empty when the running executable cannot be located.
std::vector<std::string> script_dirs();

// The path of script NAME (e.g. "plot_run.py") in the first of script_dirs() that has it; "" when none
// does, so that the caller warns (with script_dirs_text()).
std::string script_path(const std::string& name);

// script_dirs() joined by ", " for a message ("(executable not found)" when there are none).
std::string script_dirs_text();

}  // namespace hydrofrac
