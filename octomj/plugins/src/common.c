/* Topology discovery, wrench accumulation and attribute parsing shared by the plugins. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "octomj_plugins.h"

static int jnt(const mjModel* m, const char* name, int* qadr, int* dadr) {
  int id = mj_name2id(m, mjOBJ_JOINT, name);
  if (id < 0) return -1;
  *qadr = m->jnt_qposadr[id];
  *dadr = m->jnt_dofadr[id];
  return 0;
}

void octomj_topo_free(octomj_topo* t) {
  free(t->body); free(t->pbody); free(t->strut_q); free(t->strut_v);
  free(t->rad_q); free(t->rad_v); free(t->rb_q); free(t->rb_v); free(t->rb_const);
  free(t->long_act); free(t->long_ten); free(t->radial_act); free(t->V0);
  free(t->h0); free(t->rt0); free(t->rb0);
  memset(t, 0, sizeof(*t));
}

int octomj_topo_init(const mjModel* m, octomj_topo* t, const char* plugin_name) {
  char name[128];
  memset(t, 0, sizeof(*t));
  t->central = mj_name2id(m, mjOBJ_BODY, "body");

  /* count segments */
  int n = 0;
  for (int a = 1; a <= 8; a++) {
    snprintf(name, sizeof(name), "arm%d_seg%02d", a, 1);
    if (mj_name2id(m, mjOBJ_BODY, name) < 0) break;
    for (int j = 1;; j++) {
      snprintf(name, sizeof(name), "arm%d_seg%02d", a, j);
      if (mj_name2id(m, mjOBJ_BODY, name) < 0) break;
      n++;
    }
  }
  t->nseg = n;
  int k = n > 0 ? n : 1;
  t->body = malloc(sizeof(int) * k); t->pbody = malloc(sizeof(int) * k);
  t->strut_q = malloc(sizeof(int) * k); t->strut_v = malloc(sizeof(int) * k);
  t->rad_q = malloc(sizeof(int) * k); t->rad_v = malloc(sizeof(int) * k);
  t->rb_q = malloc(sizeof(int) * k); t->rb_v = malloc(sizeof(int) * k);
  t->rb_const = malloc(sizeof(mjtNum) * k); t->V0 = malloc(sizeof(mjtNum) * k);
  t->long_act = malloc(sizeof(int) * 4 * k); t->long_ten = malloc(sizeof(int) * 4 * k);
  t->radial_act = malloc(sizeof(int) * k);
  t->h0 = malloc(sizeof(mjtNum) * k); t->rt0 = malloc(sizeof(mjtNum) * k);
  t->rb0 = malloc(sizeof(mjtNum) * k);

  int s = 0;
  for (int a = 1; a <= 8 && s < n; a++) {
    mjtNum rb_numeric = 0;
    snprintf(name, sizeof(name), "arm%d_base_radius", a);
    int nid = mj_name2id(m, mjOBJ_NUMERIC, name);
    if (nid < 0) {
      mju_warning("%s: custom numeric '%s' not found", plugin_name, name);
      octomj_topo_free(t);
      return -1;
    }
    rb_numeric = m->numeric_data[m->numeric_adr[nid]];
    snprintf(name, sizeof(name), "arm%d_base", a);
    int prev = mj_name2id(m, mjOBJ_BODY, name);
    if (prev < 0) {
      mju_warning("%s: body '%s' not found", plugin_name, name);
      octomj_topo_free(t);
      return -1;
    }
    /* the reduced arm (no radius joints): nominal radii (n_arm + 1) and struts (n_arm) */
    const mjtNum *nom_r = NULL, *nom_h = NULL;
    int nom_rn = 0, nom_hn = 0;
    snprintf(name, sizeof(name), "arm%d_nominal_radii", a);
    nid = mj_name2id(m, mjOBJ_NUMERIC, name);
    if (nid >= 0) { nom_r = m->numeric_data + m->numeric_adr[nid]; nom_rn = m->numeric_size[nid]; }
    snprintf(name, sizeof(name), "arm%d_nominal_struts", a);
    nid = mj_name2id(m, mjOBJ_NUMERIC, name);
    if (nid >= 0) { nom_h = m->numeric_data + m->numeric_adr[nid]; nom_hn = m->numeric_size[nid]; }
    int prev_q = -1, prev_v = -1;
    for (int j = 1; s < n; j++, s++) {
      snprintf(name, sizeof(name), "arm%d_seg%02d", a, j);
      int b = mj_name2id(m, mjOBJ_BODY, name);
      if (b < 0) break;
      t->body[s] = b;
      t->pbody[s] = prev;
      const char* what = NULL;
      char full[160];
      snprintf(full, sizeof(full), "%s_strut", name);
      if (jnt(m, full, &t->strut_q[s], &t->strut_v[s])) what = full;
      else {
        snprintf(full, sizeof(full), "%s_radius", name);
        if (jnt(m, full, &t->rad_q[s], &t->rad_v[s])) {
          t->rad_q[s] = t->rad_v[s] = -1;
          if (j >= nom_rn || j > nom_hn) {
            mju_warning("%s: joint '%s' not found, and no arm%d_nominal_radii / "
                        "arm%d_nominal_struts numerics for arm %d segment %d", plugin_name,
                        full, a, a, a, j);
            octomj_topo_free(t);
            return -1;
          }
          t->rt0[s] = nom_r[j];
          t->rb0[s] = nom_r[j - 1];
          t->h0[s] = nom_h[j - 1];
          t->reduced = 1;
        } else {
          t->rt0[s] = m->qpos0[t->rad_q[s]];
          t->rb0[s] = prev_q >= 0 ? m->qpos0[prev_q] : rb_numeric;
          t->h0[s] = m->qpos0[t->strut_q[s]];
        }
      }
      if (what) {
        mju_warning("%s: joint '%s' not found", plugin_name, what);
        octomj_topo_free(t);
        return -1;
      }
      t->rb_q[s] = prev_q;
      t->rb_v[s] = prev_v;
      t->rb_const[s] = rb_numeric;
      for (int i = 0; i < 4; i++) {
        snprintf(full, sizeof(full), "%s_long%d", name, i + 1);
        t->long_act[4 * s + i] = mj_name2id(m, mjOBJ_ACTUATOR, full);
        t->long_ten[4 * s + i] = mj_name2id(m, mjOBJ_TENDON, full);
      }
      snprintf(full, sizeof(full), "%s_radial", name);
      t->radial_act[s] = mj_name2id(m, mjOBJ_ACTUATOR, full);
      prev = b;
      prev_q = t->rad_q[s];
      prev_v = t->rad_v[s];
    }
  }
  for (s = 0; s < n; s++) t->V0[s] = octomj_segment_volume(m, t, m->qpos0, s);
  return 0;
}

void octomj_segment_radii(const mjModel* m, const octomj_topo* t, const mjtNum* qpos, int s,
                          mjtNum* Rt, mjtNum* Rb) {
  (void)m;
  if (t->rad_q[s] < 0) {
    mjtNum sc = octomj_radius_scale(t, qpos[t->strut_q[s]], s);
    *Rt = t->rt0[s] * sc;
    *Rb = t->rb0[s] * sc;
    return;
  }
  *Rt = qpos[t->rad_q[s]];
  *Rb = t->rb_q[s] >= 0 ? qpos[t->rb_q[s]] : t->rb_const[s];
}

mjtNum octomj_radius_scale(const octomj_topo* t, mjtNum h, int s) {
  /* a strut pushed (softly) through its limit towards zero keeps a finite radius */
  mjtNum hmin = 1e-6 * t->h0[s];
  return sqrt(t->h0[s] / (h > hmin ? h : hmin));
}

mjtNum octomj_segment_volume(const mjModel* m, const octomj_topo* t, const mjtNum* qpos, int s) {
  mjtNum Rt, Rb;
  octomj_segment_radii(m, t, qpos, s, &Rt, &Rb);
  mjtNum h = qpos[t->strut_q[s]];
  return mjPI * h * (Rt * Rt + Rt * Rb + Rb * Rb) / 3.0;
}

void octomj_point_velocity(const mjModel* m, const mjData* d, int b, const mjtNum p[3],
                           mjtNum v[3]) {
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[b];
  const mjtNum* w = d->cvel + 6 * b;
  mjtNum r[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  v[0] = w[3] + w[1] * r[2] - w[2] * r[1];
  v[1] = w[4] + w[2] * r[0] - w[0] * r[2];
  v[2] = w[5] + w[0] * r[1] - w[1] * r[0];
}

void octomj_acc_force(const mjModel* m, const mjData* d, mjtNum* acc, int b,
                      const mjtNum f[3], const mjtNum p[3]) {
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[b];
  mjtNum r[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  mjtNum* w = acc + 6 * b;
  w[0] += r[1] * f[2] - r[2] * f[1];
  w[1] += r[2] * f[0] - r[0] * f[2];
  w[2] += r[0] * f[1] - r[1] * f[0];
  w[3] += f[0];
  w[4] += f[1];
  w[5] += f[2];
}

void octomj_acc_apply(const mjModel* m, const mjData* d, mjtNum* acc, mjtNum* qfrc) {
  /* bodies are ordered so that parent id < child id; world (0) has no dofs */
  for (int b = m->nbody - 1; b > 0; b--) {
    int p = m->body_parentid[b];
    if (p > 0) {
      mjtNum* src = acc + 6 * b;
      mjtNum* dst = acc + 6 * p;
      for (int i = 0; i < 6; i++) dst[i] += src[i];
    }
  }
  for (int v = 0; v < m->nv; v++) {
    const mjtNum* cd = d->cdof + 6 * v;
    const mjtNum* w = acc + 6 * m->dof_bodyid[v];
    qfrc[v] += cd[0] * w[0] + cd[1] * w[1] + cd[2] * w[2] +
               cd[3] * w[3] + cd[4] * w[4] + cd[5] * w[5];
  }
}

mjtNum octomj_attr_num(const mjModel* m, int instance, const char* name, mjtNum dflt, int* ok) {
  const char* txt = mj_getPluginConfig(m, instance, name);
  if (!txt) return dflt;
  while (*txt == ' ' || *txt == '\t') txt++;
  if (!*txt) return dflt;
  char* end;
  mjtNum v = strtod(txt, &end);
  while (*end == ' ' || *end == '\t') end++;
  if (end == txt || *end) {
    mju_warning("octomj plugin: attribute '%s' = '%s' is not a number", name, txt);
    *ok = 0;
  }
  return v;
}

int octomj_attr_list(const mjModel* m, int instance, const char* name, mjtNum** out) {
  *out = NULL;
  const char* txt = mj_getPluginConfig(m, instance, name);
  if (!txt) return 0;
  int cap = 8, n = 0;
  mjtNum* buf = malloc(sizeof(mjtNum) * cap);
  const char* p = txt;
  for (;;) {
    while (*p == ' ' || *p == '\t' || *p == ',') p++;
    if (!*p) break;
    char* end;
    mjtNum v = strtod(p, &end);
    if (end == p) {
      mju_warning("octomj plugin: attribute '%s' = '%s' is not a list of numbers", name, txt);
      free(buf);
      return -1;
    }
    if (n == cap) { cap *= 2; buf = realloc(buf, sizeof(mjtNum) * cap); }
    buf[n++] = v;
    p = end;
  }
  if (!n) { free(buf); return 0; }
  *out = buf;
  return n;
}

static int attr_bodies(const mjModel* m, int instance, const char* name, int** out,
                       const char* plugin_name) {
  *out = NULL;
  const char* txt = mj_getPluginConfig(m, instance, name);
  if (!txt || !*txt) return 0;
  int* ids = malloc(sizeof(int) * (strlen(txt) / 2 + 1));
  int n = 0, ok = 1;
  const char* p = txt;
  char buf[256];
  for (;;) {
    while (*p == ' ' || *p == '\t' || *p == ',') p++;
    if (!*p) break;
    size_t k = 0;
    while (p[k] && p[k] != ' ' && p[k] != '\t' && p[k] != ',') k++;
    size_t kk = k < sizeof(buf) ? k : sizeof(buf) - 1;
    memcpy(buf, p, kk);
    buf[kk] = 0;
    p += k;
    int id = mj_name2id(m, mjOBJ_BODY, buf);
    if (id < 0) {
      mju_warning("%s: body '%s' not found", plugin_name, buf);
      ok = 0;
    }
    ids[n++] = id;
  }
  if (!ok) { free(ids); return -1; }
  if (!n) { free(ids); return 0; }
  *out = ids;
  return n;
}

int octomj_attr_body_values(const mjModel* m, int instance, const char* names_attr,
                            const char* values_attr, int nonneg, int** ids, mjtNum** values,
                            const char* plugin_name) {
  int nb = attr_bodies(m, instance, names_attr, ids, plugin_name);
  int nv = octomj_attr_list(m, instance, values_attr, values);
  if (nb < 0 || nv < 0) return -1;
  if (nb != nv) {
    mju_warning("%s: %d %s but %d %s", plugin_name, nb, names_attr, nv, values_attr);
    return -1;
  }
  for (int i = 0; nonneg && i < nv; i++) {
    if (!((*values)[i] >= 0)) {
      mju_warning("%s: %s[%d] = %g must be >= 0", plugin_name, values_attr, i, (*values)[i]);
      return -1;
    }
  }
  return nb;
}

mjtNum octomj_actuator_force(const mjModel* m, const mjData* d, int a) {
  if (a < 0) return 0;
  mjtNum x;
  if (m->actuator_dyntype[a] != mjDYN_NONE && m->actuator_actadr[a] >= 0) {
    x = d->act[m->actuator_actadr[a] + m->actuator_actnum[a] - 1];
  } else {
    x = d->ctrl[a];
    if (m->actuator_ctrllimited[a] && !(m->opt.disableflags & mjDSBL_CLAMPCTRL)) {
      mjtNum lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
      x = x < lo ? lo : (x > hi ? hi : x);
    }
  }
  return m->actuator_gainprm[mjNGAIN * a] * x;
}
