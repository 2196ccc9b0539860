/* versions.h: versions of the tool and of the libraries it runs on, for
 * provenance in every result. */
#ifndef TT_VERSIONS_H
#define TT_VERSIONS_H

#include "version.h"

/* NLopt's version as three numbers. */
void tt_version_nlopt(int *major, int *minor, int *bugfix);

/* libyaml's version text, e.g. "0.2.5" (static storage). */
const char *tt_version_yaml(void);

#endif
