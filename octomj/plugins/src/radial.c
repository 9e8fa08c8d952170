/* octomj.radial: the radial muscles, spring and damper of the reduced arm (paper Eq. 15).
 *
 * In the reduced arm a segment has no radius joint: its radii follow from its strut length
 * h so that its volume (Eq. 20) stays V0, R_t = R_t0 sqrt(h0/h), R_b = R_b0 sqrt(h0/h).
 * The radial piston's forces then act on the strut by virtual work, Q = F_r dR_t/dh with
 * dR_t/dh = g(h) = -R_t/(2h):
 *   actuator  F_a g(h)              F_a: the `_radial` actuator's force (gain x activation)
 *   spring    -K_r (R_t - R_o) g(h) the potential 1/2 K_r (R_t(h) - R_o)^2
 *   damper    -C_r g(h)^2 hdot      the dissipation 1/2 C_r Rdot^2
 * The builder gives MuJoCo the nominal part, so that its implicit step takes the damping:
 * the actuator acts on the strut with gear g0 = g(h0), the strut joint carries the damping
 * C_r g0^2 (and the piston mass M_r g0^2 as armature). This plugin adds the remainder,
 * F_a (g - g0) - K_r (R_t - R_o) g - C_r (g^2 - g0^2) hdot, so that the sum is exact.
 * Attributes (one number per segment, arms in order, base first): stiffness, damping, rest.
 */
#include <stdlib.h>

#include "octomj_plugins.h"

typedef struct {
  octomj_topo topo;
  mjtNum *K, *C, *rest;
} radial_t;

static const char* radial_attr[] = {"stiffness", "damping", "rest"};

static void radial_free(radial_t* p) {
  if (!p) return;
  octomj_topo_free(&p->topo);
  free(p->K); free(p->C); free(p->rest);
  free(p);
}

static radial_t* radial_new(const mjModel* m, int instance) {
  radial_t* p = calloc(1, sizeof(radial_t));
  if (octomj_topo_init(m, &p->topo, "octomj.radial")) {
    free(p);
    return NULL;
  }
  int n = p->topo.nseg;
  int nk = octomj_attr_list(m, instance, "stiffness", &p->K);
  int nc = octomj_attr_list(m, instance, "damping", &p->C);
  int nr = octomj_attr_list(m, instance, "rest", &p->rest);
  if (nk != n || nc != n || nr != n) {
    mju_warning("octomj.radial: stiffness, damping and rest need one number per segment "
                "(%d), got %d, %d, %d", n, nk, nc, nr);
    radial_free(p);
    return NULL;
  }
  for (int s = 0; s < n; s++) {
    if (p->topo.rad_q[s] >= 0) {
      mju_warning("octomj.radial: segment %d has a radius joint; the plugin is for the "
                  "reduced arm only", s);
      radial_free(p);
      return NULL;
    }
    if (!(p->K[s] >= 0) || !(p->C[s] >= 0) || !(p->rest[s] > 0)) {
      mju_warning("octomj.radial: segment %d: stiffness %g, damping %g must be >= 0 and "
                  "rest %g > 0", s, p->K[s], p->C[s], p->rest[s]);
      radial_free(p);
      return NULL;
    }
  }
  return p;
}

static void radial_compute(const mjModel* m, mjData* d, int instance, int capability_bit) {
  (void)capability_bit;
  const radial_t* p = (const radial_t*)d->plugin_data[instance];
  if (!p) return;
  const octomj_topo* t = &p->topo;
  for (int s = 0; s < t->nseg; s++) {
    mjtNum h = d->qpos[t->strut_q[s]];
    mjtNum hdot = d->qvel[t->strut_v[s]];
    mjtNum sc = octomj_radius_scale(t, h, s);
    mjtNum Rt = t->rt0[s] * sc;
    mjtNum g = -0.5 * Rt * sc * sc / t->h0[s]; /* -R_t/(2h), h clamped as in the scale */
    mjtNum g0 = -0.5 * t->rt0[s] / t->h0[s];
    mjtNum Fa = octomj_actuator_force(m, d, t->radial_act[s]);
    d->qfrc_passive[t->strut_v[s]] +=
        Fa * (g - g0) - p->K[s] * (Rt - p->rest[s]) * g - p->C[s] * (g * g - g0 * g0) * hdot;
  }
}

OCTOMJ_PASSIVE_PLUGIN(octomj_register_radial, "octomj.radial", radial, radial_t, radial_attr)
