/* cmd_wheel.c - roverlab wheel: the single-wheel test bed over a range of slips. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common.h"
#include "sim.h"
#include "wheelbed.h"

void usage_wheel(FILE *f) {
  fputs("usage: roverlab wheel --soil S [options]\n\n"
        "A driven wheel on a carriage over a soil bin: fixed vertical load, imposed slip, simulated\n"
        "to steady state with the rover's soil contact and averaged over the settled half. One CSV\n"
        "row per slip, beside the model's quasi-static steady state for comparison. The last column,\n"
        "warnings, names what not to trust in the row (deep_sinkage beyond 0.3 r; gap_sinkage,\n"
        "gap_torque, gap_drawbar_pull: more than 3 % from the quasi-static state; no_steady_state;\n"
        "degenerate_slices=N), each also one line on stderr. Exit 0, 1 on a failed point or an\n"
        "output error, 2 on bad input.\n\n"
        "options:\n"
        "  --soil S           soil name (assets/soils) or file (required)\n"
        "  --model M          soil-contact model (default: the soil's own; see roverlab plugins)\n"
        "  --radius m         wheel radius (0.15)\n"
        "  --width m          wheel width (0.10)\n"
        "  --load N           vertical load (100)\n"
        "  --slip a:b:n       n slips from a to b (0:0.9:10); or one value\n"
        "  --grousers N:h     grouser count and height [m] (none)\n"
        "  --slices N         lateral slices (4)\n"
        "  --speed m/s        rim speed r*omega (0.05)\n"
        "  --duration s       simulated time per slip (20)\n"
        "  --dt s             time step (0.005)\n"
        "  --cell m           soil bin grid spacing (0.01)\n"
        "  --gravity m/s^2    gravity of the bin, for the soil's weight (9.81)\n"
        "  --set name=value   a soil parameter (kphi, n, phi_deg...) or model parameter; repeatable\n"
        "  --textbook         the classic steady-state solution: no rebound (exit angle 0), no\n"
        "                     slip-sinkage, no bulldozing, no grousers, the straight-line\n"
        "                     stress-peak law at every slip\n"
        "  --out F            CSV file, its folder made when missing (default: stdout)\n"
        "  --assets DIR       assets folder\n",
        f);
}

static int parse_slips(const char *text, double *slips, int max) {
  double a, b;
  int n;
  char tail;
  if (sscanf(text, "%lf:%lf:%d%c", &a, &b, &n, &tail) == 3) {
    if (n < 1 || n > max || !isfinite(a) || !isfinite(b)) return -1;
    for (int i = 0; i < n; i++) slips[i] = n == 1 ? a : a + (b - a) * i / (n - 1);
    return n;
  }
  char *end = NULL;
  double v = strtod(text, &end);
  if (end == text || *end || !isfinite(v)) return -1;
  slips[0] = v;
  return 1;
}

int cmd_wheel(int argc, char **argv) {
  SimWheelBedSpec spec = sim_wheelbed_defaults();
  const char *soil = NULL, *model = NULL, *out = NULL, *assets_flag = NULL;
  int textbook = 0;
  double slips[256];
  int nslip = parse_slips("0:0.9:10", slips, 256);
  SimOverride sets[MAX_SETS];
  int nset = 0;
  char err[2048];
  /* the options that take a value; anything else starting with "--" is unknown */
  static const char *const k_valued[] = {"--soil",  "--model", "--out",      "--assets",
                                         "--slip",  "--grousers", "--set",   "--slices",
                                         "--radius", "--width", "--load",    "--speed",
                                         "--duration", "--dt",  "--cell",    "--gravity",
                                         NULL};
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage_wheel(stdout);
      return 0;
    }
    if (strcmp(a, "--textbook") == 0) {
      textbook = 1;
      continue;
    }
    if (a[0] != '-' || a[1] != '-') {
      fprintf(stderr, "roverlab wheel: unexpected argument \"%s\" (see roverlab wheel --help)\n", a);
      return EXIT_BAD_INPUT;
    }
    int known = 0;
    for (int k = 0; k_valued[k]; k++) known |= strcmp(a, k_valued[k]) == 0;
    if (!known) {
      fprintf(stderr, "roverlab wheel: unknown option \"%s\" (see roverlab wheel --help)\n", a);
      return EXIT_BAD_INPUT;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, "roverlab wheel: %s needs a value\n", a);
      return EXIT_BAD_INPUT;
    }
    const char *v = argv[++i];
    double x = 0;
    if (strcmp(a, "--soil") == 0) soil = v;
    else if (strcmp(a, "--model") == 0) model = v;
    else if (strcmp(a, "--out") == 0) out = v;
    else if (strcmp(a, "--assets") == 0) assets_flag = v;
    else if (strcmp(a, "--slip") == 0) {
      nslip = parse_slips(v, slips, 256);
      if (nslip < 1) {
        fprintf(stderr, "roverlab wheel: --slip \"%s\": expected a:b:n (n from 1 to 256) or one number\n", v);
        return EXIT_BAD_INPUT;
      }
      for (int k = 0; k < nslip; k++)
        if (!(slips[k] > -0.9 && slips[k] <= 1)) {
          fprintf(stderr, "roverlab wheel: --slip \"%s\": slip %g: expected values in (-0.9, 1]\n", v, slips[k]);
          return EXIT_BAD_INPUT;
        }
    } else if (strcmp(a, "--grousers") == 0) {
      int n;
      double h;
      char tail;
      if (sscanf(v, "%d:%lf%c", &n, &h, &tail) != 2 || n < 0 || n > 1000 || !(h >= 0 && h < 1)) {
        fprintf(stderr, "roverlab wheel: --grousers \"%s\": expected N:height_m (N 0..1000, height 0..1 m)\n", v);
        return EXIT_BAD_INPUT;
      }
      spec.grouser_count = n;
      spec.grouser_height_m = h;
    } else if (strcmp(a, "--set") == 0) {
      if (nset == MAX_SETS || sim_override_parse(v, &sets[nset], err, sizeof err)) {
        fprintf(stderr, "roverlab wheel: %s\n", nset == MAX_SETS ? "too many --set options" : err);
        return EXIT_BAD_INPUT;
      }
      nset++;
    } else if (strcmp(a, "--slices") == 0) {
      if (cli_flag_number(a, v, &x)) return EXIT_BAD_INPUT;
      if (x != floor(x) || x > 32) {
        fprintf(stderr, "roverlab wheel: --slices \"%s\": expected a whole number from 1 to 32\n", v);
        return EXIT_BAD_INPUT;
      }
      spec.nslice = (int)x;
    } else {
      double *dst = strcmp(a, "--radius") == 0     ? &spec.radius_m
                    : strcmp(a, "--width") == 0    ? &spec.width_m
                    : strcmp(a, "--load") == 0     ? &spec.load_N
                    : strcmp(a, "--speed") == 0    ? &spec.rim_speed_m_s
                    : strcmp(a, "--duration") == 0 ? &spec.duration_s
                    : strcmp(a, "--dt") == 0       ? &spec.dt_s
                    : strcmp(a, "--cell") == 0     ? &spec.cell_m
                                                   : &spec.gravity_m_s2;
      if (cli_flag_number(a, v, dst)) return EXIT_BAD_INPUT;
    }
  }
  if (!soil) {
    fprintf(stderr, "roverlab wheel: --soil is required (a name in assets/soils or a soil file)\n");
    return EXIT_BAD_INPUT;
  }
  if (spec.dt_s > 0.05 || !(spec.cell_m >= 0.002 && spec.cell_m <= 0.2)) {
    fprintf(stderr, "roverlab wheel: --dt at most 0.05 s and --cell from 0.002 to 0.2 m\n");
    return EXIT_BAD_INPUT;
  }
  const char *assets = cli_assets_dir(assets_flag);
  int used[MAX_SETS] = {0};
  SimSoilSetRequest req = {.assets_dir = assets, .soil = soil, .model = model,
                           .textbook = textbook, .ovr = sets, .novr = nset, .used = used,
                           .plugin_builtin = cli_plugin_builtin()};
  SimSoilSet *soils = sim_soil_set_load(NULL, &req, err, sizeof err);
  if (!soils) {
    fprintf(stderr, "roverlab wheel: %s\n", err);
    return EXIT_BAD_INPUT;
  }
  for (int i = 0; i < nset; i++)
    if (!used[i]) {
      fprintf(stderr, "roverlab wheel: --set %s=%g: unknown name: expected a parameter of soil %s or of model %s\n",
              sets[i].name, sets[i].value, sim_soil_set_name(soils, 0),
              sim_soil_set_model(soils, 0));
      sim_soil_set_free(soils);
      return EXIT_BAD_INPUT;
    }
  if (sim_soil_set_rigid(soils, 0) == 1) {
    fprintf(stderr, "roverlab wheel: soil %s uses the rigid model: the test bed needs a soft-soil model (--model)\n",
            sim_soil_set_name(soils, 0));
    sim_soil_set_free(soils);
    return EXIT_BAD_INPUT;
  }
  /* the output: its folder is made like sim's; a file that cannot be written is an output
   * error (exit 1), as is a write that fails (a full disk) */
  FILE *f = stdout;
  if (out) {
    char dir[1024];
    snprintf(dir, sizeof dir, "%s", out);
    char *slash = strrchr(dir, '/');
    if (slash && slash != dir) {
      *slash = 0;
      if (cli_mkdir_p(dir)) {
        fprintf(stderr, "roverlab wheel: --out %s: cannot create the folder %s (%s)\n", out, dir,
                strerror(errno));
        sim_soil_set_free(soils);
        return 1;
      }
    }
    f = fopen(out, "w");
    if (!f) {
      fprintf(stderr, "roverlab wheel: --out %s: cannot write (%s)\n", out, strerror(errno));
      sim_soil_set_free(soils);
      return 1;
    }
  }
  fprintf(f, "slip,sinkage_m,drawbar_pull_N,torque_Nm,dp_over_w,t_over_rw,slip_measured,fz_N,"
             "steady_sinkage_m,steady_drawbar_pull_N,steady_torque_Nm,warnings\n");
  int rc = 0, flagged = 0;
  double wall = 0, simt = 0;
  for (int k = 0; k < nslip; k++) {
    SimWheelBedPoint p;
    if (sim_wheelbed_run(&spec, soils, slips[k], &p, err, sizeof err)) {
      fprintf(stderr, "roverlab wheel: %s\n", err);
      rc = 1;
      continue;
    }
    wall += p.wall_s;
    simt += p.sim_s;
    double W = spec.load_N, r = spec.radius_m;
    char names[256], text[1024];
    sim_wheelbed_flag_names(&p, names, sizeof names);
    fprintf(f, "%.4f,%.6f,%.4f,%.5f,%.5f,%.5f,%.4f,%.3f,", p.slip, p.sinkage_m, p.drawbar_pull_N,
            p.torque_Nm, p.drawbar_pull_N / W, p.torque_Nm / (r * W), p.slip_measured, p.fz_N);
    if (p.steady_ok)
      fprintf(f, "%.6f,%.4f,%.5f,%s\n", p.steady_sinkage_m, p.steady_drawbar_pull_N,
              p.steady_torque_Nm, names);
    else
      fprintf(f, ",,,%s\n", names);
    if (p.flags) {
      flagged++;
      fprintf(stderr, "roverlab wheel: warning: slip %g: %s\n", p.slip,
              sim_wheelbed_flag_text(&spec, &p, text, sizeof text));
    }
  }
  int werr = ferror(f) != 0;
  if (out) werr |= fclose(f) != 0;
  else werr |= fflush(f) != 0;
  if (werr) {
    fprintf(stderr, "roverlab wheel: %s: write error (%s)\n", out ? out : "standard output",
            strerror(errno ? errno : EIO));
    sim_soil_set_free(soils);
    return 1;
  }
  if (out)
    fprintf(stderr, "roverlab wheel: %d slips on %s (%s), %.0fx real time%s: %s\n", nslip,
            sim_soil_set_name(soils, 0), sim_soil_set_model(soils, 0), wall > 0 ? simt / wall : 0,
            flagged ? ", with warnings" : "", out);
  sim_soil_set_free(soils);
  return rc;
}
