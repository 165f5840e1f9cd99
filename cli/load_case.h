/* load_case.h - one case from command-line flags through sim's case assembly, its error
 * printed with the command's name. For the commands that run a scenario (sim, render). */
#ifndef ROVERLAB_CLI_LOAD_CASE_H
#define ROVERLAB_CLI_LOAD_CASE_H
#include "common.h"
#include "sim.h"

typedef struct CliCaseArgs {
  const char *cmd;          /* the command's name in messages ("render") */
  const char *scenario;     /* name or path */
  const char *rover;        /* NULL: the scenario's */
  const char *rover_flag;   /* the flag that named the rover, in messages ("--rover") */
  const char *soil, *model; /* NULL: the scenario's */
  const char *assets;
  int variant;
  double duration, speed, dt; /* 0 (speed < 0): the scenario's */
  const char *solver;       /* NULL: the scenario's */
  const SimOverride *sets;
  int nset;
} CliCaseArgs;

/* loads and validates the case; prints the error and returns EXIT_BAD_INPUT, or 0 */
int cli_case_load(const CliCaseArgs *a, SimCase *c);

#endif
