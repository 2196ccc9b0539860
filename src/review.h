/* review.h: design review reports: one self-contained HTML page and a
 * Markdown file, with the figures and tables a review board reads.
 *
 * Contents: the design (cells, element lengths, areas, materials,
 * rigidities, breaking loads, mass, length, tailoring margin), the system,
 * provenance; the quasi-static force-elongation figure (exact zig-zag,
 * approximate three-stage line, conventional equal-mass tether, energies in
 * the legend); the snap response at the problem's snap velocity and just
 * below and above the critical velocity (force and elongation against
 * time, exact and approximate together); the table of critical velocity,
 * energy to failure, energy gain, peak force and elongation at failure by
 * both models with their differences; with a design: section the
 * constraint table with margins and active constraints; the system cost
 * (the tailored design beside the conventional tether at equal working
 * load: diameter, mass, energy, critical velocity and arrested snap
 * energy by every model, drag and power loss with a system.kite section,
 * what tailoring buys and costs, and one sentence of it); beside a Pareto
 * result the front as a figure and its table; and a plain-language
 * verdict.
 *
 * With a reliability: section: the Monte Carlo of reliability.h, the
 * distribution of the energy to failure against its nominal value, the
 * fragility curve (the probability of failure against the snap velocity)
 * and the probabilities with their intervals, and one sentence of the
 * verdict (reliability.svg, fragility.svg).
 *
 * Beside an optimization job's profile.csv: the best objective against the
 * cell count, the reviewed design marked, and a table of what other counts
 * would cost.
 *
 * The review is an assessment (review_assess.h: every number and every
 * decision, the only part that runs models) and renderers that only
 * format it: review.c (the two documents, through the document builder
 * of review_doc.h) and review_figures.c (the SVG figures).
 *
 * Files in the output folder: review.html (figures inline, so the one file
 * can be mailed), review.md (referencing the SVG files beside it),
 * quasi-static.svg, snap-velocity.svg, snap-critical.svg and, with a
 * Pareto result, pareto-front.svg, with a profile, profile.svg, with a
 * reliability: section reliability.svg and fragility.svg, and with the
 * lumped-mass truth check at the snap velocity lumped-response.svg (the
 * tension at both ends against time beside the massless model's, and the
 * tension envelope along the tether with the breaking loads), and with a
 * system.kite section system-cost.svg (energy to failure, or beside a
 * Pareto sweep of critical velocity against power loss the critical
 * velocity, against the power loss).  Deterministic apart from the optional
 * date line.  Numbers in tables have 6 significant digits. */
#ifndef TT_REVIEW_H
#define TT_REVIEW_H

#include "problem.h"
#include "review_assess.h"
#include "status.h"

/* The review's verdict in brief, for the caller to report (the review's
 * first line and its Verdict section say the same). */
typedef struct {
  const char *verdict;       /* "PASS", "FAIL" or "NOT ESTABLISHED" */
  size_t checks, failed, not_established, warnings;
  char first[600];           /* the first failing (or undecided) check in words, "" none */
} tt_review_summary;

typedef struct {
  const char *folder;        /* created if missing */
  const char *date;          /* a date line, or NULL for none */
  tt_review_inputs inputs;   /* the tables and sections beside the problem */
  tt_review_summary *summary; /* NULL, or filled with the verdict when the review is written */
} tt_review_options;

/* Writes the review of `problem`: assesses it (review_assess.h), then
 * makes the folder and writes the figures and the two documents.  Returns
 * TT_OK, or TT_ERR_IO / TT_ERR_NOMEM / TT_ERR_NONFINITE / TT_ERR_INVALID
 * with `diag` set (for example a profile of other cell counts). */
tt_status tt_review_write(const tt_problem *problem, const tt_review_options *options,
                          tt_diag *diag);

#endif
