/* main.c - the bridgedyn command-line program: dispatch to the commands.
 *
 * GSL's default error handler aborts the process; it is switched off here so
 * that every GSL failure comes back as a status and a message.
 *
 * `bridgedyn --help` prints every command with its options (from the one
 * option table of cli_common.c): the man page is made from it (help2man).
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

#ifndef BD_VERSION
#define BD_VERSION "unknown"
#endif

const cli_command cli_commands[] = {
    {"frequency", cmd_frequency, "json,rules,max-work,max-memory,quiet",
     "natural modes and empirical cross-checks (the modes only: no simulation)"},
    {"simulate", cmd_simulate, "json,csv,history-speed,threads,rules,max-work,max-memory,quiet",
     "DAF of the vehicle over the speeds (the sweep)"},
    {"design", cmd_design, "json,output,template,templates,rules,threads,max-work,max-memory,quiet",
     "the five steps of the 1959 design procedure, the calculation sheet: the whole job "
     "(single-axle runs, the sweep, codes, resonance); the sheet draws that result"},
    {"codes", cmd_codes, "json,rules,threads,max-work,max-memory,quiet",
     "the allowance compared with the design codes (runs the 1959 single-axle runs and the "
     "sweep: the rows are compared with the simulated DAF; no resonance check)"},
    {"resonance", cmd_resonance, "json,rules,threads,max-work,max-memory,quiet",
     "resonance check of the design (the modes and the speeds only: no sweep, so no row of the "
     "sweep's critical speed)"},
    {"study", cmd_study, "json,csv,output,rules,threads,quiet",
     "vehicle study over a bridge stock: FILE is a study file; --csv writes the table, "
     "--journal FILE resumes a killed study"},
    {NULL, NULL, NULL, NULL},
};

/* On a usage error: the commands and where the help is. */
static void short_usage(void) {
  fprintf(stderr, "usage: bridgedyn COMMAND FILE [options]\ncommands:");
  for (const cli_command *c = cli_commands; c->name; c++) fprintf(stderr, " %s", c->name);
  fprintf(stderr, "\n(see 'bridgedyn --help')\n");
}

static void usage(FILE *f) {
  fprintf(f, "bridgedyn %s - dynamic load allowance of highway bridges\n\n"
             "Usage: bridgedyn COMMAND FILE [options]\n"
             "  or:  bridgedyn COMMAND --help\n"
             "  or:  bridgedyn --help | --version\n\n"
             "FILE is the bridge file (JSON); '-' reads it from standard input.\n"
             "'--' ends the options; --opt VALUE and --opt=VALUE are the same.\n\n"
             "Commands:\n",
          BD_VERSION);
  for (const cli_command *c = cli_commands; c->name; c++) {
    fprintf(f, "\n%s FILE: %s\n", c->name, c->summary);
    cli_print_options(f, c->options);
  }
  fprintf(f, "\nEnvironment:\n"
             "  BRIDGEDYN_RULES        the rules directory when --rules is not given\n"
             "  BRIDGEDYN_TEMPLATES    the templates directory when --templates is not given\n"
             "  SOURCE_DATE_EPOCH      creation date of the PDF sheet (reproducible sheets)\n");
  fprintf(f, "\nExit codes:\n");
  for (int s = BD_OK; s < BD_STATUS_COUNT; s++)
    fprintf(f, "  %d %s\n", bd_status_exit_code((bd_status)s), bd_status_description((bd_status)s));
}

int main(int argc, char **argv) {
  bd_errors_returned(); /* GSL errors as statuses, not an abort (error.h) */
  bd_outfile_cleanup_on_signals(); /* no temporary output left by Ctrl-C or kill */
  if (argc < 2) {
    short_usage();
    return bd_status_exit_code(BD_ERR_USAGE);
  }
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
    usage(stdout);
    return 0;
  }
  if (strcmp(argv[1], "--version") == 0) {
    printf("bridgedyn %s\n", BD_VERSION);
    return 0;
  }
  for (const cli_command *c = cli_commands; c->name; c++)
    if (strcmp(argv[1], c->name) == 0) return c->run(argc - 2, argv + 2);
  fprintf(stderr, "bridgedyn: unknown command '%s'\n", argv[1]);
  short_usage();
  return bd_status_exit_code(BD_ERR_USAGE);
}
