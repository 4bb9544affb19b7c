/* main.c - the bridgedyn command-line program: dispatch to the commands.
 *
 * GSL's default error handler aborts the process; it is switched off here so
 * that every GSL failure comes back as a status and a message.
 */
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

#ifndef BD_VERSION
#define BD_VERSION "unknown"
#endif

typedef struct {
  const char *name;
  int (*run)(int argc, char **argv);
  const char *help;
} command;

static const command commands[] = {
    {"frequency", cmd_frequency,
     "frequency FILE [--json OUT]          natural modes and empirical cross-checks"},
    {"simulate", cmd_simulate,
     "simulate FILE [--json OUT] [--csv HISTORY] [--history-speed V]\n"
     "                                      DAF of the vehicle over the speeds"},
    {"design", cmd_design,
     "design FILE [--json OUT] [-o SHEET.pdf] [--template NAME]\n"
     "                                      the five steps of the 1959 design procedure"},
    {"codes", cmd_codes,
     "codes FILE [--json OUT]              the allowance compared with the design codes"},
    {"resonance", cmd_resonance,
     "resonance FILE [--json OUT]          resonance check of the design"},
};

static void usage(FILE *f) {
  fprintf(f, "bridgedyn %s - dynamic load allowance of highway bridges\n\n"
             "usage: bridgedyn COMMAND FILE [options]\n\ncommands:\n", BD_VERSION);
  for (size_t k = 0; k < sizeof commands / sizeof commands[0]; k++)
    fprintf(f, "  %s\n", commands[k].help);
  fprintf(f, "\ncommon options: --rules DIR (design-code rules), --quiet\n"
             "exit codes: 0 ok, 2 usage, 3 invalid input, 4 file i/o, 5 numerical failure,\n"
             "            6 invalid rules file, 7 report failure, 8 out of memory, 9 internal\n");
}

int main(int argc, char **argv) {
  gsl_set_error_handler_off();
  if (argc < 2) {
    usage(stderr);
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
  for (size_t k = 0; k < sizeof commands / sizeof commands[0]; k++)
    if (strcmp(argv[1], commands[k].name) == 0) return commands[k].run(argc - 2, argv + 2);
  fprintf(stderr, "bridgedyn: unknown command '%s'\n\n", argv[1]);
  usage(stderr);
  return bd_status_exit_code(BD_ERR_USAGE);
}
