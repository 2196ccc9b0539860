/* system.c: derived quantities of the two-mass system. */
#include "system.h"

#include <math.h>

/* The station's share M / (m + M), computed without cancellation for any
 * mass ratio (1 for a fixed anchor). */
static double station_fraction(const tt_system *system) {
  if (isinf(system->station_mass_kg)) return 1.0;
  return 1.0 / (1.0 + system->airborne_mass_kg / system->station_mass_kg);
}

double tt_system_airborne_fraction(const tt_system *system) {
  if (isinf(system->station_mass_kg)) return 0.0;
  return 1.0 / (1.0 + system->station_mass_kg / system->airborne_mass_kg);
}

double tt_system_reduced_mass(const tt_system *system) {
  /* mu = m M / (m + M) = m x M / (m + M): no 1 - m / (m + M) to cancel */
  return system->airborne_mass_kg * station_fraction(system);
}

double tt_system_effective_force(const tt_system *system) {
  return station_fraction(system) * system->airborne_force_N +
         tt_system_airborne_fraction(system) * system->station_force_N;
}

const char *tt_system_airborne_name(const tt_system *system) {
  return system->airborne_name[0] != '\0' ? system->airborne_name : TT_AIRBORNE_NAME_DEFAULT;
}
