/* octomj.hydrodynamics: drag and lift on every arm segment (paper Eq. 24) and the linear /
 * angular damping C_b of the central body (Eq. 26).
 *
 * Per segment (p0 = origin of the parent body, p1 = platform origin):
 *   e = (p1 - p0)/l, l = |p1 - p0|, centroid c = (p0 + p1)/2,
 *   U = (v(p0) + v(p1))/2 - current   (v: velocity of the body origin points, from cvel)
 *   u = U/|U|, cos(theta) = |u.e|, sin(theta) = |u x e|,
 *   A = 2 Rbar l, Rbar = (R_t + R_b)/2   (broadside projected area)
 *   cross-flow principle: C_d = cf + cd90 sin^3, C_l = cd90 sin^2 cos
 *   (or linear interpolation of table_cd / table_cl over table_theta_deg when given)
 *   F_d = -1/2 rho C_d A |U| U
 *   F_l = +1/2 rho C_l A |U|^2 lhat, lhat = ((u.e) e - cos^2 u)/|(u.e) e - cos^2 u|
 *   (lhat is perpendicular to U in the plane of U and e; with cf = 0, F_d + F_l is the
 *   cross-flow normal force -1/2 rho cd90 A |U_n| U_n).
 * The force acts at c on the platform body. Rotation of a segment about its own centroid
 * produces no drag torque in this model (only the centroid velocity enters).
 * Central body "body": F = -body_linear_damping (v_com - current) at its centre of mass,
 * T = -body_angular_damping omega.
 * Named rigid bodies (graspable objects): for each name in `bodies` with the matching entry
 * of `drag_areas` (C_d A, m^2), F = -1/2 rho C_d A |U| U at the centre of mass,
 * U = v_com - current (quadratic drag of a bluff body; no lift, no drag torque).
 * Zero when |U| < 1e-12; lift is zero when |lhat| before normalisation is < 1e-12.
 * Attributes: rho_water, cd90, cf, current ("ux uy uz"), table_theta_deg, table_cd,
 * table_cl, body_linear_damping, body_angular_damping, bodies, drag_areas.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "octomj_plugins.h"

typedef struct {
  octomj_topo topo;
  mjtNum rho, cd90, cf, current[3], blin, bang;
  int ntab;
  mjtNum *tth, *tcd, *tcl;
  int nextra;
  int* extra_body;
  mjtNum* extra_cda;
} hydro_t;

static const char* hydro_attr[] = {"rho_water", "cd90", "cf", "current", "table_theta_deg",
                                   "table_cd", "table_cl", "body_linear_damping",
                                   "body_angular_damping", "bodies", "drag_areas"};

static void hydro_free(hydro_t* h) {
  if (!h) return;
  octomj_topo_free(&h->topo);
  free(h->tth); free(h->tcd); free(h->tcl);
  free(h->extra_body); free(h->extra_cda);
  free(h);
}

static hydro_t* hydro_new(const mjModel* m, int instance) {
  hydro_t* h = calloc(1, sizeof(hydro_t));
  int ok = 1;
  h->rho = octomj_attr_num(m, instance, "rho_water", 1000.0, &ok);
  h->cd90 = octomj_attr_num(m, instance, "cd90", 1.2, &ok);
  h->cf = octomj_attr_num(m, instance, "cf", 0.0, &ok);
  h->blin = octomj_attr_num(m, instance, "body_linear_damping", 0.0, &ok);
  h->bang = octomj_attr_num(m, instance, "body_angular_damping", 0.0, &ok);
  mjtNum* cur;
  int nc = octomj_attr_list(m, instance, "current", &cur);
  if (nc == 3) { memcpy(h->current, cur, sizeof(mjtNum) * 3); }
  else if (nc != 0) {
    mju_warning("octomj.hydrodynamics: 'current' needs 3 numbers");
    ok = 0;
  }
  free(cur);
  int n1 = octomj_attr_list(m, instance, "table_theta_deg", &h->tth);
  int n2 = octomj_attr_list(m, instance, "table_cd", &h->tcd);
  int n3 = octomj_attr_list(m, instance, "table_cl", &h->tcl);
  if (n1 != n2 || n1 != n3 || n1 < 0) {
    mju_warning("octomj.hydrodynamics: table_theta_deg, table_cd, table_cl need equal lengths");
    ok = 0;
  }
  for (int i = 1; i < n1; i++) {
    if (!(h->tth[i] > h->tth[i - 1])) {
      mju_warning("octomj.hydrodynamics: table_theta_deg must be increasing");
      ok = 0;
    }
  }
  h->ntab = n1 > 0 ? n1 : 0;
  int nb = octomj_attr_body_values(m, instance, "bodies", "drag_areas", 1, &h->extra_body,
                                   &h->extra_cda, "octomj.hydrodynamics");
  if (nb < 0) ok = 0;
  h->nextra = nb > 0 ? nb : 0;
  if (!ok || octomj_topo_init(m, &h->topo, "octomj.hydrodynamics")) {
    hydro_free(h);
    return NULL;
  }
  return h;
}

static mjtNum interp(const mjtNum* x, const mjtNum* y, int n, mjtNum t) {
  if (t <= x[0]) return y[0];
  if (t >= x[n - 1]) return y[n - 1];
  int i = 1;
  while (x[i] < t) i++;
  mjtNum w = (t - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

static void hydro_compute(const mjModel* m, mjData* d, int instance, int capability_bit) {
  (void)capability_bit;
  const hydro_t* h = (const hydro_t*)d->plugin_data[instance];
  if (!h) return;
  const octomj_topo* t = &h->topo;
  mj_markStack(d);
  mjtNum* acc = mj_stackAllocNum(d, 6 * m->nbody);
  mju_zero(acc, 6 * m->nbody);
  const mjtNum* cur = h->current;

  for (int s = 0; s < t->nseg; s++) {
    const mjtNum* p0 = d->xpos + 3 * t->pbody[s];
    const mjtNum* p1 = d->xpos + 3 * t->body[s];
    mjtNum e[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    mjtNum l = mju_norm3(e);
    if (l < 1e-12) continue;
    mju_scl3(e, e, 1.0 / l);
    mjtNum v0[3], v1[3];
    octomj_point_velocity(m, d, t->pbody[s], p0, v0);
    octomj_point_velocity(m, d, t->body[s], p1, v1);
    mjtNum U[3] = {0.5 * (v0[0] + v1[0]) - cur[0], 0.5 * (v0[1] + v1[1]) - cur[1],
                   0.5 * (v0[2] + v1[2]) - cur[2]};
    mjtNum Um = mju_norm3(U);
    if (Um < 1e-12) continue;
    mjtNum u[3] = {U[0] / Um, U[1] / Um, U[2] / Um};
    mjtNum ue = mju_dot3(u, e);
    mjtNum cs = fabs(ue);
    mjtNum cr[3];
    mju_cross(cr, u, e);
    mjtNum sn = mju_norm3(cr);
    mjtNum Rt, Rb;
    octomj_segment_radii(m, t, d->qpos, s, &Rt, &Rb);
    mjtNum A = (Rt + Rb) * l;
    mjtNum Cd, Cl;
    if (h->ntab) {
      mjtNum th = atan2(sn, cs) * (180.0 / mjPI);
      Cd = interp(h->tth, h->tcd, h->ntab, th);
      Cl = interp(h->tth, h->tcl, h->ntab, th);
    } else {
      Cd = h->cf + h->cd90 * sn * sn * sn;
      Cl = h->cd90 * sn * sn * cs;
    }
    mjtNum q = 0.5 * h->rho * A;
    mjtNum f[3];
    mju_scl3(f, U, -q * Cd * Um);
    mjtNum lv[3] = {ue * e[0] - cs * cs * u[0], ue * e[1] - cs * cs * u[1],
                    ue * e[2] - cs * cs * u[2]};
    mjtNum ln = mju_norm3(lv);
    if (ln > 1e-12) mju_addToScl3(f, lv, q * Cl * Um * Um / ln);
    /* c = (p0 + p1)/2 moves as the mean of the segment's two ends, so the power-consistent
       generalized force of F at c is (J_p0 + J_p1)^T F / 2: half at each end. */
    mjtNum half[3];
    mju_scl3(half, f, 0.5);
    octomj_acc_force(m, d, acc, t->pbody[s], half, p0);
    octomj_acc_force(m, d, acc, t->body[s], half, p1);
  }

  if (t->central >= 0 && (h->blin != 0 || h->bang != 0)) {
    int b = t->central;
    const mjtNum* pc = d->xipos + 3 * b;
    mjtNum v[3];
    octomj_point_velocity(m, d, b, pc, v);
    mjtNum f[3] = {-h->blin * (v[0] - cur[0]), -h->blin * (v[1] - cur[1]),
                   -h->blin * (v[2] - cur[2])};
    octomj_acc_force(m, d, acc, b, f, pc);
    const mjtNum* w = d->cvel + 6 * b;
    mjtNum* a = acc + 6 * b;
    a[0] -= h->bang * w[0];
    a[1] -= h->bang * w[1];
    a[2] -= h->bang * w[2];
  }

  for (int i = 0; i < h->nextra; i++) {
    int b = h->extra_body[i];
    if (b <= 0) continue;
    const mjtNum* pc = d->xipos + 3 * b;
    mjtNum v[3];
    octomj_point_velocity(m, d, b, pc, v);
    mjtNum U[3] = {v[0] - cur[0], v[1] - cur[1], v[2] - cur[2]};
    mjtNum f[3];
    mju_scl3(f, U, -0.5 * h->rho * h->extra_cda[i] * mju_norm3(U));
    octomj_acc_force(m, d, acc, b, f, pc);
  }

  octomj_acc_apply(m, d, acc, d->qfrc_passive);
  mj_freeStack(d);
}

OCTOMJ_PASSIVE_PLUGIN(octomj_register_hydrodynamics, "octomj.hydrodynamics", hydro, hydro_t, hydro_attr)
