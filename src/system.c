/* system.c: derived quantities of the two-mass system. */
#include "system.h"

#include <math.h>

double tt_system_airborne_fraction(const tt_system *system) {
  if (isinf(system->station_mass_kg)) return 0.0;
  return system->airborne_mass_kg /
         (system->airborne_mass_kg + system->station_mass_kg);
}

double tt_system_reduced_mass(const tt_system *system) {
  return system->airborne_mass_kg * (1.0 - tt_system_airborne_fraction(system));
}

double tt_system_effective_force(const tt_system *system) {
  const double share_m = tt_system_airborne_fraction(system);
  return (1.0 - share_m) * system->airborne_force_N +
         share_m * system->station_force_N;
}
