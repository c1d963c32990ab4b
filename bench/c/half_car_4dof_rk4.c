/* The hand-written C reference of vbi.generated.half_car_4dof: body bounce and pitch on two
 * axle masses (derivation/models/half_car_4dof.py), on n sine modes, tyres bonded to the
 * surface, total surface velocity. The RK4, the bridge and the road: rk4_core.h.
 *
 * Coordinates: body bounce y_a, pitch theta (nose up), axles y_t1, y_t2, from the static
 * equilibrium, positive upward; front axle +b1, rear axle -b2 from the centre of mass.
 *   f_1 = k1 (y_a + b1 theta - y_t1) + c1 (rates),  f_2 = k2 (y_a - b2 theta - y_t2) + ...;
 *   m_a y_a'' = -(f_1 + f_2),  J theta'' = -b1 f_1 + b2 f_2,  m_ti y_ti'' = f_i + (F_i - S_i);
 *   static axle loads S_1 = g (m_a b2 / (b1 + b2) + m_t1), S_2 = g (m_a b1 / (b1 + b2) + m_t2).
 */

#define N_VEHICLE 4
#define N_CONTACTS 2
#define VEHICLE_FIELDS(X) \
    X(m_a) X(J) X(m_t1) X(m_t2) X(b1) X(b2) X(k1) X(k2) X(c1) X(c2) X(k_t1) X(k_t2) X(c_t1) \
    X(c_t2) X(g)

typedef struct {
    double inv_m_a, inv_J, inv_m_t1, inv_m_t2;
} model_t;

#include "rk4_core.h"

static void model_setup(run_t *r)
{
    const vbi_params *p = r->p;
    model_t *m = &r->m;
    m->inv_m_a = 1.0 / p->m_a;
    m->inv_J = 1.0 / p->J;
    m->inv_m_t1 = 1.0 / p->m_t1;
    m->inv_m_t2 = 1.0 / p->m_t2;
    r->static_load[0] = p->g * (p->m_a * p->b2 / (p->b1 + p->b2) + p->m_t1);
    r->static_load[1] = p->g * (p->m_a * p->b1 / (p->b1 + p->b2) + p->m_t2);
    r->offset[0] = p->b1;
    r->offset[1] = -p->b2;
    r->tyre_k[0] = p->k_t1;
    r->tyre_k[1] = p->k_t2;
    r->tyre_c[0] = p->c_t1;
    r->tyre_c[1] = p->c_t2;
    r->tyre_dof[0] = 2;
    r->tyre_dof[1] = 3;
}

static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd)
{
    const vbi_params *p = r->p;
    const model_t *m = &r->m;
    const double f1 = p->k1 * (x[0] + p->b1 * x[1] - x[2]) + p->c1 * (xd[0] + p->b1 * xd[1] - xd[2]);
    const double f2 = p->k2 * (x[0] - p->b2 * x[1] - x[3]) + p->c2 * (xd[0] - p->b2 * xd[1] - xd[3]);
    pdd[0] = -(f1 + f2) * m->inv_m_a;
    pdd[1] = (-p->b1 * f1 + p->b2 * f2) * m->inv_J;
    pdd[2] = (f1 + dyn[0]) * m->inv_m_t1;
    pdd[3] = (f2 + dyn[1]) * m->inv_m_t2;
}
