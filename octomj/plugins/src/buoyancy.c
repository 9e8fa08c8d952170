/* octomj.buoyancy: buoyancy of the arm segments and of named bodies (paper Eqs. 22-23).
 *
 * MuJoCo's own gravity acts on the tissue masses (rho_o V0). This plugin adds, for every
 * segment, the buoyancy rho_water V_c (-g) at its centroid c = (p0 + p1)/2 on the platform
 * body, with g = m->opt.gravity and V_c = pi h (R_t^2 + R_t R_b + R_b^2)/3 the current
 * volume from qpos (Eq. 20), so that the net force is (rho_o V0 - rho_water V_c) g (Eq. 22).
 * For each name in `bodies` (space-separated) with the matching entry of `volumes` (m^3):
 * rho_water V (-g) at that body's centre of mass (xipos).
 * Attributes: rho_water, bodies, volumes.
 */
#include <stdlib.h>
#include <string.h>

#include "octomj_plugins.h"

typedef struct {
  octomj_topo topo;
  mjtNum rho;
  int nextra;
  int* extra_body;
  mjtNum* extra_vol;
} buoy_t;

static const char* buoy_attr[] = {"rho_water", "bodies", "volumes"};

static void buoy_free(buoy_t* b) {
  if (!b) return;
  octomj_topo_free(&b->topo);
  free(b->extra_body);
  free(b->extra_vol);
  free(b);
}

static buoy_t* buoy_new(const mjModel* m, int instance) {
  buoy_t* b = calloc(1, sizeof(buoy_t));
  int ok = 1;
  b->rho = octomj_attr_num(m, instance, "rho_water", 1000.0, &ok);
  int nb = octomj_attr_body_values(m, instance, "bodies", "volumes", 0, &b->extra_body,
                                   &b->extra_vol, "octomj.buoyancy");
  if (nb < 0) ok = 0;
  b->nextra = nb > 0 ? nb : 0;
  if (!ok || octomj_topo_init(m, &b->topo, "octomj.buoyancy")) {
    buoy_free(b);
    return NULL;
  }
  return b;
}

static void buoy_compute(const mjModel* m, mjData* d, int instance, int capability_bit) {
  (void)capability_bit;
  const buoy_t* b = (const buoy_t*)d->plugin_data[instance];
  if (!b) return;
  const octomj_topo* t = &b->topo;
  const mjtNum* g = m->opt.gravity;
  if (g[0] == 0 && g[1] == 0 && g[2] == 0) return;
  mj_markStack(d);
  mjtNum* acc = mj_stackAllocNum(d, 6 * m->nbody);
  mju_zero(acc, 6 * m->nbody);
  for (int s = 0; s < t->nseg; s++) {
    const mjtNum* p0 = d->xpos + 3 * t->pbody[s];
    const mjtNum* p1 = d->xpos + 3 * t->body[s];
    mjtNum V = octomj_segment_volume(m, t, d->qpos, s);
    mjtNum f[3];
    mju_scl3(f, g, -b->rho * V);
    /* c = (p0 + p1)/2 moves as the mean of the segment's two ends, so the power-consistent
       generalized force of F at c is (J_p0 + J_p1)^T F / 2: half at each end. */
    mjtNum half[3];
    mju_scl3(half, f, 0.5);
    octomj_acc_force(m, d, acc, t->pbody[s], half, p0);
    octomj_acc_force(m, d, acc, t->body[s], half, p1);
  }
  for (int i = 0; i < b->nextra; i++) {
    int id = b->extra_body[i];
    if (id <= 0) continue;
    mjtNum f[3];
    mju_scl3(f, g, -b->rho * b->extra_vol[i]);
    octomj_acc_force(m, d, acc, id, f, d->xipos + 3 * id);
  }
  octomj_acc_apply(m, d, acc, d->qfrc_passive);
  mj_freeStack(d);
}

OCTOMJ_PASSIVE_PLUGIN(octomj_register_buoyancy, "octomj.buoyancy", buoy, buoy_t, buoy_attr)
