/* run_world.c - the ODE world of a run: the start transform, the rigid ground, the rover's
 * solids (held joints welded) and joints, the initial state, and the warm-up step that sizes
 * ODE's arenas before the step loop. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "run_internal.h"
#include "vec3.h"

static void mat_mul(const double A[9], const double B[9], double C[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

static void to_dmatrix(const double R[9], dMatrix3 M) {
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) M[4 * i + j] = R[3 * i + j];
    M[4 * i + 3] = 0;
  }
}

/* rotation taking local +z to the unit vector a (ODE cylinders lie along local z) */
static void rot_z_to(const double a[3], double R[9]) {
  double z[3] = {0, 0, 1}, v[3];
  vec3_cross(z, a, v);
  double s = sqrt(vec3_dot(v, v)), c = a[2];
  if (s < 1e-12) {
    double sign = c > 0 ? 1.0 : -1.0;
    double I[9] = {1, 0, 0, 0, sign, 0, 0, 0, sign};
    memcpy(R, I, sizeof I);
    return;
  }
  for (int k = 0; k < 3; k++) v[k] /= s;
  double t = 1 - c;
  R[0] = c + v[0] * v[0] * t;
  R[1] = v[0] * v[1] * t - v[2] * s;
  R[2] = v[0] * v[2] * t + v[1] * s;
  R[3] = v[1] * v[0] * t + v[2] * s;
  R[4] = c + v[1] * v[1] * t;
  R[5] = v[1] * v[2] * t - v[0] * s;
  R[6] = v[2] * v[0] * t - v[1] * s;
  R[7] = v[2] * v[1] * t + v[0] * s;
  R[8] = c + v[2] * v[2] * t;
}

/* nominal (rover file) point to world at the start */
static void place(const SimRun *run, const double p[3], double out[3]) {
  mat3_vec(run->R0, p, out);
  for (int k = 0; k < 3; k++) out[k] += run->t0[k];
}

/* start transform: yaw about z, then the ground's tilt; lifted by start[2] along the normal */
void sim_run_start_transform(SimRun *run) {
  const SimScenario *sc = run->sc;
  double cy = cos(sc->start_yaw_rad), sy = sin(sc->start_yaw_rad);
  double Ryaw[9] = {cy, -sy, 0, sy, cy, 0, 0, 0, 1};
  double Rg[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double x = sc->start[0], y = sc->start[1];
  double pitch = 0;
  if (sc->ground.type == TERRA_GROUND_SLOPE) pitch = sc->ground.slope_rad;
  if (sc->ground.type == TERRA_GROUND_DOWNHILL && x < sc->ground.step_x_m)
    pitch = -sc->ground.slope_rad;
  if (pitch != 0) {
    double ca = cos(pitch), sa = sin(pitch);
    double Rs[9] = {ca, 0, -sa, 0, 1, 0, sa, 0, ca};
    memcpy(Rg, Rs, sizeof Rg);
  }
  mat_mul(Rg, Ryaw, run->R0);
  terra_ground_normal(&sc->ground, x, y, run->up0);
  double h = terra_ground_height(&sc->ground, x, y);
  if (run->hf && sc->relief != SIM_RELIEF_NONE) {
    /* on relief: above the highest ground under the rover's footprint (it drops onto it) */
    const double R = 0.8; /* [m] more than the half-length of the default rovers */
    for (double dx = -R; dx <= R; dx += run->hf->cell_m)
      for (double dy = -R; dy <= R; dy += run->hf->cell_m) {
        double hh = terra_hf_height(run->hf, x + dx, y + dy) - terra_ground_height(&sc->ground, x + dx, y + dy);
        if (hh + terra_ground_height(&sc->ground, x, y) > h) h = hh + terra_ground_height(&sc->ground, x, y);
      }
  }
  run->t0[0] = x + sc->start[2] * run->up0[0];
  run->t0[1] = y + sc->start[2] * run->up0[1];
  run->t0[2] = h + sc->start[2] * run->up0[2];
}

/* ODE's heightfield samples: local x along world x, local z along world -y, heights along
 * local y (the geom is rotated so that local y is world z); read live from the grid */
static dReal hf_sample(void *ud, int x, int z) {
  const TerraHeightfield *hf = ud;
  return hf->h[(size_t)(hf->ny - 1 - z) * hf->nx + x];
}

/* the relief, edges or downhill of the ground are in the grid only: the rigid collision
 * surface is then ODE's heightfield over it */
static int ground_needs_grid(const SimScenario *sc) {
  return sc->relief != SIM_RELIEF_NONE || sc->ground.step_edge_m > 0 ||
         sc->ground.type == TERRA_GROUND_DOWNHILL;
}

void sim_run_build_ground(SimRun *run) {
  const TerraGround *g = &run->sc->ground;
  run->nground = 0;
  if (run->hf && ground_needs_grid(run->sc)) {
    const TerraHeightfield *hf = run->hf;
    size_t nn = (size_t)hf->nx * hf->ny;
    double lo = 1e30, hi = -1e30;
    for (size_t k = 0; k < nn; k++) {
      lo = fmin(lo, hf->h[k]);
      hi = fmax(hi, hf->h[k]);
    }
    run->hf_data = dGeomHeightfieldDataCreate();
    double w = (hf->nx - 1) * hf->cell_m, d = (hf->ny - 1) * hf->cell_m;
    dGeomHeightfieldDataBuildCallback(run->hf_data, run->hf, hf_sample, w, d, hf->nx, hf->ny, 1.0,
                                      0.0, 1.0, 0);
    /* deformation moves heights within a wheel's radius or so of where they were */
    dGeomHeightfieldDataSetBounds(run->hf_data, lo - 1.0, hi + 1.0);
    run->hf_top = hi; /* rigid relief does not rise; soft soil rises by its deposits only */
    terra_hf_track_tops(run->hf); /* out of memory: clear_of_grid reads every node instead */
    dGeomID geom = dCreateHeightfield(0, run->hf_data, 1);
    dMatrix3 R = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0};
    dGeomSetRotation(geom, R);
    dGeomSetPosition(geom, hf->x0 + 0.5 * w, hf->y0 + 0.5 * d, 0);
    run->ground[run->nground++] = geom;
    return;
  }
  if (g->type == TERRA_GROUND_SLOPE) {
    run->ground[run->nground++] = dCreatePlane(0, -sin(g->slope_rad), 0, cos(g->slope_rad), 0);
  } else if (g->type == TERRA_GROUND_STEP) {
    /* the lower level is a plane, the upper one a large box whose top is the other level */
    double h = g->step_height_m, L = 400.0, H = 20.0;
    if (h > 0) {
      run->ground[run->nground++] = dCreatePlane(0, 0, 0, 1, 0);
      dGeomID b = dCreateBox(0, L, L, H);
      dGeomSetPosition(b, g->step_x_m + 0.5 * L, 0, h - 0.5 * H);
      run->ground[run->nground++] = b;
    } else {
      run->ground[run->nground++] = dCreatePlane(0, 0, 0, 1, h);
      dGeomID b = dCreateBox(0, L, L, H);
      dGeomSetPosition(b, g->step_x_m - 0.5 * L, 0, -0.5 * H);
      run->ground[run->nground++] = b;
    }
  } else {
    run->ground[run->nground++] = dCreatePlane(0, 0, 0, 1, 0);
  }
}

/* position-held hinges at their nominal target (and fixed joints) weld their two bodies into
 * one solid unless the scenario asks for servos: light brackets between stiff servos are what
 * makes an iterative solver converge slowly, and a held joint at a fixed target moves nothing */
static void weld_groups(SimRun *run) {
  const SimRover *rv = run->rv;
  for (int b = 0; b < rv->nbody; b++) run->group[b] = b;
  for (int i = 0; i < rv->njoint; i++) {
    const SimJoint *j = &rv->joint[i];
    int weld = j->type == SIM_JOINT_FIXED ||
               (!run->sc->servo_held_joints && j->type == SIM_JOINT_HINGE &&
                j->act == SIM_ACT_POSITION && j->act_target_rad == 0.0);
    run->welded[i] = weld;
    if (!weld) continue;
    /* union: relabel the child's group to the parent's */
    int from = run->group[j->child], to = run->group[j->parent];
    if (from == to) continue;
    for (int b = 0; b < rv->nbody; b++)
      if (run->group[b] == from) run->group[b] = to;
  }
  /* compact labels into solid indices, in body order (the chassis' solid is 0) */
  int map[SIM_MAX_BODIES];
  for (int b = 0; b < rv->nbody; b++) map[b] = -1;
  run->nsolid = 0;
  for (int b = 0; b < rv->nbody; b++) {
    int g = run->group[b];
    if (map[g] < 0) map[g] = run->nsolid++;
    run->group[b] = map[g];
  }
}

void sim_run_build_bodies(SimRun *run) {
  const SimRover *rv = run->rv;
  dMatrix3 R;
  to_dmatrix(run->R0, R);
  weld_groups(run);
  for (int s = 0; s < run->nsolid; s++) {
    /* mass properties of the solid, about its CoM, in nominal world axes */
    dMass total;
    dMassSetZero(&total);
    double com[3] = {0, 0, 0}, m = 0;
    for (int i = 0; i < rv->nbody; i++) {
      if (run->group[i] != s) continue;
      const SimBody *b = &rv->body[i];
      dMass mb;
      dMassSetParameters(&mb, b->mass_kg, 0, 0, 0, b->inertia[0], b->inertia[1], b->inertia[2],
                         b->inertia[3], b->inertia[4], b->inertia[5]);
      dMassTranslate(&mb, b->com[0], b->com[1], b->com[2]);
      dMassAdd(&total, &mb);
      for (int k = 0; k < 3; k++) com[k] += b->mass_kg * b->com[k];
      m += b->mass_kg;
    }
    for (int k = 0; k < 3; k++) com[k] /= m;
    dMassTranslate(&total, -com[0], -com[1], -com[2]);
    /* dMassTranslate leaves round-off in c: the body frame origin is the CoM */
    total.c[0] = total.c[1] = total.c[2] = 0;
    dBodyID id = dBodyCreate(run->world);
    double p[3];
    place(run, com, p);
    dBodySetPosition(id, p[0], p[1], p[2]);
    dBodySetRotation(id, R);
    dBodySetMass(id, &total);
    dBodySetAutoDisableFlag(id, 0);
    run->solid[s] = id;
    run->solid_mass[s] = m;
    for (int i = 0; i < rv->nbody; i++)
      if (run->group[i] == s) run->body[i] = id;
    /* collision shapes of its bodies, offset from the solid's CoM */
    for (int i = 0; i < rv->nbody; i++) {
      if (run->group[i] != s) continue;
      const SimBody *b = &rv->body[i];
      const SimShape *sh = &b->shape;
      run->geom[i] = NULL;
      if (sh->type == SIM_SHAPE_NONE || !sh->collide) continue;
      dGeomID g = NULL;
      if (sh->type == SIM_SHAPE_BOX) g = dCreateBox(0, sh->size[0], sh->size[1], sh->size[2]);
      else if (sh->type == SIM_SHAPE_CYLINDER) g = dCreateCylinder(0, sh->size[0], sh->size[1]);
      else g = dCreateSphere(0, sh->size[0]);
      dGeomSetBody(g, id);
      dGeomSetOffsetPosition(g, b->ref[0] + sh->offset[0] - com[0],
                             b->ref[1] + sh->offset[1] - com[1],
                             b->ref[2] + sh->offset[2] - com[2]);
      if (sh->type == SIM_SHAPE_CYLINDER) {
        double Rc[9];
        dMatrix3 M;
        rot_z_to(sh->axis, Rc);
        to_dmatrix(Rc, M);
        dGeomSetOffsetRotation(g, M);
      }
      run->geom[i] = g;
    }
  }
}

void sim_run_build_joints(SimRun *run) {
  const SimRover *rv = run->rv;
  double h = run->dt;
  for (int i = 0; i < rv->njoint; i++) {
    const SimJoint *j = &rv->joint[i];
    run->joint[i] = NULL;
    if (run->welded[i]) continue;
    dBodyID child = run->body[j->child], parent = run->body[j->parent];
    double a[3], ax[3];
    place(run, j->anchor, a);
    mat3_vec(run->R0, j->axis, ax);
    dJointID id = NULL;
    if (j->type == SIM_JOINT_HINGE) {
      id = dJointCreateHinge(run->world, 0);
      dJointAttach(id, child, parent);
      dJointSetHingeAnchor(id, a[0], a[1], a[2]);
      dJointSetHingeAxis(id, ax[0], ax[1], ax[2]);
      if (j->passive && run->opt.lock_passive) {
        dJointSetHingeParam(id, dParamLoStop, 0);
        dJointSetHingeParam(id, dParamHiStop, 0);
      } else if (j->has_limits) {
        dJointSetHingeParam(id, dParamLoStop, j->lo_rad);
        dJointSetHingeParam(id, dParamHiStop, j->hi_rad);
        if (j->stop_stiffness > 0) {
          /* a spring-damper stop: ERP = h k / (h k + c), CFM = 1 / (h k + c) (ODE manual) */
          double hk = h * j->stop_stiffness, c = j->stop_damping;
          dJointSetHingeParam(id, dParamStopERP, hk / (hk + c));
          dJointSetHingeParam(id, dParamStopCFM, 1.0 / (hk + c));
        }
      }
    } else if (j->type == SIM_JOINT_BALL) {
      id = dJointCreateBall(run->world, 0);
      dJointAttach(id, child, parent);
      dJointSetBallAnchor(id, a[0], a[1], a[2]);
    } else {
      id = dJointCreateFixed(run->world, 0);
      dJointAttach(id, child, parent);
      dJointSetFixed(id);
    }
    dJointSetFeedback(id, &run->joint_fb[i]);
    run->joint[i] = id;
  }
}

/* world axis of a hinge now */
void sim_run_hinge_axis(const SimRun *run, int ji, double ax[3]) {
  dVector3 a;
  dJointGetHingeAxis(run->joint[ji], a);
  ax[0] = a[0];
  ax[1] = a[1];
  ax[2] = a[2];
}

void sim_run_set_gravity(SimRun *run, const double g[3]) {
  dWorldSetGravity(run->world, g[0], g[1], g[2]);
  run->gmag = sqrt(vec3_dot(g, g));
  run->grav[0] = g[0];
  run->grav[1] = g[1];
  run->grav[2] = g[2];
}

/* ODE reports a failed direct LCP solve (d_ERR_LCP, "LCP internal error") through its
 * process-wide message hook, which has no user data: the step under way on this thread notes
 * it here. Other messages print as ODE's own handler does. */
static _Thread_local int lcp_failed;
static void ode_message(int num, const char *msg, va_list ap) {
  if (num == d_ERR_LCP) {
    lcp_failed = 1;
    return;
  }
  fprintf(stderr, "ODE Message %d: ", num);
  vfprintf(stderr, msg, ap);
  fputc('\n', stderr);
}

typedef dReal SolidState[SIM_MAX_BODIES][19];

static void save_state(const SimRun *run, SolidState st) {
  for (int i = 0; i < run->nsolid; i++) {
    dBodyID b = run->solid[i];
    memcpy(st[i], dBodyGetPosition(b), 3 * sizeof(dReal));
    memcpy(st[i] + 3, dBodyGetQuaternion(b), 4 * sizeof(dReal));
    memcpy(st[i] + 7, dBodyGetLinearVel(b), 3 * sizeof(dReal));
    memcpy(st[i] + 10, dBodyGetAngularVel(b), 3 * sizeof(dReal));
    memcpy(st[i] + 13, dBodyGetForce(b), 3 * sizeof(dReal));
    memcpy(st[i] + 16, dBodyGetTorque(b), 3 * sizeof(dReal));
  }
}

static void restore_state(SimRun *run, SolidState st) {
  for (int i = 0; i < run->nsolid; i++) {
    dBodyID b = run->solid[i];
    dBodySetPosition(b, st[i][0], st[i][1], st[i][2]);
    dBodySetQuaternion(b, st[i] + 3);
    dBodySetLinearVel(b, st[i][7], st[i][8], st[i][9]);
    dBodySetAngularVel(b, st[i][10], st[i][11], st[i][12]);
    dBodySetForce(b, st[i][13], st[i][14], st[i][15]);
    dBodySetTorque(b, st[i][16], st[i][17], st[i][18]);
  }
}

/* one solve: the direct LCP solver, or QuickStep's iterations. A direct solve that fails (a
 * degenerate set of contact rows, rare: once in step_down's drop) is taken again from the same
 * state, forces included, by QuickStep; metrics count these steps. */
static void solve(SimRun *run, double h, SolidState st) {
  if (!run->sc->solver_direct) {
    dWorldQuickStep(run->world, h);
    return;
  }
  if (run->tree_on) {
    if (sim_run_tree_step(run, h) == 0) {
      run->tree_steps++;
      return;
    }
    /* declined (nothing changed): ODE's solve, with the joints enabled for it */
    run->tree_declined++;
    sim_run_tree_hinges(run, 1);
    for (int w = 0; w < run->rv->nwheel; w++)
      if (run->wjoint[w]) dJointEnable(run->wjoint[w]);
    sim_run_contact_ode_joints(run);
  }
  dMessageFunction *old = dGetMessageHandler();
  dSetMessageHandler(ode_message);
  lcp_failed = 0;
  dWorldStep(run->world, h);
  dSetMessageHandler(old);
  if (lcp_failed) {
    restore_state(run, st);
    dWorldQuickStep(run->world, h);
    run->m.solver_fallbacks++;
  }
  if (run->tree_on) {
    sim_run_tree_hinges(run, 0);
    dJointGroupEmpty(run->rigid_group);
  }
}

/* one step of ODE's solver, and the torque each motor row applied. Motor rows and rigid
 * contacts go to it unbounded where they are well within their bounds (run_control.c,
 * run_contacts.c); a step where one ends beyond is taken again with the bounds, until none
 * does (each pass bounds at least one more contact or the motors) */
void sim_run_world_step(SimRun *run, double h) {
  SolidState st;
  save_state(run, st);
  for (;;) {
    sim_run_contact_joints(run);
    solve(run, h, st);
    int contacts = sim_run_contacts_check(run);
    int motors = sim_run_read_motors(run);
    int laws = sim_run_motor_laws(run);
    if (!contacts && !motors && !laws) {
      for (int ci = 0; ci < run->ncontact; ci++)
        if (run->contact_rows[ci]) {
          run->contact_unbounded_steps++;
          break;
        }
      return;
    }
    restore_state(run, st);
    if (motors) sim_run_bound_motors(run);
    if (contacts) run->contact_resolves++;
  }
}

/* ODE sizes its step arenas and threading job lists on the first step. Reserve generously and
 * take that first step here, on a saved state that is then put back, so that the step loop
 * never allocates; the random seed is reset after it. */
void sim_run_warm_up(SimRun *run) {
  dWorldStepReserveInfo policy;
  memset(&policy, 0, sizeof policy);
  policy.struct_size = sizeof policy;
  policy.reserve_factor = 1.5f;
  policy.reserve_minimum = 4u << 20; /* bytes: a rover with hundreds of contacts fits */
  dWorldSetStepMemoryReservationPolicy(run->world, &policy);
  SolidState st;
  save_state(run, st);
  sim_run_collide(run);
  sim_run_world_step(run, run->dt);
  /* the contact groups' arenas too: as many joints as a step may ever create */
  dJointGroupEmpty(run->contact_group);
  dJointGroupEmpty(run->rigid_group);
  dContact c;
  memset(&c, 0, sizeof c);
  for (int i = 0; i < SIM_MAX_CONTACTS; i++) dJointCreateContact(run->world, run->contact_group, &c);
  for (int i = 0; i < SIM_MAX_CONTACTS; i++) {
    dJointCreateContact(run->world, run->rigid_group, &c);
    for (int k = 0; k < 3; k++) dJointCreateDBall(run->world, run->rigid_group);
  }
  dJointGroupEmpty(run->contact_group);
  dJointGroupEmpty(run->rigid_group);
  run->ncontact = 0;
  run->nbounded = 0;
  run->contact_resolves = 0;
  run->contact_unbounded_steps = 0;
  restore_state(run, st);
  for (int i = 0; i < run->nsolid; i++) {
    dBodySetForce(run->solid[i], 0, 0, 0);
    dBodySetTorque(run->solid[i], 0, 0, 0);
  }
  memset(run->wst, 0, sizeof run->wst);
  dRandSetSeed(0);
}

/* the initial state: hinge joints turned from nominal (each turns the solids on its child
 * side about its axis; a joint in a closed loop cannot turn alone and is refused), then the
 * rover moving at the initial speed along its heading, wheels rolling */
int sim_run_initial_state(SimRun *run, char *err, size_t err_size) {
  const SimScenario *sc = run->sc;
  const SimRover *rv = run->rv;
  for (int q = 0; q < sc->ninit_joint; q++) {
    const char *name = sc->init_joint[q].name;
    int ji = -1;
    for (int i = 0; i < rv->njoint; i++)
      if (strcmp(rv->joint[i].name, name) == 0) ji = i;
    if (ji < 0 || rv->joint[ji].type != SIM_JOINT_HINGE) {
      snprintf(err, err_size, "%s: $.initial.joints_deg.%s: expected a hinge joint of rover %s",
               sc->file, name, rv->family);
      return -1;
    }
    if (run->welded[ji]) {
      snprintf(err, err_size, "%s: $.initial.joints_deg.%s: the joint is held at its target "
               "(welded): expected a passive or driven hinge", sc->file, name);
      return -1;
    }
    /* the solids on the child side: reachable from the child without crossing this joint */
    int side[SIM_MAX_BODIES] = {0}, stack[SIM_MAX_BODIES], top = 0;
    int cs = run->group[rv->joint[ji].child], ps = run->group[rv->joint[ji].parent];
    side[cs] = 1;
    stack[top++] = cs;
    while (top > 0) {
      int a = stack[--top];
      for (int i = 0; i < rv->njoint; i++) {
        if (i == ji || run->welded[i]) continue;
        int u = run->group[rv->joint[i].child], v = run->group[rv->joint[i].parent];
        int nb = u == a ? v : (v == a ? u : -1);
        if (nb >= 0 && !side[nb]) {
          side[nb] = 1;
          stack[top++] = nb;
        }
      }
    }
    if (side[ps]) {
      snprintf(err, err_size, "%s: $.initial.joints_deg.%s: the joint is in a closed loop "
               "(its child side reaches its parent through other joints): expected a joint "
               "whose angle can be set alone", sc->file, name);
      return -1;
    }
    dJointID id = run->joint[ji];
    dVector3 anc, ax;
    dJointGetHingeAnchor(id, anc);
    dJointGetHingeAxis(id, ax);
    /* the hinge angle is child relative to parent about the axis: turn the child side */
    dMatrix3 Rq;
    dRFromAxisAndAngle(Rq, ax[0], ax[1], ax[2], sc->init_joint[q].angle_rad);
    for (int si = 0; si < run->nsolid; si++) {
      if (!side[si]) continue;
      dBodyID b = run->solid[si];
      const dReal *p = dBodyGetPosition(b);
      dVector3 d = {p[0] - anc[0], p[1] - anc[1], p[2] - anc[2], 0}, dr;
      dMultiply0_331(dr, Rq, d);
      dBodySetPosition(b, anc[0] + dr[0], anc[1] + dr[1], anc[2] + dr[2]);
      dMatrix3 Rn;
      dMultiply0_333(Rn, Rq, dBodyGetRotation(b));
      dBodySetRotation(b, Rn);
    }
  }
  if (sc->ninit_joint > 0) {
    /* turned joints may have pushed a wheel into the ground: lift the rover by the deepest
     * such penetration (of the geoms' boxes below the ground under their centres) */
    double lift = 0;
    for (int b = 0; b < rv->nbody; b++) {
      if (!run->geom[b]) continue;
      dReal box[6];
      dGeomGetAABB(run->geom[b], box);
      double x = 0.5 * (box[0] + box[1]), y = 0.5 * (box[2] + box[3]);
      double g = run->hf ? terra_hf_height(run->hf, x, y) : terra_ground_height(&sc->ground, x, y);
      if (g - box[4] > lift) lift = g - box[4];
    }
    if (lift > 0)
      for (int si = 0; si < run->nsolid; si++) {
        const dReal *p = dBodyGetPosition(run->solid[si]);
        dBodySetPosition(run->solid[si], p[0], p[1], p[2] + lift + 0.002);
      }
  }
  if (sc->init_speed_m_s > 0) {
    double v = sc->init_speed_m_s;
    for (int si = 0; si < run->nsolid; si++)
      dBodySetLinearVel(run->solid[si], v * run->heading[0], v * run->heading[1],
                        v * run->heading[2]);
    for (int w = 0; w < rv->nwheel; w++) {
      double ax[3];
      sim_run_hinge_axis(run, rv->wheel[w].joint, ax);
      double om = v / rv->wheel[w].radius_m;
      dBodySetAngularVel(run->body[rv->wheel[w].body], om * ax[0], om * ax[1], om * ax[2]);
    }
  }
  return 0;
}
