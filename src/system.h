/* system.h: the two-mass system a tether holds: the airborne mass (kite
 * or aircraft) and the station, their steady forces and the initial
 * velocities (MODEL.md section 1).  Plain data and its derived
 * quantities; no model. */
#ifndef TT_SYSTEM_H
#define TT_SYSTEM_H

/* system.airborne_name: at most TT_AIRBORNE_NAME_SIZE - 1 bytes; its
 * default. */
#define TT_AIRBORNE_NAME_SIZE 64
#define TT_AIRBORNE_NAME_DEFAULT "airborne mass"

typedef struct {
  double airborne_mass_kg;     /* m > 0 */
  double station_mass_kg;      /* M > 0, may be +inf: a fixed anchor */
  double airborne_force_N;     /* F1 >= 0 */
  double station_force_N;      /* F2 >= 0 */
  double snap_velocity_mps;    /* u0 > 0, valid when has_snap_velocity */
  int has_snap_velocity;
  double station_velocity_mps; /* V0 */
  /* >= 0: the steady forces rise linearly from 0 over this time (the
   * lumped model; 0: a step at t = 0, which the massless models take) */
  double force_rise_time_s;
  /* What the file calls the airborne mass ("kite", "aircraft", "drone"):
   * the name messages and reports give it; "" in a system not loaded from
   * a file (tt_system_airborne_name then gives the default). */
  char airborne_name[TT_AIRBORNE_NAME_SIZE];
} tt_system;

/* The airborne body's name for prose: system->airborne_name, or
 * TT_AIRBORNE_NAME_DEFAULT when it is empty; never NULL. */
const char *tt_system_airborne_name(const tt_system *system);

/* Reduced mass mu = m M / (m + M) [kg] (= m for a fixed anchor). */
double tt_system_reduced_mass(const tt_system *system);

/* Effective force Feff = (M F1 + m F2) / (m + M) [N] (= F1 for a fixed
 * anchor). */
double tt_system_effective_force(const tt_system *system);

/* Share of the airborne mass m / (m + M) (0 for a fixed anchor). */
double tt_system_airborne_fraction(const tt_system *system);

#endif
