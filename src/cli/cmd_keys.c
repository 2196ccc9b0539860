/* cmd_keys.c: `tether keys`: the problem-file reference, problems/README.md:
 * a short hand-written guide to problem files, then the key reference
 * generated from the key rows the loader reads. */
#include <stdio.h>

#include "cli.h"
#include "key_rows.h"
#include "problem_load.h"

static const char *keys_help =
    "usage: tether keys\n"
    "\n"
    "Prints the problem-file reference as Markdown: a short guide (the bundled\n"
    "problems, how a file is read, elements, tailoring, scatter, load cases),\n"
    "then every key a problem file may give, a section per mapping (system,\n"
    "tether, tether.scatter, design, ...), each key with its type, whether it\n"
    "is required, what is allowed, its default, unit and meaning.  Generated\n"
    "from the tables the loader reads, so it is what the loader accepts;\n"
    "problems/README.md is this output.\n";

/* The guide before the generated key reference, a paragraph an item (each
 * under the length every C compiler takes in one string). */
static const char *const keys_guide[] = {
    "# Problem files\n"
    "\n"
    "A problem file is one YAML document: the system (airborne mass, station,\n"
    "forces, snap velocity), the tether (cells of primary, secondary and\n"
    "connector), and optionally what is to be done with it (`design:`,\n"
    "`pareto:`, `reliability:`, `load_cases:`, `job:`).  This file is written\n"
    "by `tether keys` (do not edit it: change `src/cli/cmd_keys.c` or the key\n"
    "rows, then `./build/tether keys > problems/README.md`; `ctest -R\n"
    "problem_file_docs` and `ctest -R keys_documented` fail until it matches,\n"
    "and `keys_documented` fails for any key the loader accepts that has no\n"
    "row here).  The models behind the keys: [src/MODEL.md](../src/MODEL.md).\n"
    "\n"
    "- [Bundled problems](#bundled-problems)\n"
    "- [How a file is read](#how-a-file-is-read)\n"
    "- [A problem file](#a-problem-file)\n"
    "- [Elements, tailoring, scatter, damping](#elements-tailoring-scatter-damping)\n"
    "- [Load cases](#load-cases)\n"
    "- [Problem-file keys](#problem-file-keys): every key, a section per mapping\n",

    "\n"
    "## Bundled problems\n"
    "\n"
    "| file | what it is |\n"
    "| --- | --- |\n"
    "| `kite-100kw.yaml` | 100 kW-class pumping kite: 60 kg kite and control unit, 30 kN "
    "traction, 500 m UHMWPE tether; `job: optimize` steered by the lumped-mass truth model, "
    "three load cases, a `reliability:` and a `pareto:` section (the README's worked "
    "example) |\n"
    "| `kite-100kw-reliability.yaml` | the same kite designed for reliability: the largest "
    "5 % quantile of the energy to failure under Weibull modulus 20, at most 1e-4 "
    "probability that a primary breaks below 1.5 x 30 kN |\n"
    "| `rigid-wing.yaml` | 1.7 t rigid-wing aircraft, 200 kN traction, fixed anchor, 430 m "
    "tether given by rigidity and load |\n"
    "| `large-slack.yaml` | 15 cells, slack ratio 20 %, traction 0.6 Pp: the approximate "
    "model's weak regime (`results/compare/large-slack.md`) |\n"
    "| `ha2021-n15.yaml`, `-n100`, `-n1000` | the seed paper's cases (Ha, *Appl. Sci.* 2021, "
    "11, 166; glass fibre / elastomer, 15, 100 and 1000 cells), calibrated to the brackets "
    "of its figures 7-12 (src/MODEL.md section 9) |\n"
    "\n"
    "Each file's comment says where its numbers come from.\n",

    "\n"
    "## How a file is read\n"
    "\n"
    "Keys are a contract.  Unknown and duplicate keys, wrong node kinds,\n"
    "missing required keys, quoted or non-numeric numbers, non-finite or\n"
    "out-of-range values and unknown materials are **errors**, reported as\n"
    "`file:line:column: error: ...` with what is allowed (exit 2, no output\n"
    "file written); an unknown key names the key it most likely meant\n"
    "(\"unknown key 'snap_velocty' in system (did you mean 'snap_velocity'?)\").\n"
    "Files over 16 MiB and nesting deeper than 64 levels are refused before the\n"
    "document is built.  Numbers are plain decimals (`4.9`, `1.1e11`); `.inf`\n"
    "only where the key's row allows it.  A tether whose derived quantities\n"
    "cannot be represented (a mass that overflows, an energy to failure that\n"
    "is not finite) is refused at its `tether:` mapping.\n"
    "\n"
    "Valid but implausible values, the usual unit slips, are **warnings**:\n"
    "every command prints them on stderr as `file:line:column: warning: ...`\n"
    "and goes on, and `tether check` lists them under `warnings:`.  They are a\n"
    "modulus outside 1 GPa to 1 TPa, a strength outside 1 MPa to 10 GPa, a\n"
    "density outside 500-10,000 kg/m^3, an element area above 0.01 m^2, a\n"
    "retardation time above 1e-4 s, a dynamic modulus or rigidity below the\n"
    "static one, and a tether heavier than 10 x the airborne mass; each says\n"
    "what the slip probably was (\"materials.fibre.modulus is 110 Pa, below\n"
    "1 GPa, implausible for a tether material: did you mean 110 GPa =\n"
    "1.1e+11?\").\n",

    "\n"
    "## A problem file\n"
    "\n"
    "```yaml\n"
    "name: kite-100kw                 # required; results go to results/<name>/\n"
    "materials:                       # optional: named materials\n"
    "  uhmwpe: {modulus: 1.1e11, strength: 3.0e9, density: 975,\n"
    "           retardation_time_band: [1.0e-6, 1.2e-5]}   # optional: damping [s]\n"
    "system:\n"
    "  airborne_mass: 60              # [kg]\n"
    "  station_mass: 20000            # [kg], or .inf for a fixed anchor\n"
    "  airborne_force: 30000          # steady traction [N]\n"
    "  snap_velocity: 25              # [m/s]\n"
    "tether:\n"
    "  cells: 100\n"
    "  primary:   {material: uhmwpe, area: 1.5e-5, length: 4.9}\n"
    "  secondary: {material: uhmwpe, area: 2.0e-5, length: 5.3}\n"
    "load_cases:                      # optional: the scenarios a review asks about\n"
    "  - {name: snap-25, snap_velocity: 25}\n"
    "  - {name: gust, snap_velocity: 15, airborne_force: 40000, initial_state: tensioned}\n"
    "design: {...}                    # optional: the optimization (src/MODEL.md section 6)\n"
    "pareto: {...}                    # optional: a Pareto sweep (section 7)\n"
    "reliability: {...}               # optional: strength scatter (sections 10, 11)\n"
    "job: optimize                    # optional: what `tether run` does\n"
    "```\n"
    "\n"
    "`problems/kite-100kw.yaml` gives every section in full.\n",

    "\n"
    "## Elements, tailoring, scatter, damping\n"
    "\n"
    "An **element** (primary, secondary, connector) is given either by\n"
    "`material` and `area` (EA = E A, breaking load su A, linear density\n"
    "rho A) or directly by `axial_rigidity`, `breaking_load` and an optional\n"
    "`linear_density`; mixing the two forms in one element is an error.\n"
    "\n"
    "The tether must be **tailored**: the slack `D = secondary.length -\n"
    "primary.length` must exceed the primary's elongation at break `Pp / kp`,\n"
    "or the secondary would take load before its primary breaks.  A design\n"
    "that violates it is refused at `secondary.length`, with the length that\n"
    "would do.\n"
    "\n"
    "**Strength scatter** (`tether.scatter`) draws one realisation of every\n"
    "primary's and secondary's breaking load (Weibull, mean 1); the\n"
    "`reliability:` section instead draws thousands of them (src/MODEL.md\n"
    "section 10).\n"
    "\n"
    "**Material damping** (`retardation_time`, `retardation_time_band`,\n"
    "`dynamic_modulus`, `system.force_rise_time`) is read by the lumped-mass\n"
    "model only; the bundled materials' values and their sources are in\n"
    "src/MODEL.md section 13, \"Material damping data\".\n",

    "\n"
    "## Load cases\n"
    "\n"
    "A snap from a just-taut tether with the full traction applied at that\n"
    "instant is a step load that doubles the force, so real reviews ask about\n"
    "several scenarios.  Each `load_cases:` item has a `name`, a\n"
    "`snap_velocity`, optional forces overriding the system's, and\n"
    "`initial_state`: `slack` (just taut at the snap velocity, the default) or\n"
    "`tensioned` (the static equilibrium of the steady forces, the snap\n"
    "velocity a sudden relative velocity on top: a gust or a winch brake).\n"
    "`simulate`, `critical` and the review run every case;\n"
    "`design.constraints.arrest_all_load_cases: true` requires every case to be\n"
    "arrested, and `critical_velocity_min` applies to every case (src/MODEL.md\n"
    "section 12).\n"
    "\n",
};

int tt_cmd_keys(int argc, char **argv) {
  if (argc > 1) {
    if (argc == 2 && cli_is_help(argv[1])) {
      fputs(keys_help, stdout);
      return cli_finish_stdout();
    }
    return cli_usage_error("keys", "'%s': takes no file or option", argv[1]);
  }
  for (size_t i = 0; i < sizeof keys_guide / sizeof *keys_guide; ++i) fputs(keys_guide[i], stdout);
  tt_problem_key_table top;
  tt_problem_keys(&top);
  if (tt_key_rows_markdown(stdout, &top.table) != 0) {
    fprintf(stderr, "tether: error: writing the key reference failed\n");
  }
  return cli_finish_stdout();
}
