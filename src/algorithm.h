/* algorithm.h: the NLopt algorithms a design section may name, as an
 * enum, the way NLopt itself carries them (nlopt_algorithm, with
 * nlopt_algorithm_to_string for the name).  A problem file's name is
 * parsed once, when the study loads (study_load.c); the job carries the
 * enum; results write the name back from this table, so they read as
 * the file did.
 *
 * Only algorithms that take nonlinear inequality constraints without
 * derivatives are offered (the objective gives none): the global stage
 * any of them, the local polish LN_COBYLA or none. */
#ifndef TT_ALGORITHM_H
#define TT_ALGORITHM_H

/* The algorithms, written once: X(id, name, NLopt's enum, global stage,
 * local polish).  The order is the order error messages list them in. */
#define TT_ALGORITHM_TABLE(X)                                                   \
  X(TT_ALGORITHM_GN_ISRES, "GN_ISRES", NLOPT_GN_ISRES, 1, 0)                    \
  X(TT_ALGORITHM_GN_ORIG_DIRECT, "GN_ORIG_DIRECT", NLOPT_GN_ORIG_DIRECT, 1, 0)  \
  X(TT_ALGORITHM_GN_ORIG_DIRECT_L, "GN_ORIG_DIRECT_L", NLOPT_GN_ORIG_DIRECT_L, 1, 0) \
  X(TT_ALGORITHM_LN_COBYLA, "LN_COBYLA", NLOPT_LN_COBYLA, 1, 1)                 \
  X(TT_ALGORITHM_NONE, "none", -1, 0, 1)

#define TT_ALGORITHM_ID(id, name, nlopt, global, local) id,
typedef enum { TT_ALGORITHM_TABLE(TT_ALGORITHM_ID) TT_ALGORITHM_COUNT } tt_algorithm;
#undef TT_ALGORITHM_ID

/* Which setting names an algorithm: design.optimizer.algorithm (the
 * global stage) or design.optimizer.local_algorithm (the local polish). */
typedef enum { TT_ALGORITHM_FOR_GLOBAL, TT_ALGORITHM_FOR_LOCAL } tt_algorithm_use;

/* The name a problem file and the results give the algorithm ("GN_ISRES",
 * ..., "none"); "?" for a value outside the table. */
const char *tt_algorithm_name(tt_algorithm algorithm);

/* The algorithm of that name (exact, case-sensitive, as NLopt's names):
 * returns 1 with *out set, 0 when the table has no such name. */
int tt_algorithm_from_name(const char *name, tt_algorithm *out);

/* 1 when the setting `use` may name the algorithm. */
int tt_algorithm_offered(tt_algorithm algorithm, tt_algorithm_use use);

/* NLopt's enum for the algorithm (an nlopt_algorithm), or -1 for none. */
int tt_algorithm_nlopt(tt_algorithm algorithm);

#endif
