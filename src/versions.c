/* versions.c: library versions, asked of the libraries at run time. */
#include "versions.h"

#include <nlopt.h>
#include <yaml.h>

void tt_version_nlopt(int *major, int *minor, int *bugfix) {
  nlopt_version(major, minor, bugfix);
}

const char *tt_version_yaml(void) { return yaml_get_version_string(); }
