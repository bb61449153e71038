#include "hydrofrac/couple/effects.hpp"

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

namespace {
PetscErrorCode read_block(MPI_Comm comm, char* mechanics, char* fluid, char* contact, char* leakoff, char* poro,
                          size_t length) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "effects_", "Effects: simulate only what the scene calls for", "couple");
  PetscCall(PetscOptionsString("-mechanics", "Solid mechanics: none | elastic (intact crack elements) | fdem (softening, breakage, joints)",
                               "", mechanics, mechanics, length, nullptr));
  PetscCall(PetscOptionsString("-fluid", "Fluid: none | lubrication (cubic-law fractures, Darcy matrix)", "", fluid,
                               fluid, length, nullptr));
  PetscCall(PetscOptionsString("-leakoff", "Leak-off: none | uniform (qL0) | carter (C_L/sqrt(t - t0)) | darcy (matrix flow)",
                               "", leakoff, leakoff, length, nullptr));
  PetscCall(PetscOptionsString("-poroelastic",
                               "Poroelastic: off | on (matrix pore pressure on the rock through Biot's alpha, and the "
                               "rock's volumetric strain in the matrix storage)", "", poro, poro, length, nullptr));
  PetscCall(PetscOptionsString("-contact", "Contact: joints (crack elements only) | full (also between fragments)", "",
                               contact, contact, length, nullptr));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

void check_choice(const char* option, const std::string& value, const std::vector<std::string>& available,
                  const std::vector<std::string>& planned) {
  for (const auto& a : available)
    if (value == a) return;
  std::string list;
  for (const auto& a : available) list += (list.empty() ? "" : ", ") + a;
  for (const auto& p : planned)
    if (value == p)
      throw InputError("option -" + std::string(option) + " = " + value +
                       ": this effect is not implemented in this version; available: " + list);
  throw InputError("option -" + std::string(option) + " = " + value + ": unknown effect; available: " + list);
}
}  // namespace

Effects read_effects(MPI_Comm comm) {
  char mechanics[64] = "elastic", fluid[64] = "none", contact[64] = "joints", leakoff[64] = "none", poro[64] = "off";
  HF_PETSC(read_block(comm, mechanics, fluid, contact, leakoff, poro, sizeof mechanics));
  Effects e;
  e.mechanics = mechanics;
  e.fluid = fluid;
  e.contact = contact;
  e.leakoff = leakoff;
  e.poroelastic = poro;
  check_choice("effects_poroelastic", e.poroelastic, {"off", "on"}, {});
  if (e.poroelastic == "on" && (e.mechanics == "none" || e.fluid != "lubrication" || e.leakoff != "darcy"))
    throw InputError("option -effects_poroelastic = on needs mechanics, -effects_fluid lubrication and "
                     "-effects_leakoff darcy (the matrix flow); here mechanics " + e.mechanics + ", fluid " + e.fluid +
                     ", leakoff " + e.leakoff);
  check_choice("effects_contact", e.contact, {"joints", "full"}, {});
  check_choice("effects_mechanics", e.mechanics, {"none", "elastic", "fdem"}, {});
  check_choice("effects_fluid", e.fluid, {"none", "lubrication", "cavity"}, {});
  check_choice("effects_leakoff", e.leakoff, {"none", "uniform", "carter", "darcy"}, {});
  if (e.fluid == "cavity" && e.leakoff != "none")
    throw InputError("options -effects_fluid = cavity and -effects_leakoff = " + e.leakoff +
                     ": the cavity model holds an impermeable, inviscid fluid; leak-off needs -effects_fluid lubrication");
  if (e.fluid == "cavity" && e.mechanics == "none")
    throw InputError("option -effects_fluid = cavity needs mechanics (-effects_mechanics elastic or fdem): the cavity "
                     "volume comes from the deformed rock");
  if (e.leakoff != "none" && e.fluid != "lubrication")
    throw InputError("option -effects_leakoff = " + e.leakoff + " needs -effects_fluid lubrication (it is " + e.fluid + ")");
  if (e.fluid == "none" && e.mechanics == "none")
    throw InputError("options -effects_mechanics = none and -effects_fluid = none: nothing to simulate");
  return e;
}

std::vector<std::pair<std::string, std::string>> Effects::listing() const {
  std::vector<std::pair<std::string, std::string>> list;
  list.emplace_back("mechanics: " + mechanics, "-effects_mechanics");
  list.emplace_back("fluid: " + fluid, "-effects_fluid");
  if (fluid != "none") list.emplace_back("leakoff: " + leakoff + (leakoff == "darcy" ? " (matrix Darcy flow)" : ""), "-effects_leakoff");
  if (mechanics != "none") list.emplace_back("contact: " + contact, "-effects_contact");
  if (poroelastic == "on") list.emplace_back("poroelastic: on (Biot)", "-effects_poroelastic");
  if (gravity) list.emplace_back("gravity: on", "-mech_gravity");
  if (insitu_stress) list.emplace_back("in-situ stress: on", "-mech_insitu_stress");
  if (cavitation) list.emplace_back("cavitation: on (the void holds vapour)", "-flow_cavitation_pressure");
  for (const std::string& well : wells) {
    const size_t open = well.rfind(" (");
    list.emplace_back(well.substr(0, open), well.substr(open + 2, well.size() - open - 3));
  }
  return list;
}

}  // namespace hydrofrac
