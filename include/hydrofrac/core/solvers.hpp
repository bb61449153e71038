// Solver defaults shared by the modules that solve a P1 diffusion operator (flow, heat).
#pragma once
#include <petscpc.h>

namespace hydrofrac {

// What the operator couples: P1 diffusion on the triangles (the matrix, the heat), or only the
// fracture network's lines.
enum class AmgOperator { Continuum, FractureNetwork };

// BoomerAMG where PETSc has hypre (on a continuum operator with HMIS coarsening, ext+i interpolation,
// P_max 4), else GAMG; -<prefix>pc_type and -<prefix>pc_hypre_boomeramg_* still override it.
void set_default_amg(PC pc, AmgOperator kind);

}  // namespace hydrofrac
