/* test_soil_load.c - the soil files of assets/soils load with their values in SI units, and
 * bad soil texts are refused with messages naming the JSON path and the value found. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ensure.h"
#include "soil_file.h"

#define DEG (M_PI / 180.0)

static const char *const k_files[] = {"lete_sand", "dry_sand", "clayey_soil", "lunar_nominal",
                                      "toyoura_sand", "mars_simulant", "hard"};

static int load_asset(const char *name, SimSoilFile *s) {
  char path[1024], err[2048];
  snprintf(path, sizeof path, "%s/soils/%s.json", ROVERLAB_ASSETS_BUILD, name);
  if (sim_soil_file_load(path, s, err, sizeof err)) {
    fprintf(stderr, "cannot load %s: %s\n", path, err);
    return -1;
  }
  return 0;
}

/* every soil file loads, with its name, SI values and struct size */
static void test_files(void) {
  for (size_t i = 0; i < sizeof k_files / sizeof k_files[0]; i++) {
    SimSoilFile s;
    ENSURE(load_asset(k_files[i], &s) == 0);
    ENSURE(strcmp(s.name, k_files[i]) == 0);
    ENSURE(s.soil.struct_size == sizeof(TerraSoil));
    ENSURE(strstr(s.file, k_files[i]) != NULL);
  }
  SimSoilFile s;
  /* LETE sand: N, Pa and radians; Ky and mu from their defaults; no unloading stiffness */
  if (load_asset("lete_sand", &s) == 0) {
    ENSURE(strcmp(s.model, "bekker_wong") == 0);
    ENSURE_NEAR(s.soil.n, 0.79, 1e-12);
    ENSURE_NEAR(s.soil.kc, 102e3, 1e-6);     /* N/m^(n+1) */
    ENSURE_NEAR(s.soil.kphi, 5301e3, 1e-6);  /* N/m^(n+2) */
    ENSURE_NEAR(s.soil.c_Pa, 1300, 1e-9);
    ENSURE_NEAR(s.soil.phi_rad, 31.1 * DEG, 1e-12);
    ENSURE_NEAR(s.soil.K_m, 0.012, 1e-12);
    ENSURE_NEAR(s.soil.Ky_m, 0.012, 1e-12);
    ENSURE_NEAR(s.soil.a0, 0.43, 1e-12);
    ENSURE_NEAR(s.soil.a1, 0.32, 1e-12);
    ENSURE(s.soil.k0_Pa_m == 0 && s.soil.Au_Pa_m2 == 0);
    ENSURE_NEAR(s.soil.mu, tan(31.1 * DEG), 1e-12);
    ENSURE(s.soil.slip_sinkage == TERRA_SLIP_SINKAGE_LYASKO);
  }
  if (load_asset("toyoura_sand", &s) == 0) {
    ENSURE_NEAR(s.soil.kphi, 814e3, 1e-6);
    ENSURE_NEAR(s.soil.phi_rad, 37.2 * DEG, 1e-12);
    ENSURE_NEAR(s.soil.K_m, 0.036, 1e-12);
    ENSURE_NEAR(s.soil.Ky_m, 0.013, 1e-12);
    ENSURE_NEAR(s.soil.a0, 0.40, 1e-12);
    ENSURE_NEAR(s.soil.a1, 0.15, 1e-12);
    ENSURE_NEAR(s.soil.rho_kg_m3, 1600, 1e-9);
  }
  if (load_asset("clayey_soil", &s) == 0) {
    ENSURE_NEAR(s.soil.c_Pa, 4140, 1e-9);
    ENSURE_NEAR(s.soil.kc, 13.19e3, 1e-6);
    ENSURE(s.soil.slip_sinkage == TERRA_SLIP_SINKAGE_NONE);
  }
  if (load_asset("lunar_nominal", &s) == 0) ENSURE_NEAR(s.soil.c_Pa, 170, 1e-9);
  if (load_asset("mars_simulant", &s) == 0) ENSURE_NEAR(s.soil.phi_rad, 17.8 * DEG, 1e-12);
  if (load_asset("hard", &s) == 0) {
    ENSURE(strcmp(s.model, "rigid") == 0);
    ENSURE_NEAR(s.soil.mu, 0.8, 1e-12);
  }
}

/* a soil text: the parameters below, one of them replaced (or left out when `repl` is ""),
 * or `repl` added when `key` is not among them; `top` is added to the top-level object */
static const char *const k_base[][2] = {
    {"n", "{\"value\": 0.79, \"source\": \"t\"}"},
    {"kc", "{\"value\": 102e3, \"unit\": \"N/m^(n+1)\", \"source\": \"t\"}"},
    {"kphi", "{\"value\": 5301e3, \"unit\": \"N/m^(n+2)\", \"source\": \"t\"}"},
    {"c", "{\"value\": 1300, \"unit\": \"Pa\", \"source\": \"t\"}"},
    {"phi_deg", "{\"value\": 31.1, \"unit\": \"deg\", \"source\": \"t\"}"},
    {"K", "{\"value\": 0.012, \"unit\": \"m\", \"source\": \"t\"}"},
    {"a0", "{\"value\": 0.43, \"source\": \"t\"}"},
    {"a1", "{\"value\": 0.32, \"source\": \"t\"}"},
    {"rho", "{\"value\": 1600, \"unit\": \"kg/m^3\", \"source\": \"t\"}"},
};

static void make_text(char *buf, size_t size, const char *top, const char *key, const char *repl) {
  int k = snprintf(buf, size, "{\"name\": \"t\", \"model\": \"bekker_wong\",%s \"parameters\": {",
                   top ? top : "");
  int first = 1, found = 0;
  for (size_t i = 0; i < sizeof k_base / sizeof k_base[0]; i++) {
    const char *v = k_base[i][1];
    if (key && strcmp(key, k_base[i][0]) == 0) {
      found = 1;
      v = repl;
      if (!*v) continue;
    }
    k += snprintf(buf + k, size - (size_t)k, "%s\"%s\": %s", first ? "" : ", ", k_base[i][0], v);
    first = 0;
  }
  if (key && !found) k += snprintf(buf + k, size - (size_t)k, ", \"%s\": %s", key, repl);
  snprintf(buf + k, size - (size_t)k, "}}");
}

/* the text is refused, the message names the file, the path and every other piece; out is
 * left as it was */
static void expect_bad(int line, const char *text, const char *path, const char *p1,
                       const char *p2) {
  SimSoilFile s;
  memset(&s, 0x5a, sizeof s);
  char err[1024] = "";
  int rc = sim_soil_file_load_text("bad.json", text, strlen(text), &s, err, sizeof err);
  char want[300];
  snprintf(want, sizeof want, "bad.json: %s: ", path);
  int ok = rc == -1 && strncmp(err, want, strlen(want)) == 0 && (!p1 || strstr(err, p1)) &&
           (!p2 || strstr(err, p2)) && (unsigned char)s.name[0] == 0x5a;
  printf("%s: %s\n", ok ? "ok  " : "FAIL", err);
  if (!ok) {
    fprintf(stderr, "%s:%d: want \"%s\" with \"%s\" and \"%s\"; rc %d, got \"%s\"\n\ttext: %s\n",
            __FILE__, line, want, p1 ? p1 : "", p2 ? p2 : "", rc, err, text);
    ensure_failures++;
  }
}

#define BAD_PARAM(key, repl, path, p1, p2)          \
  do {                                              \
    make_text(text, sizeof text, NULL, key, repl);  \
    expect_bad(__LINE__, text, path, p1, p2);       \
  } while (0)

static void test_bad_texts(void) {
  char text[4096];
  /* the base text itself is fine */
  make_text(text, sizeof text, NULL, NULL, NULL);
  SimSoilFile s;
  char err[1024] = "";
  ENSURE(sim_soil_file_load_text("ok.json", text, strlen(text), &s, err, sizeof err) == 0);
  if (err[0]) fprintf(stderr, "%s\n", err);

  BAD_PARAM("kc", "{\"value\": -5, \"unit\": \"N/m^(n+1)\", \"source\": \"t\"}",
            "$.parameters.kc.value", "value -5:", "kc >= 0");
  BAD_PARAM("phi_deg", "{\"value\": 0, \"unit\": \"deg\", \"source\": \"t\"}",
            "$.parameters.phi_deg.value", "value 0:", "(0, 90)");
  BAD_PARAM("phi_deg", "{\"value\": 95, \"unit\": \"deg\", \"source\": \"t\"}",
            "$.parameters.phi_deg.value", "value 95:", "(0, 90)");
  BAD_PARAM("n", "{\"value\": 0, \"source\": \"t\"}", "$.parameters.n.value", "value 0:",
            "(0, 3]");
  BAD_PARAM("n", "{\"value\": 3.5, \"source\": \"t\"}", "$.parameters.n.value", "value 3.5:",
            "(0, 3]");
  BAD_PARAM("K", "{\"value\": 0, \"unit\": \"m\", \"source\": \"t\"}", "$.parameters.K.value",
            "value 0:", "K > 0");
  BAD_PARAM("Ky", "{\"value\": -0.01, \"unit\": \"m\", \"source\": \"t\"}",
            "$.parameters.Ky.value", "value -0.01:", "Ky > 0");
  BAD_PARAM("rho", "{\"value\": 0, \"source\": \"t\"}", "$.parameters.rho.value", "value 0:",
            "rho > 0");
  BAD_PARAM("mu", "{\"value\": 6, \"source\": \"t\"}", "$.parameters.mu.value", "value 6:",
            "[0, 5]");
  BAD_PARAM("Au", "{\"value\": -1, \"source\": \"t\"}", "$.parameters.Au.value", "value -1:",
            "Au >= 0");
  /* missing and empty sources */
  BAD_PARAM("kc", "{\"value\": 102e3}", "$.parameters.kc.source", "missing", "source");
  BAD_PARAM("kc", "{\"value\": 102e3, \"source\": \"\"}", "$.parameters.kc.source",
            "value \"\"", "non-empty");
  BAD_PARAM("kc", "{\"value\": 102e3, \"source\": 7}", "$.parameters.kc.source", "value 7:",
            "string");
  /* kN values with their unit: refused, naming the unit the file expects */
  BAD_PARAM("kc", "{\"value\": 102, \"unit\": \"kN/m^(n+1)\", \"source\": \"t\"}",
            "$.parameters.kc.unit", "value \"kN/m^(n+1)\"", "expected \"N/m^(n+1)\"");
  BAD_PARAM("c", "{\"value\": 1.3, \"unit\": \"kPa\", \"source\": \"t\"}",
            "$.parameters.c.unit", "value \"kPa\"", "expected \"Pa\"");
  /* unknown keys: in a parameter, among the parameters, at the top */
  BAD_PARAM("kc", "{\"value\": 102e3, \"units\": \"N/m^(n+1)\", \"source\": \"t\"}",
            "$.parameters.kc.units", "unknown key \"units\"", "value, unit, source");
  BAD_PARAM("kx", "{\"value\": 0.01, \"source\": \"t\"}", "$.parameters.kx",
            "unknown key \"kx\"", "Ky");
  make_text(text, sizeof text, " \"colour\": \"red\",", NULL, NULL);
  expect_bad(__LINE__, text, "$.colour", "unknown key \"colour\"", "slip_sinkage");
  /* numbers that are not plain finite numbers */
  BAD_PARAM("kc", "{\"value\": \"NaN\", \"source\": \"t\"}", "$.parameters.kc.value",
            "value \"NaN\"", "finite number");
  BAD_PARAM("kc", "{\"value\": 1e999, \"source\": \"t\"}", "$.parameters.kc.value", "value inf",
            "finite number");
  BAD_PARAM("kc", "{\"value\": \"102e3 * 1\", \"source\": \"t\"}", "$.parameters.kc.value",
            "value \"102e3 * 1\"", "finite number");
  BAD_PARAM("kc", "{\"value\": null, \"source\": \"t\"}", "$.parameters.kc.value", "value null",
            NULL);
  BAD_PARAM("kc", "102e3", "$.parameters.kc", "value 102000", "object");
  BAD_PARAM("kc", "{\"source\": \"t\"}", "$.parameters.kc.value", "missing", NULL);
  /* missing required parameters */
  BAD_PARAM("n", "", "$.parameters.n", "missing required field", NULL);
  BAD_PARAM("kphi", "", "$.parameters.kphi", "missing required field", "N/m^(n+2)");
  BAD_PARAM("rho", "", "$.parameters.rho", "missing required field", "kg/m^3");
  /* n1 only with Ding's slip-sinkage, and then required */
  BAD_PARAM("n1", "{\"value\": 0.3, \"source\": \"t\"}", "$.parameters.n1", "value 0.3",
            "\"ding\"");
  make_text(text, sizeof text, " \"slip_sinkage\": \"lyasko\",", "n1",
            "{\"value\": 0.3, \"source\": \"t\"}");
  expect_bad(__LINE__, text, "$.parameters.n1", "value 0.3 with slip_sinkage \"lyasko\"", NULL);
  make_text(text, sizeof text, " \"slip_sinkage\": \"ding\",", NULL, NULL);
  expect_bad(__LINE__, text, "$.parameters.n1", "missing required field", NULL);
  make_text(text, sizeof text, " \"slip_sinkage\": \"ding\",", "n1",
            "{\"value\": 2.5, \"source\": \"t\"}");
  expect_bad(__LINE__, text, "$.parameters.n1.value", "value 2.5:", "[0, 2]");
  make_text(text, sizeof text, " \"slip_sinkage\": \"Lyasko\",", NULL, NULL);
  expect_bad(__LINE__, text, "$.slip_sinkage", "value \"Lyasko\"", "\"none\", \"lyasko\"");
  /* joint checks */
  make_text(text, sizeof text, NULL, "a1", "{\"value\": 0.7, \"source\": \"t\"}");
  expect_bad(__LINE__, text, "$.parameters.a1.value", "value 0.7 with a0 = 0.43",
             "a0 + a1 <= 1");
  make_text(text, sizeof text, NULL, "kc", "{\"value\": 0, \"source\": \"t\"}");
  char t2[4096];
  snprintf(t2, sizeof t2, "%s", text);
  char *kp = strstr(t2, "5301e3");
  if (kp) memcpy(kp, "0     ", 6);
  expect_bad(__LINE__, t2, "$.parameters.kphi.value", "value 0 with kc = 0", "kc + kphi > 0");
  /* duplicates are refused rather than silently read once */
  make_text(text, sizeof text, NULL, "kc",
            "{\"value\": 1, \"source\": \"t\"}, \"kc\": {\"value\": 2, \"source\": \"t\"}");
  expect_bad(__LINE__, text, "$.parameters.kc", "duplicate key \"kc\"", NULL);
  /* the model name and the document */
  const char *m = "{\"name\": \"t\", \"model\": \"bekker-wong\", \"parameters\": {}}";
  expect_bad(__LINE__, m, "$.model", "value \"bekker-wong\"", "letters, digits and _");
  m = "{\"name\": \"t\", \"model\": \"\", \"parameters\": {}}";
  expect_bad(__LINE__, m, "$.model", "value \"\"", NULL);
  m = "{\"name\": \"t\", \"parameters\": {}}";
  expect_bad(__LINE__, m, "$.model", "missing required field", NULL);
  m = "{\"name\": \"\", \"model\": \"rigid\", \"parameters\": {}}";
  expect_bad(__LINE__, m, "$.name", "value \"\"", NULL);
  m = "{\"name\": \"t\", \"model\": \"rigid\"}";
  expect_bad(__LINE__, m, "$.parameters", "missing required field", NULL);
  m = "{\"name\": \"t\", \"model\": \"rigid\", \"parameters\": {\"kc\": {\"value\": 1, "
      "\"source\": \"t\"}}}";
  expect_bad(__LINE__, m, "$.parameters.mu", "missing required field", NULL);
  m = "{\"name\": \"t\", \"model\": \"rigid\", \"parameters\": {\"mu\": {\"value\": 0.8, "
      "\"source\": \"t\"}, \"phi_deg\": {\"value\": 95, \"source\": \"t\"}}}";
  expect_bad(__LINE__, m, "$.parameters.phi_deg.value", "value 95:", NULL);
  m = "{\"name\": \"t\", \"model\": \"rigid\", \"description\": 3, \"parameters\": {}}";
  expect_bad(__LINE__, m, "$.description", "value 3:", "string");
  m = "{\"name\": \"t\", \"model\": ";
  expect_bad(__LINE__, m, "$", "malformed JSON", NULL);
  /* a rigid soil needs only mu */
  m = "{\"name\": \"r\", \"model\": \"rigid\", \"parameters\": {\"mu\": {\"value\": 0.5, "
      "\"unit\": \"-\", \"source\": \"t\"}}}";
  ENSURE(sim_soil_file_load_text("r.json", m, strlen(m), &s, err, sizeof err) == 0);
  ENSURE_NEAR(s.soil.mu, 0.5, 0);
  /* a missing file */
  ENSURE(sim_soil_file_load("/nonexistent/soil.json", &s, err, sizeof err) == -1);
  ENSURE(strstr(err, "/nonexistent/soil.json: $: cannot open") == err);
}

/* overrides by name, in file units, with the file's checks */
static void test_set(void) {
  SimSoilFile s;
  char err[512];
  if (load_asset("lete_sand", &s)) {
    ensure_failures++;
    return;
  }
  SimSoilFile before = s;
  err[0] = 0;
  ENSURE(sim_soil_file_set(&s, "phi_deg", 100, err, sizeof err) == -1);
  printf("set: %s\n", err);
  ENSURE(strstr(err, "soil lete_sand: --set phi_deg=100: expected") == err);
  ENSURE(strstr(err, "(0, 90)") != NULL);
  ENSURE(memcmp(&s, &before, sizeof s) == 0);
  ENSURE(sim_soil_file_set(&s, "kc", -1, err, sizeof err) == -1);
  ENSURE(strstr(err, "soil lete_sand: --set kc=-1: expected kc >= 0") == err);
  ENSURE(sim_soil_file_set(&s, "a1", 0.6, err, sizeof err) == -1);
  ENSURE(strstr(err, "a0 + a1 <= 1") != NULL);
  ENSURE(sim_soil_file_set(&s, "n1", 0.2, err, sizeof err) == -1);
  ENSURE(strstr(err, "\"ding\"") != NULL);
  ENSURE(sim_soil_file_set(&s, "n", NAN, err, sizeof err) == -1);
  ENSURE(strstr(err, "finite") != NULL);
  ENSURE(sim_soil_file_set(&s, "nope", 1, err, sizeof err) == 0);
  ENSURE(memcmp(&s, &before, sizeof s) == 0);
  /* applied in file units; Ky and mu follow their defaults */
  ENSURE(sim_soil_file_set(&s, "phi_deg", 35, err, sizeof err) == 1);
  ENSURE_NEAR(s.soil.phi_rad, 35 * DEG, 1e-12);
  ENSURE_NEAR(s.soil.mu, tan(35 * DEG), 1e-12);
  ENSURE(sim_soil_file_set(&s, "K", 0.02, err, sizeof err) == 1);
  ENSURE_NEAR(s.soil.K_m, 0.02, 0);
  ENSURE_NEAR(s.soil.Ky_m, 0.02, 0);
  ENSURE(sim_soil_file_set(&s, "kphi", 1e6, err, sizeof err) == 1);
  ENSURE_NEAR(s.soil.kphi, 1e6, 0);
  ENSURE(sim_soil_file_set(&s, "mu", 0.7, err, sizeof err) == 1);
  ENSURE(sim_soil_file_set(&s, "phi_deg", 30, err, sizeof err) == 1);
  ENSURE_NEAR(s.soil.mu, 0.7, 0);
  /* Toyoura's Ky is its own */
  if (load_asset("toyoura_sand", &s) == 0) {
    ENSURE(sim_soil_file_set(&s, "K", 0.05, err, sizeof err) == 1);
    ENSURE_NEAR(s.soil.Ky_m, 0.013, 0);
  }
  /* every name listed is accepted */
  int n = 0;
  for (const char *const *p = sim_soil_file_param_names(); *p; p++, n++) {
    if (load_asset("lete_sand", &s)) break;
    int rc = sim_soil_file_set(&s, *p, 0.1, err, sizeof err);
    ENSURE(rc == 1 || (rc == -1 && strcmp(*p, "n1") == 0));
  }
  ENSURE(n == 14);
}

int main(void) {
  test_files();
  test_bad_texts();
  test_set();
  return ENSURE_DONE();
}
