/* Statics of rigid bodies on axles, by hand, for the C references of the multi-axle
 * vehicles (truck_3axle_rk4.c, tractor_semitrailer_rk4.c): included after rk4_core.h. */

/* Solve a X = b in place (a: n x n row-major, overwritten; b: n x columns, row-major,
 * becomes X), by Gaussian elimination with partial pivoting: the model files' small
 * static and mass solves, once per run. */
static void solve_linear(int n, double *a, double *b, int columns)
{
    for (int i = 0; i < n; ++i) {
        int pivot = i;
        for (int row = i + 1; row < n; ++row)
            if (fabs(a[row * n + i]) > fabs(a[pivot * n + i]))
                pivot = row;
        for (int col = 0; col < n; ++col) {
            const double swap = a[i * n + col];
            a[i * n + col] = a[pivot * n + col];
            a[pivot * n + col] = swap;
        }
        for (int col = 0; col < columns; ++col) {
            const double swap = b[i * columns + col];
            b[i * columns + col] = b[pivot * columns + col];
            b[pivot * columns + col] = swap;
        }
        for (int row = i + 1; row < n; ++row) {
            const double factor = a[row * n + i] / a[i * n + i];
            for (int col = i; col < n; ++col)
                a[row * n + col] -= factor * a[i * n + col];
            for (int col = 0; col < columns; ++col)
                b[row * columns + col] -= factor * b[i * columns + col];
        }
    }
    for (int i = n - 1; i >= 0; --i)
        for (int col = 0; col < columns; ++col) {
            double value = b[i * columns + col];
            for (int k = i + 1; k < n; ++k)
                value -= a[i * n + k] * b[k * columns + col];
            b[i * columns + col] = value / a[i * n + i];
        }
}

/* Static contact loads of nb rigid-body coordinates p on K axles: axle k has mass
 * axle_mass[k] between its suspension (stiffness suspension[k], from the body point
 * z_k = sum_i D[k][i] p_i) and its tyre (r->tyre_k[k]); the bodies' weights give the
 * generalized force `weight` (N, or N m per rad); g in m/s^2. Springs in series: the
 * suspension's compression force P_k = e_k (-z_k - m_k g / k_tk), e_k = k_k k_tk /
 * (k_k + k_tk); the bodies balance when D^T P = weight, a linear solve for p (statically
 * indeterminate on three or more supports: the loads follow from the stiffnesses);
 * S_k = P_k + m_k g. The work arrays hold nb <= K (bodies on at least as many axles as
 * they have coordinates: every library vehicle). */
static void axle_statics(run_t *r, double g, int nb, const double *D, const double *weight,
                         const double *suspension, const double *axle_mass)
{
    double e[K], t[K], a[K * K], p[K];
    for (int k = 0; k < K; ++k) {
        e[k] = suspension[k] * r->tyre_k[k] / (suspension[k] + r->tyre_k[k]);
        t[k] = axle_mass[k] * g / r->tyre_k[k];
    }
    for (int i = 0; i < nb; ++i) {
        p[i] = -weight[i];
        for (int k = 0; k < K; ++k)
            p[i] -= D[k * nb + i] * e[k] * t[k];
        for (int j = 0; j < nb; ++j) {
            a[i * nb + j] = 0.0;
            for (int k = 0; k < K; ++k)
                a[i * nb + j] += D[k * nb + i] * e[k] * D[k * nb + j];
        }
    }
    solve_linear(nb, a, p, 1);
    for (int k = 0; k < K; ++k) {
        double z = 0.0;
        for (int i = 0; i < nb; ++i)
            z += D[k * nb + i] * p[i];
        r->static_load[k] = e[k] * (-z - t[k]) + axle_mass[k] * g;
    }
}
