// The effects a scene calls for. The driver builds only these, and prints them at start.
#pragma once
#include <petscsys.h>

#include <string>
#include <vector>

namespace hydrofrac {

struct Effects {
  std::string mechanics = "elastic";  // -effects_mechanics: none | elastic
  std::string fluid = "none";         // -effects_fluid: none | lubrication
  std::string leakoff = "none";       // -effects_leakoff: none | uniform | carter | darcy (matrix flow)
  std::string contact = "joints";     // -effects_contact: joints | full
  std::string poroelastic = "off";    // -effects_poroelastic: off | on (Biot coupling of matrix and rock)
  bool gravity = false;               // on when -mech_gravity is non-zero
  bool insitu_stress = false;         // on when -mech_insitu_stress is non-zero
  bool cavitation = false;            // on when -flow_cavitation_pressure is finite
  std::vector<std::string> wells;     // wells beyond a plain rate or pressure: "<kind> (-flow_well_<name>)"
  // Each active effect and the option that switched it on, for the start-up list.
  std::vector<std::pair<std::string, std::string>> listing() const;
};

// Reads the effects_ options and rejects unknown, not-yet-available or inconsistent choices, before any work.
Effects read_effects(MPI_Comm comm);

}  // namespace hydrofrac
