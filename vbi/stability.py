"""RK4's step limit for a vehicle on a modal bridge, bounded over the whole crossing.

The coupled system, in mass-normalised coordinates (vehicle z = M^(1/2) p, modes q), is
z'' + C~(t) z' + K~(t) z = f(t). Every eigenvalue lambda of dX/dt = A(t) X satisfies
lambda^2 + lambda x*C~x + x*K~x = 0 for a unit vector x, hence

    |lambda| <= r = (c + sqrt(c^2 + 4 k)) / 2   and   Re lambda >= -c

with k >= ||K~(t)||, c >= ||C~(t)|| for EVERY contact position (Weyl: the norm of a sum is
at most the sum of the norms):

    k = max(lambda_max(M^-1 K_v), max omega_j^2)
        + sum_k k_t [S + sqrt(S / m_k)] + c_t v_max sqrt((1/m_k + S) S')
    c = max(lambda_max(M^-1 C_v), max c_j) + sum_k c_t [S + sqrt(S / m_k)]

where K_v, C_v are the vehicle's own on a rigid road (tyres included), k_t, c_t and
1/m_k = (M^-1)_ii the tyre of contact k and the mass it carries, S = max_x sum_j phi_j(x)^2,
S' = max_x sum_j phi_j'(x)^2 over the bridge, v_max the highest speed. A tyre spring
k_t (p_i - phi.q)^2 / 2 on the bridge adds k_t [[0, -b phi^T], [-phi b^T, phi phi^T]]
(|b|^2 = 1/m_k) to K~ off the bridge, of norm <= k_t (|phi|^2 + |phi| |b|); the convective
term c_t u' dy/dx of eq. (10) adds a rank-one c_t u' [-b; phi] [0; phi']^T.

RK4 is stable for dt if its region |R(z)| <= 1, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24,
holds the set {|z| <= r dt, -c dt <= Re z <= 0}; R is a polynomial, so (maximum modulus)
checking the set's boundary suffices. The cost is O(n) in the modes (S, S' and the
largest omega_j) plus a small eigenvalue problem of the vehicle alone: no n^3 solve, no
dependence on BLAS threads.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import InputError

#: boundary points per piece of the set checked against RK4's region
_SAMPLES = 256


def rk4_amplification(z):
    """|R(z)| of classical RK4, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 (Horner's form)."""
    return np.abs(1 + z * (1 + z * (1 / 2 + z * (1 / 6 + z / 24))))


def _boundary(r: float, c: float) -> np.ndarray:
    """Points on the boundary of {|z| <= r, -c <= Re z <= 0}, upper half (symmetric)."""
    c = min(c, r)
    y_top = math.sqrt(max(r * r - c * c, 0.0))
    axis = 1j * np.linspace(0.0, r, _SAMPLES)
    arc = r * np.exp(1j * np.linspace(math.pi / 2, math.pi - math.asin(y_top / r)
                                      if r > 0 else math.pi, _SAMPLES))
    line = -c + 1j * np.linspace(0.0, y_top, _SAMPLES)
    return np.concatenate([axis, arc, line])


#: RK4's stability region lies within |z| < RK4_EXTENT (it reaches 2.83 on the imaginary
#: axis and 2.79 on the negative real axis)
RK4_EXTENT = 2.9


#: RK4's region holds the half-disk {|z| <= HALF_DISK, Re z <= 0}: |R| <= 1 on its
#: boundary (on the imaginary axis up to 2 sqrt(2); on the left half-plane the region's
#: boundary lies at |z| >= 2.61), so inside it (maximum modulus); tests/test_stability.py
HALF_DISK = 2.5


def stable(dt: float, r: float, c: float) -> bool:
    """RK4 with step dt is stable for every eigenvalue in {|z| <= r, -c <= Re z <= 0}: at
    once when r dt <= HALF_DISK, else by |R| on the set's boundary."""
    if r * dt <= HALF_DISK:
        return True
    return bool(rk4_amplification(_boundary(r * dt, c * dt)).max() <= 1 + 1e-12)


def step_limit(r: float, c: float) -> float:
    """The largest dt (s) that `stable` accepts, by bisection (inf when r = 0)."""
    if r <= 0:
        return math.inf
    lo, hi = 0.0, 3.0 / r  # RK4's region lies within |z| < RK4_EXTENT
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid, r, c) else (lo, mid)
    return lo


def eigenvalue_bound(stiffness: float, damping: float) -> float:
    """r = (c + sqrt(c^2 + 4 k)) / 2 >= |lambda| (1/s) for ||K~|| <= k, ||C~|| <= c."""
    return 0.5 * (damping + math.sqrt(damping * damping + 4.0 * stiffness))


def vehicle_norms(M: np.ndarray, C: np.ndarray, K: np.ndarray) -> tuple[float, float]:
    """(lambda_max(M^-1 K_v), lambda_max(M^-1 C_v)) of the vehicle on a rigid road, from its
    matrices M p'' + C p' + K p = ... (the kernel's `surface_matrices`; both products are
    similar to symmetric positive semi-definite matrices: real, non-negative eigenvalues)."""
    if M.shape[0] == 0:
        return 0.0, 0.0
    return (float(np.abs(np.linalg.eigvals(np.linalg.solve(M, K))).max()),
            float(np.abs(np.linalg.eigvals(np.linalg.solve(M, C))).max()))


def coupled_bounds(vehicle_k: float, vehicle_c: float, omega_max: float, damping_max: float,
                   tyres, S: float, S_slope: float, v_max: float) -> tuple[float, float]:
    """(k, c) of the module docstring; tyres: (k_t, c_t, 1/m) per tyre contact."""
    k = max(vehicle_k, omega_max**2)
    c = max(vehicle_c, damping_max)
    for k_t, c_t, inverse_mass in tyres:
        coupling = S + math.sqrt(S * inverse_mass)
        k += k_t * coupling + c_t * v_max * math.sqrt((inverse_mass + S) * S_slope)
        c += c_t * coupling
    return k, c


def format_step(limit: float) -> str:
    """A step limit as text that is itself accepted: rounded down to 3 significant digits."""
    if not math.isfinite(limit):
        return "inf"
    exponent = math.floor(math.log10(limit)) - 2
    return f"{math.floor(limit / 10**exponent) * 10**exponent:.3g}"


def check_highest_mode(scenario) -> None:
    """Refuse, before the bridge's mode tables are built, a run.dt that RK4 cannot take for
    the analytic span's highest mode alone: |lambda| dt <= 2.9 bounds RK4's stability
    region, and the coupled system's highest eigenvalue is at least the bridge's (the
    vehicle only adds stiffness to it)."""
    from .bridge.config import sine_frequency_limit

    omega = sine_frequency_limit(scenario.bridge)
    dt = scenario.run.dt
    if omega is not None and omega * dt > RK4_EXTENT:
        raise InputError(
            f"run.dt: {dt:g} s is too large for RK4's stability: bridge mode "
            f"{scenario.bridge.modes} alone is at {omega / (2 * np.pi):.4g} Hz; allowed: "
            f"run.dt <= {format_step(RK4_EXTENT / omega)} s, or fewer "
            "bridge.modes")
