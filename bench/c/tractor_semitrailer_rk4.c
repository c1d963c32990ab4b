/* The hand-written C reference of vbi.generated.tractor_semitrailer: a 2-axle tractor and a
 * tridem semi-trailer articulated at the fifth wheel (derivation/models/
 * tractor_semitrailer.py), on n sine modes, tyres bonded to the surface, total surface
 * velocity. The RK4, the bridge and the road: rk4_core.h.
 *
 * Coordinates (the kernel's order): axles y_t1..y_t5, then the tractor body above axle 1
 * y_1, its pitch theta1 and the trailer's pitch theta2 about the fifth wheel (nose up),
 * from the static equilibrium, positive upward. With p = (y_1, theta1, theta2) the body
 * points above the axles are z = D p:
 *   axle 1 (1, 0, 0); axle 2 (1, -w1, 0); trailer axle j (1, -f1, -b_j),
 *   b = (w2 - s3, w2, w2 + s3) behind the fifth wheel;
 * the centres of mass move c1 . p' and c2 . p', c1 = (1, -a1, 0), c2 = (1, -f1, -a2), so
 *   M = m_a1 c1 c1^T + m_a2 c2 c2^T + diag(0, J1, J2)   (the hinge couples all three);
 *   f_j = k_j (z_j - y_tj) + c_j (z_j' - y_tj')   (tension +);
 *   M p'' = -D^T f  (p'' = -A f with A = M^-1 D^T, once per run),
 *   m_tj y_tj'' = f_j + (F_j - S_j);
 * static loads: the bodies on five suspensions in series with the tyres, the weights'
 * generalized force g (m_a1 c1 + m_a2 c2) (axle_statics).
 */

#define N_VEHICLE 8
#define N_CONTACTS 5
#define VEHICLE_FIELDS(X) \
    X(m_a1) X(J1) X(m_a2) X(J2) X(m_t1) X(m_t2) X(m_t3) X(w1) X(a1) X(f1) X(a2) X(w2) X(s3) \
    X(k1) X(k2) X(k3) X(c1) X(c2) X(c3) X(k_t1) X(k_t2) X(k_t3) X(c_t1) X(c_t2) X(c_t3) X(g)

typedef struct {
    double D[5][3], A[3][5], k[5], c[5], inv_m_t[5];
} model_t;

#include "rk4_core.h"
#include "axle_statics.h"

static void model_setup(run_t *r)
{
    const vbi_params *p = r->p;
    model_t *m = &r->m;
    const double arm[3] = {p->w2 - p->s3, p->w2, p->w2 + p->s3};
    const double D[5][3] = {{1.0, 0.0, 0.0}, {1.0, -p->w1, 0.0}, {1.0, -p->f1, -arm[0]},
                            {1.0, -p->f1, -arm[1]}, {1.0, -p->f1, -arm[2]}};
    const double mass[5] = {p->m_t1, p->m_t2, p->m_t3, p->m_t3, p->m_t3};
    const double k[5] = {p->k1, p->k2, p->k3, p->k3, p->k3};
    const double c[5] = {p->c1, p->c2, p->c3, p->c3, p->c3};
    const double kt[5] = {p->k_t1, p->k_t2, p->k_t3, p->k_t3, p->k_t3};
    const double ct[5] = {p->c_t1, p->c_t2, p->c_t3, p->c_t3, p->c_t3};
    const double offset[5] = {0.0, -p->w1, -(p->f1 + arm[0]), -(p->f1 + arm[1]),
                              -(p->f1 + arm[2])};
    for (int j = 0; j < 5; ++j) {
        for (int i = 0; i < 3; ++i)
            m->D[j][i] = D[j][i];
        m->k[j] = k[j];
        m->c[j] = c[j];
        m->inv_m_t[j] = 1.0 / mass[j];
        r->offset[j] = offset[j];
        r->tyre_k[j] = kt[j];
        r->tyre_c[j] = ct[j];
        r->tyre_dof[j] = j;
    }
    const double c1[3] = {1.0, -p->a1, 0.0}, c2[3] = {1.0, -p->f1, -p->a2};
    double M[9], A[3 * 5], weight[3];
    for (int i = 0; i < 3; ++i) {
        weight[i] = p->g * (p->m_a1 * c1[i] + p->m_a2 * c2[i]);
        for (int j = 0; j < 3; ++j)
            M[3 * i + j] = p->m_a1 * c1[i] * c1[j] + p->m_a2 * c2[i] * c2[j];
        for (int j = 0; j < 5; ++j)
            A[5 * i + j] = D[j][i];
    }
    M[4] += p->J1;
    M[8] += p->J2;
    solve_linear(3, M, A, 5);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 5; ++j)
            m->A[i][j] = A[5 * i + j];
    axle_statics(r, p->g, 3, &D[0][0], weight, k, mass);
}

static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd)
{
    const model_t *m = &r->m;
    double f[5];
    for (int j = 0; j < 5; ++j) {
        const double z = m->D[j][0] * x[5] + m->D[j][1] * x[6] + m->D[j][2] * x[7];
        const double zd = m->D[j][0] * xd[5] + m->D[j][1] * xd[6] + m->D[j][2] * xd[7];
        f[j] = m->k[j] * (z - x[j]) + m->c[j] * (zd - xd[j]);
        pdd[j] = (f[j] + dyn[j]) * m->inv_m_t[j];
    }
    for (int i = 0; i < 3; ++i) {
        double sum = 0.0;
        for (int j = 0; j < 5; ++j)
            sum += m->A[i][j] * f[j];
        pdd[5 + i] = -sum;
    }
}
