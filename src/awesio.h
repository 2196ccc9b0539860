/* awesio.h: the problem's tether as an awesIO system file and back
 * (MODEL.md section 16).
 *
 * awesIO is the IEA Wind Task 48 exchange format for airborne wind energy
 * systems (github.com/awegroup/awesIO, draft 0.1.0; the schema this
 * module writes to is vendored with its commit in tests/data/awesio/).
 * Its tether is a conventional rope (length, diameter, density, modulus,
 * breaking strengths); it has no place for tailoring, damping or strength
 * scatter.  An export therefore writes the tailored tether's equivalent
 * conventional properties where the schema has fields for them, and the
 * whole problem (materials, system, kite, load cases, tether, the model
 * sections) under one extension key of the tether component,
 * TT_AWESIO_EXTENSION, which an import reads back exactly.  An import of
 * a file without that key builds the conventional tether as a one-cell
 * tailored tether that keeps its conventional properties.
 *
 * Library code: nothing here prints; errors go to a tt_diag at the
 * file:line:column of the offending node. */
#ifndef TT_AWESIO_H
#define TT_AWESIO_H

#include <stdio.h>

#include "problem.h"
#include "status.h"

/* The extension key of components.tethers[0] that holds the whole
 * problem, as a problem file would (MODEL.md section 16). */
#define TT_AWESIO_EXTENSION "tether_tailored_design"
/* The awesIO version written into metadata.awesIO_version. */
#define TT_AWESIO_VERSION "0.1.0"
/* An imported conventional tether's secondary: this fraction of the
 * rope's fibre area (2^-44), so small that the conventional properties
 * the chain gives back differ from the file's by less than 1e-13. */
#define TT_AWESIO_TOKEN_SECONDARY 5.684341886080801486968994140625e-14

/* The equivalent conventional properties of a tether (MODEL.md section
 * 16), the values of the awesIO tether's structure fields. */
typedef struct {
  double length_m;                /* structure.length: unstretched, n l_p + (n + 1) l_c */
  double diameter_m;              /* structure.diameter: the tailored cross-section's */
  double density_kgpm3;           /* structure.density: mass per length / (pi d^2 / 4) */
  double max_tether_force_N;      /* structure.max_tether_force: system.airborne_force */
  double youngs_modulus_Pa;       /* material.youngs_modulus: K_0 L / (pi d^2 / 4) */
  double breaking_strength_N;     /* material.breaking_strength: the ultimate force */
  double min_breaking_strength_N; /* material.min_breaking_strength: the first break */
  double breaking_strain;         /* material.breaking_strain: elongation at the ultimate force / L */
  double drag_coefficient;        /* aerodynamics.drag_coefficient: Cd_cyl */
} tt_awesio_tether;

/* Fills `out` with the equivalent conventional properties of `problem`'s
 * own tether.  Needs the primary and the secondary given by material and
 * area (their fibre areas give the diameter, system_cost.h): otherwise
 * TT_ERR_SCHEMA at the tether section in `diag`. */
tt_status tt_awesio_tether_of(const tt_problem *problem, tt_awesio_tether *out, tt_diag *diag);

/* Writes `problem` as an awesIO system file to `stream`: metadata,
 * assembly, one kite, one tether (its conventional properties and the
 * extension) and the ground station.  Call tt_awesio_tether_of() first
 * (its error is this function's precondition).  Returns TT_OK,
 * TT_ERR_IO or TT_ERR_NOMEM. */
tt_status tt_awesio_write(FILE *stream, const tt_problem *problem);

/* Reads the awesIO system file at `path` into a new problem (*out, owned
 * by the caller, loaded as a problem file is: tt_problem_write() writes
 * it as a loadable file): the extension's problem when the tether has
 * TT_AWESIO_EXTENSION (*exact 1), else the conventional tether's one-cell
 * starting design (*exact 0).  Errors with file:line:column in `diag`:
 * TT_ERR_IO, TT_ERR_SYNTAX (not YAML), TT_ERR_SCHEMA (not a system file,
 * no tether or more than one, a missing field, a node of the wrong kind,
 * an older awesIO shape), TT_ERR_RANGE (a non-numeric, negative or
 * non-finite number), and the problem file's own errors inside the
 * extension; *out is NULL then. */
tt_status tt_awesio_read(const char *path, tt_problem **out, int *exact, tt_diag *diag);

#endif
