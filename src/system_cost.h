/* system_cost.h: what a tether costs the system in flight, its diameter,
 * mass per metre, drag and the crosswind power its drag takes (MODEL.md
 * section 15), and the conventional tether at equal working load: the
 * uniform tether of the primary's material that carries the working load
 * with the file's safety factor, as the other design an engineer would
 * fly.
 *
 * The tailored cross-section is the primary and the secondary side by
 * side along the whole length, packed into one rope of fibre fraction
 * phi (tether.packing_factor): d = sqrt(4 (A_p + A_s) / (pi phi)); the
 * connectors are local bulges that do not count for drag.  With a
 * system.kite section the tether adds C_D,t = 1/4 Cd_cyl d L / S to the
 * kite's drag coefficient (the Loyd crosswind model), and the power
 * factor C_L^3 / (C_D,k + C_D,t)^2 loses the fraction
 * 1 - (C_D,k / (C_D,k + C_D,t))^2 against a tether without drag.  Pure
 * functions of plain data; nothing here prints. */
#ifndef TT_SYSTEM_COST_H
#define TT_SYSTEM_COST_H

#include <stddef.h>

#include "chain.h"
#include "model.h"
#include "problem.h"
#include "status.h"
#include "system.h"

/* tether.packing_factor's default: the fibre area over the rope's circle
 * of a braided UHMWPE rope, 724 / 975 = 0.74 (MODEL.md section 15). */
#define TT_PACKING_FACTOR_DEFAULT 0.74
/* system.kite.tether_drag_coefficient's default: a rope in cross flow
 * (AWE-Power's value for pumping systems, the high end of 1.0-1.2). */
#define TT_TETHER_DRAG_COEFFICIENT_DEFAULT 1.2

/* The cross-section, mass and drag of one tether. */
typedef struct {
  /* 1: the primary and secondary are given by material + area, so their
   * fibre areas (and the diameter, drag and power loss) are known */
  int has_diameter;
  double fibre_area_m2;        /* A_p + A_s (NaN without has_diameter) */
  double diameter_m;           /* sqrt(4 fibre_area / (pi phi)) (NaN without) */
  double length_m;             /* unstretched, L */
  double mass_kg;
  double mass_per_length_kgpm; /* mass / L, connectors included */
  /* with a system.kite section and has_diameter (NaN otherwise) */
  double drag_coefficient_tether; /* C_D,t = 1/4 Cd_cyl d L / S */
  double power_loss;              /* 1 - (C_D,k / (C_D,k + C_D,t))^2 */
} tt_tether_cost;

/* The fibre areas [m^2] of `chain`'s primary and secondary: each element
 * given by material + area in `problem` has linear density rho A, so
 * A = linear density / rho; 0 when an element is given directly (then
 * *known is 0). */
void tt_cost_fibre_areas(const tt_problem *problem, const tt_chain *chain, double areas[2],
                         int *known);

/* The diameter [m] of fibre area `area_m2` packed with fibre fraction
 * `packing_factor`: sqrt(4 area / (pi packing_factor)). */
double tt_cost_diameter(double area_m2, double packing_factor);

/* The tether's drag coefficient 1/4 cd_cyl d L / S, referred to the
 * kite's area S, and the power loss 1 - (cd_kite / (cd_kite + cd_t))^2. */
double tt_cost_tether_drag(const tt_kite *kite, double diameter_m, double length_m);
double tt_cost_power_loss(const tt_kite *kite, double tether_drag_coefficient);

/* The cost of `chain` (a design point of `problem`, or the problem's own
 * tether) at real cell count `cells` (length and mass n l_p + (n + 1)
 * l_c and the elements' masses at that n). */
void tt_cost_of_chain(const tt_problem *problem, const tt_chain *chain, double cells,
                      tt_tether_cost *out);

/* The conventional tether at equal working load (MODEL.md section 15):
 * a uniform rod of the primary's material, of area
 * A_c = working_load x safety_factor / strength and the design's length L,
 * so that it breaks at exactly the load the design's first break must
 * carry; its energy to failure 1/2 F_b^2 L / (E A_c) in closed form.  As
 * a chain for the models: the design's cell count n, each primary a
 * piece L / n of the rod, each secondary a token element (area
 * TT_CONVENTIONAL_TOKEN x A_c, slack twice the piece's stretch at break)
 * that fails at once: the first break is complete failure, and the
 * chain's own capacity is the rod's to a relative TT_CONVENTIONAL_TOKEN. */
#define TT_CONVENTIONAL_TOKEN 1e-9
typedef struct {
  int present;                 /* a working load and a primary material */
  double working_load_N, safety_factor;
  /* the factor >= 1 by which the nominal breaking load exceeds
   * working_load x safety_factor so that the rod meets the design's
   * first-break probability too (1: no such requirement; tt_design.h) */
  double margin;
  double area_m2;              /* A_c */
  double breaking_load_N;      /* F_b = strength A_c = working_load x safety_factor */
  double energy_to_failure_J;  /* 1/2 F_b^2 L / (E A_c), closed form */
  double elongation_at_failure_m; /* F_b L / (E A_c) */
  tt_tether_cost cost;
  tt_chain chain;              /* the rod as a chain, for every model */
} tt_conventional;

/* Fills `out` for the tether `chain` of `problem` at `cells` (the
 * design's length) and the working load `working_load_N` x
 * `safety_factor` (tt_cost_working_load()).  out->present is 0 when the
 * primary has no material or the working load is not > 0. */
void tt_conventional_equal_load(const tt_problem *problem, const tt_chain *chain, double cells,
                                double working_load_N, double safety_factor,
                                tt_conventional *out);

/* The same with the nominal breaking load `margin` (>= 1) x
 * working_load x safety_factor: the rod a reliability requirement sizes
 * (A_c = margin W SF / sigma). */
void tt_conventional_sized(const tt_problem *problem, const tt_chain *chain, double cells,
                           double working_load_N, double safety_factor, double margin,
                           tt_conventional *out);

/* The conventional tether `base` with `factor` (> 0) x its area, the same
 * material, length and cell count: breaking load, energy, mass and
 * diameter scale with it, the drag and power loss follow from the new
 * diameter (the rod of equal diameter to a design, and the line of rods a
 * review draws against its power loss). */
void tt_conventional_scaled(const tt_problem *problem, const tt_conventional *base, double factor,
                            tt_conventional *out);

/* A tether's critical velocity by one model with what it buys: the
 * critical velocity and the first break's (tt_model_critical) and the
 * arrested snap energy 1/2 mu v_c^2 + Feff d_c, d_c the largest
 * elongation of the response at v_c (0 when no snap is arrested). */
typedef struct {
  tt_status status;            /* TT_OK, or why the model gave no value */
  tt_model_critical critical;
  double arrested_snap_energy_J;
} tt_cost_critical;

/* The arrested snap energy 1/2 mu v^2 + Feff d_c of `chain` (with
 * `strengths`, may be NULL) under `system` at its critical velocity
 * `critical_mps` by `model` (prepared for that chain), d_c the largest
 * elongation of its response there, the snap just taut; 0 when
 * critical_mps is not > 0 (the steady force alone fails it).  A caller
 * that already knows the critical velocity (the review's truth check)
 * asks for this alone.  Returns TT_OK or the model's status. */
tt_status tt_cost_arrested_snap_energy(const tt_model *model, const tt_chain *chain,
                                       const tt_strengths *strengths, const tt_system *system,
                                       double critical_mps, double *energy_J);

/* The critical velocity of `chain` (with `strengths`, may be NULL) under
 * `system`, the snap just taut, by model `type` at its settings in
 * `settings` (may be NULL), into `out` (out->status says how it went;
 * the return is the same).  `progress`/`user` follow a scanned model's
 * search (may be NULL). */
tt_status tt_cost_critical_of(const tt_model_type *type, const tt_chain *chain,
                              const tt_strengths *strengths, const tt_system *system,
                              const tt_model_settings *settings, tt_cost_critical *out);

/* The most models a comparison holds (the registered ones, model.h). */
#define TT_COST_MODELS_MAX 8

/* The tailored design beside the conventional tether at equal working
 * load (MODEL.md section 15): each one's cost, and each one's critical
 * velocity and arrested snap energy by every registered model
 * (critical[k] by tt_model_types[k]), the system's snap just taut; and the
 * conventional tether of the design's own diameter, the rod an engineer
 * could fly at the same power loss. */
typedef struct {
  tt_tether_cost design;
  tt_conventional conventional;
  size_t model_count;
  const tt_model_type *model[TT_COST_MODELS_MAX];
  tt_cost_critical design_critical[TT_COST_MODELS_MAX];
  tt_cost_critical conventional_critical[TT_COST_MODELS_MAX]; /* with conventional.present */
  /* the conventional tether of the design's own diameter (its fibre area
   * in one rod: the same drag and power loss), with conventional.present
   * and design.has_diameter (present 0 otherwise) */
  tt_conventional equal_diameter;
  int equal_diameter_capped;       /* thinner than the design: the breaking-load cap decided */
  double equal_diameter_cap_N;     /* that cap (INFINITY: none) */
  tt_cost_critical equal_diameter_critical[TT_COST_MODELS_MAX];
} tt_cost_comparison;

/* Fills `out` for `chain` (with `strengths`, may be NULL: the models
 * with whole cells take it, the real-cell one identical cells) of
 * `problem` at `cells`, against the conventional tether at
 * working_load_N x safety_factor, by every registered model (or only
 * `only`, when not NULL).  A model that cannot answer keeps its status in
 * its entry; the return is TT_ERR_NOMEM when any ran out of memory (the
 * comparison is then incomplete), else TT_OK. */
tt_status tt_cost_compare(const tt_problem *problem, const tt_chain *chain,
                          const tt_strengths *strengths, double cells, double working_load_N,
                          double safety_factor, const tt_model_type *only,
                          tt_cost_comparison *out);

/* The same against the conventional tether of tt_conventional_sized(),
 * and with the rod of the design's diameter no stronger than
 * `max_breaking_load_N` (INFINITY: no cap; a design's peak_force_max: a
 * rod arrests a snap only up to its breaking load, which the airborne
 * mass and the station then take). */
tt_status tt_cost_compare_sized(const tt_problem *problem, const tt_chain *chain,
                                const tt_strengths *strengths, double cells,
                                double working_load_N, double safety_factor, double margin,
                                double max_breaking_load_N, const tt_model_type *only,
                                tt_cost_comparison *out);

/* The factor (>= 1) of the conventional tether `c`'s area that the rod of
 * fibre area `area_m2` is, no stronger than `max_breaking_load_N` (and
 * no weaker than `c` itself); *capped is 1 where the cap decided. */
double tt_cost_equal_diameter_factor(const tt_conventional *c, double area_m2,
                                     double max_breaking_load_N, int *capped);

#endif
