/* model.h: one interface for every snap model, and the table of them.
 *
 * A model type is a complete record of one model, in the spirit of GSL's
 * gsl_odeiv2_step_type and NLopt's algorithm table: its names, the roles
 * it can play in a study, its settings (their size, defaults and the key
 * rows of its own section of the problem file, read and written through
 * its record), its validity domain, and its operations.  tt_model_types
 * lists every registered one.  A caller prepares a model for one chain and
 * strength realisation (tt_model_prepare, with a diagnostic), then asks it
 * for the quasi-static capacity, the critical velocity, or the response of
 * a snap (its summary, and every sample of it for time histories) through
 * the same operations whatever the model, and finally releases it.
 *
 * Models are chosen by role (tt_model_for_role: the optimizer's search
 * model, the reference that re-checks every optimum, the truth checks with
 * what the others leave out) or by name (tt_model_find, the CLI's
 * --model), never by identity: a new model is one new file that defines
 * its tt_model_type, plus one line in the table of model.c.  Nothing here
 * prints or exits; a prepared model refers to its chain and strengths,
 * which must outlive it. */
#ifndef TT_MODEL_H
#define TT_MODEL_H

#include <stddef.h>
#include <yaml.h>

#include "chain.h"
#include "schema.h"
#include "snap.h"
#include "status.h"
#include "strength.h"
#include "system.h"
#include "yaml_out.h"

typedef struct tt_model_type tt_model_type;

/* The roles a model can play in a study (a bit set in the record). */
typedef enum {
  TT_ROLE_SEARCH = 1,    /* the optimizer's objective: closed form, smooth in a real cell count */
  TT_ROLE_REFERENCE = 2, /* the re-check of every optimum and the reviews' massless numbers */
  TT_ROLE_TRUTH = 4      /* a truth check with what the others leave out (tether inertia) */
} tt_model_role;

/* The most models the table may hold, and the room every model's
 * settings have in a problem (each model checks at compile time that its
 * settings fit). */
#define TT_MODELS_MAX 8
#define TT_MODEL_OPTIONS_SIZE 64

/* The settings of every registered model, as a problem file gave them
 * (each model's section, or its defaults): indexed like tt_model_types.
 * A plain value: copying it copies every model's settings. */
typedef struct {
  union {
    long double align_long_double;
    void *align_pointer;
    unsigned char bytes[TT_MODEL_OPTIONS_SIZE];
  } options[TT_MODELS_MAX];
  int present[TT_MODELS_MAX]; /* the file has the model's section */
  tt_mark mark[TT_MODELS_MAX]; /* of the section's mapping */
} tt_model_settings;

/* A model's settings: its own section of the problem file, as key rows
 * (schema.h) over its settings struct, which give their defaults, bounds,
 * units and help; the loader, the writers, the reports' settings lines
 * and the documentation walk them (tt_model_options_*). */
typedef struct {
  const tt_key_table *table; /* table->path is the problem file's key ("lumped") */
  const char *summary;       /* the section in a few words, for the top level's documentation */
  size_t size;               /* of the settings struct, <= TT_MODEL_OPTIONS_SIZE */
} tt_model_options_type;

/* In-place storage for a model's prepared state and for a response
 * iterator (each model checks at compile time that it fits; a model whose
 * state is larger allocates it in prepare and frees it in release). */
#define TT_MODEL_STATE_SIZE 256
#define TT_MODEL_SIM_SIZE 512

/* How far a long critical-velocity search has come (a scanned model's,
 * MODEL.md section 13): reported to the caller's tt_model_progress_fn,
 * always from the thread that asked for the critical velocity. */
typedef struct {
  const char *stage;       /* "first break", "scan" or "bisection" */
  double velocity_mps;     /* the highest snap velocity known to arrest so far */
  double limit_mps;        /* where the scan gives up (TT_ERR_BUDGET) */
  size_t responses;        /* responses computed so far */
} tt_model_progress;

/* Receives progress; the library never prints. */
typedef void (*tt_model_progress_fn)(void *user, const tt_model_progress *progress);

/* A model prepared for one chain. */
typedef struct {
  const tt_model_type *type;
  const tt_chain *chain;
  const tt_strengths *strengths;  /* NULL: identical cells */
  double cells;                   /* the cell count the model sees (real where it can) */
  const void *options;            /* the model's settings; NULL: its defaults */
  /* NULL after tt_model_prepare; a caller may set it to follow a long
   * critical-velocity search (models that scan call it) */
  tt_model_progress_fn progress;
  void *progress_user;
  union {
    long double align_long_double;
    void *align_pointer;
    unsigned char bytes[TT_MODEL_STATE_SIZE];
  } state;
} tt_model;

/* An iterator over the closed-form phases of one response. */
typedef struct {
  const tt_model_type *type;
  union {
    long double align_long_double;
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

/* One instant of a response, for histories and event lists.  A sample is
 * a history row (row = 1), an event (event >= 0), or both. */
typedef struct {
  double time_s;
  double airborne_position_m, station_position_m;     /* x, X */
  double airborne_velocity_mps, station_velocity_mps; /* v, V */
  double relative_velocity_mps; /* d' (of an event: the phase's end value) */
  double elongation_m;          /* d = x - X - L */
  double force_N;               /* tension at the airborne end */
  double force_station_N;       /* tension at the station end (models with two_end_forces) */
  size_t stage;                 /* the chain's stage: primaries broken so far */
  int row;                      /* 1: a history row */
  int event;                    /* -1, or the tt_event_kind that happens here */
  /* a break or failure event of a model whose tension varies along the
   * tether (two_end_forces): the tension of the element that breaks
   * (has_element_force 1); 0: force_N is the whole chain's */
  int has_element_force;
  double element_force_N;
} tt_model_sample;

/* Receives samples; returns 0 to stop the response (an I/O error). */
typedef int (*tt_model_sample_fn)(void *user, const tt_model_sample *sample);

/* One element's tension over a response (tt_model_envelope). */
typedef struct {
  size_t cell;          /* numbered from the airborne end */
  int secondary;        /* 0: the cell's primary, 1: its secondary */
  double top_m, bottom_m; /* its ends' distances from the airborne end, along the just-taut tether */
  double peak_N;        /* the largest tension of its segments over the response (spring and dashpot) */
  double load_N;        /* its breaking load (a connector's where that is weaker) */
} tt_model_element_peak;

/* What a numerically integrated response measured beside its summary
 * (integrated = 0 for a closed-form model). */
typedef struct {
  int integrated;
  double step_s;             /* the step used */
  size_t steps;              /* of the final run */
  size_t runs;               /* runs made (1 + refinements of the step) */
  double energy_residual;    /* largest |balance - input| / scale, final run */
  double input_energy_J;     /* kinetic + elastic at t = 0 */
  double tether_mass_kg;
  size_t segments_per_element; /* the discretisation used (0: not discretised) */
  /* 1: chosen by auto, twice as many segments agreed within 1 %; 0: auto
   * reached its finest without agreeing; -1: set by the user */
  int segments_converged;
  /* (integrated models) the response's end time (failure or arrest) against a run at half
   * the step: their relative difference (-1 where no halved run could be
   * made), and 1 where it is within the model's event tolerance with
   * the same outcome and broken primaries, 0 where the step could not be
   * refined far enough, -1 not checked */
  double event_time_difference;
  int events_converged;
} tt_model_stats;

/* A critical velocity with what was found beside it (every model reports
 * the same fields). */
typedef struct {
  double critical_mps;        /* the lowest snap velocity that fails the tether */
  double first_break_mps;     /* the lowest that breaks a primary (or fails it) */
  double resolution;          /* the scan's relative grid (0: closed form) */
  size_t segments_per_element;/* an integrated model's discretisation (0: none) */
  /* with segments_per_element: as tt_model_stats.segments_converged (1 auto
   * converged, 0 auto not converged, -1 set by the user) */
  int segments_converged;
} tt_model_critical;

/* Where a model has been validated, for one tether and system: outside
 * = 1 when the tether lies outside, with `why` naming the measured
 * ratios against their limits. */
typedef struct {
  int outside;
  char why[200];      /* "slack ratio 12 % against at most 10 %, ..." */
  char measured[160]; /* "slack ratio 12 %, ..." */
  char limits[160];   /* "slack ratios up to 10 % under ..." */
} tt_model_domain;

/* Outside its validated domain a model whose critical velocity differs
 * from the reference model's by more than this fraction is off there
 * (the command line warns, the review says so). */
#define TT_DOMAIN_WARNING_GAP 0.02

struct tt_model_type {
  const char *name;   /* the --model name: "exact", "approx" */
  const char *title;  /* for tables and legends: "exact model" */
  const char *curve_label; /* its quasi-static curve in a legend: "exact zig-zag" */
  unsigned roles;     /* the tt_model_role bits it can play */
  /* 1: the model takes a real cell count for identical cells (the
   * optimizer's search model); 0: whole cells, with the problem's strength
   * realisation (a re-check model) */
  int real_cells;
  /* 1: the model needs the masses themselves (tether inertia), not only
   * mu and Feff: tt_model_critical_velocity() and _from() refuse it. */
  int needs_system;
  /* 1: its samples carry the station end's tension apart from the
   * airborne end's (a tether with inertia) */
  int two_end_forces;
  /* The relative tolerance of its critical velocity (0: closed form). */
  double critical_tolerance;
  /* Its stated accuracy inside its validated domain: the relative
   * difference from the reference model beyond which a review names a
   * quantity (0: none stated, the reference itself). */
  double accuracy;
  /* Its settings (NULL: it has none). */
  const tt_model_options_type *options;
  /* Fills model->state from model->chain, strengths, cells and options.
   * Returns TT_OK, TT_ERR_RANGE (the chain does not suit the model: why
   * in `diag`, which may be NULL), TT_ERR_NOMEM or TT_ERR_NONFINITE. */
  tt_status (*prepare)(tt_model *model, tt_diag *diag);
  void (*release)(tt_model *model);  /* may be NULL */
  tt_status (*capacity)(const tt_model *model, tt_model_capacity *out);
  /* The quasi-static force against elongation under monotonic loading, as
   * its corner points from (0, 0) to complete failure and the drop to zero
   * there.  Returns 0 when `point` stopped it, else 1. */
  int (*quasi_static)(const tt_model *model, tt_curve_point_fn point, void *user);
  /* The infimum of the snap velocities that fail the tether under
   * `setup` (its system and start; its velocity is ignored), with the
   * lowest that breaks a primary (first_break_mps = critical_mps when the
   * first break is complete failure), the scan's resolution and the
   * discretisation.  A massless model reads only mu, Feff and d0 (0: just
   * taut; Feff c_0: tensioned, MODEL.md section 12).  TT_ERR_BUDGET when
   * it could not be found within the model's budget. */
  tt_status (*critical_velocity)(const tt_model *model, const tt_snap_setup *setup,
                                 tt_model_critical *out);
  /* The summary of the response under `setup`; with `fn` non-NULL every
   * sample of it too: every event, and rows on a grid of spacing step_s
   * (> 0) as the model defines it (tt_model_phase_response for closed-form
   * phases).  `stats` may be NULL.  Returns TT_OK, TT_ERR_BUDGET (the
   * response did not end, or its tolerance could not be met, within the
   * model's budget), TT_ERR_NONFINITE, TT_ERR_NOMEM, or TT_ERR_IO when
   * `fn` stopped it. */
  tt_status (*response)(const tt_model *model, const tt_snap_setup *setup, double step_s,
                        tt_model_sample_fn fn, void *user, tt_snap_summary *out,
                        tt_model_stats *stats);
  /* The response of `response` (the same samples) with every element's
   * largest tension over it into `peaks` (2 x chain->cells entries: the
   * primaries by cell, then the secondaries), for a model whose elements
   * carry tensions of their own (a tether with inertia); NULL for a
   * massless model, whose one force runs along the whole chain. */
  tt_status (*envelope)(const tt_model *model, const tt_snap_setup *setup, double step_s,
                        tt_model_sample_fn fn, void *user, tt_model_element_peak *peaks,
                        tt_snap_summary *out);
  /* The closed-form phases of the response, for a model that has them
   * (NULL otherwise): start, then next until it returns 0 (after the
   * phase that ends with arrest or complete failure).  The model and the
   * setup must outlive the iterator. */
  void (*sim_start)(tt_model_sim *sim, const tt_model *model, const tt_snap_setup *setup);
  int (*sim_next)(tt_model_sim *sim, tt_phase *phase);
  /* Whether `chain` under `system` lies in the model's validated domain;
   * NULL: no domain is known beyond the model's own conditions. */
  void (*domain)(const tt_chain *chain, const tt_system *system, tt_model_domain *out);
  /* One sentence of how it finds the critical velocity, from its own
   * constants (NULL: closed form, nothing to say); returns what snprintf
   * does. */
  int (*describe_critical)(char *out, size_t size);
  /* What budget a TT_ERR_BUDGET ran out of and what to change, from its
   * own constants (NULL: it has none). */
  int (*describe_budget)(char *out, size_t size);
};

/* The registered models, in the order of help texts; NULL-terminated. */
extern const tt_model_type *const tt_model_types[];

/* The model registered under `name`, or NULL. */
const tt_model_type *tt_model_find(const char *name);

/* The default model of a role: the first registered model that can play
 * it (search: approx, reference: exact, truth: lumped).  Never NULL for
 * the three roles. */
const tt_model_type *tt_model_for_role(tt_model_role role);

/* A model that may judge a study's results (design.truth_model,
 * reliability.model) by `name`: 1 with *out the named model when it has
 * the truth role, NULL when it is a reference model (the default
 * judgement); 0 for any other name (*out NULL). */
int tt_model_find_judge(const char *name, const tt_model_type **out);

/* The names tt_model_find_judge() takes, joined by ", " ("exact,
 * lumped"), for messages. */
void tt_model_judge_names(char *out, size_t size);

/* The index of `type` in tt_model_types, or -1. */
int tt_model_index(const tt_model_type *type);

/* The registered names joined by ", " ("exact, approx"), for messages. */
void tt_model_names(char *out, size_t size);

/* Every model's defaults, no section present. */
void tt_model_settings_init(tt_model_settings *settings);
/* The settings of `type` in `settings`; NULL for a model without
 * settings or when `settings` is NULL (a prepared model then takes its
 * own defaults). */
const void *tt_model_settings_of(const tt_model_settings *settings, const tt_model_type *type);
/* The settings of `type` (which has options) from its section's mapping
 * `map`, into `options` (its defaults first); errors at their node. */
tt_status tt_model_options_load(tt_schema *ctx, const yaml_node_t *map, const tt_model_type *type,
                                void *options);
/* Writes the settings as the section's keys into an open mapping. */
void tt_model_options_write(tt_yaml_out *y, const tt_model_type *type, const void *options);
/* Writes the discretisation a result used into an open mapping:
 * segments_per_element (when > 0; nothing for a model that is not
 * discretised) and, where auto's doubling stopped before two levels agreed
 * (segments_converged == 0), segments_converged: false.  The fields of
 * tt_model_stats and tt_model_critical; every writer of a result that
 * used an integrated model calls this, so the keys are named once. */
void tt_model_discretisation_write(tt_yaml_out *y, size_t segments_per_element,
                                   int segments_converged);
/* The settings in words for a report ("1 segment(s) per element, damping
 * ratio 0, energy tolerance 0.0001"). */
void tt_model_options_describe(char *out, size_t size, const tt_model_type *type,
                               const void *options);

/* Prepares `type` for `chain` with `strengths` (NULL: identical cells) at
 * `cells` (used by models with real_cells when strengths is NULL; others
 * use chain->cells), with its settings from `settings` (NULL: its
 * defaults).  Why a chain does not suit the model goes to `diag` (may be
 * NULL).  Release the model with tt_model_release() whatever this
 * returns. */
tt_status tt_model_prepare(tt_model *model, const tt_model_type *type, const tt_chain *chain,
                           const tt_strengths *strengths, double cells,
                           const tt_model_settings *settings, tt_diag *diag);
void tt_model_release(tt_model *model);

tt_status tt_model_capacity_of(const tt_model *model, tt_model_capacity *out);
int tt_model_quasi_static(const tt_model *model, tt_curve_point_fn point, void *user);
/* The critical velocity under `setup` (its velocity ignored) with the
 * first break's and how it was found: every model (its record's
 * operation; model->progress, when set, follows a scan). */
tt_status tt_model_critical_of(const tt_model *model, const tt_snap_setup *setup,
                               tt_model_critical *out);
/* Its critical velocity alone. */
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
/* The summary of the response (no samples). */
tt_status tt_model_summary(const tt_model *model, const tt_snap_setup *setup,
                           tt_snap_summary *out);
/* The response with its samples (the record's response operation). */
tt_status tt_model_response(const tt_model *model, const tt_snap_setup *setup, double step_s,
                            tt_model_sample_fn fn, void *user, tt_snap_summary *out,
                            tt_model_stats *stats);
/* The response with its samples and the tension envelope (the record's
 * envelope operation: TT_ERR_INVALID for a model without one). */
tt_status tt_model_envelope(const tt_model *model, const tt_snap_setup *setup, double step_s,
                            tt_model_sample_fn fn, void *user, tt_model_element_peak *peaks,
                            tt_snap_summary *out);
/* The validity domain of `type` for `chain` under `system` (inside when
 * the model states none). */
void tt_model_domain_of(const tt_model_type *type, const tt_chain *chain, const tt_system *system,
                        tt_model_domain *out);

/* The phase iterator of a model that has closed-form phases
 * (type->sim_start != NULL). */
void tt_model_sim_start(tt_model_sim *sim, const tt_model *model, const tt_snap_setup *setup);
int tt_model_sim_next(tt_model_sim *sim, tt_phase *phase);

/* For models with closed-form phases, the samples of their response
 * operation: at every phase's end instant, the start of the phase after a
 * break (same time, the force after the drop), a uniform time grid of
 * spacing `step_s` (> 0), at least TT_MODEL_MIN_INTERIOR interior points
 * of every timed taut or yield phase so each stage's curve shows, and one
 * event sample per phase end.  Returns TT_OK, or TT_ERR_IO when `fn`
 * stopped it. */
#define TT_MODEL_MIN_INTERIOR 4
tt_status tt_model_phase_samples(const tt_model *model, const tt_snap_setup *setup,
                                 double step_s, tt_model_sample_fn fn, void *user);

#endif
