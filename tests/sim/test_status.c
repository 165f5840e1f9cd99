/* test_status.c - the loaders' status codes beside their messages: a case that loads is
 * SIM_OK, a bad value SIM_EBADINPUT, a file that cannot be opened SIM_EIO; the forms that
 * return a status give the messages of the plain loaders. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ensure.h"
#include "sim.h"

int main(void) {
  char err[4096], err2[4096];
  SimCaseDef d = {.scenario = "flat_hard", .speed_m_s = -1, .assets_dir = ROVERLAB_ASSETS_BUILD,
                  .plugin_builtin = ROVERLAB_PLUGINS_BUILD};
  SimCase c;
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == 0);
  ENSURE(c.status == SIM_OK);
  sim_case_free(&c);

  /* a value the rover file does not allow */
  SimOverride bad[1] = {{"wheel_radius", -0.1}};
  d.ovr = bad;
  d.novr = 1;
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == -1);
  ENSURE(c.status == SIM_EBADINPUT);
  /* a scenario path that is no file */
  d.ovr = NULL;
  d.novr = 0;
  d.scenario = "/nonexistent/scenario.json";
  ENSURE(sim_case_load(&d, &c, err, sizeof err) == -1);
  ENSURE(c.status == SIM_EIO);
  ENSURE(strstr(err, "cannot open the file") != NULL);

  /* the status forms of the loaders: the same messages */
  SimStatus st = SIM_OK;
  ENSURE(sim_scenario_load_status("/nonexistent/s.json", NULL, 0, NULL, &st, err, sizeof err) ==
         NULL);
  ENSURE(st == SIM_EIO);
  ENSURE(sim_scenario_load("/nonexistent/s.json", NULL, 0, NULL, err2, sizeof err2) == NULL);
  ENSURE(strcmp(err, err2) == 0);
  char rover[1024];
  snprintf(rover, sizeof rover, "%s/rovers/exomars.json", ROVERLAB_ASSETS_BUILD);
  SimRoverTemplate *t = sim_rover_template_load_status(rover, &st, err, sizeof err);
  ENSURE(t != NULL && st == SIM_OK);
  if (t) {
    SimRover *r = sim_rover_template_build_status(t, bad, 1, &st, err, sizeof err);
    ENSURE(r == NULL && st == SIM_EBADINPUT);
    ENSURE(sim_rover_template_build(t, bad, 1, err2, sizeof err2) == NULL);
    ENSURE(strcmp(err, err2) == 0);
    r = sim_rover_template_build_status(t, NULL, 0, &st, err, sizeof err);
    ENSURE(r != NULL && st == SIM_OK);
    sim_rover_free(r);
    sim_rover_template_free(t);
  }
  ENSURE(sim_rover_load_status("/nonexistent/r.json", NULL, 0, &st, err, sizeof err) == NULL);
  ENSURE(st == SIM_EIO);
  SimSoilSetRequest req = {.assets_dir = ROVERLAB_ASSETS_BUILD, .soil = "no_such_soil"};
  ENSURE(sim_soil_set_load_status(NULL, &req, &st, err, sizeof err) == NULL);
  ENSURE(st == SIM_EBADINPUT);

  /* a mass model whose parts swing with the total (a payload of 220 (1 + 0.9 sin(total_mass))
   * kg): a bounded map far from contracting, that never settles, SIM_ENOCONVERGE */
  FILE *f = fopen(rover, "rb");
  static char text[1 << 20];
  size_t len = f ? fread(text, 1, sizeof text - 1, f) : 0;
  if (f) fclose(f);
  text[len] = 0;
  const char *from = "\"mass\": \"payload_mass\"";
  char *at = strstr(text, from);
  ENSURE(at != NULL);
  if (at) {
    char runaway[sizeof text];
    snprintf(runaway, sizeof runaway, "%.*s\"mass\": \"payload_mass*(1 + 0.9*sin(total_mass))\"%s",
             (int)(at - text), text, at + strlen(from));
    char path[] = "/tmp/roverlab_status_XXXXXX";
    int fd = mkstemp(path);
    FILE *o = fd >= 0 ? fdopen(fd, "w") : NULL;
    ENSURE(o != NULL);
    if (o) {
      fputs(runaway, o);
      fclose(o);
      SimRover *rr = sim_rover_load_status(path, NULL, 0, &st, err, sizeof err);
      printf("swinging mass model: status %s: %s\n", sim_status_name(st), err);
      ENSURE(rr == NULL && st == SIM_ENOCONVERGE);
      ENSURE(strstr(err, "does not converge") != NULL);
      sim_rover_free(rr);
      remove(path);
    }
  }

  ENSURE(strcmp(sim_status_name(SIM_OK), "ok") == 0);
  ENSURE(strcmp(sim_status_name(SIM_ENOCONVERGE), "no convergence") == 0);
  ENSURE(sim_status_name((SimStatus)99) == NULL);
  return ENSURE_DONE();
}
