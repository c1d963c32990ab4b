/* The hand-written C reference's RK4 for any library vehicle on tyres (or a moving force)
 * crossing n sine modes of a simply supported beam: what vbi.generated.<model>.rk4
 * integrates with bonded contacts and the total surface velocity (paper eq. 10).
 *
 * A model file (bench/c/<model>_rk4.c) defines, then includes this file:
 *   N_VEHICLE, N_CONTACTS        the vehicle's coordinates and contacts, in the kernel's order;
 *   TYRES 0                      (optional) contact forces that do not depend on the state
 *                                or the road (a moving force): the road, the contact sums
 *                                and the shapes' slopes are then not computed at all;
 *   VEHICLE_FIELDS(X)            its parameters, X(name) each (SI units, the kernel's names);
 *   model_t                      what its set-up computes once per run;
 * and after it, by hand from the model's energies:
 *   model_setup(r)      the contacts' offsets from u(t), tyre stiffness and damping, the
 *                       coordinate each tyre acts on (-1: none) and the static contact loads
 *                       S_k, plus its own coefficients in r->m;
 *   accelerations(r, x, xd, dyn, pdd)
 *                       the vehicle's accelerations from its state and the dynamic tyre
 *                       forces dyn_k = F_k - S_k (upward on the tyre's coordinate).
 *
 * Per contact k at xi_k(t) = u(t) + offset_k, u = u0 + v t + a t^2 / 2:
 *   on the bridge (Lambda_k = 1) for 0 < xi_k < L, the flags taken at each step's midpoint;
 *   surface height   h_k = r(xi_k) + Lambda_k w(xi_k),  w = sum_j phi_j q_j;
 *   surface velocity h_k' = u' r'(xi_k) + Lambda_k (sum_j phi_j q_j' + u' sum_j phi_j' q_j);
 *   contact force (compression +) F_k = S_k + k_tk (h_k - y_tk) + c_tk (h_k' - y_tk');
 *   modes: q_j'' + damping_j q_j' + omega2_j q_j = -sum_k Lambda_k F_k phi_j(xi_k) / modal_mass,
 *     phi_j(x) = amplitude sin(j pi x / L) (not zeroed off the span: Lambda_k does it).
 *
 * The road is read from vbi's road table ([x0, h, r0, r0', r1, r1', ...], cubic Hermite,
 * clamped outside: vbi.generated.<model>.road_at). Classical RK4 over the given grid; per
 * step it writes the state, the accelerations (p'', q'') and the outputs (contact forces
 * F_1..F_K in N, midspan deflection y(L/2) in m) at the step's start, as kernel.rk4 does
 * (the last row with the last step's flags).
 *
 * Written for speed:
 * - O(n) per stage, and one pass over the modes per stage: the pass that forms the modal
 *   accelerations also takes the RK4 update and the 3 K contact sums of the next stage;
 * - modes padded to a multiple of LANES with zero shapes and rates (they stay exactly 0)
 *   and the loops written on LANES-wide vectors, the sums kept as LANES fixed-order
 *   partial sums: vectorised without reassociation, the same bits on every run;
 * - mode shapes at the contacts only at the step's middle and end (the end is the next
 *   step's start): one sincos per instant (contact k's first harmonic is contact 1's
 *   rotated by the fixed angle pi (offset_1 - offset_k) / L), then an angle-addition
 *   recurrence in strides of LANES modes, the 2 K chains (K contacts x 2 instants) in one
 *   loop when 2 K <= 4, else one loop per instant;
 * - road heights and slopes once per distinct instant (stages 2 and 3 share t + dt/2);
 * - parameter-only coefficients (reciprocal masses, static loads) once per run;
 * - one allocation per run, none in the loop.
 *
 * Variants for profiling the generated kernel against this one (-D switches; each makes
 * the C do one thing the way the kernel does it; results agree to round-off all the same):
 *   SERIAL_SHAPES  shapes at mid and end of each step by the serial recurrence over all
 *                  modes, one sin and one cos per contact and instant (4 K per step);
 *   SERIAL_SUMS    the contact sums, modal accelerations and RK4 update in separate scalar
 *                  loops with one accumulator per sum (no vectors, as numba without
 *                  reassociation compiles them);
 *   STAGE_ROAD     the road read and the contact positions formed at every stage (4 per
 *                  step and contact instead of 2).
 *
 * vbi_rk4 returns -1, or the index of the first step whose state is not finite, or -2 if
 * the work space could not be allocated. vbi_fields names the parameter struct's fields in
 * order (the Python adapter, bench/c_reference.py, fills the struct by name).
 */

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LANES 4
#define K N_CONTACTS
#ifndef TYRES
#define TYRES 1
#endif
/* C has no zero-length arrays: a vehicle without coordinates (a moving force) keeps one */
#define VEHICLE_SLOTS (N_VEHICLE > 0 ? N_VEHICLE : 1)

/* LANES doubles, one AVX register (GNU C vector extension, gcc and clang): the modal loops
 * are written on it, so they vectorise whatever the compiler's cost model says */
typedef double v4 __attribute__((vector_size(LANES * sizeof(double))));
#define V(array, j) (*(v4 *)((array) + (j)))
#define ZERO ((v4){0.0, 0.0, 0.0, 0.0})
#define REDUCE(a) (((a)[0] + (a)[1]) + ((a)[2] + (a)[3]))

#define DECLARE_FIELD(name) double name;
#define NAME_FIELD(name) #name " "

typedef struct {
    /* motion: u(t) = u0 + v t + a t^2 / 2, m */
    double u0, v, a;
    /* vehicle, SI units (derivation/models/<model>.py) */
    VEHICLE_FIELDS(DECLARE_FIELD)
    /* bridge: span L (m), phi_j(x) = amplitude sin(j pi x / L), the modal mass of every mode */
    double L, amplitude, modal_mass;
} vbi_params;

const char vbi_fields[] = "u0 v a " VEHICLE_FIELDS(NAME_FIELD) "L amplitude modal_mass";

/* The shapes at one instant are one block of 2 K npad doubles: phi_j(xi_k) for each k,
 * then phi_j'(xi_k) for each k. */
#define PHI(block, k) ((block) + (k) * r->npad)
#define DPHI(block, k) ((block) + (K + (k)) * r->npad)

/* the contact sums of a stage state: w, w' (slope) and w_dot under each contact, y(L/2) */
typedef struct {
    double w[K], slope[K], rate[K], midspan;
} sums_t;

/* road height and slope under each contact at one instant */
typedef struct {
    double r[K], dr[K];
} road_t;

/* everything a run computes once: coefficients, per-mode constants, work arrays */
typedef struct {
    const vbi_params *p;
    int n_modes, npad;
    /* contacts (model_setup): offset from u(t), tyre, its coordinate, static load */
    double offset[K], tyre_k[K], tyre_c[K], static_load[K];
    int tyre_dof[K];
    model_t m; /* the model's own coefficients */
    double inv_modal_mass;
    double cos_gap[K], sin_gap[K]; /* of pi (offset_1 - offset_k) / L */
    double pi_over_L;
    const double *road;
    double road_points, road_x0, road_h, road_inv_h;
    /* per mode, npad each */
    double *omega2, *damping, *scale, *dscale, *midspan, *qdd;
    /* modal state: x (step start), stage state, RK4 increments */
    double *xq, *xqd, *q, *qd, *inc_q, *inc_qd;
} run_t;

/* the model file's part, by hand from its energies (see the top of this file) */
static void model_setup(run_t *r);
static inline void accelerations(const run_t *r, const double *x, const double *xd,
                                 const double *dyn, double *pdd);

static inline void road_at(const run_t *r, double x, double *height, double *slope)
{
    const double n_points = r->road_points, h = r->road_h;
    double s = (x - r->road_x0) * r->road_inv_h;
    s = s < 0.0 ? 0.0 : s;
    s = s > n_points - 1.0 ? n_points - 1.0 : s;
    long j = (long)s;
    j = j > (long)n_points - 2 ? (long)n_points - 2 : j;
    const double tau = s - (double)j;
    const double *node = r->road + 2 + 2 * j;
    const double r0 = node[0], d0 = node[1] * h, r1 = node[2], d1 = node[3] * h;
    const double tau2 = tau * tau, tau3 = tau2 * tau;
    *height = (2.0 * tau3 - 3.0 * tau2 + 1.0) * r0 + (tau3 - 2.0 * tau2 + tau) * d0
              + (-2.0 * tau3 + 3.0 * tau2) * r1 + (tau3 - tau2) * d1;
    *slope = ((6.0 * tau2 - 6.0 * tau) * r0 + (3.0 * tau2 - 4.0 * tau + 1.0) * d0
              + (6.0 * tau - 6.0 * tau2) * r1 + (3.0 * tau2 - 2.0 * tau) * d1) * r->road_inv_h;
}

static inline double position(const vbi_params *p, double t)
{
    return p->u0 + p->v * t + 0.5 * p->a * t * t;
}

static inline void road_under(const run_t *r, double u, road_t *out)
{
    if (!TYRES)
        return;
    for (int k = 0; k < K; ++k)
        road_at(r, u + r->offset[k], &out->r[k], &out->dr[k]);
}

static inline void flags_at(const run_t *r, double u, double *flag)
{
    for (int k = 0; k < K; ++k) {
        const double xi = u + r->offset[k];
        flag[k] = (0.0 < xi && xi < r->p->L) ? 1.0 : 0.0;
    }
}

#ifndef SERIAL_SHAPES
/* sin and cos of (l+1) theta, l = 0..LANES-1, by the serial angle-addition recurrence */
static inline void first_lanes(double sin1, double cos1, v4 *s, v4 *c)
{
    double sv[LANES], cv[LANES];
    sv[0] = sin1;
    cv[0] = cos1;
    for (int l = 1; l < LANES; ++l) {
        sv[l] = sv[l - 1] * cos1 + cv[l - 1] * sin1;
        cv[l] = cv[l - 1] * cos1 - sv[l - 1] * sin1;
    }
    memcpy(s, sv, sizeof sv);
    memcpy(c, cv, sizeof cv);
}

/* The first lanes of contact k's chain at the instant of motion u, into s[k], c[k]. */
static inline __attribute__((always_inline)) void instant_lanes(const run_t *r, double u,
                                                                v4 *s, v4 *c)
{
    const double theta = r->pi_over_L * (u + r->offset[0]);
    const double s1 = sin(theta), c1 = cos(theta);
    first_lanes(s1, c1, &s[0], &c[0]);
    for (int k = 1; k < K; ++k)
        first_lanes(s1 * r->cos_gap[k] - c1 * r->sin_gap[k],
                    c1 * r->cos_gap[k] + s1 * r->sin_gap[k], &s[k], &c[k]);
}

/* The recurrence over the modes for `chains` chains at once: chain m writes phi[m] and
 * dphi[m]. scale[j], dscale[j] are amplitude and amplitude (j+1) pi / L for j < n, 0 for
 * the padding, so the padded shapes are 0. */
static inline __attribute__((always_inline)) void chain_shapes(
    const run_t *r, int chains, v4 *s, v4 *c, double **phi, double **dphi)
{
    v4 S[2 * K], C[2 * K]; /* sin and cos of LANES theta */
    for (int m = 0; m < chains; ++m) {
        S[m] = s[m][LANES - 1] + ZERO;
        C[m] = c[m][LANES - 1] + ZERO;
    }
    const double *scale = r->scale, *dscale = r->dscale;
    for (int j = 0; j < r->npad; j += LANES) {
        const v4 sc = V(scale, j), dsc = V(dscale, j);
        for (int m = 0; m < chains; ++m) {
            V(phi[m], j) = sc * s[m];
            if (TYRES)
                V(dphi[m], j) = dsc * c[m];
            const v4 sn = s[m] * C[m] + c[m] * S[m];
            c[m] = c[m] * C[m] - s[m] * S[m];
            s[m] = sn;
        }
    }
}

/* The shape blocks at two instants (motion u_a, u_b). */
static inline __attribute__((always_inline)) void contact_shapes(
    const run_t *r, double u_a, double u_b, double *block_a, double *block_b)
{
    v4 s[2 * K], c[2 * K]; /* chains: (a, contact 1..K), (b, contact 1..K) */
    double *phi[2 * K], *dphi[2 * K];
    instant_lanes(r, u_a, s, c);
    instant_lanes(r, u_b, s + K, c + K);
    for (int k = 0; k < K; ++k) {
        phi[k] = PHI(block_a, k);
        dphi[k] = DPHI(block_a, k);
        phi[K + k] = PHI(block_b, k);
        dphi[K + k] = DPHI(block_b, k);
    }
    if (2 * K <= 4) {
        chain_shapes(r, 2 * K, s, c, phi, dphi);
    } else {
        chain_shapes(r, K, s, c, phi, dphi);
        chain_shapes(r, K, s + K, c + K, phi + K, dphi + K);
    }
}
#else
/* the kernel's way: per contact and instant, sin and cos, then the serial recurrence */
static inline __attribute__((always_inline)) void contact_shapes(
    const run_t *r, double u_a, double u_b, double *block_a, double *block_b)
{
    const double u[2] = {u_a, u_b};
    double *block[2] = {block_a, block_b};
    for (int i = 0; i < 2; ++i)
        for (int k = 0; k < K; ++k) {
            const double angle = r->pi_over_L * (u[i] + r->offset[k]);
            const double s1 = sin(angle), c1 = cos(angle);
            double *phi = PHI(block[i], k), *dphi = DPHI(block[i], k);
            double s = s1, c = c1;
            for (int j = 0; j < r->npad; ++j) {
                phi[j] = r->scale[j] * s;
                dphi[j] = r->dscale[j] * c;
                const double sn = s * c1 + c * s1;
                c = c * c1 - s * s1;
                s = sn;
            }
        }
}
#endif

/* contact forces F, the modal loads g_k = Lambda_k F_k / mass and the vehicle's
 * accelerations pdd at a stage state */
static inline void stage_forces(const run_t *r, const double *x, const double *xd,
                                const road_t *road, double u_dot, const double *flag,
                                const sums_t *sum, double *pdd, double *F, double *g)
{
    double dyn[K];
    if (!TYRES) {
        for (int k = 0; k < K; ++k) {
            F[k] = r->static_load[k];
            dyn[k] = 0.0;
            g[k] = (flag[k] * r->inv_modal_mass) * F[k];
        }
        accelerations(r, x, xd, dyn, pdd);
        return;
    }
    for (int k = 0; k < K; ++k) {
        const int dof = r->tyre_dof[k];
        const double kt = r->tyre_k[k], ct = r->tyre_c[k];
        /* grouped so that the chain from the contact sums (the stage's critical path)
         * to g is three fused multiply-adds and a product */
        const double vehicle_part = dof < 0 ? r->static_load[k]
                                            : r->static_load[k] - kt * x[dof] - ct * xd[dof];
        const double h = road->r[k] + flag[k] * sum->w[k];
        const double hd = flag[k] * sum->rate[k]
                          + ((flag[k] * u_dot) * sum->slope[k] + u_dot * road->dr[k]);
        F[k] = ct * hd + (kt * h + vehicle_part);
        dyn[k] = F[k] - r->static_load[k];
        g[k] = (flag[k] * r->inv_modal_mass) * F[k];
    }
    accelerations(r, x, xd, dyn, pdd);
}

enum { FIRST, MIDDLE, LAST };

#ifndef SERIAL_SUMS
/* One pass over the modes for RK4 stage `kind` at the stage state (q, qd):
 * qdd_j = -omega2_j q_j - damping_j qd_j - sum_k g_k phi_kj; the increment
 * inc += weight * slope; the next stage state x + shift * slope (LAST: the step's new
 * state x + dt/6 inc, its sum for the finiteness check and y(L/2)), and the contact sums
 * of that next state under the shapes `next`. FIRST reads the stage state from x itself
 * and stores qdd (the accelerations row). */
static inline __attribute__((always_inline)) void modal_pass(
    const run_t *r, int kind, double weight, double shift, double sixth, const double *g,
    const double *now, const double *next, sums_t *sum, double *total)
{
    v4 w[K], s[K], rt[K], mid = ZERO, tot = ZERO;
    const double *p[K], *n[K], *dn[K];
    for (int k = 0; k < K; ++k) {
        w[k] = s[k] = rt[k] = ZERO;
        p[k] = PHI(now, k);
        n[k] = PHI(next, k);
        dn[k] = DPHI(next, k);
    }
    const double *omega2 = r->omega2, *damping = r->damping, *midspan = r->midspan;
    double *xq = r->xq, *xqd = r->xqd, *q = r->q, *qd = r->qd;
    double *inc_q = r->inc_q, *inc_qd = r->inc_qd, *qdd = r->qdd;
    const double *sq = kind == FIRST ? xq : q, *sqd = kind == FIRST ? xqd : qd;
    for (int j = 0; j < r->npad; j += LANES) {
        const v4 qi = V(sq, j), qdi = V(sqd, j);
        v4 acc = -V(omega2, j) * qi - V(damping, j) * qdi;
        for (int k = 0; k < K; ++k)
            acc -= g[k] * V(p[k], j);
        v4 nq, nqd;
        if (kind == FIRST) {
            V(qdd, j) = acc;
            V(inc_q, j) = qdi * weight;
            V(inc_qd, j) = acc * weight;
        } else {
            V(inc_q, j) += weight * qdi;
            V(inc_qd, j) += weight * acc;
        }
        if (kind == LAST) {
            nq = V(xq, j) + sixth * V(inc_q, j);
            nqd = V(xqd, j) + sixth * V(inc_qd, j);
            V(xq, j) = nq;
            V(xqd, j) = nqd;
            tot += nq + nqd;
            mid += V(midspan, j) * nq;
        } else {
            nq = V(xq, j) + shift * qdi;
            nqd = V(xqd, j) + shift * acc;
            V(q, j) = nq;
            V(qd, j) = nqd;
        }
        for (int k = 0; TYRES && k < K; ++k) {
            w[k] += V(n[k], j) * nq;
            s[k] += V(dn[k], j) * nq;
            rt[k] += V(n[k], j) * nqd;
        }
    }
    for (int k = 0; TYRES && k < K; ++k) {
        sum->w[k] = REDUCE(w[k]);
        sum->slope[k] = REDUCE(s[k]);
        sum->rate[k] = REDUCE(rt[k]);
    }
    if (kind == LAST) {
        sum->midspan = REDUCE(mid);
        *total = REDUCE(tot);
    }
}
#else
/* the kernel's way: accelerations, update and sums in separate scalar loops, one
 * accumulator per sum (a serial chain of dependent adds each) */
static inline __attribute__((always_inline)) void modal_pass(
    const run_t *r, int kind, double weight, double shift, double sixth, const double *g,
    const double *now, const double *next, sums_t *sum, double *total)
{
    double *xq = r->xq, *xqd = r->xqd, *q = r->q, *qd = r->qd;
    const double *sq = kind == FIRST ? xq : q, *sqd = kind == FIRST ? xqd : qd;
    const int n = r->n_modes;
    for (int j = 0; j < n; ++j) {
        double acc = -r->omega2[j] * sq[j] - r->damping[j] * sqd[j];
        for (int k = 0; k < K; ++k)
            acc -= g[k] * PHI(now, k)[j];
        r->qdd[j] = acc;
    }
    for (int j = 0; j < n; ++j) {
        r->inc_q[j] = (kind == FIRST ? 0.0 : r->inc_q[j]) + weight * sqd[j];
        r->inc_qd[j] = (kind == FIRST ? 0.0 : r->inc_qd[j]) + weight * r->qdd[j];
    }
    if (kind == LAST) {
        for (int j = 0; j < n; ++j) {
            xq[j] += sixth * r->inc_q[j];
            xqd[j] += sixth * r->inc_qd[j];
        }
    } else {
        for (int j = 0; j < n; ++j) {
            const double a = r->qdd[j];
            q[j] = xq[j] + shift * sqd[j];
            qd[j] = xqd[j] + shift * a;
        }
    }
    const double *nq = kind == LAST ? xq : q, *nqd = kind == LAST ? xqd : qd;
    for (int k = 0; TYRES && k < K; ++k) {
        const double *nk = PHI(next, k), *dnk = DPHI(next, k);
        double w = 0, s = 0, rt = 0;
        for (int j = 0; j < n; ++j) {
            w += nk[j] * nq[j];
            rt += nk[j] * nqd[j];
            s += dnk[j] * nq[j];
        }
        sum->w[k] = w;
        sum->slope[k] = s;
        sum->rate[k] = rt;
    }
    if (kind == LAST) {
        double mid = 0, tot = 0;
        for (int j = 0; j < n; ++j) {
            tot += nq[j] + nqd[j];
            mid += r->midspan[j] * nq[j];
        }
        for (int j = 0; j < n; ++j) {
            q[j] = xq[j];
            qd[j] = xqd[j];
        }
        sum->midspan = mid;
        *total = tot;
    }
}
#endif

/* the contact sums and y(L/2) of the step-start state under the shapes `block` */
static void contact_sums(const run_t *r, const double *block, sums_t *sum)
{
    double w[K] = {0}, s[K] = {0}, rate[K] = {0}, mid = 0.0;
    for (int j = 0; j < r->npad; ++j) {
        for (int k = 0; k < K; ++k) {
            w[k] += PHI(block, k)[j] * r->xq[j];
            s[k] += DPHI(block, k)[j] * r->xq[j];
            rate[k] += PHI(block, k)[j] * r->xqd[j];
        }
        mid += r->midspan[j] * r->xq[j];
    }
    for (int k = 0; k < K; ++k) {
        sum->w[k] = w[k];
        sum->slope[k] = s[k];
        sum->rate[k] = rate[k];
    }
    sum->midspan = mid;
}

/* vehicle part of an RK4 stage: increments and the next stage state y = x + shift * slope */
static inline void vehicle_stage(int kind, double weight, double shift, const double *x,
                                 const double *xd, double *y, double *yd, const double *pdd,
                                 double *inc, double *incd)
{
    for (int j = 0; j < N_VEHICLE; ++j) {
        const double v = kind == FIRST ? xd[j] : yd[j];
        inc[j] = (kind == FIRST ? 0.0 : inc[j]) + weight * v;
        incd[j] = (kind == FIRST ? 0.0 : incd[j]) + weight * pdd[j];
        y[j] = x[j] + shift * v;
        yd[j] = xd[j] + shift * pdd[j];
    }
}

/* the outputs row: contact forces, then y(L/2) */
static inline void write_outputs(double *out_row, const double *F, const sums_t *sum)
{
    for (int k = 0; k < K; ++k)
        out_row[k] = F[k];
    out_row[K] = sum->midspan;
}

long vbi_rk4(const vbi_params *p, int n_modes, const double *omega2_in,
             const double *damping_in, const double *road, long road_size,
             const double *time, long n_time, const double *state0, double *states,
             double *accelerations_out, double *outputs)
{
    const int nq = N_VEHICLE + n_modes, n = 2 * nq;
    const int npad = (n_modes + LANES - 1) / LANES * LANES;
    const long n_steps = n_time - 1;

    /* work space: 6 per-mode arrays, 6 modal state arrays, 3 shape blocks of 2 K */
    const size_t size = sizeof(double) * (size_t)npad * (12 + 6 * K);
    double *work = aligned_alloc(64, size ? size : 64);
    if (work == NULL)
        return -2;
    memset(work, 0, size);
    run_t run, *r = &run;
    r->p = p;
    r->n_modes = n_modes;
    r->npad = npad;
    double **arrays[12] = {&r->omega2, &r->damping, &r->scale, &r->dscale, &r->midspan,
                           &r->qdd, &r->xq, &r->xqd, &r->q, &r->qd, &r->inc_q, &r->inc_qd};
    for (int i = 0; i < 12; ++i)
        *arrays[i] = work + i * npad;
    double *start = work + 12 * npad, *mid = start + 2 * K * npad, *end = mid + 2 * K * npad;

    model_setup(r);
    r->inv_modal_mass = 1.0 / p->modal_mass;
    r->pi_over_L = M_PI / p->L;
    for (int k = 0; k < K; ++k) {
        r->cos_gap[k] = cos(M_PI * (r->offset[0] - r->offset[k]) / p->L);
        r->sin_gap[k] = sin(M_PI * (r->offset[0] - r->offset[k]) / p->L);
    }
    r->road = road;
    r->road_points = (double)((road_size - 2) / 2);
    r->road_x0 = road[0];
    r->road_h = road[1];
    r->road_inv_h = 1.0 / road[1];
    for (int j = 0; j < n_modes; ++j) {
        r->omega2[j] = omega2_in[j];
        r->damping[j] = damping_in[j];
        r->scale[j] = p->amplitude;
        r->dscale[j] = p->amplitude * (j + 1) * M_PI / p->L;
        r->midspan[j] = (j % 2) ? 0.0 : ((j % 4) ? -p->amplitude : p->amplitude);
        r->xq[j] = state0[N_VEHICLE + j];
        r->xqd[j] = state0[nq + N_VEHICLE + j];
    }
    double x[VEHICLE_SLOTS], xd[VEHICLE_SLOTS], y[VEHICLE_SLOTS], yd[VEHICLE_SLOTS];
    double inc[VEHICLE_SLOTS], incd[VEHICLE_SLOTS], pdd[VEHICLE_SLOTS];
    for (int j = 0; j < N_VEHICLE; ++j) {
        x[j] = state0[j];
        xd[j] = state0[nq + j];
    }

    road_t road_start, road_mid, road_end;
    double flag[K] = {0.0}, F[K], g[K], total = 0.0;
    sums_t sum;
    const double u0 = position(p, time[0]);
    contact_shapes(r, u0, u0, start, mid);
    road_under(r, u0, &road_start);
    contact_sums(r, start, &sum);
    long failed = -1;

    for (long s = 0;; ++s) {
        const double t = time[s];
        double *row = states + s * n, *acc_row = accelerations_out + s * nq;
        double *out_row = outputs + (K + 1) * s;
        for (int j = 0; j < N_VEHICLE; ++j) {
            row[j] = x[j];
            row[nq + j] = xd[j];
        }
        for (int j = 0; j < n_modes; ++j) {
            row[N_VEHICLE + j] = r->xq[j];
            row[nq + N_VEHICLE + j] = r->xqd[j];
        }
        if (s == n_steps) { /* the last row: accelerations and outputs, last flags */
            stage_forces(r, x, xd, &road_start, p->v + p->a * t, flag, &sum, pdd, F, g);
            for (int j = 0; j < N_VEHICLE; ++j)
                acc_row[j] = pdd[j];
            for (int j = 0; j < n_modes; ++j) {
                double acc = -r->omega2[j] * r->xq[j] - r->damping[j] * r->xqd[j];
                for (int k = 0; k < K; ++k)
                    acc -= g[k] * PHI(start, k)[j];
                acc_row[N_VEHICLE + j] = acc;
            }
            write_outputs(out_row, F, &sum);
            break;
        }
        const double dt = time[s + 1] - t, half = 0.5 * dt, sixth = dt / 6.0;
        const double t_mid = t + half, t_end = t + dt;
        const double u_mid = position(p, t_mid), u_end = position(p, t_end);
        flags_at(r, u_mid, flag);
        contact_shapes(r, u_mid, u_end, mid, end);
        road_under(r, u_mid, &road_mid);
        road_under(r, u_end, &road_end);
        const double ud_start = p->v + p->a * t, ud_mid = p->v + p->a * t_mid,
                     ud_end = p->v + p->a * t_end;

        /* stage 1 at t (and the step's accelerations and outputs) */
        stage_forces(r, x, xd, &road_start, ud_start, flag, &sum, pdd, F, g);
        for (int j = 0; j < N_VEHICLE; ++j)
            acc_row[j] = pdd[j];
        write_outputs(out_row, F, &sum);
        vehicle_stage(FIRST, 1.0, half, x, xd, y, yd, pdd, inc, incd);
        modal_pass(r, FIRST, 1.0, half, sixth, g, start, mid, &sum, &total);
        for (int j = 0; j < n_modes; ++j)
            acc_row[N_VEHICLE + j] = r->qdd[j];

#ifdef STAGE_ROAD
        road_under(r, position(p, t_mid), &road_mid);
#endif
        /* stage 2 at t + dt/2 */
        stage_forces(r, y, yd, &road_mid, ud_mid, flag, &sum, pdd, F, g);
        vehicle_stage(MIDDLE, 2.0, half, x, xd, y, yd, pdd, inc, incd);
        modal_pass(r, MIDDLE, 2.0, half, sixth, g, mid, mid, &sum, &total);

#ifdef STAGE_ROAD
        road_under(r, position(p, t_mid), &road_mid);
#endif
        /* stage 3 at t + dt/2 */
        stage_forces(r, y, yd, &road_mid, ud_mid, flag, &sum, pdd, F, g);
        vehicle_stage(MIDDLE, 2.0, dt, x, xd, y, yd, pdd, inc, incd);
        modal_pass(r, MIDDLE, 2.0, dt, sixth, g, mid, end, &sum, &total);

        /* stage 4 at t + dt: the new state and the sums of the next step's first stage */
        stage_forces(r, y, yd, &road_end, ud_end, flag, &sum, pdd, F, g);
        double vehicle_total = 0.0;
        for (int j = 0; j < N_VEHICLE; ++j) {
            x[j] += sixth * (inc[j] + yd[j]);
            xd[j] += sixth * (incd[j] + pdd[j]);
            vehicle_total += x[j] + xd[j];
        }
        modal_pass(r, LAST, 1.0, dt, sixth, g, end, end, &sum, &total);
        if (!isfinite(total + vehicle_total)) {
            failed = s + 1;
            break;
        }
        double *swap = start;
        start = end;
        end = swap;
#ifdef STAGE_ROAD
        road_under(r, position(p, time[s + 1]), &road_start);
#else
        road_start = road_end;
#endif
    }
    free(work);
    return failed;
}
