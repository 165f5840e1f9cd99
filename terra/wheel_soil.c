/* wheel_soil.c - slices, entry angles, slip, soil state, and the rut a wheel leaves. */
#include "wheel_soil.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* the travel sense turns only after the wheel has moved this far against it, so that a wheel
 * at rest, or jittering, keeps its front (where the virgin soil is) */
#define TURN_DISTANCE_CELLS 1.0
#define V_EPS 5e-3   /* [m/s] slip and slip angle are regularised below this speed */
#define V_DIG 1e-2   /* [m/s] slip-sinkage fades out below this travel speed */
#define V_STICK 5e-3 /* [m/s] below this the shear follows the shear displacement */
#define STICK_TAU 0.2 /* [s] */
#define V_ROLL 1e-2  /* [m/s] the stress distribution of a rolling wheel fades to that of a
                        wheel at rest below this forward speed (of the centre or the rim) */
#define BERM_CELLS 4 /* the berm spreads over this many cells ahead of the entry */
#define THETA_MAX (80.0 * M_PI / 180.0) /* entry angles beyond are a buried wheel */

static double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static void cross3(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
static int normalize(double v[3]) {
  double l = sqrt(dot3(v, v));
  if (!(l > 1e-12)) return -1;
  for (int k = 0; k < 3; k++) v[k] /= l;
  return 0;
}

/* depth of the rim point at angle th (cosine ct, sine st) below the terrain, along the normal
 * (> 0: in the soil) */
static double gap(const TerraHeightfield *hf, const double ck[3], const double n[3],
                  const double d[3], double r, double ct, double st) {
  double p[3];
  for (int k = 0; k < 3; k++) p[k] = ck[k] - r * ct * n[k] + r * st * d[k];
  return (terra_hf_height(hf, p[0], p[1]) - p[2]) * n[2];
}

/* the surface height under the slice's lowest point, along n above that point (<= 0 when the
 * wheel is clear of it) */
static double gap_surface(const TerraHeightfield *hf, const double ck[3], const double n[3],
                          double r) {
  double zero[3] = {0, 0, 0};
  return gap(hf, ck, n, zero, r, 1, 0);
}

/* entry angle where the rim meets the surface ahead. The rim is compared with the terrain
 * ahead of the nodes this wheel deforms (theta >= th_min); a shallower entry is found by
 * extending the local surface, as z = gap(th) + r (1 - cos th) holds exactly on a plane.
 * Iterates on cos(theta), so that only the answer needs an arc cosine. */
static double entry_angle(const TerraHeightfield *hf, const double ck[3], const double n[3],
                          const double d[3], double r, double th_min, double guess, int *buried) {
  double cmax = cos(th_min), cmin = cos(THETA_MAX);
  double c = guess > th_min ? cos(guess) : cmax, c1 = 2;
  for (int it = 0; it < 4; it++) {
    double z = gap(hf, ck, n, d, r, c, sqrt(fmax(0.0, 1 - c * c))) + r * (1 - c);
    if (!(z > 0)) return 0;
    double next = 1 - z / r;
    if (next < cmin) {
      *buried = 1;
      return THETA_MAX;
    }
    if (fabs(next - c1) < 1e-9) { /* cos: 1e-9 is ~0.15 um of rim at r = 0.15 m */
      c1 = next;
      break;
    }
    c1 = next;
    c = c1 < cmax ? c1 : cmax;
  }
  return acos(c1);
}

/* the normal of the surface the wheel is about to roll onto: from the terrain just ahead of
 * its entry point, without the soil deposited in rims and berms, so that neither its own rut
 * behind, nor the berm it pushes, tilts the frame the stresses are computed in */
static int surface_normal(const TerraHeightfield *hf, const TerraWheelIn *in,
                          const TerraWheelState *st, double n[3]) {
  double up[3] = {0, 0, 1}, fh[3];
  cross3(in->axle, up, fh);
  if (normalize(fh)) return -1;
  double ah[3] = {-fh[1], fh[0], 0}; /* horizontal lateral: up x forward */
  int dir = st->dir ? st->dir : (in->omega < 0 ? -1 : 1);
  double r = in->r_m, hb = 0.25 * in->b_m > 2 * hf->cell_m ? 0.25 * in->b_m : 2 * hf->cell_m;
  /* the surface just ahead of where the wheel enters it */
  double e = 0.25 * r > 2 * hf->cell_m ? 0.25 * r : 2 * hf->cell_m;
  double xe = r * sin(st->theta1[0] > 0.1 ? st->theta1[0] : 0.1) + e;
  double px = in->c[0] + dir * xe * fh[0], py = in->c[1] + dir * xe * fh[1];
  double hf1 = terra_hf_height_undeposited(hf, px + e * fh[0], py + e * fh[1]);
  double hb1 = terra_hf_height_undeposited(hf, px - e * fh[0], py - e * fh[1]);
  double hl = terra_hf_height_undeposited(hf, px + hb * ah[0], py + hb * ah[1]);
  double hr = terra_hf_height_undeposited(hf, px - hb * ah[0], py - hb * ah[1]);
  double gx = (hf1 - hb1) / (2 * e), gy = (hl - hr) / (2 * hb); /* slopes along fh and ah */
  for (int k = 0; k < 3; k++) n[k] = up[k] - gx * fh[k] - gy * ah[k];
  return normalize(n);
}

/* the wheel on the terrain this step: its frame, its motion and what every slice shares */
typedef struct WheelPatch {
  int ns;              /* slices */
  double r, b, ds;     /* radius, width, slice width [m] */
  double a[3];         /* the axle */
  double n[3];         /* normal of the surface ahead */
  double f[3];         /* heading, a x n */
  int dir;             /* travel sense along f: +1 / -1 */
  double d[3], ap[3];  /* travel direction dir f, lateral n x d */
  double travel;       /* distance rolled along d since the last step [m] */
  double vx, vy, rw;   /* centre speed along d and ap, rim speed along d [m/s] */
  double den, denx;    /* the regularised denominators of the slip and the slip angle */
  double slip, tan_beta;
  double dig;          /* the slip the slip-sinkage law sees */
  double rolling;      /* 1 rolling .. 0 at rest */
  double th_min;       /* the shallowest entry angle read from the nodes ahead [rad] */
} WheelPatch;

/* the slice resultants summed over the patch */
typedef struct PatchSums {
  double T, dT, Fy, dFy, cap, fz, fx, rs_sum, kz;
  double cap_soil[TERRA_MAX_SOILS]; /* the shear capacity on each soil of the patch */
  unsigned soils_touched;
} PatchSums;

/* the last slice evaluated: neighbouring slices on even ground see the same inputs */
typedef struct SliceMemo {
  TerraSliceIn in;
  TerraSliceOut out;
  const TerraSoilTableEntry *se;
  int ok, rc;
} SliceMemo;

/* geometry of the patch: the surface normal, the heading and the travel sense (which turns
 * once the wheel has gone a cell's length the other way). returns -1 when the wheel cannot
 * roll (axle vertical: it lies flat) */
static int patch_frame(const TerraHeightfield *hf, const TerraWheelIn *in, TerraWheelState *st,
                       WheelPatch *w, TerraWheelOut *out) {
  w->r = in->r_m;
  w->b = in->b_m;
  w->ns = in->nslice < 1 ? 1 : (in->nslice > TERRA_MAX_SLICES ? TERRA_MAX_SLICES : in->nslice);
  for (int k = 0; k < 3; k++) w->a[k] = in->axle[k];
  if (surface_normal(hf, in, st, w->n)) return -1;
  cross3(w->a, w->n, w->f);
  if (normalize(w->f)) return -1;
  if (st->dir == 0) st->dir = in->omega < 0 ? -1 : 1;
  if (st->has_last) {
    double dc[3] = {in->c[0] - st->last_c[0], in->c[1] - st->last_c[1], in->c[2] - st->last_c[2]};
    double along = st->dir * dot3(dc, w->f);
    st->back_m = along < 0 ? st->back_m - along : fmax(0.0, st->back_m - along);
    if (st->back_m > TURN_DISTANCE_CELLS * hf->cell_m) {
      st->dir = -st->dir;
      st->back_m = 0;
    }
  }
  w->dir = st->dir;
  for (int k = 0; k < 3; k++) w->d[k] = w->dir * w->f[k];
  cross3(w->n, w->d, w->ap);
  memcpy(out->n, w->n, sizeof out->n);
  memcpy(out->d, w->d, sizeof out->d);
  memcpy(out->a, w->ap, sizeof out->a);
  return 0;
}

/* geometry of the patch: how far the wheel rolled since the last step, the pressed-surface
 * references and the shear displacement carried along with it */
static void patch_travel(const TerraHeightfield *hf, const TerraWheelIn *in, TerraWheelState *st,
                         WheelPatch *w) {
  const double *n = w->n;
  w->travel = 0;
  if (st->has_last) {
    double dc[3] = {in->c[0] - st->last_c[0], in->c[1] - st->last_c[1], in->c[2] - st->last_c[2]};
    w->travel = fabs(dot3(dc, w->d));
    /* the pressed-surface references follow the local plane to where the wheel is now, so that
     * going down a slope is not taken for the ground falling away */
    double nz = n[2] > 0.2 ? n[2] : 0.2, dz = -(n[0] * dc[0] + n[1] * dc[1]) / nz;
    for (int k = 0; k < w->ns; k++) st->surf[k] += dz;
  }
  /* the shear displacement under the patch: the rim's slip velocity along the heading f and
   * the lateral velocity along the axle, over the last step; refreshed as the wheel rolls */
  double vfw = dot3(in->v, w->f), va = dot3(in->v, w->a);
  double uf = w->r * in->omega - vfw;
  double Lc = w->r * fmax(st->theta1[0], 0.1) + hf->cell_m;
  double keep = fmax(0.0, 1.0 - w->travel / Lc);
  if (in->dt_s > 0) {
    st->shear_j[0] = st->shear_j[0] * keep + uf * in->dt_s;
    st->shear_j[1] = st->shear_j[1] * keep + va * in->dt_s;
  }
  memcpy(st->last_c, in->c, sizeof st->last_c);
  st->has_last = 1;
}

/* geometry of the patch: slip and slip angle in the front frame, the slip the slip-sinkage
 * law sees, how far the wheel is from rest */
static void patch_slip(const TerraHeightfield *hf, const TerraWheelIn *in, TerraWheelState *st,
                       WheelPatch *w, TerraWheelOut *out) {
  double r = w->r;
  w->vx = dot3(in->v, w->d);
  w->vy = dot3(in->v, w->ap);
  w->rw = r * w->dir * in->omega;
  double vx = w->vx, rw = w->rw;
  w->den = fmax(fmax(fabs(rw), fabs(vx)), V_EPS);
  double s = (rw - vx) / w->den;
  if (s > 1) s = 1;
  if (s < -1) s = -1;
  w->denx = fmax(fabs(vx), V_EPS);
  w->slip = s;
  w->tan_beta = w->vy / w->denx;
  out->slip = s;
  out->tan_beta = w->tan_beta;
  /* slip-sinkage is reached by digging: the slip it sees relaxes toward the slip (faded out
   * at rest) while the rim sweeps about one contact length of soil */
  double dig_target = s * fmin(1.0, fmax(fabs(rw), fabs(vx)) / V_DIG);
  double contact_len = r * fmax(st->theta1[0], 0.1) + hf->cell_m;
  double sweep = fmin(1.0, fabs(rw) * (in->dt_s > 0 ? in->dt_s : 0) / contact_len);
  st->dig_slip += (dig_target - st->dig_slip) * sweep;
  w->dig = st->dig_slip;
  w->rolling = fmin(1.0, fmax(0.0, fmax(vx, rw)) / V_ROLL);
  w->ds = w->b / w->ns;
  w->th_min = fmin(asin(fmin(0.99, 1.5 * M_SQRT2 * hf->cell_m / r)), 0.5 * THETA_MAX);
}

/* geometry of the patch under slice k (centre ck): the entry angle, from the terrain ahead
 * and the surface the slice is pressed into. Where the surface ahead falls away (the wheel
 * reaching a rut or a pit) the soil under the wheel still carries it until it has rolled a
 * contact length on: the reference falls with the travel, not at once. Where it rises, the
 * wheel meets it at once. Updates the slice's reference and entry angle in st. */
static double slice_entry(const TerraHeightfield *hf, TerraWheelState *st, const WheelPatch *w,
                          int k, const double ck[3], int *buried) {
  double r = w->r;
  const double *n = w->n;
  double th_prev = st->theta1[k];
  double th1 = entry_angle(hf, ck, n, w->d, r, w->th_min, th_prev, buried);
  double nz = n[2] > 0.2 ? n[2] : 0.2;
  double bottom = ck[2] - r * n[2]; /* world height of the lowest rim point */
  double surf = bottom + (th1 > 0 ? r * (1 - cos(th1)) : gap_surface(hf, ck, n, r)) / nz;
  if (st->surf_valid[k] && surf < st->surf[k]) {
    double Lc = r * sin(th_prev > 0.05 ? th_prev : 0.05) + hf->cell_m;
    surf = st->surf[k] + (surf - st->surf[k]) * fmin(1.0, w->travel / Lc);
    double z = (surf - bottom) * nz;
    if (z > 0 && z < r * (1 - cos(THETA_MAX))) th1 = acos(1 - z / r);
  } else if (!(th1 > 0)) {
    /* the rim ahead is clear (the ground drops into a deeper rut ahead) while the soil under
     * the lowest point stands above it: the wheel stands in that soil, at the entry its depth
     * gives, until it has rolled down into the lower ground */
    double z = (surf - bottom) * nz;
    if (z > 0 && z < r * (1 - cos(THETA_MAX))) th1 = acos(1 - z / r);
  }
  st->surf[k] = surf;
  st->surf_valid[k] = 1;
  st->theta1[k] = th1;
  return th1;
}

/* slice stresses: what the model of soil sid is asked for slice k at entry angle th1 (local
 * sinkage zl): the wheel's motion, its own unloading, the soil ahead as earlier passes left
 * it, and the model's state block for this wheel */
static void slice_input(const TerraHeightfield *hf, const TerraSoilTable *soils,
                        const TerraWheelIn *in, TerraWheelState *st, const WheelPatch *w, int k,
                        const double ck[3], int sid, double th1, double zl, TerraSliceIn *si) {
  double r = w->r;
  const double *d = w->d;
  const TerraSoilTableEntry *se = &soils->e[sid];
  /* this wheel's own unloading: the imprint it left is refreshed as it rolls on */
  double L = r * th1 + hf->cell_m;
  if (st->z_peak[k] > zl) st->z_peak[k] -= (st->z_peak[k] - zl) * fmin(1.0, w->travel / L);
  if (zl > st->z_peak[k]) st->z_peak[k] = zl;
  memset(si, 0, sizeof *si);
  si->struct_size = sizeof *si;
  si->r_m = r;
  si->b_m = w->b;
  si->ds_m = w->ds;
  si->theta1_rad = th1;
  si->slip = w->slip;
  si->sinkage_slip = w->dig;
  si->sinkage_slip_given = 1;
  si->out_size = sizeof(TerraSliceOut);
  si->resting = 1 - w->rolling;
  si->tan_beta = w->tan_beta;
  si->gravity_m_s2 = in->gravity_m_s2;
  si->unload_m = soils->own_unloading ? st->z_peak[k] - zl : 0;
  /* the soil ahead, at the entry: what earlier passes left */
  double xe = r * sin(th1) + hf->cell_m;
  long node = terra_hf_node(hf, ck[0] + xe * d[0], ck[1] + xe * d[1]);
  if (node >= 0 && hf->sink[node] > hf->dep[node]) {
    si->pre_sink_m = hf->sink[node] - hf->dep[node];
    si->pre_zu_m = hf->zu[node];
    si->pre_pu_Pa = hf->pu[node];
  }
  if (w->ns == 1) si->sidewall = w->tan_beta >= 0 ? 1 : -1;
  else if (k == w->ns - 1) si->sidewall = w->dir;
  else if (k == 0) si->sidewall = -w->dir;
  si->grouser_count = in->grouser_count;
  si->grouser_height_m = in->grouser_height_m;
  if (terra_model_state_size(se->model)) {
    /* a model with its own memory: this wheel's block for the soil, made on first touch */
    if (!st->model_ready[sid]) {
      terra_model_state_init(se->model, st->model_state[sid], &se->soil, se->param);
      st->model_ready[sid] = 1;
    }
    si->state = st->model_state[sid];
    si->slice_index = k;
    si->nslice = w->ns;
  }
}

/* slice stresses: the model's answer for slice k, or the last slice's when the inputs are the
 * same (a model with state sees its slice index, so it is called for each). returns the
 * model's code */
static int slice_eval(const TerraSoilTableEntry *se, int k, const TerraSliceIn *si, SliceMemo *memo,
                      TerraSliceOut *so) {
  memset(so, 0, sizeof *so);
  if (k > 0 && memo->ok && memo->se == se && memcmp(si, &memo->in, sizeof *si) == 0) {
    *so = memo->out;
    return memo->rc;
  }
  int rc = se->model->slice(&se->soil, se->param, si, so);
  memo->in = *si;
  memo->out = *so;
  memo->rc = rc;
  memo->se = se;
  memo->ok = 1;
  return rc;
}

/* a slice result the host can use: every figure finite, the shear radius within reach */
static int slice_finite(const TerraSliceOut *so, double r) {
  return isfinite(so->fz_N) && isfinite(so->fx_N) && isfinite(so->fy_N) &&
         isfinite(so->torque_Nm) && isfinite(so->dtorque_dslip) &&
         isfinite(so->dfy_dtanbeta) && isfinite(so->shear_cap_N) &&
         isfinite(so->rebound_m) && isfinite(so->sinkage_m) &&
         isfinite(so->sigma_max_Pa) && isfinite(so->shear_radius_m) &&
         so->shear_radius_m >= 0 && so->shear_radius_m < 10 * r;
}

/* sums: one slice's resultants on soil se (id sid, local sinkage zl) added to the patch's */
static void sums_add(PatchSums *sum, const TerraSoilTableEntry *se, int sid,
                     const TerraSliceOut *so, double zl, double r, TerraWheelOut *out) {
  out->soil_slices++;
  sum->fz += so->fz_N;
  sum->fx += so->fx_N;
  /* support stiffness: W grows about as z^(n + 1/2) (Bekker's rigid wheel) */
  if (so->fz_N > 0) sum->kz += (se->soil.n + 0.5) * so->fz_N / fmax(zl, 1e-4);
  sum->Fy += so->fy_N;
  sum->dFy += so->dfy_dtanbeta;
  sum->T += so->torque_Nm;
  sum->dT += so->dtorque_dslip;
  sum->cap += so->shear_cap_N;
  sum->cap_soil[sid] += so->shear_cap_N;
  sum->soils_touched |= 1u << sid;
  sum->rs_sum += so->shear_radius_m > 0 ? so->shear_radius_m : r;
  if (so->sinkage_m > out->sinkage_m) out->sinkage_m = so->sinkage_m;
}

/* slice stresses over the patch: each slice's entry angle, its soil model's stresses, summed;
 * slices over rigid soil are counted and left to the multibody contact */
static void patch_slices(const TerraHeightfield *hf, const TerraSoilTable *soils,
                         const TerraWheelIn *in, TerraWheelState *st, const WheelPatch *w,
                         PatchSums *sum, TerraWheelOut *out) {
  double r = w->r, b = w->b;
  const double *n = w->n, *a = w->a;
  SliceMemo memo;
  memset(&memo, 0, sizeof memo);
  memset(sum, 0, sizeof *sum);
  for (int k = 0; k < w->ns; k++) {
    st->active[k] = 0;
    double y = -0.5 * b + (k + 0.5) * w->ds;
    double ck[3] = {in->c[0] + y * a[0], in->c[1] + y * a[1], in->c[2] + y * a[2]};
    int sid = terra_hf_soil_at(hf, ck[0] - r * n[0], ck[1] - r * n[1], 0);
    if (sid >= soils->n) sid = 0;
    const TerraSoilTableEntry *se = &soils->e[sid];
    int buried = 0;
    double th1 = slice_entry(hf, st, w, k, ck, &buried);
    if (se->model->flags & TERRA_MODEL_RIGID) {
      if (th1 > 0) out->rigid_slices++;
      st->z_peak[k] = 0;
      continue;
    }
    if (!(th1 > 0)) {
      st->z_peak[k] = 0;
      continue;
    }
    double zl = r * (1 - cos(th1));
    TerraSliceIn si;
    slice_input(hf, soils, in, st, w, k, ck, sid, th1, zl, &si);
    TerraSliceOut so;
    int rc = slice_eval(se, k, &si, &memo, &so);
    int finite = slice_finite(&so, r);
    /* a degenerate slice (buried past the model's arc, a wall, a non-finite result) is one
     * warning when it starts, not one per step while it lasts */
    int degen = rc || buried || !finite;
    if (degen) out->degenerate++;
    if (degen && !st->degenerate[k]) st->warnings++;
    st->degenerate[k] = degen;
    if (!finite) continue;
    st->active[k] = 1;
    for (int q = 0; q < 3; q++) { /* the rim's lowest point */
      double pq = ck[q] - r * n[q];
      if (out->soil_slices == 0) out->patch[0][q] = pq;
      out->patch[1][q] = pq;
    }
    st->rebound[k] = so.rebound_m;
    st->sigma[k] = so.sigma_max_Pa;
    sums_add(sum, se, sid, &so, zl, r, out);
  }
}

/* sums: the patch's resultants split for the semi-implicit step, the shear at the rim
 * linearised in the slip velocity, the lateral force in the lateral speed */
static void patch_resultants(const TerraWheelIn *in, const WheelPatch *w, const PatchSums *sum,
                             TerraWheelOut *out) {
  double rs = sum->rs_sum / out->soil_slices;
  double den = w->den, denx = w->denx, vx = w->vx, vy = w->vy, rw = w->rw;
  out->shear_radius_m = rs;
  out->fz_N = sum->fz;
  out->fx_N = sum->fx;
  out->fy_N = sum->Fy;
  out->torque_Nm = sum->T;
  for (int k = 0; k < 3; k++) out->point[k] = in->c[k] - rs * w->n[k];
  /* the shear: the soil's torque T acts as a force T/rs at the rim; the slip velocity enters
   * s through u / den, so dF/du = (dT/ds) / (rs den) */
  out->shear_N = sum->T / rs;
  out->shear_u0 = rs * w->dir * in->omega - vx;
  /* the slope is the larger of the local one and the secant to the origin: once the shear
   * saturates its local slope vanishes, and a step linearised on it would not pull the slip
   * back; the secant does (the force is odd in the slip to first order) */
  out->shear_c = fmax(fmax(sum->dT / (rs * den),
                           fabs(out->shear_N) / fmax(fabs(rw - vx), 0.1 * den)),
                      1.0);
  out->shear_cap_N = fmax(sum->cap, fabs(out->shear_N));
  out->lat_N = sum->Fy;
  out->lat_c = fmax(fmax(-sum->dFy / denx, fabs(sum->Fy) / fmax(fabs(vy), 0.1 * denx)), 1.0);
  out->lat_v0 = vy;
  out->lat_cap_N = fmax(sum->cap, fabs(sum->Fy));
  out->normal_k = sum->kz > 1.0 ? sum->kz : 1.0;
  /* what remains at the centre: the horizontal balance of normal stress and the part of the
   * shear the rim force does not carry */
  double rest = sum->fx - out->shear_N;
  for (int k = 0; k < 3; k++) out->f_centre[k] = rest * w->d[k];
}

/* near-rest blend. Near rest the slip (a ratio of speeds) means nothing, and holding a load
 * through it would need a slip velocity: the wheel would creep. There the shear follows the
 * soil's shear displacement under the patch instead, tau = tau_max (1 - exp(-j / K)) with j
 * accumulated from the rim's slip velocity (and refreshed as the wheel rolls a contact length
 * on); the two blend below V_STICK. Both directions, longitudinal and lateral. The blend
 * follows the wheel's speed low-passed over STICK_TAU, so that a dither of the speed loop at
 * rest does not toggle it. */
static void near_rest_blend(const TerraSoilTable *soils, const TerraWheelIn *in,
                            TerraWheelState *st, const WheelPatch *w, const PatchSums *sum,
                            TerraWheelOut *out) {
  int dir = w->dir;
  double V = fmax(fabs(w->rw), fabs(w->vx)), h = in->dt_s;
  if (h > 0) st->v_slow += (V - st->v_slow) * fmin(1.0, h / STICK_TAU);
  double wgt = fmin(1.0, st->v_slow / V_STICK);
  if (!(wgt < 1 && h > 0)) return;
  double cap_s = sum->cap > 0 ? sum->cap : 0;
  double Jd = dir * st->shear_j[0], Ja = st->shear_j[1]; /* along d, along the axle a */
  /* each soil under the patch with its own shear moduli, over the share of the shear
   * capacity its slices carry */
  double Fd = 0, cd = 0, Fa = 0, ca = 0;
  int first = 1;
  for (int q = 0; q < soils->n && q < TERRA_MAX_SOILS; q++) {
    if (!(sum->soils_touched & (1u << q))) continue;
    const TerraSoil *sq = &soils->e[q].soil;
    double Ky = sq->Ky_m > 0 ? sq->Ky_m : sq->K_m;
    double K = sq->K_m > 0 ? sq->K_m : 0.01;
    if (!(Ky > 0)) Ky = K;
    double cq = sum->cap_soil[q] > 0 ? sum->cap_soil[q] : 0;
    double ex = exp(-fabs(Jd) / K), ey = exp(-fabs(Ja) / Ky);
    double fd = (Jd >= 0 ? 1 : -1) * cq * (1 - ex), dd = cq * ex / K * h;
    /* lateral along ap = dir * a: the soil resists the displacement */
    double fa = -dir * (Ja >= 0 ? 1 : -1) * cq * (1 - ey), da = cq * ey / Ky * h;
    if (first) {
      Fd = fd, cd = dd, Fa = fa, ca = da;
      first = 0;
    } else {
      Fd += fd, cd += dd, Fa += fa, ca += da;
    }
  }
  /* linearised in this step's slip velocity u (along d) and lateral speed (along ap) */
  double sN = wgt * (out->shear_N - out->shear_c * out->shear_u0) + (1 - wgt) * Fd;
  double sc = wgt * out->shear_c + (1 - wgt) * cd;
  double lN = wgt * (out->lat_N + out->lat_c * out->lat_v0) + (1 - wgt) * Fa;
  double lc = wgt * out->lat_c + (1 - wgt) * ca;
  out->shear_N = sN;
  out->shear_c = fmax(sc, 1.0);
  out->shear_u0 = 0;
  out->shear_cap_N = fmax(cap_s, fabs(sN));
  out->lat_N = lN;
  out->lat_c = fmax(lc, 1.0);
  out->lat_v0 = 0;
  out->lat_cap_N = fmax(cap_s, fabs(lN));
}

void terra_wheel_soil(const TerraHeightfield *hf, const TerraSoilTable *soils,
                      const TerraWheelIn *in, TerraWheelState *st, TerraWheelOut *out) {
  memset(out, 0, sizeof *out);
  /* geometry of the patch */
  WheelPatch w;
  if (patch_frame(hf, in, st, &w, out)) {
    memset(st->active, 0, sizeof st->active);
    return;
  }
  patch_travel(hf, in, st, &w);
  patch_slip(hf, in, st, &w, out);
  /* slice stresses, summed */
  PatchSums sum;
  patch_slices(hf, soils, in, st, &w, &sum, out);
  if (!out->soil_slices) return;
  patch_resultants(in, &w, &sum, out);
  /* near rest: the shear from the shear displacement */
  near_rest_blend(soils, in, st, &w, &sum, out);
}

/* adds a volume of soil at the node nearest (x, y), or counts it lost off the grid */
static void deposit(TerraHeightfield *hf, double x, double y, double vol) {
  long k = terra_hf_node(hf, x, y);
  if (k < 0) {
    hf->lost_m3 += vol;
    return;
  }
  double dh = vol / (hf->cell_m * hf->cell_m);
  hf->h[k] += (float)dh;
  hf->dep[k] += (float)dh;
  terra_hf_raised(hf, k);
}

void terra_wheel_deform(TerraHeightfield *hf, const TerraSoilTable *soils,
                        const TerraWheelIn *in, const TerraWheelState *st,
                        const TerraWheelOut *out) {
  if (!out->soil_slices) return;
  double r = in->r_m, b = in->b_m, cell = hf->cell_m;
  int ns = in->nslice < 1 ? 1 : (in->nslice > TERRA_MAX_SLICES ? TERRA_MAX_SLICES : in->nslice);
  double ds = b / ns;
  const double *n = out->n, *d = out->d, *a = in->axle;
  double th_back = 0;
  for (int k = 0; k < ns; k++)
    if (st->active[k] && st->theta1[k] > th_back) th_back = st->theta1[k];
  /* the nodes behind the lowest point, down to where the rim leaves the rut floor */
  double back = r * sin(th_back) + cell;
  /* the bounding box of the footprint behind the lowest point: xi in [-back, 0] along d,
   * eta in [-b/2, b/2] along the axle, around the point under the centre */
  double cx = in->c[0] - r * n[0], cy = in->c[1] - r * n[1];
  double xlo = 1e30, xhi = -1e30, ylo = 1e30, yhi = -1e30;
  for (int corner = 0; corner < 4; corner++) {
    double xi = corner & 1 ? -back : 0, eta = corner & 2 ? 0.5 * b : -0.5 * b;
    double px = cx + xi * d[0] + eta * a[0], py = cy + xi * d[1] + eta * a[1];
    xlo = fmin(xlo, px);
    xhi = fmax(xhi, px);
    ylo = fmin(ylo, py);
    yhi = fmax(yhi, py);
  }
  int i0 = (int)floor((xlo - hf->x0) / cell) - 1, i1 = (int)ceil((xhi - hf->x0) / cell) + 1;
  int j0 = (int)floor((ylo - hf->y0) / cell) - 1, j1 = (int)ceil((yhi - hf->y0) / cell) + 1;
  if (i0 < 0) i0 = 0;
  if (j0 < 0) j0 = 0;
  if (i1 > hf->nx - 1) i1 = hf->nx - 1;
  if (j1 > hf->ny - 1) j1 = hf->ny - 1;
  double area = cell * cell, nz = n[2] > 0.2 ? n[2] : 0.2;
  double berm = soils->berm_fraction;
  for (int j = j0; j <= j1; j++) {
    for (int i = i0; i <= i1; i++) {
      size_t node = (size_t)j * hf->nx + i;
      double q[3] = {hf->x0 + i * cell, hf->y0 + j * cell, hf->h[node]};
      double rel[3] = {q[0] - in->c[0], q[1] - in->c[1], q[2] - in->c[2]};
      double xi = dot3(rel, d), eta = dot3(rel, a), zeta = dot3(rel, n);
      if (xi > 0 || xi < -back || fabs(eta) >= 0.5 * b || xi <= -r) continue;
      int k = (int)((eta + 0.5 * b) / ds);
      if (k < 0 || k >= ns || !st->active[k]) continue;
      int sid = hf->soil[node] < soils->n ? hf->soil[node] : 0;
      int rigid = (soils->e[sid].model->flags & TERRA_MODEL_RIGID) != 0;
      if (rigid && !(hf->dep[node] > 0)) continue;
      double target = -sqrt(r * r - xi * xi) + st->rebound[k];
      if (zeta <= target) continue;
      double dz = (zeta - target) / nz; /* lowering along the world vertical */
      if (rigid && dz > hf->dep[node]) dz = hf->dep[node]; /* loose soil on rock: down to it */
      hf->h[node] -= (float)dz;
      /* the loose deposit goes first, then the soil below is compacted */
      double loose = hf->dep[node] < dz ? hf->dep[node] : dz;
      hf->dep[node] -= (float)loose;
      hf->sink[node] += (float)((dz - loose) * nz); /* compaction, along the normal */
      double zu = hf->sink[node] + st->rebound[k];
      if (zu > hf->zu[node]) hf->zu[node] = (float)zu;
      if (st->sigma[k] > hf->pu[node]) hf->pu[node] = (float)st->sigma[k];
      /* the displaced soil: part spread ahead of the slice's entry (the berm), the rest to
       * both rims */
      double vol = dz * area;
      hf->moved_m3 += vol;
      for (int ahead = 1; ahead <= BERM_CELLS; ahead++) {
        /* beyond the bilinear stencil the entry angle reads (sqrt 2 cells) */
        double xa = r * sin(st->theta1[k]) + (ahead + 1.5) * cell;
        double bx = in->c[0] + xa * d[0] + eta * a[0], by = in->c[1] + xa * d[1] + eta * a[1];
        deposit(hf, bx - r * n[0], by - r * n[1], berm * vol / BERM_CELLS);
      }
      for (int side = -1; side <= 1; side += 2) {
        for (int ring = 1; ring <= 2; ring++) {
          double off = side * (0.5 * b + ring * cell);
          double rx = q[0] + (off - eta) * a[0], ry = q[1] + (off - eta) * a[1];
          deposit(hf, rx, ry, 0.25 * (1 - berm) * vol);
        }
      }
    }
  }
}

/* resultants of all slices at one entry angle on flat virgin soil */
static void steady_sum(const TerraSoilTableEntry *e, const TerraWheelIn *in, double th1,
                       double slip, double resting, TerraSteady *out) {
  int ns = in->nslice < 1 ? 1 : (in->nslice > TERRA_MAX_SLICES ? TERRA_MAX_SLICES : in->nslice);
  TerraSliceIn si;
  memset(&si, 0, sizeof si);
  si.struct_size = sizeof si;
  si.r_m = in->r_m;
  si.b_m = in->b_m;
  si.ds_m = in->b_m / ns;
  si.theta1_rad = th1;
  si.slip = slip;
  si.sinkage_slip = slip;
  si.sinkage_slip_given = 1;
  si.out_size = sizeof(TerraSliceOut);
  si.resting = resting;
  si.gravity_m_s2 = in->gravity_m_s2;
  si.grouser_count = in->grouser_count;
  si.grouser_height_m = in->grouser_height_m;
  memset(out, 0, sizeof *out);
  out->theta1_rad = th1;
  /* a model with state sees a fresh wheel's */
  double state[TERRA_MODEL_STATE_MAX / sizeof(double)];
  if (terra_model_state_size(e->model)) {
    terra_model_state_init(e->model, state, &e->soil, e->param);
    si.state = state;
    si.nslice = ns;
  }
  for (int k = 0; k < ns; k++) {
    TerraSliceOut so;
    si.slice_index = si.state ? k : 0;
    e->model->slice(&e->soil, e->param, &si, &so);
    out->fz_N += so.fz_N;
    out->drawbar_pull_N += so.fx_N;
    out->torque_Nm += so.torque_Nm;
    if (so.sinkage_m > out->sinkage_m) out->sinkage_m = so.sinkage_m;
  }
}

int terra_wheel_steady(const TerraSoilTableEntry *e, const TerraWheelIn *in, double load_N,
                       double slip, double resting, TerraSteady *out) {
  double lo = 0, hi = 0.5 * M_PI;
  steady_sum(e, in, hi, slip, resting, out);
  if (!(out->fz_N >= load_N)) return -1;
  for (int it = 0; it < 100 && hi - lo > 1e-12; it++) {
    double mid = 0.5 * (lo + hi);
    steady_sum(e, in, mid, slip, resting, out);
    if (out->fz_N < load_N) lo = mid;
    else hi = mid;
  }
  steady_sum(e, in, 0.5 * (lo + hi), slip, resting, out);
  return 0;
}

void terra_wheel_state_reset(TerraWheelState *st, const TerraSoilTable *soils) {
  memset(st, 0, offsetof(TerraWheelState, model_ready));
  for (int q = 0; q < soils->n && q < TERRA_MAX_SOILS; q++) {
    const TerraSoilTableEntry *e = &soils->e[q];
    if (st->model_ready[q])
      terra_model_state_reset(e->model, st->model_state[q], &e->soil, e->param);
  }
}
