/* The hand-written C reference of vbi.generated.moving_force: a constant force P moving
 * along the beam (derivation/models/moving_force.py), on n sine modes. The RK4, the bridge
 * and the road: rk4_core.h.
 *
 * No vehicle coordinates; no tyre: the contact force is F = P (N, downward on the beam)
 * whatever the road or the bridge's state (a force does no work on the roughness), so the
 * core reads no road and forms no contact sums (TYRES 0): per stage only the modal loads
 * P phi_j(xi) / modal mass.
 */

#define N_VEHICLE 0
#define N_CONTACTS 1
#define TYRES 0
#define VEHICLE_FIELDS(X) X(P)

typedef struct {
    char unused;
} model_t;

#include "rk4_core.h"

static void model_setup(run_t *r)
{
    r->static_load[0] = r->p->P;
    r->offset[0] = 0.0;
    r->tyre_k[0] = 0.0; /* unused (TYRES 0) */
    r->tyre_c[0] = 0.0;
    r->tyre_dof[0] = -1;
}

static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd)
{
    (void)r;
    (void)x;
    (void)xd;
    (void)dyn;
    (void)pdd;
}
