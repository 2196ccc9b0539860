/* problem.h: the physical problem as loaded from its YAML file: the
 * materials, the system and the tether (with its strength scatter), plain
 * structs, no YAML.  What the file asks to be done with it (design:,
 * pareto:, job:) is the study (study.h), loaded beside it.
 *
 * A tt_problem owns its strings and arrays; create it with
 * tt_problem_load() (problem_load.c) and free it with tt_problem_destroy().
 * Every value keeps the position of the node it came from (tt_mark), so
 * that semantic errors found after loading still point into the file.
 * Units are SI. */
#ifndef TT_PROBLEM_H
#define TT_PROBLEM_H

#include <stddef.h>

#include "chain.h"
#include "model.h"
#include "sha256.h"
#include "status.h"
#include "strength.h"
#include "system.h"

/* The most cells a tether may have. */
#define TT_CELLS_MAX 10000000.0

typedef struct {
  char *name;
  double modulus_Pa;
  double strength_Pa;
  double density_kgpm3;
  /* Material damping, read by the lumped model only (MODEL.md section 13):
   * the Kelvin-Voigt retardation time tau [s], 0 to 1 (0: undamped), and
   * the literature's band it lies in, when the file gives one (low <= high;
   * tau defaults to low when the band is given without it). */
  double retardation_time_s;
  int has_retardation_time_band;
  double retardation_time_band_s[2];
  double dynamic_modulus_Pa; /* > 0, or 0: the lumped model's springs take modulus_Pa */
  tt_mark mark;
} tt_material;

/* An element of `area` [m^2] made of `material`: EA, breaking load and
 * linear density the material's values x area, its retardation time the
 * material's, its dynamic axial rigidity dynamic_modulus x area (0 when
 * the material gives none); its length is left as it is. */
void tt_material_element(const tt_material *material, double area_m2, tt_element *out);

/* How an element was specified, kept so results can be written back in the
 * user's own terms. */
typedef struct {
  int present;             /* the element appears in the file */
  int material_index;      /* index into materials, or -1: given directly */
  double area_m2;          /* with a material */
  tt_mark mark;            /* the element's mapping */
  tt_mark length_mark;
} tt_element_spec;

/* One load case (the load_cases: list): a scenario a review asks about.
 * The system's masses with the case's steady forces (the system's where
 * the case gives none), its snap velocity and how the snap starts
 * (snap.h: just taut, or tensioned in the steady forces' equilibrium). */
#define TT_LOAD_CASES_MAX 64
#define TT_LOAD_CASE_NAME_MAX 64

typedef struct {
  char name[TT_LOAD_CASE_NAME_MAX + 1]; /* [A-Za-z0-9._-]+, unique */
  double snap_velocity_mps;   /* > 0 slack, >= 0 tensioned */
  int has_airborne_force, has_station_force;
  double airborne_force_N, station_force_N;
  int tensioned;              /* initial_state: tensioned (else slack) */
  /* max_broken_primaries: the most primaries a survived snap may break
   * (a requirement of the review's verdict) */
  int has_max_broken_primaries;
  size_t max_broken_primaries;
  tt_mark mark;
} tt_load_case;

/* The system.kite section: the kite's aerodynamics, for what the tether's
 * drag costs it (system_cost.h, MODEL.md section 15). */
typedef struct {
  int present;                    /* the file gives system.kite */
  double area_m2;                 /* S, the kite's projected area */
  double lift_coefficient;        /* C_L */
  double drag_coefficient;        /* C_D,k, the kite's own (without the tether) */
  double tether_drag_coefficient; /* Cd_cyl of the tether in cross flow */
  tt_mark mark;
} tt_kite;

typedef struct tt_problem_s {
  char *path;            /* the file it was read from */
  char sha256[TT_SHA256_HEX_SIZE]; /* of the file's bytes */
  char *name;            /* [A-Za-z0-9._-]+, names results/<name>/ */
  char *description;     /* may be NULL */
  tt_material *materials;
  size_t material_count;
  tt_system system;
  tt_kite kite;          /* system.kite (present 0 without it) */
  double packing_factor; /* tether.packing_factor: fibre area over the rope's circle, (0, 1] */
  tt_chain chain;        /* the derived chain, ready for every model */
  tt_element_spec primary_spec, secondary_spec, connector_spec;
  tt_scatter scatter;    /* tether.scatter */
  tt_mark scatter_mark;
  tt_mark system_mark, tether_mark, cells_mark;
  tt_load_case *load_cases;  /* [load_case_count], in file order (owned) */
  size_t load_case_count;
  tt_model_settings models;  /* every model's section (model.h; its defaults when absent) */
} tt_problem;

/* The system of load case `c`: the problem's masses and station velocity,
 * the case's forces (the system's where the case gives none) and its snap
 * velocity. */
void tt_load_case_system(const tt_problem *problem, const tt_load_case *c, tt_system *out);

/* Frees a problem; NULL is a no-op. */
void tt_problem_destroy(tt_problem *problem);

struct tt_study_s;

/* Reads and validates a problem file, all or nothing: the physical problem
 * and, when `study` is not NULL, its study sections (study.h; validated
 * either way).  On success returns TT_OK and a new problem in *out (owned
 * by the caller).  On failure *out
 * is NULL and `diag` holds the first error with the file, line and column:
 * TT_ERR_IO (unreadable), TT_ERR_SYNTAX (malformed YAML), TT_ERR_SCHEMA
 * (unknown, duplicate or missing keys, wrong node kinds, unknown
 * material), TT_ERR_RANGE (non-numeric, non-finite or out-of-range
 * numbers), TT_ERR_TAILORING (the design is not a tailored tether),
 * TT_ERR_NOMEM. */
tt_status tt_problem_load(const char *path, tt_problem **out, struct tt_study_s *study,
                          tt_diag *diag);

/* The material of an element, or NULL when it was given directly. */
const tt_material *tt_problem_element_material(const tt_problem *problem,
                                               const tt_element_spec *spec);

/* Draws the problem's strength realisation: *out is NULL (identical cells)
 * when the problem has no tether.scatter, else a new realisation owned by
 * the caller.  Errors (TT_ERR_TAILORING when a drawn primary is too strong
 * for its slack, TT_ERR_NOMEM) point at the scatter section in `diag`. */
tt_status tt_problem_strengths(const tt_problem *problem, tt_strengths **out,
                               tt_diag *diag);

#endif
