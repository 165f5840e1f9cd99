/* common.h - helpers the roverlab commands share. */
#ifndef ROVERLAB_CLI_COMMON_H
#define ROVERLAB_CLI_COMMON_H
#include <stddef.h>
#include <stdio.h>

#define EXIT_OUTPUT 1    /* an output that cannot be written */
#define EXIT_BAD_INPUT 2
#define MAX_SETS 64

/* the assets folder: the flag, $ROVERLAB_ASSETS, then the build tree's or the installed one */
const char *cli_assets_dir(const char *flag);
/* the built-in plugin folder: the build tree's, else the installed one */
const char *cli_plugin_builtin(void);
int cli_mkdir_p(const char *dir);
/* a positive finite number from a flag's value (prints the error) */
int cli_flag_number(const char *flag, const char *text, double *out);
/* any finite number (prints the error, naming the command) */
int cli_flag_real(const char *cmd, const char *flag, const char *text, double *out);

/* a whole number in [lo, hi] from a flag's value (prints the error, naming the command) */
int cli_flag_whole(const char *cmd, const char *flag, const char *text, double lo, double hi,
                   double *out);

/* the flags of a command that takes one problem (optimize, map, sensitivity) */
typedef enum CliFlagKind {
  CLI_FLAG_TEXT,   /* --name VALUE into a const char * */
  CLI_FLAG_WHOLE,  /* --name N, a whole number in [lo, hi], into a double */
  CLI_FLAG_SWITCH  /* --name, sets an int to 1 */
} CliFlagKind;
typedef struct CliFlag {
  const char *name;
  CliFlagKind kind;
  double lo, hi;
  void *dst;
} CliFlag;
/* parses argv for command cmd ("optimize"): the flags of the table (nflag of them) and one
 * PROBLEM argument into *problem (NULL when none is given); --help or -h prints usage on
 * stdout. Returns 0, 1 after --help (the command exits 0), or -1 after printing the error (a
 * flag without its value, a bad number, an unknown option, a second problem). */
int cli_parse_problem_flags(const char *cmd, int argc, char **argv, const CliFlag *flags,
                            int nflag, void (*usage)(FILE *), const char **problem);

/* a speed from --speed: a finite number >= 0 (prints the error) */
int cli_flag_speed(const char *text, double *out);
/* closes an output stream; on a write error (full disk, /dev/full) prints it, removes the
 * file and returns 0; returns 1 when the file is complete */
int cli_close_output(const char *cmd, FILE *f, const char *path);
/* reports an output file that failed with errnum and removes what is left of it; returns 0 */
int cli_output_failed(const char *cmd, const char *path, int errnum);

/* SIGINT and SIGTERM set the returned flag (SimRunOptions.stop) instead of killing */
#include <signal.h>
const volatile sig_atomic_t *cli_stop_on_signals(void);
/* a progress line for long commands: a bar with ETA on a terminal, a plain line every 10 s
 * otherwise; nothing for commands shorter than the first interval, nothing when quiet */
typedef struct CliProgress {
  char what[64];
  double total, start, next;
  int quiet, tty, drawn;
} CliProgress;
void cli_progress_init(CliProgress *p, const char *what, double total, int quiet);
void cli_progress_update(CliProgress *p, double done);
void cli_progress_end(CliProgress *p);

int cmd_sim(int argc, char **argv);
int cmd_wheel(int argc, char **argv);
int cmd_plugins(int argc, char **argv);
int cmd_scenarios(int argc, char **argv);
int cmd_plot(int argc, char **argv);
int cmd_render(int argc, char **argv);
void usage_render(FILE *f);
void usage_plot(FILE *f);
int cmd_optimize(int argc, char **argv);
int cmd_report(int argc, char **argv);
void usage_report(FILE *f);
void usage_optimize(FILE *f);
int cmd_map(int argc, char **argv);
void usage_map(FILE *f);
int cmd_sensitivity(int argc, char **argv);
void usage_sensitivity(FILE *f);
void usage_scenarios(FILE *f);
void usage_sim(FILE *f);
void usage_wheel(FILE *f);
void usage_plugins(FILE *f);

#endif
