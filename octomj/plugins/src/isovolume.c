/* octomj.isovolume: the isovolumetric penalty of paper Eqs. 18-19 (volume from Eq. 20).
 *
 * Per segment, V = pi h (R_t^2 + R_t R_b + R_b^2)/3 from qpos, V0 the same at qpos0 and
 * e = (V0 - V)/V0.
 *  1. Conservative bulk term with potential 1/2 (K/V0) (V - V0)^2, K = bulk_modulus:
 *     qfrc -= (K/V0)(V - V0) dV/dq on the strut dof (dV/dh), this segment's radius dof
 *     (dV/dR_t) and the previous segment's radius dof (dV/dR_b; none for j = 1).
 *  2. Eq. 18: xi_v = k_l |delta_c| e along each of the 4 longitudinal tendons
 *     (qfrc += ten_J^T xi_v), delta_c the current force of the `_radial` actuator.
 *  3. Eq. 19: delta_v = k_r |sum_i xi_ci| e on this segment's radius dof, xi_ci the
 *     current forces of `_long1..4`.
 * Actuator forces are gainprm[0] * (act if the actuator has dynamics, else the clamped
 * ctrl); d->actuator_force is not yet computed when passive forces are.
 * Models with radius joints only (the reduced arm holds its volume by construction).
 * Attributes: bulk_modulus, k_l, k_r.
 */
#include <math.h>
#include <stdlib.h>

#include "octomj_plugins.h"

typedef struct {
  octomj_topo topo;
  mjtNum K, kl, kr;
} iso_t;

static const char* iso_attr[] = {"bulk_modulus", "k_l", "k_r"};

static void iso_free(iso_t* p) {
  if (!p) return;
  octomj_topo_free(&p->topo);
  free(p);
}

static iso_t* iso_new(const mjModel* m, int instance) {
  iso_t* p = calloc(1, sizeof(iso_t));
  int ok = 1;
  p->K = octomj_attr_num(m, instance, "bulk_modulus", 0.0, &ok);
  p->kl = octomj_attr_num(m, instance, "k_l", 0.0, &ok);
  p->kr = octomj_attr_num(m, instance, "k_r", 0.0, &ok);
  if (!ok || octomj_topo_init(m, &p->topo, "octomj.isovolume")) {
    iso_free(p);
    return NULL;
  }
  if (p->topo.reduced) {
    mju_warning("octomj.isovolume: the penalty acts on radius joints; this model's arms "
                "have none (their volume is exact by construction)");
    iso_free(p);
    return NULL;
  }
  return p;
}

static void iso_compute(const mjModel* m, mjData* d, int instance, int capability_bit) {
  (void)capability_bit;
  const iso_t* p = (const iso_t*)d->plugin_data[instance];
  if (!p) return;
  const octomj_topo* t = &p->topo;
  const mjtNum* q = d->qpos;
  mjtNum* qf = d->qfrc_passive;
  for (int s = 0; s < t->nseg; s++) {
    mjtNum Rt, Rb;
    octomj_segment_radii(m, t, q, s, &Rt, &Rb);
    mjtNum h = q[t->strut_q[s]];
    mjtNum V = mjPI * h * (Rt * Rt + Rt * Rb + Rb * Rb) / 3.0;
    mjtNum V0 = t->V0[s];
    if (!(V0 > 0)) continue;
    mjtNum e = (V0 - V) / V0;

    /* conservative bulk term */
    mjtNum gk = -p->K * (V - V0) / V0;
    qf[t->strut_v[s]] += gk * mjPI * (Rt * Rt + Rt * Rb + Rb * Rb) / 3.0;
    qf[t->rad_v[s]] += gk * mjPI * h * (2 * Rt + Rb) / 3.0;
    if (t->rb_v[s] >= 0) qf[t->rb_v[s]] += gk * mjPI * h * (Rt + 2 * Rb) / 3.0;

    /* Eq. 18: along the longitudinal tendons */
    if (p->kl != 0) {
      mjtNum xi = p->kl * fabs(octomj_actuator_force(m, d, t->radial_act[s])) * e;
      if (xi != 0) {
        for (int i = 0; i < 4; i++) {
          int ten = t->long_ten[4 * s + i];
          if (ten < 0) continue;
          int adr = m->ten_J_rowadr[ten], nnz = m->ten_J_rownnz[ten];
          for (int k = adr; k < adr + nnz; k++) qf[m->ten_J_colind[k]] += d->ten_J[k] * xi;
        }
      }
    }
    /* Eq. 19: on the radius dof */
    if (p->kr != 0) {
      mjtNum sum = 0;
      for (int i = 0; i < 4; i++) sum += octomj_actuator_force(m, d, t->long_act[4 * s + i]);
      qf[t->rad_v[s]] += p->kr * fabs(sum) * e;
    }
  }
}

OCTOMJ_PASSIVE_PLUGIN(octomj_register_isovolume, "octomj.isovolume", iso, iso_t, iso_attr)
