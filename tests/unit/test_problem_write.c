/* test_problem_write.c: a problem written back as a problem file
 * (problem_write.h) and loaded again with the loader.
 *
 * - every bundled problem and every good test problem (one with a Pareto
 *   sweep as a point of it, its swept constraint set): written, loaded
 *   back, and the same to the last bit in every value the writer writes
 *   (materials, system, load cases, tether, scatter, model sections,
 *   design and reliability sections); written again from what was loaded,
 *   the same bytes;
 * - 40 generated problems (random values of 17 digits, both element
 *   forms, scatter, load cases, design and reliability sections): the
 *   loaded values are the generated doubles, and the written file loads
 *   back to them, bit for bit;
 * - a tether other than the problem's own (tt_tether_values), the header
 *   comment lines, and TT_ERR_IO on a full device. */
#include <glob.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "problem.h"
#include "problem_write.h"
#include "rng.h"
#include "study.h"

/* Bit-for-bit equality of doubles (so 0 and -0 differ, NaN equals itself). */
static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static int same_element(const tt_element *a, const tt_element *b) {
  return same(a->axial_rigidity_N, b->axial_rigidity_N) &&
         same(a->breaking_load_N, b->breaking_load_N) &&
         same(a->linear_density_kgpm, b->linear_density_kgpm) && same(a->length_m, b->length_m) &&
         same(a->retardation_time_s, b->retardation_time_s) &&
         same(a->dynamic_axial_rigidity_N, b->dynamic_axial_rigidity_N);
}

static int same_physical(const tt_problem *a, const tt_problem *b, const char **where) {
  *where = "name";
  if (strcmp(a->name, b->name) != 0) return 0;
  *where = "description";
  if ((a->description == NULL) != (b->description == NULL) ||
      (a->description != NULL && strcmp(a->description, b->description) != 0)) {
    return 0;
  }
  *where = "materials";
  if (a->material_count != b->material_count) return 0;
  for (size_t i = 0; i < a->material_count; ++i) {
    const tt_material *m = &a->materials[i], *n = &b->materials[i];
    if (strcmp(m->name, n->name) != 0 || !same(m->modulus_Pa, n->modulus_Pa) ||
        !same(m->strength_Pa, n->strength_Pa) || !same(m->density_kgpm3, n->density_kgpm3) ||
        !same(m->retardation_time_s, n->retardation_time_s) ||
        m->has_retardation_time_band != n->has_retardation_time_band ||
        !same(m->retardation_time_band_s[0], n->retardation_time_band_s[0]) ||
        !same(m->retardation_time_band_s[1], n->retardation_time_band_s[1]) ||
        !same(m->dynamic_modulus_Pa, n->dynamic_modulus_Pa)) {
      return 0;
    }
  }
  *where = "system";
  const tt_system *s = &a->system, *t = &b->system;
  if (!same(s->airborne_mass_kg, t->airborne_mass_kg) || !same(s->station_mass_kg, t->station_mass_kg) ||
      !same(s->airborne_force_N, t->airborne_force_N) || !same(s->station_force_N, t->station_force_N) ||
      s->has_snap_velocity != t->has_snap_velocity ||
      (s->has_snap_velocity && !same(s->snap_velocity_mps, t->snap_velocity_mps)) ||
      !same(s->station_velocity_mps, t->station_velocity_mps) ||
      !same(s->force_rise_time_s, t->force_rise_time_s)) {
    return 0;
  }
  *where = "tether";
  if (a->chain.cells != b->chain.cells || a->chain.has_connector != b->chain.has_connector ||
      !same_element(&a->chain.primary, &b->chain.primary) ||
      !same_element(&a->chain.secondary, &b->chain.secondary) ||
      (a->chain.has_connector && !same_element(&a->chain.connector, &b->chain.connector))) {
    return 0;
  }
  *where = "element forms";
  const tt_element_spec *as[3] = {&a->primary_spec, &a->secondary_spec, &a->connector_spec};
  const tt_element_spec *bs[3] = {&b->primary_spec, &b->secondary_spec, &b->connector_spec};
  for (int k = 0; k < 3; ++k) {
    if (as[k]->material_index != bs[k]->material_index ||
        (as[k]->material_index >= 0 && !same(as[k]->area_m2, bs[k]->area_m2))) {
      return 0;
    }
  }
  *where = "scatter";
  if (a->scatter.enabled != b->scatter.enabled ||
      (a->scatter.enabled && (!same(a->scatter.weibull_modulus, b->scatter.weibull_modulus) ||
                              a->scatter.seed != b->scatter.seed))) {
    return 0;
  }
  *where = "load cases";
  if (a->load_case_count != b->load_case_count) return 0;
  for (size_t i = 0; i < a->load_case_count; ++i) {
    const tt_load_case *c = &a->load_cases[i], *d = &b->load_cases[i];
    if (strcmp(c->name, d->name) != 0 || !same(c->snap_velocity_mps, d->snap_velocity_mps) ||
        c->has_airborne_force != d->has_airborne_force || c->has_station_force != d->has_station_force ||
        (c->has_airborne_force && !same(c->airborne_force_N, d->airborne_force_N)) ||
        (c->has_station_force && !same(c->station_force_N, d->station_force_N)) ||
        c->tensioned != d->tensioned) {
      return 0;
    }
  }
  *where = "model sections";
  for (size_t i = 0; i < TT_MODELS_MAX; ++i) {
    if (a->models.present[i] != b->models.present[i] ||
        memcmp(a->models.options[i].bytes, b->models.options[i].bytes, TT_MODEL_OPTIONS_SIZE) != 0) {
      return 0;
    }
  }
  return 1;
}

static int same_design(const tt_design_spec *a, const tt_design_spec *b) {
  if (a->present != b->present) return 0;
  if (!a->present) return 1;
  if (a->objective != b->objective || a->variable_count != b->variable_count ||
      a->truth_model != b->truth_model || a->algorithm != b->algorithm ||
      a->local_algorithm != b->local_algorithm || a->max_evaluations != b->max_evaluations ||
      !same(a->relative_tolerance, b->relative_tolerance) || a->seed != b->seed ||
      !same(a->recheck_tolerance, b->recheck_tolerance) ||
      !same(a->feasibility_tolerance, b->feasibility_tolerance)) {
    return 0;
  }
  for (size_t k = 0; k < a->variable_count; ++k) {
    const tt_variable *v = &a->variables[k], *w = &b->variables[k];
    if (v->kind != w->kind || !same(v->min, w->min) || !same(v->max, w->max) ||
        v->has_start != w->has_start || (v->has_start && !same(v->start, w->start))) {
      return 0;
    }
  }
  for (int c = 0; c < TT_CON_COUNT; ++c) {
    if (a->enabled[c] != b->enabled[c] || (a->enabled[c] && !same(a->limit[c], b->limit[c]))) {
      return 0;
    }
  }
  return !a->enabled[TT_CON_WORKING_LOAD] || (same(a->working_load_N, b->working_load_N) &&
                                              same(a->safety_factor, b->safety_factor));
}

static int same_reliability(const tt_reliability_spec *a, const tt_reliability_spec *b) {
  if (a->present != b->present) return 0;
  return !a->present ||
         (same(a->modulus[0], b->modulus[0]) && same(a->modulus[1], b->modulus[1]) &&
          same(a->modulus[2], b->modulus[2]) && same(a->reference_length_m, b->reference_length_m) &&
          a->samples == b->samples && a->seed == b->seed && same(a->quantile, b->quantile) &&
          a->model == b->model);
}

/* Writes `p` (its own tether, its study's sections) to `path`. */
static tt_status write_file(const char *path, const tt_problem *p, const tt_study *study) {
  FILE *f = fopen(path, "w");
  if (f == NULL) return TT_ERR_IO;
  tt_tether_values values;
  tt_tether_values_of(p, &values);
  const char *header[] = {"written by test_problem_write", "a second comment line"};
  tt_status status = tt_problem_write(f, p, &study->design, &study->reliability, &values, header, 2);
  if (fclose(f) != 0 && status == TT_OK) status = TT_ERR_IO;
  return status;
}

static char *file_text(const char *path) {
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  char *text = calloc(1 << 16, 1);
  if (text != NULL) (void)fread(text, 1, (1 << 16) - 1, f);
  fclose(f);
  return text;
}

/* Loads `path`, writes it, loads that back and compares; returns 1 when
 * every written value came back the same. */
static int round_trip(const char *path, const char *label, tt_problem **first_out) {
  char written[] = "/tmp/tether-test-write-XXXXXX", again[] = "/tmp/tether-test-again-XXXXXX";
  close(mkstemp(written));
  close(mkstemp(again));
  tt_study s1, s2;
  tt_study_init(&s1);
  tt_study_init(&s2);
  tt_problem *p1 = NULL, *p2 = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  int ok = check_true(tt_problem_load(path, &p1, &s1, &diag) == TT_OK, "%s loads (%s)", label,
                      diag.message);
  if (ok && s1.pareto.present) {
    /* a Pareto point's design: the file's with the swept constraint set,
     * as pareto.c writes it (without, the objective may be unbounded) */
    const tt_constraint_kind swept = tt_sweep_constraint(s1.pareto.minimize);
    s1.design.enabled[swept] = 1;
    s1.design.limit[swept] = 0.5 * (s1.pareto.range_min + s1.pareto.range_max);
  }
  ok = ok && check_true(write_file(written, p1, &s1) == TT_OK, "%s is written", label);
  ok = ok && check_true(tt_problem_load(written, &p2, &s2, &diag) == TT_OK,
                        "%s: the written file loads (%s:%zu:%zu: %s)", label, diag.file,
                        diag.line, diag.column, diag.message);
  if (ok) {
    const char *where = "";
    check_true(same_physical(p1, p2, &where), "%s: the problem comes back bit for bit (%s)",
               label, where);
    check_true(same_design(&s1.design, &s2.design) && same_reliability(&s1.reliability, &s2.reliability),
               "%s: its design and reliability sections come back", label);
    /* written again from what was loaded: the same bytes */
    char *a = file_text(written);
    ok = write_file(again, p2, &s2) == TT_OK;
    char *b = file_text(again);
    check_true(ok && a != NULL && b != NULL && strcmp(a, b) == 0 &&
                   strncmp(a, "# written by test_problem_write\n# a second comment line\n", 56) == 0,
               "%s: written twice, the same bytes, after the header lines", label);
    free(a);
    free(b);
  }
  unlink(written);
  unlink(again);
  tt_problem_destroy(p2);
  if (first_out != NULL) {
    *first_out = p1;
  } else {
    tt_problem_destroy(p1);
  }
  return ok;
}

static void test_bundled(void) {
  const char *patterns[] = {"problems/*.yaml", "tests/data/good/*.yaml"};
  size_t files = 0;
  for (size_t k = 0; k < 2; ++k) {
    glob_t found;
    if (glob(patterns[k], 0, NULL, &found) != 0) continue;
    for (size_t i = 0; i < found.gl_pathc; ++i, ++files) {
      round_trip(found.gl_pathv[i], found.gl_pathv[i], NULL);
    }
    globfree(&found);
  }
  check_true(files >= 15, "%zu problem files written back", files);
}

/* A random double in [lo, hi) with all 17 digits significant. */
static double draw(tt_rng *rng, double lo, double hi) {
  return lo + (hi - lo) * tt_rng_uniform_open(rng);
}

static void test_generated(void) {
  tt_rng rng;
  tt_rng_seed(&rng, 26);
  int loaded_exactly = 0;
  for (int k = 0; k < 40; ++k) {
    const double modulus = draw(&rng, 2e10, 2e11), strength = draw(&rng, 5e8, 4e9);
    const double density = draw(&rng, 900, 2600), area = draw(&rng, 1e-7, 1e-4);
    const double primary_length = draw(&rng, 0.05, 20);
    const double strain = strength / modulus;
    const double secondary_length = primary_length * (1 + strain * draw(&rng, 1.2, 3));
    const double secondary_load = strength * area * draw(&rng, 1.1, 3);
    const double secondary_ea = modulus * area * draw(&rng, 0.5, 2);
    const double airborne_mass = draw(&rng, 0.5, 2000), snap = draw(&rng, 0.5, 60);
    const double force = draw(&rng, 0, 1e4), weibull = draw(&rng, 2, 40);
    const unsigned cells = 1 + (unsigned)(tt_rng_next(&rng) % 400);
    const unsigned seed = (unsigned)(tt_rng_next(&rng) % 100000);
    char text[4096];
    snprintf(text, sizeof text,
             "name: generated-%d\n"
             "description: 'yes'\n"
             "materials:\n  m%d: {modulus: %.17g, strength: %.17g, density: %.17g}\n"
             "system: {airborne_mass: %.17g, station_mass: .inf, airborne_force: %.17g, "
             "snap_velocity: %.17g}\n"
             "tether:\n  cells: %u\n"
             "  primary: {material: m%d, area: %.17g, length: %.17g}\n"
             "  secondary: {axial_rigidity: %.17g, breaking_load: %.17g, length: %.17g}\n"
             "  scatter: {weibull_modulus: %.17g, seed: %u}\n"
             "load_cases:\n  - {name: '1e3', snap_velocity: %.17g, airborne_force: %.17g}\n"
             "design:\n  objective: mass\n  variables:\n"
             "    primary.area: {min: %.17g, max: %.17g}\n"
             "  constraints: {working_load: %.17g, safety_factor: %.17g}\n"
             "reliability: {weibull_modulus: %.17g, samples: 100, seed: %u, quantile: %.17g}\n",
             k, k, modulus, strength, density, airborne_mass, force, snap, cells, k, area,
             primary_length, secondary_ea, secondary_load, secondary_length, weibull, seed,
             snap * 1.5, force * 0.5, area * 0.5, area * 2, force + 1, draw(&rng, 1, 3), weibull,
             seed + 1, draw(&rng, 0.01, 0.2));
    char path[] = "/tmp/tether-test-generated-XXXXXX";
    const int fd = mkstemp(path);
    FILE *f = fdopen(fd, "w");
    fputs(text, f);
    fclose(f);
    char label[64];
    snprintf(label, sizeof label, "generated problem %d", k);
    tt_problem *p = NULL;
    if (round_trip(path, label, &p) && p != NULL) {
      loaded_exactly += same(p->materials[0].modulus_Pa, modulus) &&
                        same(p->primary_spec.area_m2, area) &&
                        same(p->chain.primary.length_m, primary_length) &&
                        same(p->chain.secondary.breaking_load_N, secondary_load) &&
                        same(p->system.airborne_mass_kg, airborne_mass) &&
                        same(p->scatter.weibull_modulus, weibull) &&
                        strcmp(p->description, "yes") == 0 &&
                        strcmp(p->load_cases[0].name, "1e3") == 0;
    }
    tt_problem_destroy(p);
    unlink(path);
  }
  check_true(loaded_exactly == 40, "the generated values are loaded bit for bit (%d of 40)",
             loaded_exactly);
}

static void test_other_tether_and_errors(void) {
  tt_study study;
  tt_study_init(&study);
  tt_problem *p = NULL;
  tt_diag diag;
  tt_diag_init(&diag);
  if (!check_true(tt_problem_load("tests/data/good/material.yaml", &p, &study, &diag) == TT_OK,
                  "material.yaml loads")) {
    return;
  }
  tt_tether_values values;
  tt_tether_values_of(p, &values);
  check_true(same(values.area_m2[0], p->primary_spec.area_m2) && values.chain.cells == p->chain.cells,
             "tt_tether_values_of: the problem's own chain and areas");
  values.chain.cells = 17;
  values.area_m2[0] *= 1.25;
  values.chain.primary.length_m *= 0.75;
  char path[] = "/tmp/tether-test-other-XXXXXX";
  FILE *f = fdopen(mkstemp(path), "w");
  check_true(tt_problem_write(f, p, NULL, NULL, &values, NULL, 0) == TT_OK, "another tether is written");
  fclose(f);
  tt_problem *q = NULL;
  check_true(tt_problem_load(path, &q, NULL, &diag) == TT_OK, "and loads (%s)", diag.message);
  if (q != NULL) {
    check_true(q->chain.cells == 17 && same(q->primary_spec.area_m2, values.area_m2[0]) &&
                   same(q->chain.primary.length_m, values.chain.primary.length_m),
               "with the given cells, area and length");
  }
  tt_problem_destroy(q);
  unlink(path);
  FILE *full = fopen("/dev/full", "w");
  if (full != NULL) {
    setvbuf(full, NULL, _IONBF, 0);
    check_true(tt_problem_write(full, p, &study.design, NULL, &values, NULL, 0) == TT_ERR_IO,
               "a full device: TT_ERR_IO");
    fclose(full);
  }
  tt_problem_destroy(p);
}

int main(void) {
  check_verbose = 0; /* hundreds of checks: the failures and the summary only */
  test_bundled();
  test_generated();
  test_other_tether_and_errors();
  return check_report();
}
