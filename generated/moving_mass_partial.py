# vbi-generated: sha256=9417e1441bdb08608a1264531cb4dd925e22e54ae2204a530b2401737ad85faf
# GENERATED FILE: DO NOT EDIT. Rewritten by `make generate` from
#   model:    derivation/models/moving_mass.py (constant moving mass (inertia coupled to the beam))
#   template: derivation/templates/kernel.py.j2 (with fastmath.py.j2, trig.py.j2)
#   option:   surface_velocity = partial
#   SymPy 1.14.0; sha256 above covers the model, the engine, the templates, the options.
"""Numba kernels for the constant moving mass (inertia coupled to the beam) on a bridge given as modal data.

Equations of motion (Lagrange, paper eq. 5), vehicle DOFs from static equilibrium:

    M x'' + C(t) x' + K(t) x = F(t),   i.e.  dX/dt = A(t) X + f(t)   (eq. 8)

State X = [p, q_1..q_n, p', q_1'..q_n'] (eq. A.1), length 2 (N_VEHICLE + n), with
p = () (none) (DOF_UNITS) and q_j the modal
coordinates in m kg^(1/2): y(x, t) = sum_j phi_j(x) q_j with mass-normalised mode
shapes phi_j (int mu phi_j^2 dx = 1), so q_j'' + c_j q_j' + omega_j^2 q_j = sum_k
phi_j(xi_k) F_k. Vertical quantities are positive upward.

Bridge (flat float64 array, vbi.bridge.ModalBridge.kernel_array): [L, n, m, amplitude,
omega_1^2..omega_n^2 (rad^2/s^2), c_1..c_n (1/s), x_0..x_{m-1} (m), table], where m = 0
means the analytic simply supported span, phi_j = amplitude sin(j pi x / L) (amplitude =
sqrt(2 / (rho L))), and m > 0 a table of (phi_j, phi_j') at the nodes x_i, read by cubic
Hermite interpolation (exactly the finite elements' shape functions):
table[(i * 2 + v) * n + j] = phi_j(x_i) (v = 0) or phi_j'(x_i) (v = 1).

Parameters (one float64 array, in this order, SI units):
     0  u0     [m]
     1  v      [m/s]
     2  a      [m/s^2]
     3  mass   [kg]
     4  g      [m/s^2]

Motion u(t) = u0 + v t + a t^2 / 2; contact k sits at xi_k = u(t) + offset_k with
offsets (0) and is on the bridge (flag Lambda_k = 1) for 0 < xi_k < L.
Tyres: contact[k] = gamma_k = 1 while tyre k touches the road; with unilateral contact a
tyre whose compression force reaches zero flies (gamma_k = 0) until it lands again.
Surface velocity: partial derivative only, App. A.5.

Road table (flat float64 array): [x0, h, r(x0), r'(x0), r(x0+h), r'(x0+h), ...], a
uniform grid in m read by cubic Hermite interpolation (`road_at`).

Functions: rhs, outputs, rk4 (fixed-step RK4, bonded or unilateral tyres),
contact_flags, contact_shapes, road_at, shape_at; crossing_metrics (one crossing's
metrics, no histories, without the GIL: vbi.batch runs it on threads) and rk4_batch (many
crossings per call over crossing_metrics, numba prange).
"""

import numba
import numpy

# Every kernel: the numpy error model (no ZeroDivisionError checks) and no fast-math flags.
# Contraction (fused multiply-add) and reciprocals were measured faster, but which
# multiply-adds LLVM fuses depends on what it sees at once: a kernel compiled fresh (its
# callees inlined) and the same kernel loaded from numba's cache gave different last bits
# (a cold `vbi sweep` against a warm one, Dask workers against the local run). A case must
# give the same numbers in every process, so every operation is the IEEE one written here.
FASTMATH = set()

# sin and cos without a libm call: a call inside the RK4 loop makes LLVM spill every live
# vector register around it (the fused loop's sin and cos at two instants per step were a
# quarter of its time at 4 modes). fdlibm's argument reduction by pi/2 (FreeBSD msun
# e_rem_pio2.c, one step: pi/2 in 33 + 53 bits, exact products for |x| < 2^19 pi/2) and
# its polynomials on [-pi/4, pi/4] (k_sin.c, k_cos.c). Against libm: within 2^-52 (an ulp
# of 1, the mode shapes' scale) in absolute value for |x| < 1e6, 2^-53 measured; within
# 1 ulp relative for |x| < pi/4 (no reduction); relative accuracy is lost only within
# ~1e-10 of a nonzero multiple of pi/2, where the value itself is below 1e-10
# (tests/test_kernel_lambdify.py). A plain njit function: LLVM inlines it where it is
# called (numba's inline="always" would type it again at every call site: +3.6 s, a
# quarter more, to compile the half car's rk4_bonded, for the same machine code).
_INV_PIO2 = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e+00
_PIO2_1T = 6.07710050650619224932e-11
_SIN_1 = -1.66666666666666324348e-01
_SIN_2 = 8.33333333332248946124e-03
_SIN_3 = -1.98412698298579493134e-04
_SIN_4 = 2.75573137070700676789e-06
_SIN_5 = -2.50507602534068634195e-08
_SIN_6 = 1.58969099521155010221e-10
_COS_1 = 4.16666666666666019037e-02
_COS_2 = -1.38888888888741095749e-03
_COS_3 = 2.48015872894767294178e-05
_COS_4 = -2.75573143513906633035e-07
_COS_5 = 2.08757232129817482790e-09
_COS_6 = -1.13596475577881948265e-11


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _sincos(x):
    """(sin x, cos x), x in rad: r = x - fn pi/2 (fn the nearest integer to x / (pi/2)),
    sin r and cos r by fdlibm's kernels, then the quadrant fn mod 4."""
    fn = numpy.floor(x * _INV_PIO2 + 0.5)
    r = (x - fn * _PIO2_1) - fn * _PIO2_1T
    z = r * r
    w = z * z
    sine = r + z * r * (_SIN_1 + z * (_SIN_2 + z * (_SIN_3 + z * _SIN_4)
                                      + z * w * (_SIN_5 + z * _SIN_6)))
    tail = z * (_COS_1 + z * (_COS_2 + z * _COS_3)) + w * w * (_COS_4 + z * (_COS_5
                                                                          + z * _COS_6))
    half_z = 0.5 * z
    lead = 1.0 - half_z
    cosine = lead + (((1.0 - lead) - half_z) + z * tail)
    quadrant = int(fn) & 3
    if quadrant == 0:
        return sine, cosine
    if quadrant == 1:
        return cosine, -sine
    if quadrant == 2:
        return -sine, -cosine
    return -cosine, sine

MODEL = "moving_mass"
TITLE = 'constant moving mass (inertia coupled to the beam)'
SURFACE_VELOCITY = "partial"
INPUT_HASH = "9417e1441bdb08608a1264531cb4dd925e22e54ae2204a530b2401737ad85faf"
SYMPY_VERSION = "1.14.0"
N_VEHICLE = 0
N_CONTACTS = 1
#: vehicle DOFs in state order, the body each moves, and their units
VEHICLE_DOFS = ()
DOF_LABELS = ()
DOF_UNITS = ()
#: the kernel's params array: the motion (u0, v, a), then the model's own parameters
PARAMETER_NAMES = ("u0", "v", "a", "mass", "g", )
PARAMETER_UNITS = ("m", "m/s", "m/s^2", "kg", "m/s^2", )
#: the model's own parameters: (name, default, unit, meaning, check, lower, upper); check
#: "positive" (lower < value <= upper) or "nonnegative" (lower <= value <= upper)
MODEL_PARAMETERS = (
    ('mass', 20000.0, 'kg', "moving mass (20 t: mass ratio 0.01 on the paper's bridge)", 'positive', 0.001, 1000000.0),
    ('g', 9.81, 'm/s^2', 'gravitational acceleration', 'positive', 0.0, 100.0),
)
DEFAULTS_SOURCE = "m = 20 t, a round heavy axle: mass ratio 0.01 on the paper's 100 m bridge (the moving-mass literature is dimensionless: m / (rho L))"
#: contacts with the road, front first: label, offset from u(t) (m), tyre or direct
CONTACT_LABELS = ('mass', )
CONTACT_OFFSETS = ('0', )
TYRES = (False, )
#: the outputs that are the contact forces (N, positive in compression), one per contact:
#: the first N_CONTACTS of OUTPUT_NAMES
CONTACT_FORCES = ("contact_force_1", )
OUTPUT_NAMES = ("contact_force_1", )
#: ISO 2631-1 comfort points: (label, vehicle DOF, weighting)
COMFORT_POINTS = ()
#: the model's energies and derived equations of motion (`vbi models show`)
EQUATIONS_TEXT = 'Energies (w_k, w_k_dot: road surface under contact k and its rate; gamma_k = 1 while tyre k touches the road):\n  T = mass*w_1_dot**2/2\n  V = g*mass*w_1\n  R = 0\nRoad surface under contact 1 (Lambda_1 = 1 on the bridge):\n  total derivative, eq. (10): w_1 = Lambda_1*deflection_1 + r_1, w_1_dot = Lambda_1*slope_1*u_dot + Lambda_1*velocity_1 + dr_1*u_dot\n  partial derivative, App. A.5: w_1 = Lambda_1*deflection_1 + r_1, w_1_dot = Lambda_1*velocity_1 + dr_1*u_dot\nStatic equilibrium on a rigid, smooth road:\n  F_s1 = g*mass\nEquations of motion (about static equilibrium, every tyre on the road; mode i of the beam, any i):\n  [q_i]  F_s1*Lambda_1*phi_1 + Lambda_1**2*acceleration_1*mass*phi_1 + Lambda_1**2*curvature_1*mass*phi_1*u_dot**2 + Lambda_1**2*mass*phi_1*slope_1*u_ddot + 2*Lambda_1**2*mass*phi_1*slope_velocity_1*u_dot + Lambda_1*ddr_1*mass*phi_1*u_dot**2 + Lambda_1*dr_1*mass*phi_1*u_ddot + damping_i*q_i_dot + omega2_i*q_i + q_i_ddot = 0'
EQUATIONS_LATEX = "% energies (w_k: road surface under contact k)\nT = \\frac{mass \\dot{w}_{1}^{2}}{2}\nV = g mass w_{1}\nR = 0\n% static equilibrium\nF_s1 = g mass\n% equations of motion\nF_{s1} \\Lambda_{1} \\phi_{i}(\\xi_{1}) + \\Lambda_{1}^{2} \\partial_t^2 y(\\xi_{1}) mass \\phi_{i}(\\xi_{1}) + \\Lambda_{1}^{2} \\partial_x^2 y(\\xi_{1}) mass \\phi_{i}(\\xi_{1}) \\dot{u}^{2} + \\Lambda_{1}^{2} mass \\phi_{i}(\\xi_{1}) \\partial_x y(\\xi_{1}) \\ddot{u} + 2 \\Lambda_{1}^{2} mass \\phi_{i}(\\xi_{1}) \\partial_x \\partial_t y(\\xi_{1}) \\dot{u} + \\Lambda_{1} r''(\\xi_{1}) mass \\phi_{i}(\\xi_{1}) \\dot{u}^{2} + \\Lambda_{1} r'(\\xi_{1}) mass \\phi_{i}(\\xi_{1}) \\ddot{u} + c_{i} \\dot{q_{i}} + \\omega_{i}^2 q_{i} + \\ddot{q_{i}} = 0"


def state_names(n_modes):
    """Names of the state vector's entries for n modes (order of eq. A.1)."""
    positions = list(VEHICLE_DOFS) + [f"q_{j}" for j in range(1, n_modes + 1)]
    return tuple(positions + [f"{name}_dot" for name in positions])


#: layout of the bridge array (see the module docstring)
HEADER = 4
#: per contact: (index in VEHICLE_DOFS of the mass on the tyre, tyre stiffness, tyre
#: damping) as parameter names, or (-1, "", "") for a direct contact
TYRE_PARAMETERS = ((-1, "", ""), )


def surface_matrices(params):
    """(M, C, K, B, D, E) of the vehicle on a given surface W_k(t) under its contacts, every
    tyre on the road, DOFs from static equilibrium: M p'' + C p' + K p = B W + D W' + E W''
    (M, C, K: N_VEHICLE square; B, D, E: N_VEHICLE x N_CONTACTS; SI units). From a measured
    response, the surface under the contacts (the contact-point response) follows."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    mass = params[3]
    g = params[4]
    out = []
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_CONTACTS))
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_CONTACTS))
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_CONTACTS))
    out.append(matrix)
    return tuple(out)


def vehicle_mass(params):
    """The vehicle's mass matrix M_vv (N_VEHICLE square, kg and kg m^2), constant."""
    M = numpy.zeros((N_VEHICLE, N_VEHICLE))
    u0 = params[0]
    v = params[1]
    a = params[2]
    mass = params[3]
    g = params[4]
    return M




@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _constants(params):
    """The parameters and the terms of the parameters alone, computed once per run: a tuple
    the stages read from registers (a stage never reloads or recomputes them), of the
    terms the stages name (not the intermediates shared among the constants alone)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    mass = params[3]
    g = params[4]

    term_const_0 = -g*mass
    term_const_1 = -mass
    out_term_const_0 = g*mass
    return (u0, v, a, mass, g, term_const_0, term_const_1, out_term_const_0, )


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def contact_position(t, params, k):
    """xi_k(t) = u0 + v t + a t^2 / 2 + offset_k, m."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    mass = params[3]
    g = params[4]

    u = u0 + v * t + 0.5 * a * t * t
    if k == 0:
        return u + 0
    return numpy.nan


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def contact_flags(t, params, bridge, flags):
    """Lambda_k(t) = 1 while contact k is on the bridge (0 < xi_k < L), else 0 (eq. 7)."""
    L = bridge[0]
    for k in range(N_CONTACTS):
        xi = contact_position(t, params, k)
        flags[k] = 1.0 if 0.0 < xi < L else 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _road_node(x, x0, h, n_points):
    """(j, tau): the road table's node at or left of x and x's fraction of the step past
    it, x clamped to the table; written without branches, which makes the whole RK4 step
    about 1.6 times faster."""
    s = min(max((x - x0) / h, 0.0), n_points - 1.0)
    j = min(int(s), n_points - 2)
    return j, s - j


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _hermite(tau, r0, d0, r1, d1, h):
    """(height, slope) of the cubic Hermite interpolant at tau in [0, 1] of a step h (m)
    between heights r0, r1 with slopes times h d0, d1 (numbers, or Lanes of several
    tables: the same operations)."""
    tau2 = tau * tau
    tau3 = tau2 * tau
    height = ((2.0 * tau3 - 3.0 * tau2 + 1.0) * r0 + (tau3 - 2.0 * tau2 + tau) * d0
              + (-2.0 * tau3 + 3.0 * tau2) * r1 + (tau3 - tau2) * d1)
    slope = ((6.0 * tau2 - 6.0 * tau) * r0 + (3.0 * tau2 - 4.0 * tau + 1.0) * d0
             + (6.0 * tau - 6.0 * tau2) * r1 + (3.0 * tau2 - 2.0 * tau) * d1) / h
    return height, slope


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def road_at(road, x):
    """(r(x), r'(x)) by cubic Hermite interpolation of the road table; m and m/m.

    Outside the table: the end values (height and slope of the first or last node)."""
    h = road[1]
    j, tau = _road_node(x, road[0], h, (road.shape[0] - 2) // 2)
    return _hermite(tau, road[2 + 2 * j], road[3 + 2 * j] * h, road[4 + 2 * j],
                    road[5 + 2 * j] * h, h)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _sine_shapes(x, bridge, phi, dphi, k):
    """phi[k, j] = amplitude sin((j + 1) pi x / L) and its slope dphi[k, j], by the
    angle-addition recurrence (two trig calls for all modes)."""
    n = phi.shape[1]
    L = bridge[0]
    amplitude = bridge[3]
    angle = numpy.pi * x / L
    s1, c1 = _sincos(angle)
    s = s1
    c = c1
    for j in range(n):
        phi[k, j] = amplitude * s
        dphi[k, j] = amplitude * (j + 1) * numpy.pi / L * c
        s, c = s * c1 + c * s1, c * c1 - s * s1


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _table_weights(x, bridge):
    """Where x falls in the table and the cubic Hermite weights there: (index in bridge of
    phi at the element's left node, h00, h10, h01, h11 for phi, d00, d10, d01, d11 for phi')
    from a binary search over the nodes, x clamped to one element beyond the ends."""
    m = int(bridge[2])
    n_all = int(bridge[1])
    nodes = HEADER + 2 * n_all
    table = nodes + m
    x = min(max(x, 2.0 * bridge[nodes] - bridge[nodes + 1]),
            2.0 * bridge[nodes + m - 1] - bridge[nodes + m - 2])
    lo = 0
    hi = m - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if bridge[nodes + mid] <= x:
            lo = mid
        else:
            hi = mid
    h = bridge[nodes + hi] - bridge[nodes + lo]
    tau = (x - bridge[nodes + lo]) / h
    tau2 = tau * tau
    tau3 = tau2 * tau
    return (table + 2 * lo * n_all, 2.0 * tau3 - 3.0 * tau2 + 1.0, (tau3 - 2.0 * tau2 + tau) * h,
            -2.0 * tau3 + 3.0 * tau2, (tau3 - tau2) * h, (6.0 * tau2 - 6.0 * tau) / h,
            3.0 * tau2 - 4.0 * tau + 1.0, (6.0 * tau - 6.0 * tau2) / h, 3.0 * tau2 - 2.0 * tau)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _table_shapes(x, bridge, phi, dphi, k):
    """phi[k, j], dphi[k, j]: the cubic Hermite interpolant of the table's (phi, phi')
    between the nodes around x (binary search), x clamped to one element beyond the ends."""
    n = phi.shape[1]
    n_all = int(bridge[1])
    a0, h00, h10, h01, h11, d00, d10, d01, d11 = _table_weights(x, bridge)
    a1 = a0 + n_all
    b0 = a0 + 2 * n_all
    b1 = b0 + n_all
    for j in range(n):
        phi[k, j] = (h00 * bridge[a0 + j] + h10 * bridge[a1 + j] + h01 * bridge[b0 + j]
                     + h11 * bridge[b1 + j])
        dphi[k, j] = (d00 * bridge[a0 + j] + d10 * bridge[a1 + j] + d01 * bridge[b0 + j]
                      + d11 * bridge[b1 + j])


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _shapes(x, bridge, phi, dphi, k):
    """shape_at into row k of phi and dphi, inlined where it is called at every step (the
    metrics' static deflection: a call of shape_at there cost 0.4 ms of a 2.5 ms case)."""
    if bridge[2] == 0.0:
        _sine_shapes(x, bridge, phi, dphi, k)
    else:
        _table_shapes(x, bridge, phi, dphi, k)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def shape_at(x, bridge, phi, dphi):
    """phi_j(x) and phi_j'(x), j = 1..len(phi), from the bridge array.

    Analytic span (m = 0): amplitude sin(j pi x / L) by the angle-addition recurrence (two
    trig calls for all modes). Table (m > 0): the cubic Hermite interpolant of (phi, phi')
    between the nodes around x (binary search), x clamped to one element beyond the ends.
    Not zeroed off the span: every contact term carries Lambda_k, and the slope at a
    support (x = 0 or L, the last stage of the step before an exit) is part of the
    convective term c_t Lambda_k u' dy/dx of eq. (10).
    """
    n = phi.shape[0]
    _shapes(x, bridge, phi.reshape((1, n)), dphi.reshape((1, n)), 0)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def curvature_at(x, bridge, ddphi):
    """phi_j''(x), j = 1..len(ddphi): -(j pi / L)^2 phi_j on the analytic span, the Hermite
    interpolant's second derivative (linear within an element) on a table."""
    n = ddphi.shape[0]
    L = bridge[0]
    m = int(bridge[2])
    if m == 0:
        amplitude = bridge[3]
        for j in range(n):
            k = (j + 1) * numpy.pi / L
            ddphi[j] = -amplitude * k * k * numpy.sin(k * x)
        return
    n_all = int(bridge[1])
    nodes = HEADER + 2 * n_all
    table = nodes + m
    x = min(max(x, 2.0 * bridge[nodes] - bridge[nodes + 1]),
            2.0 * bridge[nodes + m - 1] - bridge[nodes + m - 2])
    lo = 0
    hi = m - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if bridge[nodes + mid] <= x:
            lo = mid
        else:
            hi = mid
    h = bridge[nodes + hi] - bridge[nodes + lo]
    tau = (x - bridge[nodes + lo]) / h
    e00 = (12.0 * tau - 6.0) / (h * h)
    e10 = (6.0 * tau - 4.0) / h
    e01 = (6.0 - 12.0 * tau) / (h * h)
    e11 = (6.0 * tau - 2.0) / h
    a0 = table + 2 * lo * n_all
    for j in range(n):
        ddphi[j] = (e00 * bridge[a0 + j] + e10 * bridge[a0 + n_all + j]
                    + e01 * bridge[a0 + 2 * n_all + j] + e11 * bridge[a0 + 3 * n_all + j])


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def road_curvature_at(road, x):
    """(r(x), r'(x), r''(x)) of the road table (cubic Hermite, r'' linear in a cell)."""
    h = road[1]
    j, tau = _road_node(x, road[0], h, (road.shape[0] - 2) // 2)
    r0 = road[2 + 2 * j]
    d0 = road[3 + 2 * j] * h
    r1 = road[4 + 2 * j]
    d1 = road[5 + 2 * j] * h
    height, slope = _hermite(tau, r0, d0, r1, d1, h)
    curvature = ((12.0 * tau - 6.0) * r0 + (6.0 * tau - 4.0) * d0 + (6.0 - 12.0 * tau) * r1
                 + (6.0 * tau - 2.0) * d1) / (h * h)
    return height, slope, curvature


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _solve_small(matrix, rhs):
    """matrix x = rhs in place (rhs becomes x), Gaussian elimination with partial pivoting;
    matrix is small (the contacts of a vehicle)."""
    n = rhs.shape[0]
    for col in range(n):
        pivot = col
        for r in range(col + 1, n):
            if abs(matrix[r, col]) > abs(matrix[pivot, col]):
                pivot = r
        for c in range(n):
            matrix[col, c], matrix[pivot, c] = matrix[pivot, c], matrix[col, c]
        rhs[col], rhs[pivot] = rhs[pivot], rhs[col]
        for r in range(col + 1, n):
            f = matrix[r, col] / matrix[col, col]
            for c in range(col, n):
                matrix[r, c] -= f * matrix[col, c]
            rhs[r] -= f * rhs[col]
    for r in range(n - 1, -1, -1):
        total = rhs[r]
        for c in range(r + 1, n):
            total -= matrix[r, c] * rhs[c]
        rhs[r] = total / matrix[r, r]


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def contact_shapes(t, params, bridge, phi, dphi):
    """phi_j(xi_k(t)) into phi[k, j] and phi_j'(xi_k(t)) into dphi[k, j] (the bridge's kind
    is chosen once per call: each branch is small enough to be inlined)."""
    if bridge[2] == 0.0:
        for k in range(N_CONTACTS):
            _sine_shapes(contact_position(t, params, k), bridge, phi, dphi, k)
    else:
        for k in range(N_CONTACTS):
            _table_shapes(contact_position(t, params, k), bridge, phi, dphi, k)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _evaluate(t, x, params, const, bridge, road, flags, contact, airborne, dxdt, out, row, phi,
              dphi):
    """dX/dt into dxdt and, if row >= 0, OUTPUT_NAMES into out[row] (one code path).

    const: _constants(params); phi, dphi: the mode shapes at the contacts at time t, from
    contact_shapes;
    contact[k] = gamma_k: 1 while tyre k touches the road, 0 while it flies (airborne:
    True if any does; then the flying tyres' forces are taken away)."""
    n_modes = phi.shape[1]
    n_all = int(bridge[1])
    (u0, v, a, mass, g, term_const_0, term_const_1, out_term_const_0, ) = const
    # motion and contacts
    u_dot = v + a * t
    u_ddot = a
    nq = N_VEHICLE + n_modes
    Lambda_1 = flags[0]
    gamma_1 = contact[0]
    r_1, dr_1, ddr_1 = road_curvature_at(road, contact_position(t, params, 0))
    deflection_1 = 0.0
    velocity_1 = 0.0
    slope_1 = 0.0
    slope_velocity_1 = 0.0
    for j in range(n_modes):
        q_j = x[N_VEHICLE + j]
        q_j_dot = x[nq + N_VEHICLE + j]
        deflection_1 += phi[0, j] * q_j
        velocity_1 += phi[0, j] * q_j_dot
        slope_1 += dphi[0, j] * q_j
        slope_velocity_1 += dphi[0, j] * q_j_dot

    for j in range(nq):
        dxdt[j] = x[nq + j]
    contact_mass = numpy.empty((N_CONTACTS, N_CONTACTS))
    # vehicle accelerations and mode-independent terms (18 operations)
    term_0 = Lambda_1*term_const_1
    term_1 = term_0*u_dot**2
    term_2 = Lambda_1**2
    term_3 = term_2*term_const_1*u_dot
    contact_load_1 = Lambda_1*term_const_0 + ddr_1*term_1 + dr_1*term_0*u_ddot + slope_velocity_1*term_3
    contact_moment_1 = dr_1*term_1 + term_3*velocity_1
    contact_mass[0, 0] = mass*term_2
    if airborne:
        # tyres off the road (run.contact = "unilateral"): take their forces away
        airborne_1 = 1.0 - gamma_1
    # modal accelerations, one mode at a time (7 operations per mode)
    for j in range(n_modes):
        q_i = x[N_VEHICLE + j]
        q_i_dot = x[nq + N_VEHICLE + j]
        omega2_i = bridge[HEADER + j]
        damping_i = bridge[HEADER + n_all + j]
        phi_1 = phi[0, j]
        dphi_1 = dphi[0, j]
        dxdt[nq + N_VEHICLE + j] = contact_load_1*phi_1 + contact_moment_1*dphi_1 - damping_i*q_i_dot - omega2_i*q_i
    # masses riding on the surface: q_j'' = (the above) - sum_k phi_j(xi_k) (M A)_k with
    # A_k = sum_j phi_j(xi_k) q_j'' the beam's acceleration under contact k: the rank-n_c
    # update (I + G M) A = b, G_kl = sum_j phi_jk phi_jl, b_k = sum_j phi_jk q_j''(A = 0),
    # solved in O(n n_c^2) (Sherman-Morrison-Woodbury)
    system = numpy.zeros((N_CONTACTS, N_CONTACTS))
    beam_acceleration = numpy.zeros(N_CONTACTS)
    for j in range(n_modes):
        for k in range(N_CONTACTS):
            beam_acceleration[k] += phi[k, j] * dxdt[nq + N_VEHICLE + j]
            for m in range(N_CONTACTS):
                system[k, m] += phi[k, j] * phi[m, j]
    gram = system.copy()
    for k in range(N_CONTACTS):
        for m in range(N_CONTACTS):
            total = 1.0 if k == m else 0.0
            for l in range(N_CONTACTS):
                total += gram[k, l] * contact_mass[l, m]
            system[k, m] = total
    _solve_small(system, beam_acceleration)
    inertia = numpy.zeros(N_CONTACTS)
    for k in range(N_CONTACTS):
        for m in range(N_CONTACTS):
            inertia[k] += contact_mass[k, m] * beam_acceleration[m]
    for j in range(n_modes):
        for k in range(N_CONTACTS):
            dxdt[nq + N_VEHICLE + j] -= phi[k, j] * inertia[k]
    acceleration_1 = beam_acceleration[0]
    if row < 0:
        return
    # outputs (10 operations)
    out[row, 0] = Lambda_1*acceleration_1*mass + ddr_1*mass*u_dot**2 + dr_1*mass*u_ddot + out_term_const_0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _any_airborne(contact):
    """True if a tyre is off the road (gamma_k != 1 for some contact k): a bool, never a
    literal, so the functions it is passed to are compiled for one type of it."""
    for k in range(N_CONTACTS):
        if contact[k] != 1.0:
            return True
    return False


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def rhs(t, state, params, bridge, road, flags, contact, dxdt):
    """dX/dt = A(t) X + f(t) at time t (s) into dxdt (eq. 8).

    state = [q_1..q_n, then their rates]; params in the
    order of PARAMETER_NAMES; bridge and road arrays (module docstring); flags = Lambda_k
    (0 or 1) per contact; contact = gamma_k (1: tyre on the road, 0: flying) per contact.
    """
    n_modes = (state.shape[0] - 2 * N_VEHICLE) // 2
    phi = numpy.empty((N_CONTACTS, n_modes))
    dphi = numpy.empty((N_CONTACTS, n_modes))
    contact_shapes(t, params, bridge, phi, dphi)
    airborne = _any_airborne(contact)
    _evaluate(t, state, params, _constants(params), bridge, road, flags, contact, airborne,
              dxdt, numpy.empty((1, 1)), -1, phi, dphi)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def outputs(t, state, params, bridge, road, flags, contact, out):
    """OUTPUT_NAMES at time t into out: the contact forces in N (static + dynamic, positive
    in compression, gamma_k times the tyre's force), then the model's own outputs."""
    n_modes = (state.shape[0] - 2 * N_VEHICLE) // 2
    phi = numpy.empty((N_CONTACTS, n_modes))
    dphi = numpy.empty((N_CONTACTS, n_modes))
    contact_shapes(t, params, bridge, phi, dphi)
    _evaluate(t, state, params, _constants(params), bridge, road, flags, contact, False,
              numpy.empty(state.shape[0]), out.reshape((1, out.shape[0])), 0, phi, dphi)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _step(t, dt, x, params, bridge, road, flags, contact, airborne, phi_start, dphi_start,
          phi_mid, dphi_mid, phi_end, dphi_end, slope, increment, stage, x_new):
    """One classical RK4 step of length dt from (t, x) into x_new (no outputs)."""
    n = x.shape[0]
    const = _constants(params)
    for j in range(4):
        shift = 0.0 if j == 0 else (0.5 * dt if j < 3 else dt)
        weight = 1.0 if j == 0 or j == 3 else 2.0
        phi = phi_start if j == 0 else (phi_mid if j < 3 else phi_end)
        dphi = dphi_start if j == 0 else (dphi_mid if j < 3 else dphi_end)
        if j == 0:
            for m in range(n):
                stage[m] = x[m]
        _evaluate(t + shift, stage, params, const, bridge, road, flags, contact, airborne,
                  slope, slope.reshape((1, n)), -1, phi, dphi)
        next_shift = 0.5 * dt if j < 2 else dt
        for m in range(n):
            increment[m] = slope[m] * weight if j == 0 else increment[m] + weight * slope[m]
            stage[m] = x[m] + next_shift * slope[m]
    for m in range(n):
        x_new[m] = x[m] + dt / 6.0 * increment[m]


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _bonded_forces(t, x, params, bridge, road, flags, forces):
    """The contact forces at (t, x) with every tyre on the road (the compression a tyre
    would carry): the test of lift-off (< 0) and landing (> 0)."""
    outputs(t, x, params, bridge, road, flags, numpy.ones(N_CONTACTS), forces)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _switch_time(t, dt, x, params, bridge, road, flags, contact, airborne, k, forces, work):
    """The fraction theta in (0, 1] of the step at which tyre k's force changes sign, by
    the Illinois method on f(theta) = force_k after an RK4 step of theta dt (so the state
    at the switch is an RK4 state of the same order)."""
    n = x.shape[0]
    n_modes = (n - 2 * N_VEHICLE) // 2
    phi0 = work[0, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes))
    dphi0 = work[1, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes))
    phi1 = work[2, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes))
    dphi1 = work[3, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes))
    phi2 = work[4, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes))
    dphi2 = work[5, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes))
    contact_shapes(t, params, bridge, phi0, dphi0)
    _bonded_forces(t, x, params, bridge, road, flags, forces)
    a, fa = 0.0, forces[k]
    b = 1.0
    fb = 0.0
    side = 0
    for iteration in range(60):
        theta = b if iteration == 0 else (a * fb - b * fa) / (fb - fa)
        h = theta * dt
        contact_shapes(t + 0.5 * h, params, bridge, phi1, dphi1)
        contact_shapes(t + h, params, bridge, phi2, dphi2)
        _step(t, h, x, params, bridge, road, flags, contact, airborne, phi0, dphi0, phi1, dphi1,
              phi2, dphi2, work[6, :n], work[7, :n], work[8, :n], work[9, :n])
        _bonded_forces(t + h, work[9, :n], params, bridge, road, flags, forces)
        f = forces[k]
        if iteration == 0:
            fb = f
            continue
        if abs(f) <= 1e-9 * (abs(fa) + abs(fb)) or (b - a) < 1e-12:
            return theta
        if (f < 0.0) == (fb < 0.0):
            b, fb = theta, f
            if side == 1:
                fa *= 0.5
            side = 1
        else:
            a, fa = theta, f
            if side == -1:
                fb *= 0.5
            side = -1
    return theta


#: at most this many tyre switches (lift-off or landing) inside one RK4 step
MAX_SWITCHES_PER_STEP = 16


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def rk4(time, state0, params, bridge, road, limits, unilateral, contact, events, states,
        accelerations, outputs):
    """Integrate over the step grid `time` (s) with classical RK4; fills the histories.

    states[s] = X(time[s]); accelerations[s] = p'', q'' at time[s] (from the equations);
    outputs[s] = OUTPUT_NAMES at time[s]. Lambda_k is taken at each step's midpoint, so
    a grid aligned to the entry and exit instants never steps across a jump.
    contact: gamma_k per contact at the start (1: on the road), updated to the end.
    unilateral: if true, a tyre whose force reaches zero flies and lands when its force
    would be positive again; each switch is located inside its step (Illinois method on
    RK4 sub-steps) and the step is finished from there, so RK4 keeps its order. Each
    switch is a row of `events`: (time s, contact k, +1 landing / -1 lift-off, force N at
    the previous grid point); unused rows are left as they are (NaN-filled by the caller).
    limits: a physical bound per state entry (|X_m| <= limits[m]); a state past it, or not
    finite, stops the run.
    Returns -1; the index of the first step whose state is past its limits or not finite;
    or -2 if more switches occur than `events` holds or MAX_SWITCHES_PER_STEP in one step.

    One loop, stage by stage (_rk4_general): this model has a mass riding on the beam or
    the curvature under a contact, which the fused loop does not take.
    """
    return _rk4_general(time, state0, params, bridge, road, limits, unilateral, contact,
                        events, states, accelerations, outputs)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _rk4_general(time, state0, params, bridge, road, limits, unilateral, contact, events,
                 states, accelerations, outputs):
    """rk4 stage by stage through _evaluate (tyres that fly, masses riding on the beam).

    states[s] = X(time[s]); accelerations[s] = p'', q'' at time[s] (from the equations);
    outputs[s] = OUTPUT_NAMES at time[s]. Lambda_k is taken at each step's midpoint, so
    a grid aligned to the entry and exit instants never steps across a jump.
    contact: gamma_k per contact at the start (1: on the road), updated to the end.
    unilateral: if true, a tyre whose force reaches zero flies and lands when its force
    would be positive again; each switch is located inside its step (Illinois method on
    RK4 sub-steps) and the step is finished from there, so RK4 keeps its order. Each
    switch is a row of `events`: (time s, contact k, +1 landing / -1 lift-off, force N at
    the previous grid point); unused rows are left as they are (NaN-filled by the caller).
    limits: a physical bound per state entry (|X_m| <= limits[m]); a state past it, or not
    finite, stops the run.
    Returns -1; the index of the first step whose state is past its limits or not finite;
    or -2 if more switches occur than `events` holds or MAX_SWITCHES_PER_STEP in one step.
    """
    n = state0.shape[0]
    n_modes = (n - 2 * N_VEHICLE) // 2
    nq = n // 2
    x = numpy.empty(n)
    stage = numpy.empty(n)
    for m in range(n):
        x[m] = state0[m]
        stage[m] = state0[m]
    slope = numpy.zeros(n)
    increment = numpy.zeros(n)
    x_new = numpy.empty(n)
    flags = numpy.empty(N_CONTACTS)
    forces = numpy.empty(1)
    work = numpy.empty((10, max(n, N_CONTACTS * n_modes)))
    n_events = 0
    # mode shapes at the contacts at t, t + dt/2 and t + dt: stages 2 and 3 share the
    # middle ones, and the end of a step is the start of the next
    phi_start = numpy.empty((N_CONTACTS, n_modes))
    dphi_start = numpy.empty((N_CONTACTS, n_modes))
    phi_mid = numpy.empty((N_CONTACTS, n_modes))
    dphi_mid = numpy.empty((N_CONTACTS, n_modes))
    phi_end = numpy.empty((N_CONTACTS, n_modes))
    dphi_end = numpy.empty((N_CONTACTS, n_modes))
    contact_shapes(time[0], params, bridge, phi_start, dphi_start)
    const = _constants(params)
    n_steps = time.shape[0] - 1
    for s in range(n_steps + 1):
        t = time[s]
        dt = time[s + 1] - t if s < n_steps else 0.0
        if s < n_steps:
            contact_flags(t + 0.5 * dt, params, bridge, flags)
            contact_shapes(t + 0.5 * dt, params, bridge, phi_mid, dphi_mid)
            contact_shapes(t + dt, params, bridge, phi_end, dphi_end)
        airborne = _any_airborne(contact)
        for m in range(n):
            states[s, m] = x[m]
        # stages k1..k4 at t, t + dt/2, t + dt/2, t + dt (k1 with the outputs at t);
        # a single call site keeps the compile time short
        for j in range(4):
            shift = 0.0 if j == 0 else (0.5 * dt if j < 3 else dt)
            weight = 1.0 if j == 0 or j == 3 else 2.0
            phi = phi_start if j == 0 else (phi_mid if j < 3 else phi_end)
            dphi = dphi_start if j == 0 else (dphi_mid if j < 3 else dphi_end)
            _evaluate(t + shift, stage, params, const, bridge, road, flags, contact, airborne,
                      slope, outputs, s if j == 0 else -1, phi, dphi)
            if j == 0:
                for m in range(nq):
                    accelerations[s, m] = slope[nq + m]
                if s == n_steps:
                    break
            next_shift = 0.5 * dt if j < 2 else dt
            for m in range(n):
                increment[m] = slope[m] * weight if j == 0 else increment[m] + weight * slope[m]
                stage[m] = x[m] + next_shift * slope[m]
        if s == n_steps:
            break
        for m in range(n):
            x_new[m] = x[m] + dt / 6.0 * increment[m]
        if unilateral:
            # a tyre that changes state inside the step: go to the first switch, change
            # its gamma, finish the step from there (repeat for further switches)
            start, rest = t, dt
            switched = numpy.zeros(N_CONTACTS)
            for switches in range(MAX_SWITCHES_PER_STEP + 1):
                _bonded_forces(start + rest, x_new, params, bridge, road, flags, forces)
                first, theta_first = -1, 2.0
                for k in range(N_CONTACTS):
                    # a tyre that has just switched starts from a zero force: a sign at the
                    # round-off level is not a new switch
                    settled = switched[k] == 0.0 or abs(forces[k]) > 1e-9 * switched[k]
                    if TYRES[k] and settled and (forces[k] < 0.0) == (contact[k] == 1.0):
                        theta = _switch_time(start, rest, x, params, bridge, road, flags,
                                             contact, airborne, k, forces, work)
                        if theta < theta_first:
                            first, theta_first = k, theta
                if first < 0:
                    break
                if switches == MAX_SWITCHES_PER_STEP or n_events >= events.shape[0]:
                    return -2
                h = theta_first * rest
                contact_shapes(start, params, bridge, work[0, :N_CONTACTS * n_modes].reshape(
                    (N_CONTACTS, n_modes)), work[1, :N_CONTACTS * n_modes].reshape(
                    (N_CONTACTS, n_modes)))
                contact_shapes(start + 0.5 * h, params, bridge,
                               work[2, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                               work[3, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)))
                contact_shapes(start + h, params, bridge,
                               work[4, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                               work[5, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)))
                _step(start, h, x, params, bridge, road, flags, contact, airborne,
                      work[0, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[1, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[2, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[3, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[4, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[5, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[6, :n], work[7, :n], work[8, :n], x)
                events[n_events, 0] = start + h
                events[n_events, 1] = first
                events[n_events, 2] = -1.0 if contact[first] == 1.0 else 1.0
                events[n_events, 3] = outputs[s, first]
                n_events += 1
                switched[first] = max(abs(outputs[s, first]), 1.0)
                contact[first] = 0.0 if contact[first] == 1.0 else 1.0
                airborne = _any_airborne(contact)
                start, rest = start + h, rest - h
                contact_shapes(start, params, bridge,
                               work[0, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                               work[1, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)))
                contact_shapes(start + 0.5 * rest, params, bridge,
                               work[2, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                               work[3, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)))
                _step(start, rest, x, params, bridge, road, flags, contact, airborne,
                      work[0, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[1, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[2, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      work[3, :N_CONTACTS * n_modes].reshape((N_CONTACTS, n_modes)),
                      phi_end, dphi_end, work[6, :n], work[7, :n], work[8, :n], x_new)
        within = True
        for m in range(n):
            x[m] = x_new[m]
            stage[m] = x[m]
            within = within and abs(x[m]) <= limits[m]  # false for NaN too
        if not within:
            return s + 1
        phi_start, phi_end = phi_end, phi_start
        dphi_start, dphi_end = dphi_end, dphi_start
    return -1




# --- many crossings per call (vbi sweep): metrics only, no histories ----------------

#: RK4 steps per call of rk4 inside crossing_metrics (rows of its history buffers)
WINDOW_STEPS = 256
#: switches of the tyres recorded per window of crossing_metrics
WINDOW_EVENTS = 4096


def batch_metric_names(weighted, n_probes):
    """Names of the entries crossing_metrics writes, for the weighted vehicle DOFs
    `weighted` (indices into VEHICLE_DOFS) and n_probes bridge output points, in order:

    per vehicle DOF p: p_ddot_peak = max |p''|, p_ddot_rms = sqrt(mean p''^2);
    per weighted DOF: p_ddot_a_w = sqrt(mean a_w^2), p_ddot_vdv = (sum a_w^4 / fs)^(1/4)
    (ISO 2631-1 eq. 1 and 5, a_w the frequency-weighted p'');
    per contact: the minimum of its force (N, positive in compression), its number of
    lift-offs and its time off the road (s) with unilateral tyres (0 when bonded);
    per bridge output point o: deflection_o_peak = max |y(x_o, t)| and
    deflection_o_static_peak = max |y_static(x_o, t)|, the deflection under the contacts'
    static forces at the same positions (the same modes).
    """
    names = [f"{d}_ddot_peak" for d in VEHICLE_DOFS] + [f"{d}_ddot_rms" for d in VEHICLE_DOFS]
    for j in weighted:
        names += [f"{VEHICLE_DOFS[j]}_ddot_a_w", f"{VEHICLE_DOFS[j]}_ddot_vdv"]
    names += [f"{name}_min" for name in CONTACT_FORCES]
    names += [f"{name}_lift_offs" for name in CONTACT_FORCES]
    names += [f"{name}_airborne" for name in CONTACT_FORCES]
    for o in range(1, n_probes + 1):
        names += [f"deflection_{o}_peak", f"deflection_{o}_static_peak"]
    return tuple(names)


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FASTMATH)
def static_peaks(time, params, bridge, probes, static, peaks):
    """peaks[o] = max over the grid `time` (s) of |y_static(x_o, t)| (m), the denominator
    of the dynamic amplification factor: y_static(x_o) = -sum_j phi_j(x_o) sum_k F_k
    phi_j(xi_k) / omega_j^2, F_k = static[k] the contact forces of the vehicle at rest on
    a smooth road (N), over the contacts on the bridge (0 < xi_k < L); probes: (n_probes,
    n_modes) shapes phi_j(x_o). It reads neither the state nor the road, so cases that
    differ in those alone share it (vbi.batch computes it once for them)."""
    n_modes = probes.shape[1]
    n_probes = probes.shape[0]
    phi = numpy.empty((N_CONTACTS, n_modes))
    dphi = numpy.empty((N_CONTACTS, n_modes))
    on = numpy.empty(N_CONTACTS, dtype=numpy.int64)
    loads = numpy.empty(n_modes)
    peaks[:] = 0.0
    for s in range(time.shape[0]):
        # the contacts on the bridge only: one off it adds static[k] * (+-0) to each
        # mode's load, which changes no sum (the loads start at +0); with none on it,
        # y_static = +-0 leaves the peaks as they are.
        t = time[s]
        n_on = 0
        for k in range(N_CONTACTS):
            xi = contact_position(t, params, k)
            if 0.0 < xi < bridge[0]:
                on[n_on] = k
                n_on += 1
                _shapes(xi, bridge, phi, dphi, k)
        if n_on == 0:
            continue
        for j in range(n_modes):
            load = 0.0
            for i in range(n_on):
                k = on[i]
                load += static[k] * phi[k, j]
            loads[j] = load
        for o in range(n_probes):
            y_static = 0.0
            for j in range(n_modes):
                y_static -= probes[o, j] * loads[j] / bridge[HEADER + j]
            peaks[o] = max(peaks[o], abs(y_static))


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FASTMATH)
def crossing_metrics(time, state0, params, bridge, probes, road, limits, unilateral, sos,
                     fs_hz, weighted, with_static, metrics):
    """One crossing's metrics (order of batch_metric_names) without keeping its histories.

    Integrates with rk4 itself, WINDOW_STEPS steps per call, each call starting from the
    state (and tyre contact states) the previous one ended on: the states, accelerations
    and outputs are rk4's over the whole grid `time`, bit for bit. A window's last row is
    evaluated with the flags of the step before it, so it is dropped and taken as the first
    row of the next window (the grid's last row is kept as rk4 gives it).
    probes: (n_probes, n) mode shapes phi_j(x_o) at the bridge output points.
    Weighting: the acceleration of DOF weighted[w] passes through the second-order
    sections sos[w] (rows b0 b1 b2 a0 a1 a2, a0 = 1), transposed direct form II started
    at rest (as scipy.signal.sosfilt); fs_hz is the sampling rate in Hz for the VDV.
    Static deflection: y_static(x_o) = -sum_j phi_j(x_o) sum_k F_k phi_j(xi_k) / omega_j^2,
    F_k the contact forces of the vehicle at rest on a smooth road (static_peaks); with
    with_static False its peaks are not computed and their entries of metrics are left as
    they are (vbi.batch copies them from a case of the same grid, parameters, bridge and
    output points: they read neither state nor road).
    Memory: O(WINDOW_STEPS state size), whatever the number of steps.
    Returns -1, or the index of the first step whose state is not finite (metrics nan), or
    -2 (too many tyre switches).
    """
    n = state0.shape[-1]
    nq = n // 2
    n_modes = nq - N_VEHICLE
    n_steps = time.shape[0] - 1
    n_weighted = weighted.shape[0]
    n_sections = sos.shape[1]
    n_probes = probes.shape[0]
    window = min(WINDOW_STEPS, n_steps)
    states = numpy.empty((window + 1, 1 * n))
    accelerations = numpy.empty((window + 1, 1 * nq))
    forces = numpy.empty((window + 1, 1 * 1))
    events = numpy.full((WINDOW_EVENTS, 4), numpy.nan)
    contact = numpy.ones(N_CONTACTS)
    # running metrics, a column per case (static_peak: a row, as static_peaks fills it)
    peak = numpy.zeros((N_VEHICLE, 1))
    square = numpy.zeros((N_VEHICLE, 1))
    filter_state = numpy.zeros((2 * n_weighted * n_sections, 1))
    weighted_square = numpy.zeros((n_weighted, 1))
    weighted_fourth = numpy.zeros((n_weighted, 1))
    lowest = numpy.full((N_CONTACTS, 1), numpy.inf)
    lift_offs = numpy.zeros(N_CONTACTS)
    airborne_time = numpy.zeros(N_CONTACTS)
    left_road = numpy.zeros(N_CONTACTS)
    deflection_peak = numpy.zeros((n_probes, 1))
    static_peak = numpy.zeros((1, n_probes))
    for c in range(1):
        if not with_static:
            continue
        # static contact forces: vehicle at rest in static equilibrium, smooth road, off the bridge
        smooth = numpy.zeros(6)
        smooth[1] = 1.0
        static = numpy.empty(1)
        outputs(0.0, numpy.zeros(n), params, bridge, smooth, numpy.zeros(N_CONTACTS),
                numpy.ones(N_CONTACTS), static)
        static_peaks(time, params, bridge, probes, static, static_peak[c])
    x = state0.copy()
    start = 0
    while True:
        m = min(window, n_steps - start)
        last = start + m == n_steps
        events[:, 0] = numpy.nan
        failed = rk4(time[start:start + m + 1], x, params, bridge, road, limits, unilateral,
                     contact, events, states[:m + 1], accelerations[:m + 1], forces[:m + 1])
        if failed != -1:
            metrics[:] = numpy.nan
            return failed if failed < 0 else start + failed
        for e in range(WINDOW_EVENTS):
            if not numpy.isfinite(events[e, 0]):
                break
            k = int(events[e, 1])
            if events[e, 2] < 0.0:
                lift_offs[k] += 1.0
                left_road[k] = events[e, 0]
            else:
                airborne_time[k] += events[e, 0] - left_road[k]
        for r in range(m + 1 if last else m):
            for j in range(N_VEHICLE):
                a_j = accelerations[r, j]
                peak[j, 0] = max(peak[j, 0], abs(a_j))
                square[j, 0] += a_j * a_j
            for w in range(n_weighted):
                x_cur = accelerations[r, weighted[w]]
                for s in range(n_sections):
                    row = 2 * (w * n_sections + s)
                    x_new = sos[w, s, 0] * x_cur + filter_state[row, 0]
                    filter_state[row, 0] = (sos[w, s, 1] * x_cur - sos[w, s, 4] * x_new
                                            + filter_state[row + 1, 0])
                    filter_state[row + 1, 0] = sos[w, s, 2] * x_cur - sos[w, s, 5] * x_new
                    x_cur = x_new
                weighted_square[w, 0] += x_cur * x_cur
                weighted_fourth[w, 0] += x_cur ** 4
            for k in range(N_CONTACTS):
                lowest[k, 0] = min(lowest[k, 0], forces[r, k])
            for o in range(n_probes):
                y = 0.0
                for j in range(n_modes):
                    y += probes[o, j] * states[r, N_VEHICLE + j]
                deflection_peak[o, 0] = max(deflection_peak[o, 0], abs(y))
        if last:
            break
        for i in range(n):
            x[i] = states[m, i]
        start += m
    for k in range(N_CONTACTS):
        if contact[k] == 0.0:  # still off the road at the end
            airborne_time[k] += time[n_steps] - left_road[k]
    samples = n_steps + 1
    for c in range(1):
        out = metrics
        i = 0
        for j in range(N_VEHICLE):
            out[i] = peak[j, c]
            i += 1
        for j in range(N_VEHICLE):
            out[i] = numpy.sqrt(square[j, c] / samples)
            i += 1
        for w in range(n_weighted):
            out[i] = numpy.sqrt(weighted_square[w, c] / samples)
            out[i + 1] = (weighted_fourth[w, c] / fs_hz) ** 0.25
            i += 2
        for k in range(N_CONTACTS):
            out[i] = lowest[k, c]
            out[i + N_CONTACTS] = lift_offs[k]
            out[i + 2 * N_CONTACTS] = airborne_time[k]
            i += 1
        i += 2 * N_CONTACTS
        for o in range(n_probes):
            out[i] = deflection_peak[o, c]
            if with_static:
                out[i + 1] = static_peak[c, o]
            i += 2
    return -1


@numba.njit(cache=True, parallel=True, nogil=True, error_model="numpy", fastmath=FASTMATH)
def rk4_batch(times, time_start, states0, state_start, params, bridges, bridge_start,
              probes, probe_start, roads, road_start, limits, unilateral, sos, fs_hz, weighted,
              metrics, failed):
    """crossing_metrics of many cases in one call, in parallel over cores (numba prange).

    Case i: time grid times[time_start[i]:time_start[i + 1]] (s), initial state
    states0[state_start[i]:state_start[i + 1]], parameters params[i] (PARAMETER_NAMES
    order), bridge array bridges[bridge_start[i]:bridge_start[i + 1]], output-point shapes
    probes[probe_start[i]:probe_start[i + 1]] (rows of n values, n its number of modes),
    road table roads[road_start[i]:road_start[i + 1]], state limits
    limits[state_start[i]:state_start[i + 1]], tyres unilateral[i], weighting
    sections sos[i] (per weighted DOF) at fs_hz[i]; its metrics into metrics[i], -1 or its
    failing step into failed[i]. Cases share nothing, so a case's metrics depend neither on
    the others nor on the number of threads. Runs without the GIL: the caller's other
    threads go on meanwhile. (vbi.batch calls crossing_metrics per case from threads
    instead, the same numbers: this parallel loop's first compilation, which links and
    re-optimises every function below it, costs 15-30 s per model.)
    """
    for i in numba.prange(params.shape[0]):
        n_modes = (state_start[i + 1] - state_start[i]) // 2 - N_VEHICLE
        rows = (probe_start[i + 1] - probe_start[i]) // max(n_modes, 1)
        failed[i] = crossing_metrics(
            times[time_start[i]:time_start[i + 1]], states0[state_start[i]:state_start[i + 1]],
            params[i], bridges[bridge_start[i]:bridge_start[i + 1]],
            probes[probe_start[i]:probe_start[i + 1]].reshape((rows, n_modes)),
            roads[road_start[i]:road_start[i + 1]], limits[state_start[i]:state_start[i + 1]],
            unilateral[i], sos[i], fs_hz[i], weighted, True, metrics[i])
