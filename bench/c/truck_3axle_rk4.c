/* The hand-written C reference of vbi.generated.truck_3axle: a rigid body (bounce, pitch)
 * on a steer axle and a tandem (derivation/models/truck_3axle.py), on n sine modes, tyres
 * bonded to the surface, total surface velocity. The RK4, the bridge and the road:
 * rk4_core.h.
 *
 * Coordinates (the kernel's order): axles y_t1, y_t2, y_t3, then body bounce y_a and pitch
 * theta (nose up), from the static equilibrium, positive upward. Axle j at the arm s_j
 * from the centre of mass: s = (b1, -(b2 - s2/2), -(b2 + s2/2)).
 *   f_j = k_j (y_a + s_j theta - y_tj) + c_j (y_a' + s_j theta' - y_tj')   (tension +);
 *   m_a y_a'' = -sum_j f_j,  J theta'' = -sum_j s_j f_j,  m_tj y_tj'' = f_j + (F_j - S_j);
 * static loads: the body on three suspensions in series with the tyres (axle_statics).
 */

#define N_VEHICLE 5
#define N_CONTACTS 3
#define VEHICLE_FIELDS(X) \
    X(m_a) X(J) X(m_t1) X(m_t2) X(b1) X(b2) X(s2) X(k1) X(k2) X(c1) X(c2) X(k_t1) X(k_t2) \
    X(c_t1) X(c_t2) X(g)

typedef struct {
    double arm[3], k[3], c[3], inv_m_t[3], inv_m_a, inv_J;
} model_t;

#include "rk4_core.h"
#include "axle_statics.h"

static void model_setup(run_t *r)
{
    const vbi_params *p = r->p;
    model_t *m = &r->m;
    const double arm[3] = {p->b1, -(p->b2 - p->s2 / 2), -(p->b2 + p->s2 / 2)};
    const double mass[3] = {p->m_t1, p->m_t2, p->m_t2};
    const double k[3] = {p->k1, p->k2, p->k2}, c[3] = {p->c1, p->c2, p->c2};
    double D[3 * 2];
    for (int j = 0; j < 3; ++j) {
        m->arm[j] = arm[j];
        m->k[j] = k[j];
        m->c[j] = c[j];
        m->inv_m_t[j] = 1.0 / mass[j];
        r->offset[j] = arm[j];
        r->tyre_k[j] = j ? p->k_t2 : p->k_t1;
        r->tyre_c[j] = j ? p->c_t2 : p->c_t1;
        r->tyre_dof[j] = j;
        D[2 * j] = 1.0;
        D[2 * j + 1] = arm[j];
    }
    m->inv_m_a = 1.0 / p->m_a;
    m->inv_J = 1.0 / p->J;
    const double weight[2] = {p->m_a * p->g, 0.0};
    axle_statics(r, p->g, 2, D, weight, k, mass);
}

static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd)
{
    const model_t *m = &r->m;
    double force = 0.0, moment = 0.0;
    for (int j = 0; j < 3; ++j) {
        const double f = m->k[j] * (x[3] + m->arm[j] * x[4] - x[j])
                         + m->c[j] * (xd[3] + m->arm[j] * xd[4] - xd[j]);
        force += f;
        moment += m->arm[j] * f;
        pdd[j] = (f + dyn[j]) * m->inv_m_t[j];
    }
    pdd[3] = -force * m->inv_m_a;
    pdd[4] = -moment * m->inv_J;
}
