/* run_solve.c - a run's direct solve on the rover's tree of solids (treesolve.h). The rows are
 * the ones ODE's dWorldStep builds from the hinges (their motors and stops) and the step's
 * rigid contacts, the same Jacobians, right-hand sides, CFM and bounds; the solve that ODE does
 * densely (factoring every row, then adding each bounded one to the factorization) takes time
 * linear in the solids here. The constraint forces go on the solids, which are then integrated
 * as dWorldStep integrates a body without joints. A rover whose solids are not a tree
 * of hinges (ball or fixed joints, a loop) keeps dWorldStep; so does a step the tree declines
 * (soft-soil contacts, a powered stop, more rows than it holds), with its joints enabled. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "run_internal.h"
#include "vec2.h"
#include "vec3.h"

/* rows the tree holds: each hinge's six and SIM_TREE_CONTACTS contacts' three */
#define TREE_CONTACTS SIM_TREE_CONTACTS

/* the rows' owners, for the joints' feedback */
enum { OWN_HINGE, OWN_ROW, OWN_CONTACT, OWN_SOIL };

void sim_run_tree_free(SimRun *run) {
  sim_tree_free(run->tree);
  free(run->tree_rows);
  free(run->tree_lambda);
  free(run->tree_owner);
  run->tree = NULL;
  run->tree_rows = NULL;
  run->tree_lambda = NULL;
  run->tree_owner = NULL;
}

/* enables or disables every hinge (ODE skips disabled joints) */
void sim_run_tree_hinges(SimRun *run, int enable) {
  for (int i = 0; i < run->rv->njoint; i++) {
    if (!run->joint[i]) continue;
    if (enable) dJointEnable(run->joint[i]);
    else dJointDisable(run->joint[i]);
  }
}

int sim_run_tree_init(SimRun *run) {
  const SimRover *rv = run->rv;
  run->tree_on = 0;
  if (!run->sc->solver_direct || run->opt.ode_solve) return 0;
  int ns = run->nsolid, nh = 0;
  int adj[SIM_MAX_BODIES][SIM_MAX_BODIES];
  int parent[SIM_MAX_BODIES], seen[SIM_MAX_BODIES], queue[SIM_MAX_BODIES];
  memset(adj, 0, sizeof adj);
  for (int i = 0; i < rv->njoint; i++) {
    if (!run->joint[i]) continue;
    if (rv->joint[i].type != SIM_JOINT_HINGE) return 0;
    int c = run->group[rv->joint[i].child], p = run->group[rv->joint[i].parent];
    if (c == p || adj[c][p]) return 0; /* two hinges between two solids: a loop */
    adj[c][p] = adj[p][c] = 1;
    nh++;
    /* ODE's second axis, in the parent's frame, as dJointSetHingeAxis set it */
    double ax[3];
    sim_run_hinge_axis(run, i, ax);
    const dReal *R = dBodyGetRotation(run->body[rv->joint[i].parent]);
    for (int k = 0; k < 3; k++)
      run->tree_axis2[i][k] = R[k] * ax[0] + R[4 + k] * ax[1] + R[8 + k] * ax[2];
  }
  /* parents by a walk from each unseen solid: an edge to a seen solid other than the parent
   * closes a loop */
  for (int s = 0; s < ns; s++) seen[s] = 0, parent[s] = -1;
  int edges = 0;
  for (int r = 0; r < ns; r++) {
    if (seen[r]) continue;
    int qh = 0, qt = 0;
    queue[qt++] = r;
    seen[r] = 1;
    while (qh < qt) {
      int s = queue[qh++];
      for (int u = 0; u < ns; u++) {
        if (!adj[s][u] || u == parent[s]) continue;
        if (seen[u]) return 0;
        seen[u] = 1;
        parent[u] = s;
        edges++;
        queue[qt++] = u;
      }
    }
  }
  if (edges != nh) return 0;
  for (int s = 0; s < ns; s++) {
    /* the tree step integrates the solids as ODE's body step does without these */
    dBodyID b = run->solid[s];
    if (dBodyGetFiniteRotationMode(b) || dBodyIsKinematic(b) || dBodyGetLinearDamping(b) != 0 ||
        dBodyGetAngularDamping(b) != 0 || dBodyGetMaxAngularSpeed(b) < dInfinity)
      return 0;
    dMass m;
    dBodyGetMass(run->solid[s], &m);
    run->tree_inv_m[s] = 1.0 / m.mass;
    if (mat3_inverse(m.I, 4, run->tree_inv_Ib[s])) return 0;
  }
  int max_rows = 6 * nh + 3 * TREE_CONTACTS;
  run->tree = sim_tree_create(ns, parent, max_rows);
  run->tree_rows = calloc((size_t)max_rows, sizeof *run->tree_rows);
  run->tree_lambda = calloc((size_t)max_rows, sizeof *run->tree_lambda);
  run->tree_owner = calloc((size_t)max_rows, sizeof *run->tree_owner);
  if (!run->tree || !run->tree_rows || !run->tree_lambda || !run->tree_owner) {
    sim_run_tree_free(run);
    return 0;
  }
  run->tree_max_rows = max_rows;
  run->tree_on = 1;
  sim_run_tree_hinges(run, 0);
  return 1;
}

static SimTreeRow *new_row(SimRun *run, int *n, int a, int b, int kind, int who, int k) {
  if (*n >= run->tree_max_rows) return NULL;
  SimTreeRow *r = &run->tree_rows[*n];
  memset(r, 0, sizeof *r);
  r->body[0] = a;
  r->body[1] = b;
  r->cfm = dWorldGetCFM(run->world);
  r->lo = -INFINITY;
  r->hi = INFINITY;
  r->findex = -1;
  run->tree_owner[*n][0] = kind;
  run->tree_owner[*n][1] = who;
  run->tree_owner[*n][2] = k;
  (*n)++;
  return r;
}

/* a hinge's rows as ODE's hinge builds them: the ball (3), two across the axis, and its motor
 * or stop; -1 when a row is of a kind the tree leaves to ODE */
static int hinge_rows(SimRun *run, int ji, int *n, double rh) {
  const SimJoint *jd = &run->rv->joint[ji];
  dJointID id = run->joint[ji];
  dBodyID b1 = run->body[jd->child], b2 = run->body[jd->parent];
  int s1 = run->group[jd->child], s2 = run->group[jd->parent];
  double erp = dWorldGetERP(run->world), k = rh * erp;
  dVector3 A1, A2, ax1;
  dJointGetHingeAnchor(id, A1);
  dJointGetHingeAnchor2(id, A2);
  dJointGetHingeAxis(id, ax1);
  const dReal *p1 = dBodyGetPosition(b1), *p2 = dBodyGetPosition(b2), *R2 = dBodyGetRotation(b2);
  double a1[3], a2[3];
  for (int q = 0; q < 3; q++) a1[q] = A1[q] - p1[q], a2[q] = A2[q] - p2[q];
  for (int q = 0; q < 3; q++) {
    SimTreeRow *r = new_row(run, n, s1, s2, OWN_HINGE, ji, q);
    if (!r) return -1;
    double e[3] = {0, 0, 0};
    e[q] = 1;
    /* J1 = [e, a1 x e], J2 = [-e, -(a2 x e)] */
    r->J[0][q] = 1;
    vec3_cross(a1, e, r->J[0] + 3);
    r->J[1][q] = -1;
    double t[3];
    vec3_cross(a2, e, t);
    for (int c = 0; c < 3; c++) r->J[1][3 + c] = -t[c];
    r->c = k * (A2[q] - A1[q]);
  }
  dVector3 pp, qq, ax2;
  dPlaneSpace(ax1, pp, qq);
  for (int c = 0; c < 3; c++)
    ax2[c] = R2[4 * c] * run->tree_axis2[ji][0] + R2[4 * c + 1] * run->tree_axis2[ji][1] +
             R2[4 * c + 2] * run->tree_axis2[ji][2];
  double bb[3], a1v[3] = {ax1[0], ax1[1], ax1[2]}, a2v[3] = {ax2[0], ax2[1], ax2[2]};
  vec3_cross(a1v, a2v, bb);
  for (int q = 0; q < 2; q++) {
    const dReal *d = q ? qq : pp;
    SimTreeRow *r = new_row(run, n, s1, s2, OWN_HINGE, ji, 3 + q);
    if (!r) return -1;
    for (int c = 0; c < 3; c++) r->J[0][3 + c] = d[c], r->J[1][3 + c] = -d[c];
    r->c = k * (bb[0] * d[0] + bb[1] * d[1] + bb[2] * d[2]);
  }
  /* the motor and the stops (ODE's limot) */
  double fmax = dJointGetHingeParam(id, dParamFMax), vel = dJointGetHingeParam(id, dParamVel);
  double lostop = dJointGetHingeParam(id, dParamLoStop), histop = dJointGetHingeParam(id, dParamHiStop);
  int limit = 0;
  double limit_err = 0;
  if ((lostop >= -M_PI || histop <= M_PI) && lostop <= histop) {
    double ang = dJointGetHingeAngle(id);
    if (ang <= lostop) limit = 1, limit_err = ang - lostop;
    else if (ang >= histop) limit = 2, limit_err = ang - histop;
  }
  int powered = fmax > 0;
  if (!powered && !limit) return 0;
  if (limit && lostop == histop) powered = 0;
  if (powered && limit) return -1; /* ODE adds a fudge torque there: left to ODE */
  SimTreeRow *r = new_row(run, n, s1, s2, OWN_HINGE, ji, 5);
  if (!r) return -1;
  r->hold = run->tree_hinge_hold[ji];
  r->guess = run->tree_hinge_guess[ji];
  for (int c = 0; c < 3; c++) r->J[0][3 + c] = ax1[c], r->J[1][3 + c] = -ax1[c];
  if (powered) {
    r->cfm = dJointGetHingeParam(id, dParamCFM);
    r->c = vel;
    r->lo = -fmax;
    r->hi = fmax;
  }
  if (limit) {
    if (dJointGetHingeParam(id, dParamBounce) > 0) return -1;
    r->c = -rh * dJointGetHingeParam(id, dParamStopERP) * limit_err;
    r->cfm = dJointGetHingeParam(id, dParamStopCFM);
    if (lostop != histop) {
      if (limit == 1) r->lo = 0;
      else r->hi = 0;
    }
  }
  return 0;
}

/* a contact joint's rows as ODE's contact joint builds them, on model body b, owned by (kind,
 * who), started from the last solve of the contact with key; -1 for modes left to ODE */
static int contact_rows(SimRun *run, const dContact *c, int b, int kind, int who, long long key,
                        int *n, double rh) {
  int mode = c->surface.mode;
  const int ok = dContactApprox1 | dContactSoftERP | dContactSoftCFM | dContactFDir1 |
                 dContactSlip1 | dContactSlip2 | dContactMu2 | dContactMotion1 | dContactMotion2;
  if (mode & ~ok) return -1;
  int s = run->group[b];
  const dReal *p = dBodyGetPosition(run->body[b]);
  double c1[3] = {c->geom.pos[0] - p[0], c->geom.pos[1] - p[1], c->geom.pos[2] - p[2]};
  double nrm[3] = {c->geom.normal[0], c->geom.normal[1], c->geom.normal[2]};
  double erp = (mode & dContactSoftERP) ? c->surface.soft_erp : dWorldGetERP(run->world);
  double depth = c->geom.depth - dWorldGetContactSurfaceLayer(run->world);
  if (depth < 0) depth = 0;
  double push = rh * erp * depth, maxvel = dWorldGetContactMaxCorrectingVel(run->world);
  int r0 = *n, prev = -1;
  for (int i = 0; i < run->tree_prev_n && prev < 0; i++)
    if (run->tree_prev_key[i] == key) prev = i;
  SimTreeRow *r = new_row(run, n, s, -1, kind, who, 0);
  if (!r) return -1;
  if (prev >= 0) r->hold = run->tree_prev_hold[prev][0], r->guess = run->tree_prev_guess[prev][0];
  for (int q = 0; q < 3; q++) r->J[0][q] = nrm[q];
  vec3_cross(c1, nrm, r->J[0] + 3);
  r->c = push > maxvel ? maxvel : push;
  if (mode & dContactSoftCFM) r->cfm = c->surface.soft_cfm;
  r->lo = 0;
  if (!(c->surface.mu > 0)) return 0;
  dVector3 t1, t2, nn = {nrm[0], nrm[1], nrm[2], 0};
  if (mode & dContactFDir1) {
    for (int q = 0; q < 3; q++) t1[q] = c->fdir1[q];
    dCalcVectorCross3(t2, nn, t1);
  } else {
    dPlaneSpace(nn, t1, t2);
  }
  double mu2 = (mode & dContactMu2) ? c->surface.mu2 : c->surface.mu;
  for (int k = 1; k <= 2; k++) {
    double mu = k == 1 ? c->surface.mu : mu2;
    if (!(mu > 0)) continue;
    const dReal *t = k == 1 ? t1 : t2;
    r = new_row(run, n, s, -1, kind, who, k);
    if (!r) return -1;
    double tv[3] = {t[0], t[1], t[2]};
    for (int q = 0; q < 3; q++) r->J[0][q] = tv[q];
    vec3_cross(c1, tv, r->J[0] + 3);
    if (mode & (k == 1 ? dContactMotion1 : dContactMotion2))
      r->c = k == 1 ? c->surface.motion1 : c->surface.motion2;
    if (mode & (k == 1 ? dContactSlip1 : dContactSlip2))
      r->cfm = k == 1 ? c->surface.slip1 : c->surface.slip2;
    r->lo = -mu;
    r->hi = mu;
    if (prev >= 0) r->hold = run->tree_prev_hold[prev][k], r->guess = run->tree_prev_guess[prev][k];
    if (mode & (k == 1 ? dContactApprox1_1 : dContactApprox1_2)) r->findex = r0;
  }
  return 0;
}

/* an unbounded contact's three rows (ODE's double-ball joints of run_contacts.c) */
static int contact_free_rows(SimRun *run, int ci, int *n, double rh) {
  int b = run->contact_body[ci], s = run->group[b];
  const dReal *p = dBodyGetPosition(run->body[b]);
  const dReal *cp = run->contact_spec[ci].geom.pos;
  double c1[3] = {cp[0] - p[0], cp[1] - p[1], cp[2] - p[2]};
  for (int k = 0; k < 3; k++) {
    SimTreeRow *r = new_row(run, n, s, -1, OWN_ROW, ci, k);
    if (!r) return -1;
    const double *d = run->contact_row_dir[ci][k];
    for (int q = 0; q < 3; q++) r->J[0][q] = d[q];
    vec3_cross(c1, d, r->J[0] + 3);
    r->c = rh * run->contact_row_erp[ci][k] * run->contact_row_push[ci][k];
    r->cfm = run->contact_row_cfm[ci][k];
  }
  return 0;
}

static void add_fb(dJointFeedback *fb, int slot, const double J[6], double l) {
  dReal *f = slot ? fb->f2 : fb->f1, *t = slot ? fb->t2 : fb->t1;
  vec2_add_scaled(f, l, J, 3);
  vec2_add_scaled(t, l, J + 3, 3);
}

int sim_run_tree_step(SimRun *run, double h) {
  const SimRover *rv = run->rv;
  double rh = 1.0 / h;
  int n = 0;
  for (int i = 0; i < rv->njoint; i++)
    if (run->joint[i] && hinge_rows(run, i, &n, rh)) return -1;
  for (int ci = 0; ci < run->ncontact; ci++) {
    int rc = run->contact_rows[ci]
                 ? contact_free_rows(run, ci, &n, rh)
                 : contact_rows(run, &run->contact_spec[ci], run->contact_body[ci], OWN_CONTACT,
                                ci, run->contact_key[ci], &n, rh);
    if (rc) return -1;
  }
  for (int w = 0; w < rv->nwheel; w++) /* soft soil: the wheel's shear and support rows */
    if (run->wjoint[w] &&
        contact_rows(run, &run->wspec[w], rv->wheel[w].body, OWN_SOIL, w, -1 - (long long)w, &n, rh))
      return -1;
  /* per solid: inverse mass and world inverse inertia, v / h + M^-1 f with gravity and ODE's
   * implicit gyroscopic torque (Lacoursiere 2006) */
  dVector3 g;
  dWorldGetGravity(run->world, g);
  double inv_I[SIM_MAX_BODIES][9], vh[SIM_MAX_BODIES][6];
  double fu[SIM_MAX_BODIES][3], tu[SIM_MAX_BODIES][3], tau0[SIM_MAX_BODIES][3]; /* forces as
   * applied, and the gyroscopic torque [N, N m] */
  for (int s = 0; s < run->nsolid; s++) {
    dBodyID b = run->solid[s];
    const dReal *R = dBodyGetRotation(b), *v = dBodyGetLinearVel(b), *w = dBodyGetAngularVel(b);
    const dReal *F = dBodyGetForce(b), *T = dBodyGetTorque(b);
    double tmp[9], *iI = inv_I[s];
    const double *ib = run->tree_inv_Ib[s];
    /* R Ib^-1 R^T */
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        tmp[3 * i + j] = ib[3 * i] * R[4 * j] + ib[3 * i + 1] * R[4 * j + 1] + ib[3 * i + 2] * R[4 * j + 2];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        iI[3 * i + j] = R[4 * i] * tmp[j] + R[4 * i + 1] * tmp[3 + j] + R[4 * i + 2] * tmp[6 + j];
    double f[3], t[3];
    double m = 1.0 / run->tree_inv_m[s];
    for (int q = 0; q < 3; q++) {
      f[q] = F[q] + (dBodyGetGravityMode(b) ? m * g[q] : 0), t[q] = T[q];
      fu[s][q] = F[q], tu[s][q] = T[q], tau0[s][q] = 0;
    }
    if (dBodyGetGyroscopicMode(b)) {
      dMass ms;
      dBodyGetMass(b, &ms);
      double I[9], L[3], It[9], itInv[9];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          tmp[3 * i + j] = ms.I[4 * i] * R[4 * j] + ms.I[4 * i + 1] * R[4 * j + 1] + ms.I[4 * i + 2] * R[4 * j + 2];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          I[3 * i + j] = R[4 * i] * tmp[j] + R[4 * i + 1] * tmp[3 + j] + R[4 * i + 2] * tmp[6 + j];
      for (int i = 0; i < 3; i++) L[i] = I[3 * i] * w[0] + I[3 * i + 1] * w[1] + I[3 * i + 2] * w[2];
      /* Itilde = I + h (-[L x]) */
      double cm[9] = {0, L[2], -L[1], -L[2], 0, L[0], L[1], -L[0], 0};
      for (int i = 0; i < 9; i++) It[i] = cm[i] * h + I[i];
      for (int i = 0; i < 3; i++) L[i] *= rh;
      if (mat3_inverse(It, 3, itInv) == 0) {
        double M[9];
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++)
            M[3 * i + j] = I[3 * i] * itInv[j] + I[3 * i + 1] * itInv[3 + j] + I[3 * i + 2] * itInv[6 + j];
        M[0] -= 1, M[4] -= 1, M[8] -= 1;
        for (int i = 0; i < 3; i++) {
          tau0[s][i] = M[3 * i] * L[0] + M[3 * i + 1] * L[1] + M[3 * i + 2] * L[2];
          t[i] += tau0[s][i];
        }
      }
    }
    double im = run->tree_inv_m[s];
    for (int q = 0; q < 3; q++) {
      vh[s][q] = f[q] * im + v[q] * rh;
      vh[s][3 + q] = iI[3 * q] * t[0] + iI[3 * q + 1] * t[1] + iI[3 * q + 2] * t[2] + w[q] * rh;
    }
  }
  if (sim_tree_solve(run->tree, run->tree_rows, n, run->tree_inv_m, (const double(*)[9])inv_I,
                     (const double(*)[6])vh, h, run->tree_lambda))
    return -1;
  {
    int fr, guess = sim_tree_last_guess(run->tree);
    sim_tree_last(run->tree, NULL, NULL, &fr);
    run->tree_frozen += fr;
    if (guess >= 0) run->tree_guess[!guess]++;
  }
  /* the bounded rows' ends, for the next solve's start */
  int np = 0;
  for (int i = 0; i < n; i++) {
    int kind = run->tree_owner[i][0], who = run->tree_owner[i][1], k = run->tree_owner[i][2];
    if (kind == OWN_HINGE && k == 5) {
      run->tree_hinge_hold[who] = sim_tree_row_hold(run->tree, i);
      run->tree_hinge_guess[who] = run->tree_lambda[i];
    } else if (kind == OWN_CONTACT || kind == OWN_SOIL) {
      long long key = kind == OWN_SOIL ? -1 - (long long)who : run->contact_key[who];
      if (k == 0 && np < TREE_CONTACTS) {
        run->tree_prev_key[np] = key;
        memset(run->tree_prev_hold[np], 0, sizeof run->tree_prev_hold[np]);
        memset(run->tree_prev_guess[np], 0, sizeof run->tree_prev_guess[np]);
        np++;
      }
      if (np > 0 && run->tree_prev_key[np - 1] == key) {
        run->tree_prev_hold[np - 1][k] = sim_tree_row_hold(run->tree, i);
        run->tree_prev_guess[np - 1][k] = run->tree_lambda[i];
      }
    }
  }
  run->tree_prev_n = np;
  /* feedback as ODE gives it (force and torque of the rows on each body), and the forces */
  for (int i = 0; i < rv->njoint; i++)
    if (run->joint[i]) memset(&run->joint_fb[i], 0, sizeof run->joint_fb[i]);
  for (int w = 0; w < rv->nwheel; w++)
    if (run->wjoint[w]) memset(&run->wfb[w], 0, sizeof run->wfb[w]);
  for (int ci = 0; ci < run->ncontact; ci++) {
    memset(&run->contact_fb[ci], 0, sizeof run->contact_fb[ci]);
    memset(run->contact_row_fb[ci], 0, sizeof run->contact_row_fb[ci]);
  }
  const double(*F)[6] = (const double(*)[6])sim_tree_forces(run->tree);
  for (int i = 0; i < n; i++) {
    const SimTreeRow *r = &run->tree_rows[i];
    double l = run->tree_lambda[i];
    int kind = run->tree_owner[i][0], who = run->tree_owner[i][1];
    for (int s = 0; s < 2; s++) {
      if (r->body[s] < 0) continue;
      if (kind == OWN_HINGE) add_fb(&run->joint_fb[who], s, r->J[s], l);
      else if (kind == OWN_CONTACT) add_fb(&run->contact_fb[who], s, r->J[s], l);
      else if (kind == OWN_SOIL) add_fb(&run->wfb[who], s, r->J[s], l);
      else add_fb(&run->contact_row_fb[who][run->tree_owner[i][2]], s, r->J[s], l);
    }
  }
  for (int w = 0; w < rv->nwheel; w++)
    if (run->wjoint[w]) dJointDisable(run->wjoint[w]);
  /* the solids' step as dWorldStep takes it for a body without joints (its island stepper, and
   * its body step without finite rotation, speed cap or damping, which runs leave off), in its
   * order of operations: the forces as accumulated, then gravity and the gyroscopic torque */
  for (int s = 0; s < run->nsolid; s++) {
    dBodyID b = run->solid[s];
    const dReal *v = dBodyGetLinearVel(b), *w = dBodyGetAngularVel(b), *p = dBodyGetPosition(b);
    const double *iI = inv_I[s];
    double f[3], acc[3], lv[3], im = run->tree_inv_m[s], m = 1.0 / im;
    dVector3 av = {0, 0, 0, 0};
    for (int q = 0; q < 3; q++) {
      f[q] = fu[s][q] + F[s][q];
      if (dBodyGetGravityMode(b)) f[q] += m * g[q];
      acc[q] = (tu[s][q] + F[s][3 + q] + tau0[s][q]) * h;
      lv[q] = v[q] + f[q] * (h * im);
    }
    for (int q = 0; q < 3; q++) av[q] = w[q] + (iI[3 * q] * acc[0] + iI[3 * q + 1] * acc[1] + iI[3 * q + 2] * acc[2]);
    dQuaternion q0, dq, q1;
    memcpy(q0, dBodyGetQuaternion(b), sizeof q0);
    dDQfromW(dq, av, q0);
    for (int k = 0; k < 4; k++) q1[k] = q0[k] + h * dq[k];
    dBodySetPosition(b, p[0] + h * lv[0], p[1] + h * lv[1], p[2] + h * lv[2]);
    dBodySetQuaternion(b, q1); /* normalised, as the body step does */
    dBodySetLinearVel(b, lv[0], lv[1], lv[2]);
    dBodySetAngularVel(b, av[0], av[1], av[2]);
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
  }
  return 0;
}
