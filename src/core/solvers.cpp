#include "hydrofrac/core/solvers.hpp"

#include <string>

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

namespace {
// An option of the PC's prefix, unless the user gave it.
void default_option(const std::string& prefix, const char* name, const char* value) {
  const std::string option = "-" + prefix + name;
  PetscBool given = PETSC_FALSE;
  HF_PETSC(PetscOptionsHasName(nullptr, nullptr, option.c_str(), &given));
  if (!given) HF_PETSC(PetscOptionsSetValue(nullptr, option.c_str(), value));
}
}  // namespace

// BoomerAMG's default (Falgout coarsening, classical interpolation) builds a hierarchy of operator
// complexity 3.3 on the P1 operator of a triangle mesh (7 entries a row); HMIS coarsening with
// extended+i interpolation truncated to 4 entries a row builds 2.5, and the solve at 1e6 unknowns
// takes about 0.75 of the time (bench_flow_step, benchmarks/README.md). On the fracture network alone
// (lines of cubic-law conductances) HMIS needs 1.6 x the iterations of the default (the kgd scene:
// 639 against 393), so there the default stays.
void set_default_amg(PC pc, AmgOperator kind) {
#if defined(PETSC_HAVE_HYPRE)
  HF_PETSC(PCSetType(pc, PCHYPRE));
  HF_PETSC(PCHYPRESetType(pc, "boomeramg"));
  if (kind == AmgOperator::FractureNetwork) return;
  const char* prefix = nullptr;
  HF_PETSC(PCGetOptionsPrefix(pc, &prefix));
  const std::string own = prefix ? prefix : "";
  default_option(own, "pc_hypre_boomeramg_coarsen_type", "HMIS");
  default_option(own, "pc_hypre_boomeramg_interp_type", "ext+i");
  default_option(own, "pc_hypre_boomeramg_P_max", "4");
#else
  (void)kind;
  HF_PETSC(PCSetType(pc, PCGAMG));
#endif
}

}  // namespace hydrofrac
