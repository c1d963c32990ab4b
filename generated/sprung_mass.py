# vbi-generated: sha256=24f97c3f6664188f7297a53c201eb8c6f94c4b4aaa9baab050fb3d4b48908291
# GENERATED FILE: DO NOT EDIT. Rewritten by `make generate` from
#   model:    derivation/models/sprung_mass.py (sprung mass (1 DOF: mass on a spring and dashpot))
#   template: derivation/templates/kernel.py.j2 (with fastmath.py.j2, trig.py.j2)
#   option:   surface_velocity = total
#   SymPy 1.14.0; sha256 above covers the model, the engine, the templates, the options.
"""Numba kernels for the sprung mass (1 DOF: mass on a spring and dashpot) on a bridge given as modal data.

Equations of motion (Lagrange, paper eq. 5), vehicle DOFs from static equilibrium:

    M x'' + C(t) x' + K(t) x = F(t),   i.e.  dX/dt = A(t) X + f(t)   (eq. 8)

State X = [p, q_1..q_n, p', q_1'..q_n'] (eq. A.1), length 2 (N_VEHICLE + n), with
p = (y_v) (DOF_UNITS) and q_j the modal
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
     3  m_v    [kg]
     4  k_v    [N/m]
     5  c_v    [N s/m]
     6  g      [m/s^2]

Motion u(t) = u0 + v t + a t^2 / 2; contact k sits at xi_k = u(t) + offset_k with
offsets (0) and is on the bridge (flag Lambda_k = 1) for 0 < xi_k < L.
Tyres: contact[k] = gamma_k = 1 while tyre k touches the road; with unilateral contact a
tyre whose compression force reaches zero flies (gamma_k = 0) until it lands again.
Surface velocity: total derivative, eq. (10).

Road table (flat float64 array): [x0, h, r(x0), r'(x0), r(x0+h), r'(x0+h), ...], a
uniform grid in m read by cubic Hermite interpolation (`road_at`).

Functions: rhs, outputs, rk4 (fixed-step RK4, bonded or unilateral tyres),
rk4_bonded (rk4's fused loop for bonded tyres alone, quicker to compile),
contact_flags, contact_shapes, road_at, shape_at; crossing_metrics (one crossing's
metrics, no histories, without the GIL: vbi.batch runs it on threads),
crossing_metrics_bonded (the same through rk4_bonded alone) and rk4_batch (many
crossings per call over crossing_metrics, numba prange).
"""

import numba
import numpy
import operator

from llvmlite import ir
from numba.core import cgutils
from numba.core.typing.templates import AbstractTemplate, infer_global, signature
from numba.extending import intrinsic, lower_builtin, models, register_model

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

MODEL = "sprung_mass"
TITLE = 'sprung mass (1 DOF: mass on a spring and dashpot)'
SURFACE_VELOCITY = "total"
INPUT_HASH = "24f97c3f6664188f7297a53c201eb8c6f94c4b4aaa9baab050fb3d4b48908291"
SYMPY_VERSION = "1.14.0"
N_VEHICLE = 1
N_CONTACTS = 1
#: vehicle DOFs in state order, the body each moves, and their units
VEHICLE_DOFS = ("y_v", )
DOF_LABELS = ('sprung mass', )
DOF_UNITS = ("m", )
#: the kernel's params array: the motion (u0, v, a), then the model's own parameters
PARAMETER_NAMES = ("u0", "v", "a", "m_v", "k_v", "c_v", "g", )
PARAMETER_UNITS = ("m", "m/s", "m/s^2", "kg", "N/m", "N s/m", "m/s^2", )
#: the model's own parameters: (name, default, unit, meaning, check, lower, upper); check
#: "positive" (lower < value <= upper) or "nonnegative" (lower <= value <= upper)
MODEL_PARAMETERS = (
    ('m_v', 1200.0, 'kg', 'sprung mass', 'positive', 0.001, 1000000.0),
    ('k_v', 500000.0, 'N/m', 'spring stiffness (mass to road)', 'positive', 1.0, 100000000000.0),
    ('c_v', 0.0, 'N s/m', 'dashpot (mass to road)', 'nonnegative', 0.0, 1000000000.0),
    ('g', 9.81, 'm/s^2', 'gravitational acceleration', 'positive', 0.0, 100.0),
)
DEFAULTS_SOURCE = 'Yang, Lin & Yau (2004), J. Sound Vib. 272: 471-493, the drive-by test vehicle: m_v = 1200 kg, k_v = 5e5 N/m, c_v = 0 (as read in OpenSees-VBI-Simulation/vehicle_configs.json, docs/references.md 1.1)'
#: contacts with the road, front first: label, offset from u(t) (m), tyre or direct
CONTACT_LABELS = ('wheel', )
CONTACT_OFFSETS = ('0', )
TYRES = (True, )
#: the outputs that are the contact forces (N, positive in compression), one per contact:
#: the first N_CONTACTS of OUTPUT_NAMES
CONTACT_FORCES = ("tyre_force_1", )
OUTPUT_NAMES = ("tyre_force_1", )
#: ISO 2631-1 comfort points: (label, vehicle DOF, weighting)
COMFORT_POINTS = (('sprung mass', "y_v", "Wk"), )
#: the model's energies and derived equations of motion (`vbi models show`)
EQUATIONS_TEXT = 'Energies (w_k, w_k_dot: road surface under contact k and its rate; gamma_k = 1 while tyre k touches the road):\n  T = m_v*y_v_dot**2/2\n  V = g*m_v*y_v\n  R = 0\n  V_tyre_1 = gamma_1*k_v*(-w_1 + y_v)**2/2\n  R_tyre_1 = c_v*gamma_1*(-w_1_dot + y_v_dot)**2/2\nRoad surface under contact 1 (Lambda_1 = 1 on the bridge):\n  total derivative, eq. (10): w_1 = Lambda_1*deflection_1 + r_1, w_1_dot = Lambda_1*slope_1*u_dot + Lambda_1*velocity_1 + dr_1*u_dot\n  partial derivative, App. A.5: w_1 = Lambda_1*deflection_1 + r_1, w_1_dot = Lambda_1*velocity_1 + dr_1*u_dot\nStatic equilibrium on a rigid, smooth road:\n  y_v* = -g*m_v/k_v\n  F_s1 = g*m_v\nEquations of motion (about static equilibrium, every tyre on the road; mode i of the beam, any i):\n  [y_v]  -Lambda_1*c_v*slope_1*u_dot - Lambda_1*c_v*velocity_1 - Lambda_1*deflection_1*k_v - c_v*dr_1*u_dot + c_v*y_v_dot - k_v*r_1 + k_v*y_v + m_v*y_v_ddot = 0\n  [q_i]  F_s1*Lambda_1*phi_1 + Lambda_1**2*c_v*phi_1*slope_1*u_dot + Lambda_1**2*c_v*phi_1*velocity_1 + Lambda_1**2*deflection_1*k_v*phi_1 + Lambda_1*c_v*dr_1*phi_1*u_dot - Lambda_1*c_v*phi_1*y_v_dot + Lambda_1*k_v*phi_1*r_1 - Lambda_1*k_v*phi_1*y_v + damping_i*q_i_dot + omega2_i*q_i + q_i_ddot = 0'
EQUATIONS_LATEX = "% energies (w_k: road surface under contact k)\nT = \\frac{m_v \\dot{y_v}^{2}}{2}\nV = g m_v y_v\nR = 0\nV_{tyre,1} = \\frac{\\gamma_{1} k_v \\left(- w_{1} + y_v\\right)^{2}}{2}\nR_{tyre,1} = \\frac{c_v \\gamma_{1} \\left(- \\dot{w}_{1} + \\dot{y_v}\\right)^{2}}{2}\n% static equilibrium\ny_v* = - \\frac{g m_v}{k_v}\nF_s1 = g m_v\n% equations of motion\n- \\Lambda_{1} c_v \\partial_x y(\\xi_{1}) \\dot{u} - \\Lambda_{1} c_v \\partial_t y(\\xi_{1}) - \\Lambda_{1} y(\\xi_{1}) k_v - c_v r'(\\xi_{1}) \\dot{u} + c_v \\dot{y_v} - k_v r(\\xi_{1}) + k_v y_v + m_v \\ddot{y_v} = 0\nF_{s1} \\Lambda_{1} \\phi_{i}(\\xi_{1}) + \\Lambda_{1}^{2} c_v \\phi_{i}(\\xi_{1}) \\partial_x y(\\xi_{1}) \\dot{u} + \\Lambda_{1}^{2} c_v \\phi_{i}(\\xi_{1}) \\partial_t y(\\xi_{1}) + \\Lambda_{1}^{2} y(\\xi_{1}) k_v \\phi_{i}(\\xi_{1}) + \\Lambda_{1} c_v r'(\\xi_{1}) \\phi_{i}(\\xi_{1}) \\dot{u} - \\Lambda_{1} c_v \\phi_{i}(\\xi_{1}) \\dot{y_v} + \\Lambda_{1} k_v \\phi_{i}(\\xi_{1}) r(\\xi_{1}) - \\Lambda_{1} k_v \\phi_{i}(\\xi_{1}) y_v + c_{i} \\dot{q_{i}} + \\omega_{i}^2 q_{i} + \\ddot{q_{i}} = 0"


def state_names(n_modes):
    """Names of the state vector's entries for n modes (order of eq. A.1)."""
    positions = list(VEHICLE_DOFS) + [f"q_{j}" for j in range(1, n_modes + 1)]
    return tuple(positions + [f"{name}_dot" for name in positions])


#: layout of the bridge array (see the module docstring)
HEADER = 4
#: per contact: (index in VEHICLE_DOFS of the mass on the tyre, tyre stiffness, tyre
#: damping) as parameter names, or (-1, "", "") for a direct contact
TYRE_PARAMETERS = ((0, "k_v", "c_v"), )


def surface_matrices(params):
    """(M, C, K, B, D, E) of the vehicle on a given surface W_k(t) under its contacts, every
    tyre on the road, DOFs from static equilibrium: M p'' + C p' + K p = B W + D W' + E W''
    (M, C, K: N_VEHICLE square; B, D, E: N_VEHICLE x N_CONTACTS; SI units). From a measured
    response, the surface under the contacts (the contact-point response) follows."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_v = params[3]
    k_v = params[4]
    c_v = params[5]
    g = params[6]
    out = []
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    matrix[0, 0] = m_v
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    matrix[0, 0] = c_v
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    matrix[0, 0] = k_v
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_CONTACTS))
    matrix[0, 0] = k_v
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_CONTACTS))
    matrix[0, 0] = c_v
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
    m_v = params[3]
    k_v = params[4]
    c_v = params[5]
    g = params[6]
    M[0, 0] = m_v
    return M




@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _constants(params):
    """The parameters and the terms of the parameters alone, computed once per run: a tuple
    the stages read from registers (a stage never reloads or recomputes them), of the
    terms the stages name (not the intermediates shared among the constants alone)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_v = params[3]
    k_v = params[4]
    c_v = params[5]
    g = params[6]

    term_const_0 = -k_v
    term_const_1 = -c_v
    term_const_2 = g*m_v
    term_const_3 = 1.0/(m_v)
    term_const_4 = -g
    lift_term_shared_0 = g*m_v
    lift_term_const_0 = -k_v
    lift_term_const_1 = -c_v
    lift_term_const_2 = -lift_term_shared_0
    lift_term_const_3 = 1.0/(m_v)
    lift_term_const_4 = lift_term_shared_0
    out_term_const_0 = -k_v
    out_term_const_1 = -c_v
    out_term_const_2 = g*m_v
    return (u0, v, a, m_v, k_v, c_v, g, term_const_0, term_const_1, term_const_2, term_const_3, term_const_4, lift_term_const_0, lift_term_const_1, lift_term_const_2, lift_term_const_3, lift_term_const_4, out_term_const_0, out_term_const_1, out_term_const_2, )


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def contact_position(t, params, k):
    """xi_k(t) = u0 + v t + a t^2 / 2 + offset_k, m."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_v = params[3]
    k_v = params[4]
    c_v = params[5]
    g = params[6]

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
    (u0, v, a, m_v, k_v, c_v, g, term_const_0, term_const_1, term_const_2, term_const_3, term_const_4, lift_term_const_0, lift_term_const_1, lift_term_const_2, lift_term_const_3, lift_term_const_4, out_term_const_0, out_term_const_1, out_term_const_2, ) = const
    # motion and contacts
    u_dot = v + a * t
    u_ddot = a
    nq = N_VEHICLE + n_modes
    y_v = x[0]
    y_v_dot = x[nq + 0]
    Lambda_1 = flags[0]
    gamma_1 = contact[0]
    r_1, dr_1 = road_at(road, contact_position(t, params, 0))
    deflection_1 = 0.0
    velocity_1 = 0.0
    slope_1 = 0.0
    for j in range(n_modes):
        q_j = x[N_VEHICLE + j]
        q_j_dot = x[nq + N_VEHICLE + j]
        deflection_1 += phi[0, j] * q_j
        velocity_1 += phi[0, j] * q_j_dot
        slope_1 += dphi[0, j] * q_j

    for j in range(nq):
        dxdt[j] = x[nq + j]
    # vehicle accelerations and mode-independent terms (22 operations)
    term_0 = Lambda_1*c_v
    term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
    dxdt[nq + 0] = term_1*term_const_3 + term_const_4
    contact_load_1 = -Lambda_1*term_1
    if airborne:
        # tyres off the road (run.contact = "unilateral"): take their forces away
        airborne_1 = 1.0 - gamma_1
        lift_term_0 = Lambda_1*lift_term_const_0
        lift_term_1 = Lambda_1*lift_term_const_1
        lift_term_2 = dr_1*u_dot
        lift_term_3 = slope_1*u_dot
        lift_term_4 = Lambda_1**2
        lift_term_5 = c_v*lift_term_4
        dxdt[nq + 0] += airborne_1*lift_term_const_3*(c_v*y_v_dot + deflection_1*lift_term_0 + k_v*y_v + lift_term_1*lift_term_3 + lift_term_1*velocity_1 + lift_term_2*lift_term_const_1 + lift_term_const_0*r_1 + lift_term_const_2)
        contact_load_1 += airborne_1*(Lambda_1*c_v*lift_term_2 + Lambda_1*k_v*r_1 + Lambda_1*lift_term_const_4 + deflection_1*k_v*lift_term_4 + lift_term_0*y_v + lift_term_1*y_v_dot + lift_term_3*lift_term_5 + lift_term_5*velocity_1)
    # modal accelerations, one mode at a time (5 operations per mode)
    for j in range(n_modes):
        q_i = x[N_VEHICLE + j]
        q_i_dot = x[nq + N_VEHICLE + j]
        omega2_i = bridge[HEADER + j]
        damping_i = bridge[HEADER + n_all + j]
        phi_1 = phi[0, j]
        dphi_1 = dphi[0, j]
        dxdt[nq + N_VEHICLE + j] = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
    if row < 0:
        return
    # outputs (18 operations)
    out_term_0 = Lambda_1*c_v
    out[row, 0] = gamma_1 * (Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_v + out_term_const_1*y_v_dot + out_term_const_2)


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

    state = [y_v, q_1..q_n, then their rates]; params in the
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

    Bonded tyres run the fused loop (rk4_bonded: one pass over the modes per stage); tyres
    that can fly the general one (_rk4_general): the same equations, the same classical
    RK4.
    """
    if not unilateral and contact.min() == 1.0:
        return rk4_bonded(time, state0, params, bridge, road, limits, states, accelerations,
                          outputs)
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




# --- LANES float64 in one vector register, for the fused RK4 loop ---------------------
# The fused loop takes the modes LANES at a time, as bench/c/rk4_core.h does with GNU
# C vectors: numba leaves LLVM's SLP vectoriser off (numba issue 8705) and its loop
# vectoriser does not vectorise a sum without reassociation, so the modal loops are
# written on this type. +, -, * and / with a Lanes or a number on either side, lane by
# lane with the FASTMATH flags (a multiply and an add may fuse; never reassociated);
# _total adds the lanes in a fixed order: the same bits on every run.
LANES = 4
_VECTOR = ir.VectorType(ir.DoubleType(), LANES)
_FLAGS = tuple(sorted(FASTMATH))


class _LanesType(numba.types.Type):
    def __init__(self):
        super().__init__(name=f"Lanes{LANES}[{__name__}]")


_LANES = _LanesType()


@register_model(_LanesType)
class _LanesModel(models.PrimitiveModel):
    def __init__(self, dmm, fe_type):
        super().__init__(dmm, fe_type, _VECTOR)


def _vector(builder, ty, value):
    """value as a vector: itself, or a number in every lane"""
    if isinstance(ty, _LanesType):
        return value
    vector = ir.Constant(_VECTOR, ir.Undefined)
    for i in range(LANES):
        vector = builder.insert_element(vector, value, ir.Constant(ir.IntType(32), i))
    return vector


def _lanes_binary(name):
    def lower(context, builder, sig, args):
        left, right = (_vector(builder, t, v) for t, v in zip(sig.args, args, strict=True))
        return getattr(builder, name)(left, right, flags=_FLAGS)
    return lower


for _operator, _instruction in ((operator.add, "fadd"), (operator.sub, "fsub"),
                                (operator.mul, "fmul"), (operator.truediv, "fdiv"),
                                (operator.iadd, "fadd"), (operator.isub, "fsub"),
                                (operator.imul, "fmul"), (operator.itruediv, "fdiv")):
    @infer_global(_operator)
    class _LanesBinary(AbstractTemplate):
        def generic(self, args, kws):
            if len(args) != 2 or kws or not any(isinstance(t, _LanesType) for t in args):
                return None
            if not all(isinstance(t, (_LanesType, numba.types.Number)) for t in args):
                return None
            return signature(_LANES, *(t if isinstance(t, _LanesType) else numba.types.float64
                                       for t in args))

    for _types in ((_LanesType, _LanesType), (_LanesType, numba.types.Float),
                   (numba.types.Float, _LanesType)):
        lower_builtin(_operator, *_types)(_lanes_binary(_instruction))


@infer_global(operator.neg)
class _LanesNegative(AbstractTemplate):
    def generic(self, args, kws):
        if len(args) == 1 and isinstance(args[0], _LanesType):
            return signature(_LANES, _LANES)


@lower_builtin(operator.neg, _LanesType)
def _lanes_negative(context, builder, sig, args):
    return builder.fneg(args[0], flags=_FLAGS)


def _address(context, builder, array_type, array, indices):
    """pointer to the LANES doubles from array[indices] on (C order, no wraparound)"""
    array = context.make_array(array_type)(context, builder, value=array)
    pointer = cgutils.get_item_pointer2(
        context, builder, data=array.data,
        shape=cgutils.unpack_tuple(builder, array.shape, array_type.ndim),
        strides=cgutils.unpack_tuple(builder, array.strides, array_type.ndim),
        layout=array_type.layout, inds=indices, wraparound=False, boundscheck=False)
    return builder.bitcast(pointer, _VECTOR.as_pointer())


@intrinsic
def _load(typingctx, array, j):
    """array[j:j + LANES] (1-D)"""
    def codegen(context, builder, sig, args):
        return builder.load(_address(context, builder, sig.args[0], args[0], [args[1]]),
                            align=8)
    return _LANES(array, j), codegen


@intrinsic
def _load2(typingctx, array, i, j):
    """array[i, j:j + LANES] (2-D)"""
    def codegen(context, builder, sig, args):
        return builder.load(_address(context, builder, sig.args[0], args[0], list(args[1:])),
                            align=8)
    return _LANES(array, i, j), codegen


@intrinsic
def _store(typingctx, array, j, value):
    """array[j:j + LANES] = value (1-D)"""
    def codegen(context, builder, sig, args):
        builder.store(args[2], _address(context, builder, sig.args[0], args[0], [args[1]]),
                      align=8)
        return context.get_dummy_value()
    return numba.types.none(array, j, value), codegen


@intrinsic
def _store2(typingctx, array, i, j, value):
    """array[i, j:j + LANES] = value (2-D)"""
    def codegen(context, builder, sig, args):
        builder.store(args[3], _address(context, builder, sig.args[0], args[0],
                                        list(args[1:3])), align=8)
        return context.get_dummy_value()
    return numba.types.none(array, i, j, value), codegen


@intrinsic
def _splat(typingctx, x):
    """x in every lane"""
    def codegen(context, builder, sig, args):
        return _vector(builder, numba.types.float64, args[0])
    return _LANES(numba.types.float64), codegen


@intrinsic
def _lanes(typingctx, x0, x1, x2, x3):
    """(x0, x1, x2, x3) as Lanes"""
    def codegen(context, builder, sig, args):
        vector = ir.Constant(_VECTOR, ir.Undefined)
        for i, x in enumerate(args):
            vector = builder.insert_element(vector, x, ir.Constant(ir.IntType(32), i))
        return vector
    return _LANES(*(numba.types.float64,) * LANES), codegen


@intrinsic
def _lane(typingctx, v, i):
    """lane i (a constant) of v"""
    def codegen(context, builder, sig, args):
        return builder.extract_element(args[0], builder.trunc(args[1], ir.IntType(32)))
    return numba.types.float64(v, numba.types.intp), codegen


@intrinsic
def _abs(typingctx, v):
    """|v| lane by lane (llvm.fabs, as numba's abs of a float)"""
    def codegen(context, builder, sig, args):
        return _fabs(builder, args[0])
    return _LANES(v), codegen


def _fabs(builder, vector):
    """llvm.fabs of a Lanes vector"""
    fabs = cgutils.get_or_insert_function(builder.module, ir.FunctionType(_VECTOR, [_VECTOR]),
                                          f"llvm.fabs.v{LANES}f64")
    return builder.call(fabs, [vector])


def _select(comparison):
    def select(typingctx, accumulator, value):
        """numba's max / min of two floats lane by lane: value where value > / < accumulator
        (ordered: a NaN value keeps the accumulator), else the accumulator"""
        def codegen(context, builder, sig, args):
            accumulator, value = args
            return builder.select(builder.fcmp_ordered(comparison, value, accumulator),
                                  value, accumulator)
        return _LANES(accumulator, value), codegen
    return intrinsic(select)


#: max(accumulator, value) and min(accumulator, value), lane by lane
_max = _select(">")
_min = _select("<")


@intrinsic
def _beyond(typingctx, flags, value, limit):
    """flags with 1.0 in every lane where not |value| <= limit (|value| > limit, or either
    a NaN: an unordered comparison), lane by lane; the others as they were"""
    def codegen(context, builder, sig, args):
        flags, value, limit = args
        outside = builder.fcmp_unordered(">", _fabs(builder, value), limit)
        return builder.select(outside, _vector(builder, numba.types.float64,
                                               ir.Constant(ir.DoubleType(), 1.0)), flags)
    return _LANES(flags, value, limit), codegen


@intrinsic
def _total(typingctx, v):
    """(v_0 + v_1) + (v_2 + v_3): the lanes added in a fixed order"""
    def codegen(context, builder, sig, args):
        lanes = [builder.extract_element(args[0], ir.Constant(ir.IntType(32), i))
                 for i in range(LANES)]
        return builder.fadd(builder.fadd(lanes[0], lanes[1], flags=_FLAGS),
                            builder.fadd(lanes[2], lanes[3], flags=_FLAGS), flags=_FLAGS)
    return numba.types.float64(v), codegen


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _sine_blocks(xi_a, xi_b, bridge, scale, dscale, rotation, shapes, a, b):
    """The analytic span's mode shapes under every contact at two instants: rows a + k
    (phi_j(xi_k)) and a + N_CONTACTS + k (phi_j'(xi_k)) of shapes, and the same from row b;
    xi_a, xi_b: the first contact's position (m) at each.

    phi_j = scale_j sin(j theta_k), phi_j' = dscale_j cos(j theta_k), theta_k = pi xi_k / L,
    scale_j = amplitude, dscale_j = amplitude j pi / L (0 for the padded modes). One sin and
    one cos per instant: theta_k = theta_1 + pi (offset_k - offset_1) / L, whose cos and sin
    are rotation[k]; then the angle-addition recurrence in strides of LANES modes, every
    (instant, contact) one chain of LANES independent lanes."""
    npad = scale.shape[0]
    pi_over_L = numpy.pi / bridge[0]
    s, c = _sincos(pi_over_L * xi_a)
    s_0 = s
    c_0 = c
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_a0 = _lanes(s_0, s_1, s_2, s_3)
    cos_a0 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_a0 = _splat(s_3)
    stride_cos_a0 = _splat(c_3)
    s, c = _sincos(pi_over_L * xi_b)
    s_0 = s
    c_0 = c
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_b0 = _lanes(s_0, s_1, s_2, s_3)
    cos_b0 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_b0 = _splat(s_3)
    stride_cos_b0 = _splat(c_3)
    for j in range(0, npad, LANES):
        scale_j = _load(scale, j)
        dscale_j = _load(dscale, j)
        _store2(shapes, a + 0, j, scale_j * sin_a0)
        _store2(shapes, a + 1, j, dscale_j * cos_a0)
        sin_next = sin_a0 * stride_cos_a0 + cos_a0 * stride_sin_a0
        cos_a0 = cos_a0 * stride_cos_a0 - sin_a0 * stride_sin_a0
        sin_a0 = sin_next
        _store2(shapes, b + 0, j, scale_j * sin_b0)
        _store2(shapes, b + 1, j, dscale_j * cos_b0)
        sin_next = sin_b0 * stride_cos_b0 + cos_b0 * stride_sin_b0
        cos_b0 = cos_b0 * stride_cos_b0 - sin_b0 * stride_sin_b0
        sin_b0 = sin_next


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _table_blocks(xi, bridge, n_modes, shapes, row, k):
    """The tabulated mode shapes under contact k at position xi (m) into shapes[row + k, j]
    = phi_j(xi) and shapes[row + N_CONTACTS + k, j] = phi_j'(xi), j < n_modes (the padded
    modes stay 0): the cubic Hermite interpolant of _table_shapes, LANES modes at a time,
    the last n_modes % LANES one by one (a table row holds n_all >= n_modes values)."""
    n_all = int(bridge[1])
    a0, h00, h10, h01, h11, d00, d10, d01, d11 = _table_weights(xi, bridge)
    a1 = a0 + n_all
    b0 = a0 + 2 * n_all
    b1 = b0 + n_all
    full = n_modes // LANES * LANES
    for j in range(0, full, LANES):
        left = _load(bridge, a0 + j)
        left_slope = _load(bridge, a1 + j)
        right = _load(bridge, b0 + j)
        right_slope = _load(bridge, b1 + j)
        _store2(shapes, row + k, j, h00 * left + h10 * left_slope + h01 * right
                + h11 * right_slope)
        _store2(shapes, row + N_CONTACTS + k, j, d00 * left + d10 * left_slope + d01 * right
                + d11 * right_slope)
    for j in range(full, n_modes):
        shapes[row + k, j] = (h00 * bridge[a0 + j] + h10 * bridge[a1 + j]
                              + h01 * bridge[b0 + j] + h11 * bridge[b1 + j])
        shapes[row + N_CONTACTS + k, j] = (d00 * bridge[a0 + j] + d10 * bridge[a1 + j]
                                           + d01 * bridge[b0 + j] + d11 * bridge[b1 + j])


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def rk4_bonded(time, state0, params, bridge, road, limits, states, accelerations, outputs):
    """rk4 with every tyre on the road (bonded, not unilateral), fused: what rk4 runs then,
    callable on its own (it compiles in about half the time of rk4, which compiles its
    general loop for flying tyres too). Per stage the vehicle's equations once, then
    ONE pass over the modes that computes each mode's acceleration, its RK4 increment, its
    state at the next stage and its share of the next stage's contact sums. The same
    equations as _evaluate (the same generated terms).

    Written for speed (as bench/c/rk4_core.h): the four stages written out (no branch
    on the stage inside a loop); the vehicle's state in locals; the modes LANES at a time on
    the Lanes vector type, padded with modes of zero shape and rate that stay exactly 0,
    each sum kept as LANES partial sums added in a fixed order (vectorised without
    reassociation: the same bits on every run); the mode shapes at the contacts and the
    road once per distinct instant (t + dt/2 for stages 2 and 3; the end of a step is the
    start of the next), on the analytic span by one sin and cos per instant and a
    recurrence in strides of LANES."""
    n = state0.shape[0]
    nq = n // 2
    n_modes = nq - N_VEHICLE
    (u0, v, a, m_v, k_v, c_v, g, term_const_0, term_const_1, term_const_2, term_const_3, term_const_4, lift_term_const_0, lift_term_const_1, lift_term_const_2, lift_term_const_3, lift_term_const_4, out_term_const_0, out_term_const_1, out_term_const_2, ) = _constants(params)
    L = bridge[0]
    n_all = int(bridge[1])
    sine = bridge[2] == 0.0
    npad = (n_modes + LANES - 1) // LANES * LANES
    # per mode, padded to npad with zeros: the bridge's constants, the state at the step's
    # start (xq, xqd), at the stage (zq, zqd), the RK4 increments, the accelerations of
    # stage 1, the sine shapes' scales
    omega2 = numpy.zeros(npad)
    damping = numpy.zeros(npad)
    xq = numpy.zeros(npad)
    xqd = numpy.zeros(npad)
    zq = numpy.zeros(npad)
    zqd = numpy.zeros(npad)
    increment_q = numpy.zeros(npad)
    increment_qd = numpy.zeros(npad)
    qdd = numpy.zeros(npad)
    scale = numpy.zeros(npad)
    dscale = numpy.zeros(npad)
    # the modes' state limits, padded with 0 (a padded mode stays exactly 0: within them)
    limit_q = numpy.zeros(npad)
    limit_qd = numpy.zeros(npad)
    for j in range(n_modes):
        omega2[j] = bridge[HEADER + j]
        damping[j] = bridge[HEADER + n_all + j]
        xq[j] = state0[N_VEHICLE + j]
        xqd[j] = state0[nq + N_VEHICLE + j]
        scale[j] = bridge[3]
        dscale[j] = bridge[3] * (j + 1) * numpy.pi / L
        limit_q[j] = limits[N_VEHICLE + j]
        limit_qd[j] = limits[nq + N_VEHICLE + j]
    # mode shapes at the contacts at the start, middle and end of a step, from rows first,
    # middle, final: phi under contact k (row + k), phi' (row + N_CONTACTS + k); first and
    # final swap (the end of a step is the start of the next)
    shapes = numpy.zeros((6 * N_CONTACTS, npad))
    first, middle, final = 0, 2 * N_CONTACTS, 4 * N_CONTACTS
    # cos and sin of pi (offset_k - offset_1) / L: contact k's angle from the first's
    rotation = numpy.empty((N_CONTACTS, 2))
    # the contacts' positions at an instant (m), for the tabulated shapes: one inlined
    # _table_blocks in a loop over the contacts (not one per contact and instant: each
    # copy is typed and lowered again, 16 s of the tractor's compilation)
    positions = numpy.empty(2 * N_CONTACTS)
    rotation[0, 1], rotation[0, 0] = _sincos(numpy.pi * ((0) - (0)) / L)
    # the vehicle's state at the step's start and at the stage
    start_0 = state0[0]
    start_rate_0 = state0[nq + 0]
    y_v = start_0
    y_v_dot = start_rate_0
    # the start of the first step: shapes, road, flags, contact sums
    t = time[0]
    u = u0 + v * t + 0.5 * a * t * t
    if sine:
        _sine_blocks(u + 0, u + 0, bridge, scale, dscale, rotation, shapes, first, first)
    else:
        positions[0] = u + 0
        for k in range(N_CONTACTS):
            _table_blocks(positions[k], bridge, n_modes, shapes, first, k)
    road_end_1, road_slope_end_1 = road_at(road, u + 0)
    xi = u + 0
    Lambda_1 = 1.0 if 0.0 < xi < L else 0.0
    gamma_1 = 1.0
    deflection_1_lanes = _splat(0.0)
    velocity_1_lanes = _splat(0.0)
    slope_1_lanes = _splat(0.0)
    for j in range(0, npad, LANES):
        position = _load(xq, j)
        rate = _load(xqd, j)
        deflection_1_lanes = deflection_1_lanes + _load2(shapes, first + 0, j) * position
        velocity_1_lanes = velocity_1_lanes + _load2(shapes, first + 0, j) * rate
        slope_1_lanes = slope_1_lanes + _load2(shapes, first + 1, j) * position
    deflection_1 = _total(deflection_1_lanes)
    velocity_1 = _total(velocity_1_lanes)
    slope_1 = _total(slope_1_lanes)
    u_ddot = a
    n_steps = time.shape[0] - 1
    for s in range(n_steps + 1):
        t = time[s]
        states[s, 0] = start_0
        states[s, nq + 0] = start_rate_0
        for j in range(n_modes):
            states[s, N_VEHICLE + j] = xq[j]
        for j in range(n_modes):
            states[s, nq + N_VEHICLE + j] = xqd[j]
        road_start_1 = road_end_1
        road_slope_start_1 = road_slope_end_1
        u_dot_start = v + a * t
        if s < n_steps:  # the step's set-up (the grid's last row has no step)
            t_end = time[s + 1]
            dt = t_end - t
            half = 0.5 * dt
            sixth = dt / 6.0
            t_mid = t + half
            u_mid = u0 + v * t_mid + 0.5 * a * t_mid * t_mid
            u_end = u0 + v * t_end + 0.5 * a * t_end * t_end
            u_dot_mid = v + a * t_mid
            u_dot_end = v + a * t_end
            # flags at the step's midpoint; road and shapes at its middle and end
            xi = u_mid + 0
            Lambda_1 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_1, road_slope_mid_1 = road_at(road, xi)
            road_end_1, road_slope_end_1 = road_at(road, u_end + 0)
            if sine:
                _sine_blocks(u_mid + 0, u_end + 0, bridge, scale, dscale, rotation, shapes, middle, final)
            else:
                positions[0] = u_mid + 0
                positions[1] = u_end + 0
                for k in range(2 * N_CONTACTS):
                    _table_blocks(positions[k], bridge, n_modes, shapes,
                                  middle if k < N_CONTACTS else final, k % N_CONTACTS)
        # stage 1 at t (with the outputs and accelerations of time[s]; at the grid's last
        # row these alone, under the last step's flags)
        u_dot = u_dot_start
        r_1 = road_start_1
        dr_1 = road_slope_start_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1
        accelerations[s, 0] = vehicle_acceleration_0
        # outputs at time[s]
        out_term_0 = Lambda_1*c_v
        outputs[s, 0] = gamma_1 * (Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_v + out_term_const_1*y_v_dot + out_term_const_2)

        if s == n_steps:
            for j in range(n_modes):
                q_i = xq[j]
                q_i_dot = xqd[j]
                omega2_i = omega2[j]
                damping_i = damping[j]
                phi_1 = shapes[first + 0, j]
                dphi_1 = shapes[first + 1, j]
                accelerations[s, N_VEHICLE + j] = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            break
        increment_0 = y_v_dot
        increment_rate_0 = vehicle_acceleration_0
        y_v = start_0 + half * y_v_dot
        y_v_dot = start_rate_0 + half * vehicle_acceleration_0

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(xq, j)
            q_i_dot = _load(xqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, first + 0, j)
            dphi_1 = _load2(shapes, first + 1, j)
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            _store(qdd, j, mode_acceleration)
            _store(increment_q, j, q_i_dot)
            _store(increment_qd, j, mode_acceleration)
            position = q_i + half * q_i_dot
            rate = _load(xqd, j) + half * mode_acceleration
            _store(zq, j, position)
            _store(zqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, middle + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, middle + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, middle + 1, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)

        for j in range(n_modes):
            accelerations[s, N_VEHICLE + j] = qdd[j]
        # stage 2 at t + dt/2
        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1

        increment_0 += 2.0 * y_v_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_v = start_0 + half * y_v_dot
        y_v_dot = start_rate_0 + half * vehicle_acceleration_0

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(zq, j)
            q_i_dot = _load(zqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, middle + 0, j)
            dphi_1 = _load2(shapes, middle + 1, j)
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            _store(increment_q, j, _load(increment_q, j) + 2.0 * q_i_dot)
            _store(increment_qd, j, _load(increment_qd, j) + 2.0 * mode_acceleration)
            position = _load(xq, j) + half * q_i_dot
            rate = _load(xqd, j) + half * mode_acceleration
            _store(zq, j, position)
            _store(zqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, middle + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, middle + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, middle + 1, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)

        # stage 3 at t + dt/2
        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1

        increment_0 += 2.0 * y_v_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_v = start_0 + dt * y_v_dot
        y_v_dot = start_rate_0 + dt * vehicle_acceleration_0

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(zq, j)
            q_i_dot = _load(zqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, middle + 0, j)
            dphi_1 = _load2(shapes, middle + 1, j)
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            _store(increment_q, j, _load(increment_q, j) + 2.0 * q_i_dot)
            _store(increment_qd, j, _load(increment_qd, j) + 2.0 * mode_acceleration)
            position = _load(xq, j) + dt * q_i_dot
            rate = _load(xqd, j) + dt * mode_acceleration
            _store(zq, j, position)
            _store(zqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, final + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, final + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, final + 1, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)

        # stage 4 at t + dt: the new state, and the sums of the next step's first stage
        u_dot = u_dot_end
        r_1 = road_end_1
        dr_1 = road_slope_end_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1

        start_0 = start_0 + sixth * (increment_0 + y_v_dot)
        start_rate_0 = start_rate_0 + sixth * (increment_rate_0 + vehicle_acceleration_0)
        y_v = start_0
        y_v_dot = start_rate_0

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(zq, j)
            q_i_dot = _load(zqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, final + 0, j)
            dphi_1 = _load2(shapes, final + 1, j)
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            position = _load(xq, j) + sixth * (_load(increment_q, j) + q_i_dot)
            rate = _load(xqd, j) + sixth * (_load(increment_qd, j) + mode_acceleration)
            _store(xq, j, position)
            _store(xqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, final + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, final + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, final + 1, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)

        bad = False
        bad = bad | (not (abs(start_0) <= limits[0]))  # true for NaN too
        bad = bad | (not (abs(start_rate_0) <= limits[nq + 0]))
        # the modes LANES at a time: 1.0 in a lane where a mode is past its limit (or NaN)
        beyond = _splat(0.0)
        for j in range(0, npad, LANES):
            beyond = _beyond(beyond, _load(xq, j), _load(limit_q, j))
            beyond = _beyond(beyond, _load(xqd, j), _load(limit_qd, j))
        if bad or _total(beyond) != 0.0:
            return s + 1
        first, final = final, first
    return -1




#: cases integrated at once by rk4_bonded_cases, one per lane of a Lanes value
CASES = LANES


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def _road_cases(road, x):
    """road_at of CASES road tables at one x, as Lanes: road[:, c] is case c's table, the
    tables of one length, start x0 and step h (the nodes' heights and slopes differ). The
    same operations as road_at, lane by lane, the node found once."""
    h = road[1, 0]
    j, tau = _road_node(x, road[0, 0], h, (road.shape[0] - 2) // 2)
    return _hermite(tau, _load2(road, 2 + 2 * j, 0), _load2(road, 3 + 2 * j, 0) * h,
                    _load2(road, 4 + 2 * j, 0), _load2(road, 5 + 2 * j, 0) * h, h)


#: the parameters rk4_bonded_cases takes from its first case (the motion and the contacts'
#: positions: equal in the cases of one call); the others are a lane each
SHARED_PARAMETERS = ("a", "u0", "v", )


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def rk4_bonded_cases(time, state0, params, bridges, road, limits, states, accelerations,
                     outputs):
    """rk4_bonded for CASES cases at once, case l in lane l of every Lanes value: each
    case's states, accelerations and outputs are rk4_bonded's, bit for bit (every
    operation is the same IEEE one, lane by lane; the contact sums are added in
    rk4_bonded's order). The cases share the time grid, the SHARED_PARAMETERS (their
    contacts are where case 0's are) and the bridge's mode shapes (bridges[l]: the same
    array but for omega^2 and damping); each has its own parameters params[l], initial
    state state0[l], road table road[:, l] (the tables of one length, start and step: the
    cases' tables side by side) and limits[l]. Histories: states[s, CASES * i + l] is
    state i of case l at time[s]; accelerations and outputs the same. Vectorised across
    the cases: one case's loop is a chain of dependent operations that leaves most of the
    machine's vector width and pipelines idle. Returns -1, or 1 + the first step after which any
    case's state left its limits (the caller integrates those cases one by one)."""
    n = state0.shape[1]
    nq = n // 2
    n_modes = nq - N_VEHICLE
    bridge = bridges[0]
    constants_0 = _constants(params[0])
    constants_1 = _constants(params[1])
    constants_2 = _constants(params[2])
    constants_3 = _constants(params[3])
    u0 = constants_0[0]
    v = constants_0[1]
    a = constants_0[2]
    m_v = _lanes(constants_0[3], constants_1[3], constants_2[3], constants_3[3])
    k_v = _lanes(constants_0[4], constants_1[4], constants_2[4], constants_3[4])
    c_v = _lanes(constants_0[5], constants_1[5], constants_2[5], constants_3[5])
    g = _lanes(constants_0[6], constants_1[6], constants_2[6], constants_3[6])
    term_const_0 = _lanes(constants_0[7], constants_1[7], constants_2[7], constants_3[7])
    term_const_1 = _lanes(constants_0[8], constants_1[8], constants_2[8], constants_3[8])
    term_const_2 = _lanes(constants_0[9], constants_1[9], constants_2[9], constants_3[9])
    term_const_3 = _lanes(constants_0[10], constants_1[10], constants_2[10], constants_3[10])
    term_const_4 = _lanes(constants_0[11], constants_1[11], constants_2[11], constants_3[11])
    lift_term_const_0 = _lanes(constants_0[12], constants_1[12], constants_2[12], constants_3[12])
    lift_term_const_1 = _lanes(constants_0[13], constants_1[13], constants_2[13], constants_3[13])
    lift_term_const_2 = _lanes(constants_0[14], constants_1[14], constants_2[14], constants_3[14])
    lift_term_const_3 = _lanes(constants_0[15], constants_1[15], constants_2[15], constants_3[15])
    lift_term_const_4 = _lanes(constants_0[16], constants_1[16], constants_2[16], constants_3[16])
    out_term_const_0 = _lanes(constants_0[17], constants_1[17], constants_2[17], constants_3[17])
    out_term_const_1 = _lanes(constants_0[18], constants_1[18], constants_2[18], constants_3[18])
    out_term_const_2 = _lanes(constants_0[19], constants_1[19], constants_2[19], constants_3[19])
    L = bridge[0]
    n_all = int(bridge[1])
    sine = bridge[2] == 0.0
    npad = (n_modes + LANES - 1) // LANES * LANES
    # per mode and case (row j, column l), padded to npad modes with zeros: as rk4_bonded
    omega2 = numpy.zeros((npad, CASES))
    damping = numpy.zeros((npad, CASES))
    xq = numpy.zeros((npad, CASES))
    xqd = numpy.zeros((npad, CASES))
    zq = numpy.zeros((npad, CASES))
    zqd = numpy.zeros((npad, CASES))
    increment_q = numpy.zeros((npad, CASES))
    increment_qd = numpy.zeros((npad, CASES))
    qdd = numpy.zeros((npad, CASES))
    scale = numpy.zeros(npad)
    dscale = numpy.zeros(npad)
    # limits[c, m] as row m, column c: one vector comparison per state entry and step
    case_limits = numpy.empty((n, CASES))
    for m in range(n):
        for c in range(CASES):
            case_limits[m, c] = limits[c, m]
    for j in range(n_modes):
        for c in range(CASES):
            omega2[j, c] = bridges[c, HEADER + j]
            damping[j, c] = bridges[c, HEADER + n_all + j]
            xq[j, c] = state0[c, N_VEHICLE + j]
            xqd[j, c] = state0[c, nq + N_VEHICLE + j]
        scale[j] = bridge[3]
        dscale[j] = bridge[3] * (j + 1) * numpy.pi / L
    # the mode shapes at the contacts (shared by the cases), as rk4_bonded
    shapes = numpy.zeros((6 * N_CONTACTS, npad))
    first, middle, final = 0, 2 * N_CONTACTS, 4 * N_CONTACTS
    rotation = numpy.empty((N_CONTACTS, 2))
    positions = numpy.empty(2 * N_CONTACTS)
    rotation[0, 1], rotation[0, 0] = _sincos(numpy.pi * ((0) - (0)) / L)
    start_0 = _lanes(state0[0, 0], state0[1, 0], state0[2, 0], state0[3, 0])
    start_rate_0 = _lanes(state0[0, nq + 0], state0[1, nq + 0], state0[2, nq + 0], state0[3, nq + 0])
    y_v = start_0
    y_v_dot = start_rate_0
    t = time[0]
    u = u0 + v * t + 0.5 * a * t * t
    if sine:
        _sine_blocks(u + 0, u + 0, bridge, scale, dscale, rotation, shapes, first, first)
    else:
        positions[0] = u + 0
        for k in range(N_CONTACTS):
            _table_blocks(positions[k], bridge, n_modes, shapes, first, k)
    road_end_1, road_slope_end_1 = _road_cases(road, u + 0)

    xi = u + 0
    Lambda_1 = 1.0 if 0.0 < xi < L else 0.0
    gamma_1 = 1.0
    # the contact sums' LANES partial sums, a row each (LANES rows per sum)
    partial = numpy.zeros((3 * LANES, CASES))
    for j in range(npad):
        position = _load2(xq, j, 0)
        rate = _load2(xqd, j, 0)
        lane = j % LANES
        _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[first + 0, j] * position)
        _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[first + 0, j] * rate)
        _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[first + 1, j] * position)
    deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                      + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
    velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                      + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
    slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                      + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))
    u_ddot = a
    n_steps = time.shape[0] - 1
    for s in range(n_steps + 1):
        t = time[s]
        _store2(states, s, CASES * 0, start_0)
        _store2(states, s, CASES * (nq + 0), start_rate_0)
        for j in range(n_modes):
            _store2(states, s, CASES * (N_VEHICLE + j), _load2(xq, j, 0))
            _store2(states, s, CASES * (nq + N_VEHICLE + j), _load2(xqd, j, 0))
        road_start_1 = road_end_1
        road_slope_start_1 = road_slope_end_1
        u_dot_start = v + a * t
        if s < n_steps:
            t_end = time[s + 1]
            dt = t_end - t
            half = 0.5 * dt
            sixth = dt / 6.0
            t_mid = t + half
            u_mid = u0 + v * t_mid + 0.5 * a * t_mid * t_mid
            u_end = u0 + v * t_end + 0.5 * a * t_end * t_end
            u_dot_mid = v + a * t_mid
            u_dot_end = v + a * t_end
            xi = u_mid + 0
            Lambda_1 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_1, road_slope_mid_1 = _road_cases(road, xi)

            road_end_1, road_slope_end_1 = _road_cases(road, u_end + 0)

            if sine:
                _sine_blocks(u_mid + 0, u_end + 0, bridge, scale, dscale, rotation, shapes, middle, final)
            else:
                positions[0] = u_mid + 0
                positions[1] = u_end + 0
                for k in range(2 * N_CONTACTS):
                    _table_blocks(positions[k], bridge, n_modes, shapes,
                                  middle if k < N_CONTACTS else final, k % N_CONTACTS)
        u_dot = u_dot_start
        r_1 = road_start_1
        dr_1 = road_slope_start_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1
        _store2(accelerations, s, CASES * 0, vehicle_acceleration_0)
        # outputs at time[s]
        out_term_0 = Lambda_1*c_v
        _store2(outputs, s, CASES * 0, gamma_1 * _splat(1.0) * (Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_v + out_term_const_1*y_v_dot + out_term_const_2))

        if s == n_steps:
            for j in range(n_modes):
                q_i = _load2(xq, j, 0)
                q_i_dot = _load2(xqd, j, 0)
                omega2_i = _load2(omega2, j, 0)
                damping_i = _load2(damping, j, 0)
                phi_1 = shapes[first + 0, j]
                dphi_1 = shapes[first + 1, j]
                _store2(accelerations, s, CASES * (N_VEHICLE + j), contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i)
            break
        increment_0 = y_v_dot
        increment_rate_0 = vehicle_acceleration_0
        y_v = start_0 + half * y_v_dot
        y_v_dot = start_rate_0 + half * vehicle_acceleration_0

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(xq, j, 0)
            q_i_dot = _load2(xqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[first + 0, j]
            dphi_1 = shapes[first + 1, j]
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            _store2(qdd, j, 0, mode_acceleration)
            _store2(increment_q, j, 0, q_i_dot)
            _store2(increment_qd, j, 0, mode_acceleration)
            position = q_i + half * q_i_dot
            rate = _load2(xqd, j, 0) + half * mode_acceleration
            _store2(zq, j, 0, position)
            _store2(zqd, j, 0, rate)
            lane = j % LANES
            _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[middle + 0, j] * position)
            _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[middle + 0, j] * rate)
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[middle + 1, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))

        for j in range(n_modes):
            _store2(accelerations, s, CASES * (N_VEHICLE + j), _load2(qdd, j, 0))
        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1

        increment_0 += 2.0 * y_v_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_v = start_0 + half * y_v_dot
        y_v_dot = start_rate_0 + half * vehicle_acceleration_0

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(zq, j, 0)
            q_i_dot = _load2(zqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[middle + 0, j]
            dphi_1 = shapes[middle + 1, j]
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            _store2(increment_q, j, 0, _load2(increment_q, j, 0) + 2.0 * q_i_dot)
            _store2(increment_qd, j, 0, _load2(increment_qd, j, 0) + 2.0 * mode_acceleration)
            position = _load2(xq, j, 0) + half * q_i_dot
            rate = _load2(xqd, j, 0) + half * mode_acceleration
            _store2(zq, j, 0, position)
            _store2(zqd, j, 0, rate)
            lane = j % LANES
            _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[middle + 0, j] * position)
            _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[middle + 0, j] * rate)
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[middle + 1, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))

        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1

        increment_0 += 2.0 * y_v_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_v = start_0 + dt * y_v_dot
        y_v_dot = start_rate_0 + dt * vehicle_acceleration_0

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(zq, j, 0)
            q_i_dot = _load2(zqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[middle + 0, j]
            dphi_1 = shapes[middle + 1, j]
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            _store2(increment_q, j, 0, _load2(increment_q, j, 0) + 2.0 * q_i_dot)
            _store2(increment_qd, j, 0, _load2(increment_qd, j, 0) + 2.0 * mode_acceleration)
            position = _load2(xq, j, 0) + dt * q_i_dot
            rate = _load2(xqd, j, 0) + dt * mode_acceleration
            _store2(zq, j, 0, position)
            _store2(zqd, j, 0, rate)
            lane = j % LANES
            _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[final + 0, j] * position)
            _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[final + 0, j] * rate)
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[final + 1, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))

        u_dot = u_dot_end
        r_1 = road_end_1
        dr_1 = road_slope_end_1
        term_0 = Lambda_1*c_v
        term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
        vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
        contact_load_1 = -Lambda_1*term_1

        start_0 = start_0 + sixth * (increment_0 + y_v_dot)
        start_rate_0 = start_rate_0 + sixth * (increment_rate_0 + vehicle_acceleration_0)
        y_v = start_0
        y_v_dot = start_rate_0

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(zq, j, 0)
            q_i_dot = _load2(zqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[final + 0, j]
            dphi_1 = shapes[final + 1, j]
            mode_acceleration = contact_load_1*phi_1 - damping_i*q_i_dot - omega2_i*q_i
            position = _load2(xq, j, 0) + sixth * (_load2(increment_q, j, 0) + q_i_dot)
            rate = _load2(xqd, j, 0) + sixth * (_load2(increment_qd, j, 0) + mode_acceleration)
            _store2(xq, j, 0, position)
            _store2(xqd, j, 0, rate)
            lane = j % LANES
            _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[final + 0, j] * position)
            _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[final + 0, j] * rate)
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[final + 1, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))

        # 1.0 in the lane of a case with a state entry past its limit (or NaN)
        beyond = _splat(0.0)
        beyond = _beyond(beyond, start_0, _load2(case_limits, 0, 0))
        beyond = _beyond(beyond, start_rate_0, _load2(case_limits, nq + 0, 0))
        for j in range(n_modes):
            beyond = _beyond(beyond, _load2(xq, j, 0), _load2(case_limits, N_VEHICLE + j, 0))
            beyond = _beyond(beyond, _load2(xqd, j, 0), _load2(case_limits, nq + N_VEHICLE + j, 0))
        if _total(beyond) != 0.0:
            return s + 1
        first, final = final, first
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


@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FASTMATH)
def crossing_metrics_bonded(time, state0, params, bridge, probes, road, limits, sos, fs_hz,
                            weighted, with_static, metrics):
    """crossing_metrics with every tyre on the road (not unilateral): the same numbers,
    through rk4_bonded alone (what rk4 runs then), so rk4's general loop for flying tyres
    and kernel.outputs are not compiled for it (vbi.batch calls it for bonded cases)."""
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
        # (X = 0 on the road alone, no modes: a zero-length step of rk4_bonded, as
        # Crossing.static_contact_forces)
        alone = numpy.zeros(HEADER)
        alone[0] = bridge[0]
        rest = numpy.zeros((2, 1))
        rk4_bonded(numpy.zeros(2), numpy.zeros(2 * N_VEHICLE), params, alone, smooth,
                   numpy.full(2 * N_VEHICLE, numpy.inf), numpy.empty((2, 2 * N_VEHICLE)),
                   numpy.empty((2, N_VEHICLE)), rest)
        static = rest[0]
        static_peaks(time, params, bridge, probes, static, static_peak[c])
    x = state0.copy()
    start = 0
    while True:
        m = min(window, n_steps - start)
        last = start + m == n_steps
        events[:, 0] = numpy.nan
        failed = rk4_bonded(time[start:start + m + 1], x, params, bridge, road, limits,
                            states[:m + 1], accelerations[:m + 1], forces[:m + 1])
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



@numba.njit(cache=True, nogil=True, error_model="numpy", fastmath=FASTMATH)
def crossing_metrics_bonded_cases(time, state0, params, bridges, probes, road, limits, sos,
                                  fs_hz, weighted, with_static, metrics):
    """crossing_metrics_bonded of CASES cases at once through rk4_bonded_cases (the cases
    and arrays as there: state0, params, bridges, road and limits a row per case; the grid,
    the output points' shapes probes, the weighting sos and fs_hz shared); metrics[c] and
    with_static[c] case c's. Each case's metrics are crossing_metrics_bonded's bit for
    bit. Returns -1, or (metrics nan) 1 + the first step after which any case's state
    left its limits: the caller then integrates the cases one by one."""
    n = state0.shape[-1]
    nq = n // 2
    n_modes = nq - N_VEHICLE
    n_steps = time.shape[0] - 1
    n_weighted = weighted.shape[0]
    n_sections = sos.shape[1]
    n_probes = probes.shape[0]
    bridge = bridges[0]
    window = min(WINDOW_STEPS, n_steps)
    states = numpy.empty((window + 1, CASES * n))
    accelerations = numpy.empty((window + 1, CASES * nq))
    forces = numpy.empty((window + 1, CASES * 1))
    events = numpy.full((WINDOW_EVENTS, 4), numpy.nan)
    contact = numpy.ones(N_CONTACTS)
    # running metrics, a column per case (static_peak: a row, as static_peaks fills it)
    peak = numpy.zeros((N_VEHICLE, CASES))
    square = numpy.zeros((N_VEHICLE, CASES))
    filter_state = numpy.zeros((2 * n_weighted * n_sections, CASES))
    weighted_square = numpy.zeros((n_weighted, CASES))
    weighted_fourth = numpy.zeros((n_weighted, CASES))
    lowest = numpy.full((N_CONTACTS, CASES), numpy.inf)
    lift_offs = numpy.zeros(N_CONTACTS)
    airborne_time = numpy.zeros(N_CONTACTS)
    left_road = numpy.zeros(N_CONTACTS)
    deflection_peak = numpy.zeros((n_probes, CASES))
    static_peak = numpy.zeros((CASES, n_probes))
    for c in range(CASES):
        if not with_static[c]:
            continue
        # static contact forces: vehicle at rest in static equilibrium, smooth road, off the bridge
        smooth = numpy.zeros(6)
        smooth[1] = 1.0
        # (X = 0 on the road alone, no modes: a zero-length step of rk4_bonded, as
        # Crossing.static_contact_forces)
        alone = numpy.zeros(HEADER)
        alone[0] = bridge[0]
        rest = numpy.zeros((2, 1))
        rk4_bonded(numpy.zeros(2), numpy.zeros(2 * N_VEHICLE), params[c], alone, smooth,
                   numpy.full(2 * N_VEHICLE, numpy.inf), numpy.empty((2, 2 * N_VEHICLE)),
                   numpy.empty((2, N_VEHICLE)), rest)
        static = rest[0]
        static_peaks(time, params[c], bridges[c], probes, static, static_peak[c])
    x = state0.copy()
    start = 0
    while True:
        m = min(window, n_steps - start)
        last = start + m == n_steps
        events[:, 0] = numpy.nan
        failed = rk4_bonded_cases(time[start:start + m + 1], x, params, bridges, road, limits,
                                  states[:m + 1], accelerations[:m + 1], forces[:m + 1])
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
        # every case at once, a Lanes value of the CASES cases: the same operations
        for r in range(m + 1 if last else m):
            for j in range(N_VEHICLE):
                a_j = _load2(accelerations, r, CASES * j)
                _store2(peak, j, 0, _max(_load2(peak, j, 0), _abs(a_j)))
                _store2(square, j, 0, _load2(square, j, 0) + a_j * a_j)
            for w in range(n_weighted):
                x_cur = _load2(accelerations, r, CASES * weighted[w])
                for s in range(n_sections):
                    row = 2 * (w * n_sections + s)
                    x_new = sos[w, s, 0] * x_cur + _load2(filter_state, row, 0)
                    _store2(filter_state, row, 0, sos[w, s, 1] * x_cur - sos[w, s, 4] * x_new
                            + _load2(filter_state, row + 1, 0))
                    _store2(filter_state, row + 1, 0, sos[w, s, 2] * x_cur - sos[w, s, 5] * x_new)
                    x_cur = x_new
                _store2(weighted_square, w, 0, _load2(weighted_square, w, 0) + x_cur * x_cur)
                # x ** 4 as numba computes it: (x x)(x x)
                _store2(weighted_fourth, w, 0, _load2(weighted_fourth, w, 0)
                        + (x_cur * x_cur) * (x_cur * x_cur))
            for k in range(N_CONTACTS):
                _store2(lowest, k, 0, _min(_load2(lowest, k, 0), _load2(forces, r, CASES * k)))
            for o in range(n_probes):
                y = _splat(0.0)
                for j in range(n_modes):
                    y += probes[o, j] * _load2(states, r, CASES * (N_VEHICLE + j))
                _store2(deflection_peak, o, 0, _max(_load2(deflection_peak, o, 0), _abs(y)))
        if last:
            break
        for c in range(CASES):
            for i in range(n):
                x[c, i] = states[m, CASES * i + c]
        start += m
    for k in range(N_CONTACTS):
        if contact[k] == 0.0:  # still off the road at the end
            airborne_time[k] += time[n_steps] - left_road[k]
    samples = n_steps + 1
    for c in range(CASES):
        out = metrics[c]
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
            if with_static[c]:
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
