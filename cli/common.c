/* common.c - what every command shares: the assets and plugin folders,
 * numbers from flags, output folders. */
#include "common.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* the assets folder: flag, environment, then the build tree's or the installed one */
const char *cli_assets_dir(const char *flag) {
  if (flag) return flag;
  const char *env = getenv("ROVERLAB_ASSETS");
  if (env && *env) return env;
  struct stat st;
  if (stat(ROVERLAB_ASSETS_BUILD, &st) == 0) return ROVERLAB_ASSETS_BUILD;
  return ROVERLAB_ASSETS_INSTALL;
}

int cli_mkdir_p(const char *dir) {
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", dir);
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/') continue;
    *p = 0;
    if (mkdir(buf, 0777) && errno != EEXIST) return -1;
    *p = '/';
  }
  if (mkdir(buf, 0777) && errno != EEXIST) return -1;
  return 0;
}

/* a positive finite number from a flag's value */
int cli_flag_number(const char *flag, const char *text, double *out) {
  char *end = NULL;
  double v = strtod(text, &end);
  if (end == text || *end || !isfinite(v) || v <= 0) {
    fprintf(stderr, "roverlab: %s \"%s\": expected a positive number\n", flag, text);
    return -1;
  }
  *out = v;
  return 0;
}

const char *cli_plugin_builtin(void) {
  struct stat st;
  if (stat(ROVERLAB_PLUGINS_BUILD, &st) == 0) return ROVERLAB_PLUGINS_BUILD;
  return ROVERLAB_PLUGINS_INSTALL;
}

int cli_flag_real(const char *cmd, const char *flag, const char *text, double *out) {
  char *end = NULL;
  double v = strtod(text, &end);
  if (end == text || *end || !isfinite(v)) {
    fprintf(stderr, "roverlab %s: %s \"%s\": expected a number\n", cmd, flag, text);
    return -1;
  }
  *out = v;
  return 0;
}

int cli_flag_whole(const char *cmd, const char *flag, const char *text, double lo, double hi,
                   double *out) {
  char *end = NULL;
  double v = strtod(text, &end);
  if (end == text || *end || !isfinite(v) || v != floor(v) || v < lo || v > hi) {
    fprintf(stderr, "roverlab %s: %s \"%s\": expected a whole number from %.0f to %.0f\n", cmd,
            flag, text, lo, hi);
    return -1;
  }
  *out = v;
  return 0;
}

int cli_parse_problem_flags(const char *cmd, int argc, char **argv, const CliFlag *flags,
                            int nflag, void (*usage)(FILE *), const char **problem) {
  *problem = NULL;
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage(stdout);
      return 1;
    }
    const CliFlag *fl = NULL;
    for (int k = 0; k < nflag && !fl; k++)
      if (strcmp(a, flags[k].name) == 0) fl = &flags[k];
    if (fl && fl->kind == CLI_FLAG_SWITCH) {
      *(int *)fl->dst = 1;
    } else if (fl) {
      if (i + 1 >= argc) {
        fprintf(stderr, "roverlab %s: %s needs a value\n", cmd, a);
        return -1;
      }
      const char *val = argv[++i];
      if (fl->kind == CLI_FLAG_TEXT) *(const char **)fl->dst = val;
      else if (cli_flag_whole(cmd, a, val, fl->lo, fl->hi, fl->dst)) return -1;
    } else if (a[0] == '-') {
      fprintf(stderr, "roverlab %s: unknown option \"%s\" (see roverlab %s --help)\n", cmd, a,
              cmd);
      return -1;
    } else if (!*problem) {
      *problem = a;
    } else {
      fprintf(stderr, "roverlab %s: a second problem \"%s\": expected one\n", cmd, a);
      return -1;
    }
  }
  return 0;
}

int cli_flag_speed(const char *text, double *out) {
  char *end = NULL;
  double v = strtod(text, &end);
  if (end == text || *end || !isfinite(v) || v < 0) {
    fprintf(stderr, "roverlab sim: --speed \"%s\": expected a speed >= 0 in m/s\n", text);
    return -1;
  }
  *out = v;
  return 0;
}

int cli_output_failed(const char *cmd, const char *path, int errnum) {
  /* only a regular file or a link is removed (a link, not what it points to): a device given
   * as the output stays (as root, removing /dev/full would take the device away) */
  struct stat st;
  int regular = lstat(path, &st) == 0 && (S_ISREG(st.st_mode) || S_ISLNK(st.st_mode));
  fprintf(stderr, "roverlab %s: %s: write error (%s)%s\n", cmd, path,
          errnum ? strerror(errnum) : "unknown cause",
          regular ? ": the file is removed, it is not an output" : ": it is not an output");
  if (regular) remove(path);
  return 0;
}

int cli_close_output(const char *cmd, FILE *f, const char *path) {
  int bad = fflush(f) != 0 || ferror(f);
  int why = bad ? errno : 0;
  if (fclose(f) && !bad) {
    bad = 1;
    why = errno;
  }
  if (bad) return cli_output_failed(cmd, path, why);
  return 1;
}
