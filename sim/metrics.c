/* metrics.c - metrics.json and the rover's read-only accessors. */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "rover.h"
#include "scenario.h"
#include "sim.h"

const char *sim_rover_family(const SimRover *r) { return r->family; }
double sim_rover_mass(const SimRover *r) { return r->mass_kg; }
void sim_rover_com(const SimRover *r, double com[3]) {
  for (int k = 0; k < 3; k++) com[k] = r->com[k];
}
int sim_rover_wheel_count(const SimRover *r) { return r->nwheel; }
int sim_rover_part_count(const SimRover *r) { return r->npart; }
const char *sim_rover_part(const SimRover *r, int i, double *mass_kg) {
  if (i < 0 || i >= r->npart) return NULL;
  if (mass_kg) *mass_kg = r->part[i].mass_kg;
  return r->part[i].name;
}
int sim_rover_param(const SimRover *r, const char *name, double *value) {
  return sim_params_get(r->params, name, value);
}

/* a number, or null where it is undefined (no sample) */
static void add_number(cJSON *o, const char *key, double v) {
  if (isfinite(v)) cJSON_AddNumberToObject(o, key, v);
  else cJSON_AddNullToObject(o, key);
}

int sim_metrics_write_json(const SimMetrics *m, const SimRover *r, const SimScenario *s,
                           const char *path) {
  cJSON *o = cJSON_CreateObject();
  if (!o) return -1;
  cJSON_AddStringToObject(o, "outcome", sim_outcome_name(m->outcome));
  cJSON_AddStringToObject(o, "reason", m->reason);
  cJSON_AddBoolToObject(o, "failed", m->failed);
  cJSON_AddStringToObject(o, "rover", r->family);
  cJSON_AddStringToObject(o, "scenario", s->name);
  if (s->variant) {
    char vt[512];
    sim_scenario_variant_text(s, s->variant, vt, sizeof vt);
    cJSON_AddNumberToObject(o, "variant", s->variant);
    cJSON_AddStringToObject(o, "variant_values", vt);
  }
  cJSON_AddNumberToObject(o, "mass_kg", m->mass_kg);
  cJSON_AddNumberToObject(o, "avg_power_W", m->avg_power_W);
  cJSON_AddNumberToObject(o, "energy_J", m->energy_J);
  add_number(o, "static_stability_deg", m->static_stability_deg);
  add_number(o, "static_stability_p05_deg", m->static_stability_p05_deg);
  add_number(o, "force_angle_min", m->force_angle_min);
  add_number(o, "force_angle_p05", m->force_angle_p05);
  cJSON_AddNumberToObject(o, "unsupported_s", m->unsupported_s);
  cJSON_AddNumberToObject(o, "distance_m", m->distance_m);
  cJSON_AddNumberToObject(o, "drift_angle_deg", m->drift_angle_deg);
  cJSON_AddNumberToObject(o, "mean_speed_m_s", m->mean_speed_m_s);
  add_number(o, "mean_slip", m->mean_slip);
  add_number(o, "mean_slip_signed", m->mean_slip_signed);
  cJSON_AddNumberToObject(o, "max_sinkage_m", m->max_sinkage_m);
  cJSON_AddNumberToObject(o, "traction_sum_N", m->traction_sum_N);
  if (s->soil[0]) {
    cJSON_AddStringToObject(o, "soil", s->soil);
    cJSON_AddNumberToObject(o, "soil_warnings", (double)m->soil_warnings);
  }
  /* contact-state transitions summed over the wheels, "from->to": count */
  cJSON *tr = cJSON_AddObjectToObject(o, "contact_transitions");
  for (int a = 0; a < 5; a++)
    for (int b = 0; b < 5; b++)
      if (m->contact_transitions[a][b]) {
        char key[40];
        snprintf(key, sizeof key, "%s->%s", sim_contact_state_name(a), sim_contact_state_name(b));
        cJSON_AddNumberToObject(tr, key, (double)m->contact_transitions[a][b]);
      }
  if (m->nstones) cJSON_AddNumberToObject(o, "stones", m->nstones);
  if (m->ndrawbar > 0) {
    /* the drawbar pull curve: per load stage, means over its second half */
    cJSON *db = cJSON_AddArrayToObject(o, "drawbar_pull");
    for (int k = 0; k < m->ndrawbar; k++) {
      cJSON *e = cJSON_CreateObject();
      cJSON_AddNumberToObject(e, "load_N", m->drawbar_load_N[k]);
      cJSON_AddNumberToObject(e, "slip", m->drawbar_slip[k]);
      cJSON_AddNumberToObject(e, "traction_N", m->drawbar_traction_N[k]);
      cJSON_AddNumberToObject(e, "speed_m_s", m->drawbar_speed_m_s[k]);
      cJSON_AddItemToArray(db, e);
    }
  }
  cJSON_AddNumberToObject(o, "sim_time_s", m->sim_time_s);
  cJSON_AddNumberToObject(o, "wall_time_s", m->wall_time_s);
  cJSON_AddNumberToObject(o, "real_time_factor", m->real_time_factor);
  cJSON_AddNumberToObject(o, "steps", (double)m->steps);
  cJSON_AddNumberToObject(o, "ode_wall_s", m->ode_wall_s);
  cJSON_AddNumberToObject(o, "soil_wall_s", m->soil_wall_s);
  cJSON_AddNumberToObject(o, "dt_s", m->dt_s);
  if (m->dt_s != s->dt_s) cJSON_AddNumberToObject(o, "scenario_dt_s", s->dt_s);
  cJSON_AddStringToObject(o, "solver", s->solver_direct ? "direct" : "iterative");
  if (!s->solver_direct) cJSON_AddNumberToObject(o, "solver_iterations", s->solver_iterations);
  else cJSON_AddNumberToObject(o, "solver_fallbacks", (double)m->solver_fallbacks);
  cJSON *com = cJSON_AddArrayToObject(o, "com_m");
  for (int k = 0; k < 3; k++) cJSON_AddItemToArray(com, cJSON_CreateNumber(r->com[k]));
  cJSON *we = cJSON_AddArrayToObject(o, "wheel_energy_J");
  for (int w = 0; w < m->nwheel && w < SIM_MAX_WHEEL_METRICS; w++)
    cJSON_AddItemToArray(we, cJSON_CreateNumber(m->wheel_energy_J[w]));
  cJSON *parts = cJSON_AddArrayToObject(o, "parts");
  for (int i = 0; i < r->npart; i++) {
    cJSON *p = cJSON_CreateObject();
    cJSON_AddStringToObject(p, "name", r->part[i].name);
    cJSON_AddStringToObject(p, "body", r->body[r->part[i].body].name);
    cJSON_AddNumberToObject(p, "mass_kg", r->part[i].mass_kg);
    cJSON_AddItemToArray(parts, p);
  }
  char *text = cJSON_Print(o);
  cJSON_Delete(o);
  if (!text) return -1;
  FILE *f = fopen(path, "w");
  int rc = -1;
  if (f) {
    rc = (fputs(text, f) >= 0 && fputc('\n', f) != EOF) ? 0 : -1;
    if (fclose(f)) rc = -1;
  }
  free(text);
  return rc;
}
