/* run_contacts.c - a run's collision before each solver step: rigid contacts (ground, the
 * grid's rigid relief under the wheels, stones) as ODE contact joints with feedback, and each
 * wheel's soft-soil contact through terra. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "run_internal.h"
#include "soil_contact.h"
#include "vec3.h"

/* rigid contact: stiffness and damping per contact point, turned into ODE's ERP/CFM.
 * 1e5 N/m sinks a 6-wheel 300 kg rover on Mars ~1 mm per two-point wheel contact; 1.4e3
 * N s/m is about the critical damping of a 2 to 5 kg wheel on it. The stiffness is a
 * compromise between two errors. A stiffer contact is not resolved at the default step:
 * with 2e5 N/m the contact period of exomars' 2 kg wheel is 20 ms, four steps of 5 ms, and
 * climbs followed the step (rocker_bogie over a 0.1 m step: 7.79 W at 5 ms, 6.48 W at 2.5 ms;
 * 6.52 and 6.66 W with 1e5 N/m). A softer one tilts a rover on the edges of its wheels: at
 * 5e4 N/m a rigid exomars on a side slope tipped 2.1 deg early (the downhill rims compress
 * 7 mm across a 0.12 m wheel) */
#define CONTACT_STIFFNESS SIM_CONTACT_STIFFNESS
#define CONTACT_DAMPING 1.4e3
/* a rolling wheel's slip stiffness on rigid ground, per contact point [N per unit slip]: the
 * traction a contact carries at a slip of 1. Without a slip that grows with the traction, the
 * wheels on one rigid chassis are a statically indeterminate set whose internal traction is
 * set by their speed loops' integrals and the step's numerical microslip: they drive against
 * each other, more so at finer steps (plane_stones: 3.3 W at 5 ms, 4.5 W at 0.625 ms; with
 * this stiffness 3.06 to 3.07 W). 500 N is ~5x a wheel's weight share on exomars (two
 * contacts): 4 % slip at a traction of a fifth of the load */
#define CONTACT_SLIP_STIFFNESS 500.0

/* rover-ground contacts into contact joints with feedback */
/* each wheel over soft soil: terra's slice forces, applied for the coming step */
static void soil_contacts(SimRun *run) {
  const SimRover *rv = run->rv;
  double t0 = sim_run_now_s();
  for (int w = 0; w < rv->nwheel; w++) {
    double ax[3];
    sim_run_hinge_axis(run, rv->wheel[w].joint, ax);
    TerraWheelIn *in = &run->win[w];
    run->wjoint[w] = sim_soil_contact_step(run->world, run->contact_group,
                                           run->body[rv->wheel[w].body], ax, run->hf,
                                           &run->soils->table, in, &run->wst[w], &run->wout[w],
                                           run->dt, &run->wfb[w], &run->wspec[w]);
  }
  run->soil_wall_s += sim_run_now_s() - t0;
}

/* one rigid contact point, as ODE's contact joint would take it (its joints: sim_run_contact_joints) */
/* a contact's identity from step to step: its body, and on it the rim edge (tag 0, 1), the
 * stone and the collider's point (2 + 8 stone + k), or the ground geom and point */
static long long contact_key(const SimRun *run, int b, int tag) {
  return (long long)b * (2 + 8LL * (run->nstone + 2)) + tag;
}

static void add_contact(SimRun *run, int b, const dContactGeom *cg, double mu, int rock, int tag) {
  if (run->ncontact >= SIM_MAX_CONTACTS) return;
  double h = run->dt;
  dContact c;
  memset(&c, 0, sizeof c);
  c.geom = *cg;
  c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  c.surface.mu = mu;
  if (run->is_wheel[b]) {
    /* a wheel's friction directions: rolling (axle x normal) and lateral, each with its creep */
    double ax[3], fd[3];
    sim_run_hinge_axis(run, run->rv->wheel[run->wheel_of[b]].joint, ax);
    double nn[3] = {cg->normal[0], cg->normal[1], cg->normal[2]};
    vec3_cross(ax, nn, fd);
    double l = sqrt(vec3_dot(fd, fd));
    if (l > 1e-6) {
      for (int q = 0; q < 3; q++) c.fdir1[q] = fd[q] / l;
      /* a rolling wheel creeps along its rolling direction with the force (slip proportional
       * to traction, as a wheel's slip stiffness gives): ODE's force-dependent slip v = F
       * slip1, with slip1 = |r omega| / CONTACT_SLIP_STIFFNESS. A wheel at rest does not */
      double rim = fabs(run->rv->wheel[run->wheel_of[b]].radius_m *
                        dJointGetHingeAngleRate(run->joint[run->rv->wheel[run->wheel_of[b]].joint]));
      c.surface.mode |= dContactFDir1 | dContactSlip1;
      c.surface.slip1 = rim / CONTACT_SLIP_STIFFNESS;
    }
  }
  /* ERP = h k / (h k + c'), CFM = 1 / (h k + c') make ODE's row the force k (x + h v') + c' v'
   * (x the depth at the step's start, v' the speed into the ground at its end): the spring at
   * the end of the step, which adds h k to the damping. With c' = c - h k it is k x + c v':
   * the spring at the step's start, the damper c at its end, whatever the step. On one mass
   * this is stable for h^2 k / m < 4, and the step bound keeps h^2 k / m at most 1.44 (health.c).
   * Either form errs by about 6 % at 5 ms in how fast a 2 kg wheel settles on the spring (in
   * opposite directions); with c' = c, 1.9e3 N s/m at 5 ms, exomars was stuck at a 0.25 m
   * step that it climbed at 4 ms and finer, and with c' = c - h k it climbs at every step */
  double hk = h * CONTACT_STIFFNESS, cd = fmax(CONTACT_DAMPING - hk, 0.0);
  c.surface.soft_erp = hk / (hk + cd);
  c.surface.soft_cfm = 1.0 / (hk + cd);
  int ci = run->ncontact++;
  run->contact_spec[ci] = c;
  run->contact_key[ci] = contact_key(run, b, tag);
  run->contact_body[ci] = b;
  run->contact_rock[ci] = rock;
  run->contact_mu[ci] = mu;
  run->contact_depth[ci] = cg->depth;
  for (int q = 0; q < 3; q++) {
    run->contact_pos[ci][q] = cg->pos[q];
    run->contact_normal[ci][q] = cg->normal[q];
  }
}

/* A contact's three rows as three one-row joints without bounds (ODE's double-ball joint: one
 * row along the line between its anchors, at the anchor on the body). With the anchors at the
 * contact point and 1 m from it along the normal, the rolling and the lateral direction, the
 * rows are the contact joint's own (same Jacobian, CFM, and along the normal the push ERP
 * (depth - surface layer) / h), and the solver factors them with the hinges in one pass instead
 * of adding them one by one to the factorization (ODE's Dantzig solve: on exomars_robust's
 * cases 55 % of a step). When the solution keeps every such contact within its bounds
 * (pushing, friction within mu times the push in each direction, ODE's box), it is the bounded
 * problem's solution too; else the step is solved again with those contacts as contact joints
 * (sim_run_world_step), and they keep their bounds for a while.
 *   The hold backs off: a contact keeps its bounds for CONTACT_HOLD_STEPS steps the first time
 * it ends beyond them and twice as long each time it does again within CONTACT_FORGET holds'
 * length after its hold ends, up to CONTACT_HOLD_MAX_STEPS; one that stays within its bounds
 * that long is forgotten. Transients (a wheel landing, a stone passed) pay a few bounded steps;
 * a contact that slides again and again stays bounded instead of wasting a solve each time its
 * hold ends. Instructions per step against a fixed hold of 1,000 steps: step_down 0.91,
 * plane_step (0.1 m) 0.85, plane_stones 0.98, gaussian_stones 1.03 (0.94 over the four); a
 * fixed 200 gave 0.91, 0.90, 1.00, 1.04, a fixed 4,000 1.21, 1.06, 1.00, 1.02, and forgetting
 * after one hold's length instead of 8 gave gaussian_stones 1.04. gaussian_stones, where the
 * lateral rows of wheels on rough ground end beyond their friction in most steps (the rear
 * bogie swings its wheels sideways), had 6.8 contacts bounded in an average solve with the
 * fixed hold. */
#define CONTACT_HOLD_STEPS 50
#define CONTACT_HOLD_MAX_STEPS 3200
#define CONTACT_FORGET 8
#define CONTACT_ANCHOR_M 1.0

static void row_joint(SimRun *run, int ci, int k, const double dir[3], double erp, double cfm,
                      double push_m) {
  run->contact_row_erp[ci][k] = erp;
  run->contact_row_cfm[ci][k] = cfm;
  run->contact_row_push[ci][k] = push_m;
  for (int q = 0; q < 3; q++) run->contact_row_dir[ci][k][q] = dir[q];
}

/* the contacts' ODE joints as decided for the coming solve (ODE's own solve, sim_run_world_step) */
void sim_run_contact_ode_joints(SimRun *run) {
  dJointGroupEmpty(run->rigid_group);
  for (int ci = 0; ci < run->ncontact; ci++) {
    dBodyID body = run->body[run->contact_body[ci]];
    if (!run->contact_rows[ci]) {
      dJointID cj = dJointCreateContact(run->world, run->rigid_group, &run->contact_spec[ci]);
      dJointAttach(cj, body, 0);
      dJointSetFeedback(cj, &run->contact_fb[ci]);
      continue;
    }
    const dReal *p = run->contact_spec[ci].geom.pos;
    for (int k = 0; k < 3; k++) {
      const double *dir = run->contact_row_dir[ci][k];
      dJointID j = dJointCreateDBall(run->world, run->rigid_group);
      dJointAttach(j, body, 0);
      dJointSetDBallAnchor1(j, p[0], p[1], p[2]);
      dJointSetDBallAnchor2(j, p[0] - CONTACT_ANCHOR_M * dir[0], p[1] - CONTACT_ANCHOR_M * dir[1],
                            p[2] - CONTACT_ANCHOR_M * dir[2]);
      dJointSetDBallDistance(j, CONTACT_ANCHOR_M + run->contact_row_push[ci][k]);
      dJointSetDBallParam(j, dParamERP, run->contact_row_erp[ci][k]);
      dJointSetDBallParam(j, dParamCFM, run->contact_row_cfm[ci][k]);
      dJointSetFeedback(j, &run->contact_row_fb[ci][k]);
    }
  }
}

/* the step count until which contact key keeps its bounds (0: not remembered) */
static long bounded_until(const SimRun *run, long long key) {
  for (int i = 0; i < run->nbounded; i++)
    if (run->bounded_key[i] == key) return run->bounded_until[i];
  return 0;
}

/* contact key ended beyond its bounds: it keeps them for its hold, doubled when it is
 * remembered from an earlier one (when the list is full, over the entry that expires first) */
static void remember_bounded(SimRun *run, long long key) {
  int slot = -1;
  for (int i = 0; i < run->nbounded && slot < 0; i++)
    if (run->bounded_key[i] == key) slot = i;
  long hold = CONTACT_HOLD_STEPS;
  if (slot >= 0) {
    hold = 2 * run->bounded_hold[slot];
    if (hold > CONTACT_HOLD_MAX_STEPS) hold = CONTACT_HOLD_MAX_STEPS;
  } else if (run->nbounded < SIM_MAX_BOUNDED) {
    slot = run->nbounded++;
  } else {
    slot = 0;
    for (int i = 1; i < run->nbounded; i++)
      if (run->bounded_until[i] < run->bounded_until[slot]) slot = i;
  }
  run->bounded_key[slot] = key;
  run->bounded_hold[slot] = hold;
  run->bounded_until[slot] = run->m.steps + hold;
}

void sim_run_contact_joints(SimRun *run) {
  /* forget the contacts that held within their bounds for their hold's length after it */
  int kept = 0;
  for (int i = 0; i < run->nbounded; i++)
    if (run->bounded_until[i] + CONTACT_FORGET * run->bounded_hold[i] > run->m.steps) {
      run->bounded_key[kept] = run->bounded_key[i];
      run->bounded_hold[kept] = run->bounded_hold[i];
      run->bounded_until[kept++] = run->bounded_until[i];
    }
  run->nbounded = kept;
  double layer = dWorldGetContactSurfaceLayer(run->world), cfm = dWorldGetCFM(run->world);
  for (int ci = 0; ci < run->ncontact; ci++) {
    const dContact *c = &run->contact_spec[ci];
    if (!run->sc->solver_direct || run->contacts_bounded || !(c->surface.mu > 0) ||
        bounded_until(run, run->contact_key[ci]) > run->m.steps) {
      run->contact_rows[ci] = 0;
      continue;
    }
    /* the contact joint's directions: the normal, fdir1 (or ODE's plane space), normal x t1 */
    dVector3 n = {c->geom.normal[0], c->geom.normal[1], c->geom.normal[2], 0}, t1, t2;
    if (c->surface.mode & dContactFDir1) {
      for (int q = 0; q < 3; q++) t1[q] = c->fdir1[q];
      dCalcVectorCross3(t2, n, t1);
    } else {
      dPlaneSpace(n, t1, t2);
    }
    double dn[3] = {n[0], n[1], n[2]}, d1[3] = {t1[0], t1[1], t1[2]}, d2[3] = {t2[0], t2[1], t2[2]};
    row_joint(run, ci, 0, dn, c->surface.soft_erp, c->surface.soft_cfm,
              fmax(c->geom.depth - layer, 0.0));
    row_joint(run, ci, 1, d1, 0.0, (c->surface.mode & dContactSlip1) ? c->surface.slip1 : cfm, 0.0);
    row_joint(run, ci, 2, d2, 0.0, cfm, 0.0);
    run->contact_rows[ci] = 3;
  }
  if (!run->tree_on) sim_run_contact_ode_joints(run);
}

int sim_run_contacts_check(SimRun *run) {
  int over = 0;
  for (int ci = 0; ci < run->ncontact; ci++) {
    if (!run->contact_rows[ci]) continue;
    dJointFeedback *fb = &run->contact_fb[ci];
    memset(fb, 0, sizeof *fb);
    double lam[3];
    for (int k = 0; k < 3; k++) {
      const dJointFeedback *r = &run->contact_row_fb[ci][k];
      lam[k] = vec3_dot(r->f1, run->contact_row_dir[ci][k]);
      for (int q = 0; q < 3; q++) {
        fb->f1[q] += r->f1[q];
        fb->t1[q] += r->t1[q];
      }
    }
    double mu = run->contact_spec[ci].surface.mu;
    if (lam[0] < 0 || fabs(lam[1]) > mu * lam[0] || fabs(lam[2]) > mu * lam[0]) {
      remember_bounded(run, run->contact_key[ci]);
      over = 1;
    }
  }
  return over;
}

typedef struct StoneHit {
  SimRun *run;
  int body;
} StoneHit;

/* a wheel (cylinder: centre c, unit axle x, radius r, half width hw) and a stone: how far the
 * wheel has to move along unit n to clear it, the stone's reach along n past the wheel's
 * nearest point (<= 0: n separates them); the two extreme points into ps (stone), pw (wheel) */
static double clearance(const TerraStone *st, const double c[3], const double x[3], double r,
                        double hw, const double n[3], double ps[3], double pw[3]) {
  double best = -INFINITY;
  for (int i = 0; i < st->nv; i++) {
    double q[3] = {st->pos[0] + st->v[i][0], st->pos[1] + st->v[i][1], st->pos[2] + st->v[i][2]};
    double d = vec3_dot(q, n);
    if (d > best) best = d, memcpy(ps, q, sizeof q);
  }
  /* the wheel's support along -n: the rim edge on the -n side, the rim point furthest along -n */
  double ux = -vec3_dot(n, x), rad[3];
  for (int k = 0; k < 3; k++) rad[k] = -n[k] - ux * x[k];
  double l = sqrt(vec3_dot(rad, rad));
  for (int k = 0; k < 3; k++)
    pw[k] = c[k] + (ux >= 0 ? hw : -hw) * x[k] + (l > 1e-12 ? r * rad[k] / l : 0.0);
  return best - vec3_dot(pw, n);
}

/* dSpaceCollide2 callback: a rover geom near a stone.
 *   ODE's cylinder-convex collider (libccd's MPR) measures the depth along the portal it
 * finds from the two centres, not the least one: for a stone beside a wheel, below and out
 * from its centre, it reported 0.3 to 37 mm with the normal swinging between lateral and
 * diagonal, where no rim point was inside the stone and the stone's nearest vertex 0.6 mm
 * clear of the wheel (9 of 1,900 designs of a paper-scale exomars_robust search ended
 * unstable "deep in a stone" that way). A wheel's contact is therefore checked along the
 * axle both ways: the wheel and the stone are convex, so an axis along which they do not
 * overlap separates them (no contact); where they overlap less along the axle than the
 * collider's depth, the stone presses on the wheel's flat side and the contact is the axial
 * one, with that overlap as its depth. */
static void stone_near(void *data, dGeomID a, dGeomID b) {
  StoneHit *sh = data;
  SimRun *run = sh->run;
  dContactGeom cg[8];
  int n = dCollide(a, b, 8, cg, sizeof cg[0]);
  int stone = (int)(intptr_t)dGeomGetData(b) - 1;
  int wheel = run->is_wheel[sh->body] && dGeomGetClass(a) == dCylinderClass;
  double c[3], x[3], r = 0, hw = 0;
  if (wheel && n > 0) {
    dReal rr, len;
    dGeomCylinderGetParams(a, &rr, &len);
    const dReal *gp = dGeomGetPosition(a), *R = dGeomGetRotation(a);
    r = rr;
    hw = 0.5 * len;
    for (int k = 0; k < 3; k++) c[k] = gp[k], x[k] = R[4 * k + 2]; /* the cylinder's local z */
  }
  for (int k = 0; k < n; k++) {
    /* dCollide(a, b): the normal pushes a (the rover geom) out of b */
    if (wheel) {
      const TerraStone *st = &run->stones[stone];
      double ps[3] = {0, 0, 0}, pw[3] = {0, 0, 0}, qs[3] = {0, 0, 0}, qw[3] = {0, 0, 0};
      double best = INFINITY, ax[3] = {0, 0, 0};
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        double u[3] = {sgn * x[0], sgn * x[1], sgn * x[2]};
        double t = clearance(st, c, x, r, hw, u, qs, qw);
        if (t < best) best = t, memcpy(ax, u, sizeof u), memcpy(ps, qs, sizeof qs), memcpy(pw, qw, sizeof qw);
      }
      if (!(best > 0)) continue; /* separated along the axle */
      if (best < cg[k].depth) {
        for (int q = 0; q < 3; q++) {
          cg[k].normal[q] = ax[q];
          cg[k].pos[q] = 0.5 * (ps[q] + pw[q]);
        }
        cg[k].depth = best;
      }
    }
    add_contact(run, sh->body, &cg[k], run->sc->stone_mu, 1, 2 + 8 * stone + k);
  }
}

/* a wheel on the rigid relief of the grid: at each of its two rim edges the point that sinks
 * deepest into the ground (the lower arc sampled every RIM_STEP_DEG), as one contact along the
 * ground's normal there. ODE's own heightfield collider costs ~100x more (it builds and sorts
 * two planes per cell under the wheel) for what, at a wheel's scale of a smooth relief, is
 * the same contact. Cells of soft soil are left to terra. */
#define RIM_STEP_DEG 10.0

/* the sampled arc's cosines and sines, from -70 to 70 deg from the downward direction */
void sim_run_rim_table(SimRun *run) {
  for (int q = 0; q < SIM_RIM_SAMPLES; q++) {
    double th = (-70.0 + RIM_STEP_DEG * q) * SIM_DEG;
    run->rim_cs[q][0] = cos(th);
    run->rim_cs[q][1] = sin(th);
  }
}

/* a height above every point of the grid under a wheel edge's rim arc (c + y a + r (cos dn +
 * sin fw), within the grid: the bound of the tiles under the arc's box, and a margin over
 * the rounding of an interpolated height), or +inf where the arc leaves the grid */
#define RIM_TOP_MARGIN_M 1e-9
static double rim_top(const TerraHeightfield *hf, const double c[3], double y, const double a[3],
                      double r, const double dn[3], const double fw[3]) {
  double lo[2], hi[2];
  for (int k = 0; k < 2; k++) {
    double e = r * sqrt(dn[k] * dn[k] + fw[k] * fw[k]), m = c[k] + y * a[k];
    lo[k] = m - e;
    hi[k] = m + e;
  }
  double u0 = floor((lo[0] - hf->x0) / hf->cell_m), u1 = floor((hi[0] - hf->x0) / hf->cell_m) + 1;
  double v0 = floor((lo[1] - hf->y0) / hf->cell_m), v1 = floor((hi[1] - hf->y0) / hf->cell_m) + 1;
  if (!(u0 >= 0 && v0 >= 0 && u1 <= hf->nx - 1 && v1 <= hf->ny - 1)) return INFINITY;
  return terra_hf_top_bound(hf, (int)u0, (int)u1, (int)v0, (int)v1) + RIM_TOP_MARGIN_M;
}

static void rigid_wheel_contacts(SimRun *run, int b, int w) {
  const SimWheel *wh = &run->rv->wheel[w];
  const TerraHeightfield *hf = run->hf;
  double a[3];
  sim_run_hinge_axis(run, wh->joint, a);
  const dReal *cp = dBodyGetPosition(run->body[b]);
  double c[3] = {cp[0], cp[1], cp[2]};
  /* the downward direction in the wheel's plane, and forward */
  double dn[3] = {a[2] * a[0], a[2] * a[1], a[2] * a[2] - 1};
  double l = sqrt(vec3_dot(dn, dn));
  if (l < 1e-6) return; /* the wheel lies flat: no rolling contact */
  for (int k = 0; k < 3; k++) dn[k] /= l;
  double fw[3];
  vec3_cross(dn, a, fw);
  /* two rim points, at the wheel's edges: where a rigid wheel's load line runs when it tilts
   * on its edge, and the fewest rows that carry its roll moment (more points across the
   * width only add rows that the direct solve has to factor: 3 or 5 slices cost 1.3 to 2x) */
  const int ns = 2;
  double r = wh->radius_m, b_m = wh->width_m;
  for (int s = 0; s < ns; s++) {
    double y = (s == 0 ? -0.5 : 0.5) * b_m;
    double best = 0, bp[3] = {0, 0, 0};
    const TerraSoilTableEntry *se = NULL;
    double top = rim_top(hf, c, y, a, r, dn, fw);
    for (int q = 0; q < SIM_RIM_SAMPLES; q++) {
      double ct = run->rim_cs[q][0], st = run->rim_cs[q][1], p[3];
      p[2] = c[2] + y * a[2] + r * (ct * dn[2] + st * fw[2]);
      if (p[2] > top) continue; /* above every node under the arc: no gap */
      for (int k = 0; k < 2; k++) p[k] = c[k] + y * a[k] + r * (ct * dn[k] + st * fw[k]);
      double gap = terra_hf_height(hf, p[0], p[1]) - p[2];
      if (!(gap > best)) continue;
      /* only rigid ground: the rim in soft soil is terra's (a rock face ahead of a wheel in
       * sand is met here, by the rim's front) */
      int sid = terra_hf_soil_at(hf, p[0], p[1], 0);
      const TerraSoilTableEntry *e = &run->soils->table.e[sid < run->soils->table.n ? sid : 0];
      if (!(e->model->flags & TERRA_MODEL_RIGID)) continue;
      best = gap;
      se = e;
      memcpy(bp, p, sizeof bp);
    }
    if (!(best > 0) || !se) continue;
    double n[3];
    terra_hf_normal(hf, bp[0], bp[1], n);
    dContactGeom cg;
    memset(&cg, 0, sizeof cg);
    for (int k = 0; k < 3; k++) {
      cg.pos[k] = bp[k];
      cg.normal[k] = n[k];
    }
    cg.depth = best * n[2]; /* along the normal, for the local plane */
    cg.g1 = run->geom[b];
    cg.g2 = run->ground[0];
    add_contact(run, b, &cg, run->sc->soil_implicit ? run->sc->mu : se->soil.mu, 0, s);
  }
}

/* 1 when a box is clear above every node of the grid under it (and one cell around): ODE's
 * heightfield collider finds no contact there, at a fraction of its cost (it walks the cells
 * under the box and builds their triangles). Heights are read as they are now: first the
 * bound of the tiles under the box, then, when the box is not clear of that, the nodes. */
#define CLEAR_MARGIN_M 0.01
static int clear_of_grid(const TerraHeightfield *hf, const dReal aabb[6]) {
  int i0 = (int)floor((aabb[0] - hf->x0) / hf->cell_m) - 1, i1 = (int)ceil((aabb[1] - hf->x0) / hf->cell_m) + 1;
  int j0 = (int)floor((aabb[2] - hf->y0) / hf->cell_m) - 1, j1 = (int)ceil((aabb[3] - hf->y0) / hf->cell_m) + 1;
  /* no nodes under the box: the tops are -1e30 */
  if (aabb[4] > terra_hf_top_bound(hf, i0, i1, j0, j1) + CLEAR_MARGIN_M) return 1;
  return aabb[4] > terra_hf_top(hf, i0, i1, j0, j1) + CLEAR_MARGIN_M;
}

/* 1 when the two geoms' axis-aligned bounding boxes overlap (ODE's space would cull the pair
 * otherwise: its colliders report touching solids only) */
static int aabb_overlap(dGeomID a, dGeomID b) {
  dReal ba[6], bb[6];
  dGeomGetAABB(a, ba);
  dGeomGetAABB(b, bb);
  for (int k = 0; k < 3; k++)
    if (ba[2 * k] > bb[2 * k + 1] || bb[2 * k] > ba[2 * k + 1]) return 0;
  return 1;
}

void sim_run_collide(SimRun *run) {
  const SimRover *rv = run->rv;
  dJointGroupEmpty(run->contact_group);
  dJointGroupEmpty(run->rigid_group);
  run->ncontact = 0;
  dContactGeom cg[8];
  for (int b = 0; b < rv->nbody; b++) {
    if (!run->geom[b]) continue;
    if (run->hf && run->is_wheel[b] && (run->hf_data || run->grid_has_rigid)) {
      rigid_wheel_contacts(run, b, run->wheel_of[b]);
      if (run->stone_space) {
        StoneHit sh = {run, b};
        dSpaceCollide2(run->geom[b], (dGeomID)run->stone_space, &sh, stone_near);
      }
      continue;
    }
    for (int g = 0; g < run->nground; g++) {
      if (run->hf_data && run->ground[g] == run->ground[0]) {
        /* ODE's heightfield collider works cell by cell over the geom's box: skip geoms whose
         * box is clear above the highest node (the chassis, nearly always) */
        dReal aabb[6];
        dGeomGetAABB(run->geom[b], aabb);
        if (aabb[4] > run->hf_top + 0.05) continue; /* margin: deposits pile up a little */
        if (clear_of_grid(run->hf, aabb)) continue;
      } else if (dGeomGetClass(run->ground[g]) != dPlaneClass && !aabb_overlap(run->geom[b], run->ground[g])) {
        continue; /* a step's box: a geom whose bounding box misses its box touches nothing there */
      }
      int n = dCollide(run->geom[b], run->ground[g], 8, cg, sizeof cg[0]);
      for (int k = 0; k < n; k++) {
        /* on the grid a wheel meets the ground through terra (soft soil) and the rim
         * contacts (rigid soil); ODE's ground geoms only beyond it */
        if (run->hf && run->is_wheel[b] && terra_hf_node(run->hf, cg[k].pos[0], cg[k].pos[1]) >= 0)
          continue;
        double mu = run->sc->mu;
        add_contact(run, b, &cg[k], mu, 0, 2 + 8 * (run->nstone + g) + k);
      }
    }
    if (run->stone_space) {
      StoneHit sh = {run, b};
      dSpaceCollide2(run->geom[b], (dGeomID)run->stone_space, &sh, stone_near);
    }
  }
  /* a grid of rigid soil only leaves terra nothing to do: its slices there are the rim
   * contacts' (the wheels' terra outputs stay those of no soft contact) */
  if (run->hf && run->grid_has_soft) soil_contacts(run);
}
