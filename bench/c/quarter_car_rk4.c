/* The hand-written C reference of vbi.generated.quarter_car: a body on a suspension over
 * an axle mass on a tyre (derivation/models/quarter_car.py), on n sine modes, tyre bonded
 * to the surface, total surface velocity. The RK4, the bridge and the road: rk4_core.h.
 *
 * Coordinates: body y_a, axle y_t, from the static equilibrium, positive upward.
 *   suspension force (tension +) f = k_s (y_a - y_t) + c_s (y_a' - y_t');
 *   m_a y_a'' = -f,  m_t y_t'' = f + (F - S);  static tyre load S = (m_a + m_t) g.
 */

#define N_VEHICLE 2
#define N_CONTACTS 1
#define VEHICLE_FIELDS(X) X(m_a) X(m_t) X(k_s) X(c_s) X(k_t) X(c_t) X(g)

typedef struct {
    double inv_m_a, inv_m_t;
} model_t;

#include "rk4_core.h"

static void model_setup(run_t *r)
{
    const vbi_params *p = r->p;
    r->m.inv_m_a = 1.0 / p->m_a;
    r->m.inv_m_t = 1.0 / p->m_t;
    r->static_load[0] = (p->m_a + p->m_t) * p->g;
    r->offset[0] = 0.0;
    r->tyre_k[0] = p->k_t;
    r->tyre_c[0] = p->c_t;
    r->tyre_dof[0] = 1;
}

static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd)
{
    const vbi_params *p = r->p;
    const double f = p->k_s * (x[0] - x[1]) + p->c_s * (xd[0] - xd[1]);
    pdd[0] = -f * r->m.inv_m_a;
    pdd[1] = (f + dyn[0]) * r->m.inv_m_t;
}
