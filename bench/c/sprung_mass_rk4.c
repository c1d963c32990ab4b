/* The hand-written C reference of vbi.generated.sprung_mass: a mass on a spring and dashpot
 * riding on the road (derivation/models/sprung_mass.py; the spring is the "tyre"), on n
 * sine modes, bonded, total surface velocity. The RK4, the bridge and the road: rk4_core.h.
 *
 * Coordinate: y_v from the static equilibrium, positive upward.
 *   m_v y_v'' = F - S,  F = S + k_v (h - y_v) + c_v (h' - y_v');  static load S = m_v g.
 */

#define N_VEHICLE 1
#define N_CONTACTS 1
#define VEHICLE_FIELDS(X) X(m_v) X(k_v) X(c_v) X(g)

typedef struct {
    double inv_m_v;
} model_t;

#include "rk4_core.h"

static void model_setup(run_t *r)
{
    const vbi_params *p = r->p;
    r->m.inv_m_v = 1.0 / p->m_v;
    r->static_load[0] = p->m_v * p->g;
    r->offset[0] = 0.0;
    r->tyre_k[0] = p->k_v;
    r->tyre_c[0] = p->c_v;
    r->tyre_dof[0] = 0;
}

static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd)
{
    (void)x;
    (void)xd;
    pdd[0] = dyn[0] * r->m.inv_m_v;
}
