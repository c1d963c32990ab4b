/* The hand-written C reference of vbi.generated.half_car: the paper's 6-DOF half car
 * (derivation/models/half_car.py) on n sine modes, tyres bonded to the surface, total
 * surface velocity (paper eq. 10). The RK4, the bridge and the road: rk4_core.h.
 *
 * Coordinates (the kernel's order): body bounce y_a, pitch theta (nose up), driver and
 * passenger seats y_s1, y_s2, front and rear axles y_t1, y_t2; all from the static
 * equilibrium, positive upward. Front axle +b1, rear axle -b2, driver seat +d1, passenger
 * seat -d2 from the body's centre of mass. Link forces, positive in tension of the
 * spring-damper (upper end above lower):
 *   f_1 = k1 (y_a + b1 theta - y_t1) + c1 (rates),  f_2 = k2 (y_a - b2 theta - y_t2) + ...,
 *   fs_1 = k_s1 (y_a + d1 theta - y_s1) + ...,       fs_2 = k_s2 (y_a - d2 theta - y_s2) + ...;
 *   m_a y_a'' = -(f_1 + f_2 + fs_1 + fs_2),  J theta'' = -b1 f_1 + b2 f_2 - d1 fs_1 + d2 fs_2,
 *   m_si y_si'' = fs_i,  m_ti y_ti'' = f_i + (F_i - S_i);
 * static axle loads (eq. 3), with the seats' masses on the body:
 *   S_1 = g ((b2 M + d1 m_s1 - d2 m_s2) / (b1 + b2) + m_t1),  M = m_a + m_s1 + m_s2,
 *   S_2 = g ((b1 M - d1 m_s1 + d2 m_s2) / (b1 + b2) + m_t2).
 */

#define N_VEHICLE 6
#define N_CONTACTS 2
#define VEHICLE_FIELDS(X) \
    X(m_a) X(J) X(m_s1) X(m_s2) X(m_t1) X(m_t2) X(b1) X(b2) X(d1) X(d2) X(k1) X(k2) X(k_t1) \
    X(k_t2) X(k_s1) X(k_s2) X(c1) X(c2) X(c_t1) X(c_t2) X(c_s1) X(c_s2) X(g)

typedef struct {
    double inv_m_a, inv_J, inv_m_s1, inv_m_s2, inv_m_t1, inv_m_t2;
} model_t;

#include "rk4_core.h"

static void model_setup(run_t *r)
{
    const vbi_params *p = r->p;
    model_t *m = &r->m;
    m->inv_m_a = 1.0 / p->m_a;
    m->inv_J = 1.0 / p->J;
    m->inv_m_s1 = 1.0 / p->m_s1;
    m->inv_m_s2 = 1.0 / p->m_s2;
    m->inv_m_t1 = 1.0 / p->m_t1;
    m->inv_m_t2 = 1.0 / p->m_t2;
    const double sprung = p->m_a + p->m_s1 + p->m_s2, moment = p->d1 * p->m_s1 - p->d2 * p->m_s2;
    r->static_load[0] = p->g * ((p->b2 * sprung + moment) / (p->b1 + p->b2) + p->m_t1);
    r->static_load[1] = p->g * ((p->b1 * sprung - moment) / (p->b1 + p->b2) + p->m_t2);
    r->offset[0] = p->b1;
    r->offset[1] = -p->b2;
    r->tyre_k[0] = p->k_t1;
    r->tyre_k[1] = p->k_t2;
    r->tyre_c[0] = p->c_t1;
    r->tyre_c[1] = p->c_t2;
    r->tyre_dof[0] = 4;
    r->tyre_dof[1] = 5;
}

static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd)
{
    const vbi_params *p = r->p;
    const model_t *m = &r->m;
    const double y_a = x[0], th = x[1], y_s1 = x[2], y_s2 = x[3], y_t1 = x[4], y_t2 = x[5];
    const double v_a = xd[0], w_th = xd[1], v_s1 = xd[2], v_s2 = xd[3], v_t1 = xd[4],
                 v_t2 = xd[5];
    const double f1 = p->k1 * (y_a + p->b1 * th - y_t1) + p->c1 * (v_a + p->b1 * w_th - v_t1);
    const double f2 = p->k2 * (y_a - p->b2 * th - y_t2) + p->c2 * (v_a - p->b2 * w_th - v_t2);
    const double fs1 = p->k_s1 * (y_a + p->d1 * th - y_s1)
                       + p->c_s1 * (v_a + p->d1 * w_th - v_s1);
    const double fs2 = p->k_s2 * (y_a - p->d2 * th - y_s2)
                       + p->c_s2 * (v_a - p->d2 * w_th - v_s2);
    pdd[0] = -(f1 + f2 + fs1 + fs2) * m->inv_m_a;
    pdd[1] = (-p->b1 * f1 + p->b2 * f2 - p->d1 * fs1 + p->d2 * fs2) * m->inv_J;
    pdd[2] = fs1 * m->inv_m_s1;
    pdd[3] = fs2 * m->inv_m_s2;
    pdd[4] = (f1 + dyn[0]) * m->inv_m_t1;
    pdd[5] = (f2 + dyn[1]) * m->inv_m_t2;
}
