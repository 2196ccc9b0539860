/* model.h: one interface for every snap model.
 *
 * A model type is a table of operations, in the spirit of GSL's
 * gsl_odeiv2_step_type and NLopt's algorithm table; tt_model_types lists
 * every registered one.  A caller prepares a model for one chain and
 * strength realisation (tt_model_prepare), then asks it for the
 * quasi-static capacity, the summary of a snap at a velocity, the critical
 * velocity, or iterates the phases of a response (for time histories),
 * and finally releases it.  The CLI's --model, the design evaluation, the
 * optimizer, the reviews, compare and bench all go through this interface:
 * a new model is one new file that defines its tt_model_type, plus one
 * line in the table of model.c.
 *
 * Registered: "exact" (exact.h: event by event in closed form, O(n), any
 * strengths) and "approx" (approx.h: three stages of equal work, O(1) for
 * identical cells at a real cell count, from the exact path with
 * scatter).  A prepared model refers to its chain and strengths, which
 * must outlive it; nothing here prints or exits. */
#ifndef TT_MODEL_H
#define TT_MODEL_H

#include <stddef.h>

#include "chain.h"
#include "snap.h"
#include "status.h"
#include "strength.h"

typedef struct tt_model_type tt_model_type;

/* The lumped model's settings and samples (lumped.h). */
typedef struct tt_lumped_options tt_lumped_options;
typedef struct tt_lumped_sample tt_lumped_sample;
typedef int (*tt_lumped_sample_fn)(void *user, const tt_lumped_sample *sample);

/* In-place storage for a model's prepared state and for a response
 * iterator (each model checks at compile time that it fits; a model whose
 * state is larger allocates it in prepare and frees it in release). */
#define TT_MODEL_STATE_SIZE 256
#define TT_MODEL_SIM_SIZE 512

/* A model prepared for one chain. */
typedef struct {
  const tt_model_type *type;
  const tt_chain *chain;
  const tt_strengths *strengths;  /* NULL: identical cells */
  double cells;                   /* the cell count the model sees (real where it can) */
  const tt_lumped_options *lumped; /* the lumped model's settings (NULL: its defaults) */
  union {
    double align_double;
    void *align_pointer;
    unsigned char bytes[TT_MODEL_STATE_SIZE];
  } state;
} tt_model;

/* An iterator over the phases of one response. */
typedef struct {
  const tt_model_type *type;
  union {
    double align_double;
    void *align_pointer;
    unsigned char bytes[TT_MODEL_SIM_SIZE];
  } state;
} tt_model_sim;

/* The quasi-static capacity as a model sees it. */
typedef struct {
  double energy_to_failure_J;
  double elongation_at_failure_m;
  double first_break_force_N;
  double ultimate_force_N;        /* the largest force before complete failure */
} tt_model_capacity;

/* Receives one corner point of a quasi-static curve; returns 0 to stop
 * (out of memory). */
typedef int (*tt_curve_point_fn)(void *user, double elongation_m, double force_N);

struct tt_model_type {
  const char *name;   /* the --model name: "exact", "approx" */
  const char *title;  /* for tables and legends: "exact model" */
  const char *curve_label; /* its quasi-static curve in a legend: "exact zig-zag" */
  /* 1: the model takes a real cell count for identical cells (the
   * optimizer's search model); 0: whole cells, with the problem's strength
   * realisation (a re-check model) */
  int real_cells;
  /* Fills model->state from model->chain, strengths and cells.  Returns
   * TT_OK, TT_ERR_RANGE, TT_ERR_NOMEM or TT_ERR_NONFINITE. */
  tt_status (*prepare)(tt_model *model);
  void (*release)(tt_model *model);  /* may be NULL */
  tt_status (*capacity)(const tt_model *model, tt_model_capacity *out);
  /* The quasi-static force against elongation under monotonic loading, as
   * its corner points from (0, 0) to complete failure and the drop to zero
   * there.  Returns 0 when `point` stopped it, else 1. */
  int (*quasi_static)(const tt_model *model, tt_curve_point_fn point, void *user);
  /* The infimum of the snap velocities that fail the tether under
   * `setup` (its system and start; its velocity is ignored).  A massless
   * model reads only mu, Feff and d0 (0: just taut; Feff c_0: tensioned,
   * MODEL.md section 12). */
  tt_status (*critical_velocity)(const tt_model *model, const tt_snap_setup *setup,
                                 double *critical_mps);
  tt_status (*summary)(const tt_model *model, const tt_snap_setup *setup, tt_snap_summary *out);
  /* Phases of the response: start, then next until it returns 0 (after the
   * phase that ends with arrest or complete failure).  The model and the
   * setup must outlive the iterator.  NULL for a model whose response has
   * no closed-form phases (lumped): it has `sample` instead. */
  void (*sim_start)(tt_model_sim *sim, const tt_model *model, const tt_snap_setup *setup);
  int (*sim_next)(tt_model_sim *sim, tt_phase *phase);
  /* The response sampled every step_s and at every event (lumped.h), with
   * its summary; NULL for the phase models. */
  tt_status (*sample)(const tt_model *model, const tt_snap_setup *setup, double step_s,
                      tt_lumped_sample_fn fn, void *user, tt_snap_summary *out);
  /* 1: the model needs the masses themselves (tether inertia), not only
   * mu and Feff: tt_model_critical_velocity() and _from() refuse it. */
  int needs_system;
};

/* The registered models, in the order of help texts; NULL-terminated. */
extern const tt_model_type *const tt_model_types[];

/* The two seed models, for the jobs that use them in their roles: the
 * optimizer searches with tt_model_approx and re-checks with
 * tt_model_exact. */
extern const tt_model_type tt_model_exact;
extern const tt_model_type tt_model_approx;
/* The truth check with tether inertia (lumped.h). */
extern const tt_model_type tt_model_lumped;

/* The model registered under `name`, or NULL. */
const tt_model_type *tt_model_find(const char *name);

/* The registered names joined by ", " ("exact, approx"), for messages. */
void tt_model_names(char *out, size_t size);

/* Prepares `type` for `chain` with `strengths` (NULL: identical cells) at
 * `cells` (used by models with real_cells when strengths is NULL; others
 * use chain->cells).  Release the model with tt_model_release() whatever
 * this returns. */
tt_status tt_model_prepare(tt_model *model, const tt_model_type *type, const tt_chain *chain,
                           const tt_strengths *strengths, double cells);
/* The same with the lumped model's settings (NULL: the defaults). */
tt_status tt_model_prepare_with(tt_model *model, const tt_model_type *type, const tt_chain *chain,
                                const tt_strengths *strengths, double cells,
                                const tt_lumped_options *lumped);
void tt_model_release(tt_model *model);

tt_status tt_model_capacity_of(const tt_model *model, tt_model_capacity *out);
int tt_model_quasi_static(const tt_model *model, tt_curve_point_fn point, void *user);
/* The critical velocity under `setup` (its velocity ignored): every model. */
tt_status tt_model_critical_velocity_for(const tt_model *model, const tt_snap_setup *setup,
                                         double *critical_mps);
/* The same for a massless model from mu and Feff alone (TT_ERR_INVALID
 * for a model with needs_system), the snap just taut. */
tt_status tt_model_critical_velocity(const tt_model *model, double reduced_mass_kg,
                                     double effective_force_N, double *critical_mps);
/* The same for a snap starting at elongation d0 on the first stage. */
tt_status tt_model_critical_velocity_from(const tt_model *model, double reduced_mass_kg,
                                          double effective_force_N, double initial_elongation_m,
                                          double *critical_mps);
tt_status tt_model_summary(const tt_model *model, const tt_snap_setup *setup,
                           tt_snap_summary *out);
void tt_model_sim_start(tt_model_sim *sim, const tt_model *model, const tt_snap_setup *setup);
int tt_model_sim_next(tt_model_sim *sim, tt_phase *phase);

#endif
