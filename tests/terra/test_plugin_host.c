/* test_plugin_host.c - the soil-model plugin host (terra/plugin_host.c): the built-in plugins
 * load with their names, flags and parameter tables; a plugin of another ABI version is
 * refused with a message naming the versions; a missing name lists the folders searched;
 * terra_plugin_list reports every plugin; ROVERLAB_PLUGIN_PATH is searched before the built-in
 * folder.
 *
 *   test_plugin_host                 the checks above
 *   test_plugin_host --out-of-tree   loads "scaled_bekker" from $ROVERLAB_PLUGIN_PATH (built
 *                                    by tests/terra/outoftree/build_and_load.sh) and
 *                                    evaluates a slice */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ensure.h"
#include "heightfield.h"
#include "plugin_host.h"
#include "wheel_soil.h"

#ifndef ROVERLAB_OLD_PLUGINS
#error "ROVERLAB_OLD_PLUGINS: the folder holding abi_v1.so (tests/terra/terra.cmake)"
#endif
#ifndef ROVERLAB_BAD_PLUGINS
#error "ROVERLAB_BAD_PLUGINS: the folder holding bad_abi.so (tests/terra/terra.cmake)"
#endif

static int contains(const char *s, const char *part) { return strstr(s, part) != NULL; }

static int ends_with(const char *s, const char *tail) {
  size_t ls = strlen(s), lt = strlen(tail);
  return ls >= lt && strcmp(s + ls - lt, tail) == 0;
}

static TerraSoil lete_sand(void) {
  TerraSoil s;
  memset(&s, 0, sizeof s);
  s.struct_size = sizeof s;
  s.n = 0.79;
  s.kc = 102e3;
  s.kphi = 5301e3;
  s.c_Pa = 1300;
  s.phi_rad = 31.1 * M_PI / 180;
  s.K_m = s.Ky_m = 0.012;
  s.a0 = 0.43;
  s.a1 = 0.32;
  s.rho_kg_m3 = 1600;
  s.mu = 0.6;
  return s;
}

static TerraSliceIn slice_in(double th1, double slip, double tan_beta) {
  TerraSliceIn in;
  memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  in.r_m = 0.15;
  in.b_m = 0.10;
  in.ds_m = 0.10;
  in.theta1_rad = th1;
  in.slip = slip;
  in.tan_beta = tan_beta;
  in.gravity_m_s2 = 9.81;
  return in;
}

/* ---- (a) the built-in plugins -------------------------------------------------------------- */
static void check_builtin(void) {
  const char *dirs[] = {ROVERLAB_PLUGINS_BUILD, NULL};
  char err[1024] = "";
  TerraPlugin tm;

  ENSURE(terra_plugin_open(&tm, "rigid", dirs, err, sizeof err) == 0);
  if (tm.m) {
    printf("rigid: %s (%s), flags %u, %d parameters\n", tm.path, tm.m->summary,
           (unsigned)tm.m->flags, (int)tm.m->nparam);
    ENSURE(strcmp(tm.m->name, "rigid") == 0 && ends_with(tm.path, "/rigid.so"));
    ENSURE(tm.m->abi_version == TERRA_SOIL_ABI_VERSION);
    ENSURE(tm.m->struct_size == sizeof(TerraSoilModel));
    ENSURE(tm.m->flags & TERRA_MODEL_RIGID);
    ENSURE(tm.m->slice == NULL && tm.m->nparam == 0);
    terra_plugin_close(&tm);
    ENSURE(tm.dl == NULL && tm.m == NULL);
  } else {
    fprintf(stderr, "%s\n", err);
  }

  ENSURE(terra_plugin_open(&tm, "bekker_wong", dirs, err, sizeof err) == 0);
  if (tm.m) {
    const TerraSoilModel *m = tm.m;
    printf("bekker_wong: %s, flags %u, %d parameters:", tm.path, (unsigned)m->flags,
           (int)m->nparam);
    for (int i = 0; i < m->nparam; i++)
      printf(" %s=%g [%g, %g]", m->param[i].name, m->param[i].dflt, m->param[i].lo,
             m->param[i].hi);
    printf("\n");
    ENSURE(strcmp(m->name, "bekker_wong") == 0 && ends_with(tm.path, "/bekker_wong.so"));
    ENSURE(m->abi_version == TERRA_SOIL_ABI_VERSION);
    ENSURE(!(m->flags & TERRA_MODEL_RIGID) && m->slice != NULL);
    /* append-only: the first six keep their places, skid_sinkage and peak_slip follow */
    const char *names[] = {"quad_points", "rebound", "slip_sinkage", "bulldozing", "grousers",
                           "unload_ratio", "skid_sinkage", "peak_slip"};
    const double dflt[] = {4, 1, 1, 1, 1, 25, 1, 0.5};
    ENSURE(m->nparam == 8);
    for (int i = 0; i < 8 && i < m->nparam; i++) {
      ENSURE(strcmp(m->param[i].name, names[i]) == 0);
      ENSURE(terra_model_param_index(m, names[i]) == i);
      ENSURE(m->param[i].dflt == dflt[i]);
      ENSURE(m->param[i].unit && m->param[i].doc && *m->param[i].doc);
    }
    ENSURE(terra_model_param_index(m, "no_such_parameter") == -1);
    double v[TERRA_MODEL_MAX_PARAM];
    terra_model_param_defaults(m, v);
    ENSURE(v[0] == 4 && v[4] == 1);
    /* it computes: a whole LETE wheel at theta1 0.2 rad carries a load and shears at s 0.2 */
    TerraSoil soil = lete_sand();
    TerraSliceIn in = slice_in(0.2, 0.2, 0);
    TerraSliceOut out;
    ENSURE(m->slice(&soil, v, &in, &out) == 0);
    printf("  slice at theta1 0.2 rad, s 0.2: fz %.2f N, fx %.2f N, torque %.3f N m\n", out.fz_N,
           out.fx_N, out.torque_Nm);
    ENSURE(out.fz_N > 0 && out.torque_Nm > 0);
    terra_plugin_close(&tm);
  } else {
    fprintf(stderr, "%s\n", err);
  }

  ENSURE(terra_plugin_open(&tm, "bekker_closed", dirs, err, sizeof err) == 0);
  if (tm.m) {
    printf("bekker_closed: %s (%s), flags %u, %d parameters\n", tm.path, tm.m->summary,
           (unsigned)tm.m->flags, (int)tm.m->nparam);
    ENSURE(strcmp(tm.m->name, "bekker_closed") == 0 && ends_with(tm.path, "/bekker_closed.so"));
    ENSURE(tm.m->abi_version == TERRA_SOIL_ABI_VERSION);
    ENSURE(!(tm.m->flags & TERRA_MODEL_RIGID) && tm.m->slice != NULL);
    ENSURE(tm.m->nparam == 0 && tm.m->summary && *tm.m->summary);
    terra_plugin_close(&tm);
  } else {
    fprintf(stderr, "%s\n", err);
  }
}

/* ---- (b) a plugin of the next ABI version is refused --------------------------------------- */
static void check_bad_abi(void) {
  const char *dirs[] = {ROVERLAB_BAD_PLUGINS, NULL};
  char err[1024] = "", want[128];
  TerraPlugin tm;
  ENSURE(terra_plugin_open(&tm, "bad_abi", dirs, err, sizeof err) == -1);
  printf("bad_abi: %s\n", err);
  ENSURE(tm.dl == NULL && tm.m == NULL);
  snprintf(want, sizeof want, "ABI version %u", TERRA_SOIL_ABI_VERSION + 1u);
  ENSURE(contains(err, want));
  snprintf(want, sizeof want, "speaks version %u", TERRA_SOIL_ABI_VERSION);
  ENSURE(contains(err, want));
  ENSURE(contains(err, "refused") && contains(err, "/bad_abi.so"));
  /* the fixture stays out of the normal plugin folder */
  const char *normal[] = {ROVERLAB_PLUGINS_BUILD, NULL};
  ENSURE(terra_plugin_open(&tm, "bad_abi", normal, err, sizeof err) == -1);
  ENSURE(contains(err, "searched"));
}

/* ---- (c) a missing name lists the folders searched ----------------------------------------- */
static void check_missing(void) {
  const char *dirs[] = {ROVERLAB_BAD_PLUGINS, ROVERLAB_PLUGINS_BUILD, NULL};
  char err[2048] = "";
  TerraPlugin tm;
  ENSURE(terra_plugin_open(&tm, "no_such_model", dirs, err, sizeof err) == -1);
  printf("missing: %s\n", err);
  ENSURE(contains(err, "no_such_model.so") && contains(err, "searched"));
  ENSURE(contains(err, ROVERLAB_BAD_PLUGINS) && contains(err, ROVERLAB_PLUGINS_BUILD));
  ENSURE(contains(err, "ROVERLAB_PLUGIN_PATH"));
  /* a path is not a name */
  ENSURE(terra_plugin_open(&tm, "../plugins/rigid", dirs, err, sizeof err) == -1);
  printf("a path for a name: %s\n", err);
  ENSURE(contains(err, "expected a plugin name"));
  const char *none[] = {NULL};
  ENSURE(terra_plugin_open(&tm, "rigid", none, err, sizeof err) == -1);
  ENSURE(contains(err, "searched: none"));
}

/* ---- (d) terra_plugin_list ------------------------------------------------------------------ */
typedef struct Listing {
  int n, ok_rigid, ok_bw, ok_bc, bad_abi_refused, unsorted;
  char last_dir[600], last_name[80];
} Listing;

static void on_plugin(void *ud, const char *name, const char *path, const TerraSoilModel *m,
                      const char *error) {
  Listing *l = ud;
  l->n++;
  printf("  %-14s %s: %s\n", name, path, m ? m->summary : error);
  /* names come sorted within each folder */
  size_t dl = strlen(path) - strlen(name) - 4; /* "<dir>/<name>.so" */
  if (strncmp(l->last_dir, path, dl) == 0 && strlen(l->last_dir) == dl &&
      strcmp(l->last_name, name) >= 0)
    l->unsorted++;
  snprintf(l->last_dir, sizeof l->last_dir, "%.*s", (int)dl, path);
  snprintf(l->last_name, sizeof l->last_name, "%s", name);
  if (m && strcmp(name, "rigid") == 0) l->ok_rigid = (m->flags & TERRA_MODEL_RIGID) != 0;
  if (m && strcmp(name, "bekker_wong") == 0) l->ok_bw = m->nparam == 8;
  if (m && strcmp(name, "bekker_closed") == 0) l->ok_bc = m->nparam == 0;
  if (strcmp(name, "bad_abi") == 0) l->bad_abi_refused = !m && error && contains(error, "ABI");
}

static void check_list(void) {
  const char *dirs[] = {ROVERLAB_BAD_PLUGINS, ROVERLAB_PLUGINS_BUILD, NULL};
  Listing l;
  memset(&l, 0, sizeof l);
  printf("terra_plugin_list:\n");
  int n = terra_plugin_list(dirs, on_plugin, &l);
  printf("  %d plugins\n", n);
  ENSURE(n == l.n && n >= 4);
  ENSURE(l.ok_rigid && l.ok_bw && l.ok_bc && l.bad_abi_refused);
  ENSURE(l.unsorted == 0);
}

/* ---- (e) ROVERLAB_PLUGIN_PATH comes first -------------------------------------------------- */
static void check_env_first(void) {
  const char *old = getenv("ROVERLAB_PLUGIN_PATH");
  char saved[1024] = "";
  if (old) snprintf(saved, sizeof saved, "%s", old);

  /* a folder holding "rigid.so" that is really bekker_closed: found first, it must be the one
   * opened (and refused for calling itself by another name) */
  char tmp[] = "/tmp/roverlab-plugin-path.XXXXXX";
  ENSURE(mkdtemp(tmp) != NULL);
  char link_path[600];
  snprintf(link_path, sizeof link_path, "%s/rigid.so", tmp);
  ENSURE(symlink(ROVERLAB_PLUGINS_BUILD "/bekker_closed.so", link_path) == 0);

  char env[1400];
  snprintf(env, sizeof env, "%s::%s", tmp, ROVERLAB_BAD_PLUGINS); /* an empty entry is skipped */
  setenv("ROVERLAB_PLUGIN_PATH", env, 1);
  char buf[2048];
  const char *dirs[8];
  int n = terra_plugin_search_path(ROVERLAB_PLUGINS_BUILD, buf, sizeof buf, dirs, 8);
  printf("ROVERLAB_PLUGIN_PATH=%s: %d folders:", env, n);
  for (int i = 0; i < n; i++) printf(" %s", dirs[i]);
  printf("\n");
  ENSURE(n == 3);
  if (n == 3) {
    ENSURE(strcmp(dirs[0], tmp) == 0);
    ENSURE(strcmp(dirs[1], ROVERLAB_BAD_PLUGINS) == 0);
    ENSURE(strcmp(dirs[2], ROVERLAB_PLUGINS_BUILD) == 0);
    ENSURE(dirs[3] == NULL);

    char err[1024] = "";
    TerraPlugin tm;
    ENSURE(terra_plugin_open(&tm, "rigid", dirs, err, sizeof err) == -1);
    printf("rigid through the path: %s\n", err);
    ENSURE(contains(err, link_path) && contains(err, "calls itself \"bekker_closed\""));
    ENSURE(terra_plugin_open(&tm, "bad_abi", dirs, err, sizeof err) == -1);
    ENSURE(contains(err, ROVERLAB_BAD_PLUGINS "/bad_abi.so") && contains(err, "ABI version"));
    ENSURE(terra_plugin_open(&tm, "bekker_wong", dirs, err, sizeof err) == 0);
    if (tm.m) {
      printf("bekker_wong through the path: %s\n", tm.path);
      ENSURE(strcmp(tm.path, ROVERLAB_PLUGINS_BUILD "/bekker_wong.so") == 0);
      terra_plugin_close(&tm);
    }
  }

  /* without it only the built-in folder is left */
  unsetenv("ROVERLAB_PLUGIN_PATH");
  n = terra_plugin_search_path(ROVERLAB_PLUGINS_BUILD, buf, sizeof buf, dirs, 8);
  ENSURE(n == 1 && strcmp(dirs[0], ROVERLAB_PLUGINS_BUILD) == 0 && dirs[1] == NULL);
  /* and no built-in folder at all: an empty list */
  n = terra_plugin_search_path(NULL, buf, sizeof buf, dirs, 8);
  ENSURE(n == 0 && dirs[0] == NULL);

  unlink(link_path);
  rmdir(tmp);
  if (old) setenv("ROVERLAB_PLUGIN_PATH", saved, 1);
}

/* a wheel (r 0.15 m, b 0.10 m, 3 slices) standing still on a flat grid of one soil, its centre
 * lowered to each sinkage z[i] in turn through one wheel state; fz[i] the support. After
 * reset_at steps (> 0) the state is started over (terra_wheel_state_reset). */
static void press(const TerraSoilModel *m, const double *param, const double *z, int n,
                  int reset_at, double *fz) {
  char err[256];
  TerraGround g = terra_ground_default();
  TerraHeightfield *hf = terra_hf_create(&g, 0, 0, 1.0, 1.0, 0.01, 0, err, sizeof err);
  ENSURE(hf != NULL);
  if (!hf) return;
  static TerraSoilTable soils;
  memset(&soils, 0, sizeof soils);
  soils.n = 1;
  snprintf(soils.e[0].name, sizeof soils.e[0].name, "lete_sand");
  soils.e[0].soil = lete_sand();
  soils.e[0].model = m;
  for (int i = 0; i < m->nparam; i++) soils.e[0].param[i] = param[i];
  static TerraWheelState st;
  memset(&st, 0, sizeof st);
  TerraWheelIn in;
  memset(&in, 0, sizeof in);
  in.r_m = 0.15;
  in.b_m = 0.10;
  in.axle[1] = 1;
  in.nslice = 3;
  in.gravity_m_s2 = 3.711;
  in.dt_s = 0.005;
  for (int i = 0; i < n; i++) {
    if (reset_at > 0 && i == reset_at) terra_wheel_state_reset(&st, &soils);
    in.c[2] = in.r_m - z[i];
    TerraWheelOut out;
    terra_wheel_soil(hf, &soils, &in, &st, &out);
    fz[i] = out.fz_N;
  }
  terra_hf_free(hf);
}

/* ---- (f) a plugin of ABI version 1 still loads and works ----------------------------------- */
static void check_old_abi(void) {
  const char *dirs[] = {ROVERLAB_OLD_PLUGINS, NULL};
  char err[1024] = "";
  TerraPlugin tm;
  ENSURE(terra_plugin_open(&tm, "abi_v1", dirs, err, sizeof err) == 0);
  if (!tm.m) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  printf("abi_v1: %s, ABI version %u, struct_size %u\n", tm.path, (unsigned)tm.m->abi_version,
         (unsigned)tm.m->struct_size);
  ENSURE(tm.m->abi_version == 1 && tm.m->struct_size < sizeof(TerraSoilModel));
  ENSURE(terra_model_state_size(tm.m) == 0);
  /* the host drives it as any other: support rising with the sinkage, on a 3-slice wheel */
  double z[3] = {0.005, 0.01, 0.02}, fz[3];
  press(tm.m, NULL, z, 3, 0, fz);
  printf("abi_v1 wheel: fz %.2f, %.2f, %.2f N at 5, 10, 20 mm\n", fz[0], fz[1], fz[2]);
  ENSURE(fz[0] > 0 && fz[1] > fz[0] && fz[2] > fz[1]);
  terra_plugin_close(&tm);
}

/* ---- the out-of-tree plugin ---------------------------------------------------------------- */
static int out_of_tree(void) {
  const char *env = getenv("ROVERLAB_PLUGIN_PATH");
  if (!env || !*env) {
    fprintf(stderr, "--out-of-tree: expected ROVERLAB_PLUGIN_PATH to name the folder holding "
            "scaled_bekker.so\n");
    return EXIT_FAILURE;
  }
  char first[600];
  snprintf(first, sizeof first, "%.*s", (int)strcspn(env, ":"), env);
  char buf[2048], err[1024] = "";
  const char *dirs[8];
  terra_plugin_search_path(ROVERLAB_PLUGINS_BUILD, buf, sizeof buf, dirs, 8);
  TerraPlugin sb, bw;
  if (terra_plugin_open(&sb, "scaled_bekker", dirs, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    return EXIT_FAILURE;
  }
  const TerraSoilModel *m = sb.m;
  printf("scaled_bekker: %s (%s), %d parameter(s)\n", sb.path, m->summary, (int)m->nparam);
  char want[700];
  snprintf(want, sizeof want, "%s/scaled_bekker.so", first);
  ENSURE(strcmp(sb.path, want) == 0);
  ENSURE(m->abi_version == TERRA_SOIL_ABI_VERSION && m->slice != NULL);
  ENSURE(m->nparam == 1 && terra_model_param_index(m, "scale") == 0);

  /* a whole wheel at theta1 0.2 rad on LETE sand, scale 1 and 2 */
  TerraSoil soil = lete_sand();
  TerraSliceIn in = slice_in(0.2, 0.3, 0.2);
  double p1[1], p2[1] = {2};
  terra_model_param_defaults(m, p1);
  TerraSliceOut o1, o2;
  ENSURE(m->slice(&soil, p1, &in, &o1) == 0);
  ENSURE(m->slice(&soil, p2, &in, &o2) == 0);
  printf("slice at theta1 0.2 rad, s 0.3, tan beta 0.2: fz %.3f N (scale 2: %.3f N), fx %.3f N, "
         "fy %.3f N, torque %.4f N m, sinkage %.3f mm\n", o1.fz_N, o2.fz_N, o1.fx_N, o1.fy_N,
         o1.torque_Nm, 1e3 * o1.sinkage_m);
  double k = soil.kc / in.b_m + soil.kphi;
  double fz = k * in.ds_m * in.r_m * in.r_m * (0.2 - sin(0.2) * cos(0.2)) / 2;
  ENSURE_NEAR(o1.fz_N, fz, 1e-9 * fz);      /* its own closed form, to rounding */
  ENSURE_NEAR(o2.fz_N, 2 * o1.fz_N, 1e-9 * fz); /* the parameter reaches the plugin */
  ENSURE(o1.torque_Nm > 0 && o1.fy_N < 0 && isfinite(o1.dtorque_dslip));

  /* the same soil through bekker_wong, from the built-in folder on the same search path: at
   * n = 1 with the peak at the bottom and no shear, both integrate the same stress
   * k r (cos theta - cos theta1); 1e-6: 16 Gauss points integrate that smooth integrand to
   * ~1e-12, so this is rounding plus the closed form */
  if (terra_plugin_open(&bw, "bekker_wong", dirs, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    ENSURE(0);
  } else {
    printf("bekker_wong: %s\n", bw.path);
    ENSURE(strcmp(bw.path, ROVERLAB_PLUGINS_BUILD "/bekker_wong.so") == 0);
    TerraSoil lin = soil;
    lin.n = 1;
    lin.a0 = lin.a1 = 0;
    lin.c_Pa = 0;
    lin.phi_rad = 0;
    /* the model reads nparam values: start from its defaults */
    double textbook[TERRA_MODEL_MAX_PARAM];
    terra_model_param_defaults(bw.m, textbook);
    const char *off[] = {"rebound", "slip_sinkage", "bulldozing", "grousers"};
    for (int q = 0; q < 4; q++) textbook[terra_model_param_index(bw.m, off[q])] = 0;
    textbook[terra_model_param_index(bw.m, "quad_points")] = 16;
    TerraSliceOut ow, os;
    bw.m->slice(&lin, textbook, &in, &ow);
    sb.m->slice(&lin, p1, &in, &os);
    printf("linear soil, no shear: scaled_bekker fz %.6f N fx %.6f N, bekker_wong fz %.6f N "
           "fx %.6f N\n", os.fz_N, os.fx_N, ow.fz_N, ow.fx_N);
    ENSURE_NEAR(ow.fz_N / os.fz_N, 1.0, 1e-6);
    ENSURE_NEAR(ow.fx_N / os.fx_N, 1.0, 1e-6);
    terra_plugin_close(&bw);
  }
  terra_plugin_close(&sb);

  /* a model with its own memory, through the host's wheel contact: pressed to 20 mm, a wheel
   * raised to 15 mm is carried less than a fresh one there (the soil unloads along its
   * steeper line, here twice as stiff: p = k (20 - 2 x 5) mm, 2/3 of k 15 mm); started over,
   * it is a fresh wheel again, and the cache its init made survives the reset (the second
   * unloading equals the first) */
  TerraPlugin mw;
  if (terra_plugin_open(&mw, "memory_winkler", dirs, err, sizeof err)) {
    fprintf(stderr, "%s\n", err);
    ENSURE(0);
    return ENSURE_DONE();
  }
  printf("memory_winkler: %s, %u bytes of state per wheel\n", mw.path,
         (unsigned)terra_model_state_size(mw.m));
  ENSURE(terra_model_state_size(mw.m) > 0 && mw.m->init && mw.m->reset);
  double ratio[1];
  ratio[0] = 2;
  double z[6] = {0.015, 0.020, 0.015, 0.015, 0.020, 0.015}, fzm[6];
  press(mw.m, ratio, z, 6, 3, fzm);
  printf("memory_winkler wheel: fresh %.3f N at 15 mm, %.3f N at 20 mm, %.3f N back at 15 mm; "
         "started over %.3f N, %.3f N, %.3f N\n", fzm[0], fzm[1], fzm[2], fzm[3], fzm[4], fzm[5]);
  ENSURE(fzm[0] > 0 && fzm[1] > fzm[0]);
  ENSURE_NEAR(fzm[2], fzm[0] * 2.0 / 3.0, 1e-9 * fzm[0]); /* unloading, to rounding */
  ENSURE(memcmp(&fzm[3], &fzm[0], sizeof fzm[0]) == 0); /* reset: a fresh wheel */
  ENSURE(memcmp(&fzm[4], &fzm[1], sizeof fzm[0]) == 0);
  ENSURE(memcmp(&fzm[5], &fzm[2], sizeof fzm[0]) == 0); /* init's cache kept */
  /* each wheel its own memory: another wheel state sees fresh soil */
  double z1[1] = {0.015}, f1[1];
  press(mw.m, ratio, z1, 1, 0, f1);
  ENSURE(memcmp(&f1[0], &fzm[0], sizeof fzm[0]) == 0);
  terra_plugin_close(&mw);
  return ENSURE_DONE();
}

int main(int argc, char **argv) {
  if (argc == 2 && strcmp(argv[1], "--out-of-tree") == 0) return out_of_tree();
  if (argc != 1) {
    fprintf(stderr, "usage: %s [--out-of-tree]\n", argv[0]);
    return 2;
  }
  check_builtin();
  check_bad_abi();
  check_missing();
  check_list();
  check_env_first();
  check_old_abi();
  return ENSURE_DONE();
}
