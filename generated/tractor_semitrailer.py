# vbi-generated: sha256=bcede848db0dd9b70fd743af19c770dffaec19003809803a35fc12ca3656188f
# GENERATED FILE: DO NOT EDIT. Rewritten by `make generate` from
#   model:    derivation/models/tractor_semitrailer.py (5-axle tractor with semi-trailer (articulated at the fifth wheel, 8 DOF))
#   template: derivation/templates/kernel.py.j2 (with fastmath.py.j2, trig.py.j2)
#   option:   surface_velocity = total
#   SymPy 1.14.0; sha256 above covers the model, the engine, the templates, the options.
"""Numba kernels for the 5-axle tractor with semi-trailer (articulated at the fifth wheel, 8 DOF) on a bridge given as modal data.

Equations of motion (Lagrange, paper eq. 5), vehicle DOFs from static equilibrium:

    M x'' + C(t) x' + K(t) x = F(t),   i.e.  dX/dt = A(t) X + f(t)   (eq. 8)

State X = [p, q_1..q_n, p', q_1'..q_n'] (eq. A.1), length 2 (N_VEHICLE + n), with
p = (y_t1, y_t2, y_t3, y_t4, y_t5, y_1, theta1, theta2) (DOF_UNITS) and q_j the modal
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
     3  m_a1   [kg]
     4  J1     [kg m^2]
     5  m_a2   [kg]
     6  J2     [kg m^2]
     7  m_t1   [kg]
     8  m_t2   [kg]
     9  m_t3   [kg]
    10  w1     [m]
    11  a1     [m]
    12  f1     [m]
    13  a2     [m]
    14  w2     [m]
    15  s3     [m]
    16  k1     [N/m]
    17  k2     [N/m]
    18  k3     [N/m]
    19  c1     [N s/m]
    20  c2     [N s/m]
    21  c3     [N s/m]
    22  k_t1   [N/m]
    23  k_t2   [N/m]
    24  k_t3   [N/m]
    25  c_t1   [N s/m]
    26  c_t2   [N s/m]
    27  c_t3   [N s/m]
    28  g      [m/s^2]

Motion u(t) = u0 + v t + a t^2 / 2; contact k sits at xi_k = u(t) + offset_k with
offsets (0, -w1, -f1 + s3 - w2, -f1 - w2, -f1 - s3 - w2) and is on the bridge (flag Lambda_k = 1) for 0 < xi_k < L.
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

MODEL = "tractor_semitrailer"
TITLE = '5-axle tractor with semi-trailer (articulated at the fifth wheel, 8 DOF)'
SURFACE_VELOCITY = "total"
INPUT_HASH = "bcede848db0dd9b70fd743af19c770dffaec19003809803a35fc12ca3656188f"
SYMPY_VERSION = "1.14.0"
N_VEHICLE = 8
N_CONTACTS = 5
#: vehicle DOFs in state order, the body each moves, and their units
VEHICLE_DOFS = ("y_t1", "y_t2", "y_t3", "y_t4", "y_t5", "y_1", "theta1", "theta2", )
DOF_LABELS = ('axle 1', 'axle 2', 'axle 3', 'axle 4', 'axle 5', 'tractor body above axle 1', 'tractor pitch', 'trailer pitch (about the fifth wheel)', )
DOF_UNITS = ("m", "m", "m", "m", "m", "m", "rad", "rad", )
#: the kernel's params array: the motion (u0, v, a), then the model's own parameters
PARAMETER_NAMES = ("u0", "v", "a", "m_a1", "J1", "m_a2", "J2", "m_t1", "m_t2", "m_t3", "w1", "a1", "f1", "a2", "w2", "s3", "k1", "k2", "k3", "c1", "c2", "c3", "k_t1", "k_t2", "k_t3", "c_t1", "c_t2", "c_t3", "g", )
PARAMETER_UNITS = ("m", "m/s", "m/s^2", "kg", "kg m^2", "kg", "kg m^2", "kg", "kg", "kg", "m", "m", "m", "m", "m", "m", "N/m", "N/m", "N/m", "N s/m", "N s/m", "N s/m", "N/m", "N/m", "N/m", "N s/m", "N s/m", "N s/m", "m/s^2", )
#: the model's own parameters: (name, default, unit, meaning, check, lower, upper); check
#: "positive" (lower < value <= upper) or "nonnegative" (lower <= value <= upper)
MODEL_PARAMETERS = (
    ('m_a1', 4500.0, 'kg', 'tractor body mass', 'positive', 0.001, 1000000.0),
    ('J1', 4604.0, 'kg m^2', 'tractor pitch inertia', 'positive', 0.001, 100000000.0),
    ('m_a2', 31450.0, 'kg', 'trailer body mass', 'positive', 0.001, 1000000.0),
    ('J2', 16302.0, 'kg m^2', 'trailer pitch inertia', 'positive', 0.001, 100000000.0),
    ('m_t1', 700.0, 'kg', 'axle 1 (tractor front) mass', 'positive', 0.001, 1000000.0),
    ('m_t2', 1100.0, 'kg', 'axle 2 (tractor rear) mass', 'positive', 0.001, 1000000.0),
    ('m_t3', 750.0, 'kg', 'mass of each trailer axle (3, 4, 5)', 'positive', 0.001, 1000000.0),
    ('w1', 3.0, 'm', 'tractor wheelbase (axle 2 behind axle 1)', 'positive', 0.0, 100.0),
    ('a1', 0.5, 'm', 'tractor centre of mass behind axle 1', 'positive', 0.0, 100.0),
    ('f1', 2.65, 'm', 'fifth wheel behind axle 1', 'positive', 0.0, 100.0),
    ('a2', 6.15, 'm', 'trailer centre of mass behind the fifth wheel', 'positive', 0.0, 100.0),
    ('w2', 9.05, 'm', 'tridem centre (axle 4) behind the fifth wheel', 'positive', 0.0, 100.0),
    ('s3', 1.1, 'm', 'tridem axle spacing', 'positive', 0.0, 100.0),
    ('k1', 400000.0, 'N/m', 'axle 1 suspension stiffness', 'positive', 1.0, 100000000000.0),
    ('k2', 1000000.0, 'N/m', 'axle 2 suspension stiffness', 'positive', 1.0, 100000000000.0),
    ('k3', 750000.0, 'N/m', 'suspension stiffness of each trailer axle', 'positive', 1.0, 100000000000.0),
    ('c1', 1000.0, 'N s/m', 'axle 1 suspension damping', 'nonnegative', 0.0, 1000000000.0),
    ('c2', 1000.0, 'N s/m', 'axle 2 suspension damping', 'nonnegative', 0.0, 1000000000.0),
    ('c3', 1000.0, 'N s/m', 'suspension damping of each trailer axle', 'nonnegative', 0.0, 1000000000.0),
    ('k_t1', 1750000.0, 'N/m', 'axle 1 tyre stiffness', 'positive', 1.0, 100000000000.0),
    ('k_t2', 3500000.0, 'N/m', 'axle 2 tyre stiffness', 'positive', 1.0, 100000000000.0),
    ('k_t3', 3500000.0, 'N/m', 'tyre stiffness of each trailer axle', 'positive', 1.0, 100000000000.0),
    ('c_t1', 10000.0, 'N s/m', 'axle 1 tyre damping', 'nonnegative', 0.0, 1000000000.0),
    ('c_t2', 10000.0, 'N s/m', 'axle 2 tyre damping', 'nonnegative', 0.0, 1000000000.0),
    ('c_t3', 10000.0, 'N s/m', 'tyre damping of each trailer axle', 'nonnegative', 0.0, 1000000000.0),
    ('g', 9.81, 'm/s^2', 'gravitational acceleration', 'positive', 0.0, 100.0),
)
DEFAULTS_SOURCE = "the default Vehicle_2A3 of Cantero's VBI-2D, DanielCanteroNTNU/VBI-2D/A01_VBI_input_and_run.m (docs/references.md 1.5; its paper is not named there)"
#: contacts with the road, front first: label, offset from u(t) (m), tyre or direct
CONTACT_LABELS = ('axle 1', 'axle 2', 'axle 3', 'axle 4', 'axle 5', )
CONTACT_OFFSETS = ('0', '-w1', '-f1 + s3 - w2', '-f1 - w2', '-f1 - s3 - w2', )
TYRES = (True, True, True, True, True, )
#: the outputs that are the contact forces (N, positive in compression), one per contact:
#: the first N_CONTACTS of OUTPUT_NAMES
CONTACT_FORCES = ("tyre_force_1", "tyre_force_2", "tyre_force_3", "tyre_force_4", "tyre_force_5", )
OUTPUT_NAMES = ("tyre_force_1", "tyre_force_2", "tyre_force_3", "tyre_force_4", "tyre_force_5", )
#: ISO 2631-1 comfort points: (label, vehicle DOF, weighting)
COMFORT_POINTS = (('tractor above axle 1', "y_1", "Wk"), ('tractor pitch', "theta1", "We"), ('trailer pitch', "theta2", "We"), )
#: the model's energies and derived equations of motion (`vbi models show`)
EQUATIONS_TEXT = 'Energies (w_k, w_k_dot: road surface under contact k and its rate; gamma_k = 1 while tyre k touches the road):\n  T = J1*theta1_dot**2/2 + J2*theta2_dot**2/2 + m_a1*(-a1*theta1_dot + y_1_dot)**2/2 + m_a2*(-a2*theta2_dot - f1*theta1_dot + y_1_dot)**2/2 + m_t1*y_t1_dot**2/2 + m_t2*y_t2_dot**2/2 + m_t3*y_t3_dot**2/2 + m_t3*y_t4_dot**2/2 + m_t3*y_t5_dot**2/2\n  V = g*(m_a1*(-a1*theta1 + y_1) + m_a2*(-a2*theta2 - f1*theta1 + y_1) + m_t1*y_t1 + m_t2*y_t2 + m_t3*y_t3 + m_t3*y_t4 + m_t3*y_t5) + k1*(y_1 - y_t1)**2/2 + k2*(-theta1*w1 + y_1 - y_t2)**2/2 + k3*(-f1*theta1 - theta2*w2 + y_1 - y_t4)**2/2 + k3*(-f1*theta1 - theta2*(-s3 + w2) + y_1 - y_t3)**2/2 + k3*(-f1*theta1 - theta2*(s3 + w2) + y_1 - y_t5)**2/2\n  R = c1*(y_1_dot - y_t1_dot)**2/2 + c2*(-theta1_dot*w1 + y_1_dot - y_t2_dot)**2/2 + c3*(-f1*theta1_dot - theta2_dot*w2 + y_1_dot - y_t4_dot)**2/2 + c3*(-f1*theta1_dot - theta2_dot*(-s3 + w2) + y_1_dot - y_t3_dot)**2/2 + c3*(-f1*theta1_dot - theta2_dot*(s3 + w2) + y_1_dot - y_t5_dot)**2/2\n  V_tyre_1 = gamma_1*k_t1*(-w_1 + y_t1)**2/2\n  R_tyre_1 = c_t1*gamma_1*(-w_1_dot + y_t1_dot)**2/2\n  V_tyre_2 = gamma_2*k_t2*(-w_2 + y_t2)**2/2\n  R_tyre_2 = c_t2*gamma_2*(-w_2_dot + y_t2_dot)**2/2\n  V_tyre_3 = gamma_3*k_t3*(-w_3 + y_t3)**2/2\n  R_tyre_3 = c_t3*gamma_3*(-w_3_dot + y_t3_dot)**2/2\n  V_tyre_4 = gamma_4*k_t3*(-w_4 + y_t4)**2/2\n  R_tyre_4 = c_t3*gamma_4*(-w_4_dot + y_t4_dot)**2/2\n  V_tyre_5 = gamma_5*k_t3*(-w_5 + y_t5)**2/2\n  R_tyre_5 = c_t3*gamma_5*(-w_5_dot + y_t5_dot)**2/2\nRoad surface under contact 1 (Lambda_1 = 1 on the bridge):\n  total derivative, eq. (10): w_1 = Lambda_1*deflection_1 + r_1, w_1_dot = Lambda_1*slope_1*u_dot + Lambda_1*velocity_1 + dr_1*u_dot\n  partial derivative, App. A.5: w_1 = Lambda_1*deflection_1 + r_1, w_1_dot = Lambda_1*velocity_1 + dr_1*u_dot\nStatic equilibrium on a rigid, smooth road:\n  y_t1* = (6*a1*f1*g*k1*k2*k3*k_t3*m_a1*s3**2 + 6*a1*f1*g*k1*k3*k_t2*k_t3*m_a1*s3**2 + 2*a1*g*k1*k2*k3*k_t2*m_a1*s3**2*w1 + 3*a1*g*k1*k2*k3*k_t2*m_a1*w1*w2**2 + 2*a1*g*k1*k2*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*g*k1*k2*k_t2*k_t3*m_a1*w1*w2**2 - 3*a2*f1*g*k1*k2*k3*k_t2*m_a2*w1*w2 - 3*a2*f1*g*k1*k2*k_t2*k_t3*m_a2*w1*w2 + 3*a2*g*k1*k2*k3*k_t2*m_a2*w1**2*w2 + 3*a2*g*k1*k2*k_t2*k_t3*m_a2*w1**2*w2 - 6*f1**2*g*k1*k2*k3*k_t3*m_a1*s3**2 - 6*f1**2*g*k1*k2*k3*k_t3*m_t1*s3**2 - 6*f1**2*g*k1*k2*k3*k_t3*m_t2*s3**2 - 6*f1**2*g*k1*k3*k_t2*k_t3*m_a1*s3**2 - 6*f1**2*g*k1*k3*k_t2*k_t3*m_t1*s3**2 - 6*f1**2*g*k2*k3*k_t2*k_t3*m_t1*s3**2 + 2*f1*g*k1*k2*k3*k_t2*m_a2*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t2*m_a2*w1*w2**2 + 6*f1*g*k1*k2*k3*k_t2*m_t3*s3**2*w1 + 6*f1*g*k1*k2*k3*k_t3*m_t2*s3**2*w1 + 2*f1*g*k1*k2*k_t2*k_t3*m_a2*s3**2*w1 + 3*f1*g*k1*k2*k_t2*k_t3*m_a2*w1*w2**2 + 12*f1*g*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 - 2*g*k1*k2*k3*k_t2*m_a1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*m_a1*w1**2*w2**2 - 2*g*k1*k2*k3*k_t2*m_a2*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*m_a2*w1**2*w2**2 - 2*g*k1*k2*k3*k_t2*m_t1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*m_t1*w1**2*w2**2 - 6*g*k1*k2*k3*k_t2*m_t3*s3**2*w1**2 - 2*g*k1*k2*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*g*k1*k2*k_t2*k_t3*m_a1*w1**2*w2**2 - 2*g*k1*k2*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*g*k1*k2*k_t2*k_t3*m_a2*w1**2*w2**2 - 2*g*k1*k2*k_t2*k_t3*m_t1*s3**2*w1**2 - 3*g*k1*k2*k_t2*k_t3*m_t1*w1**2*w2**2 - 6*g*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  y_t2* = -g*(-6*a1*f1*k1*k2*k3*k_t3*m_a1*s3**2 - 6*a1*f1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 2*a1*k1*k2*k3*k_t1*m_a1*s3**2*w1 + 3*a1*k1*k2*k3*k_t1*m_a1*w1*w2**2 + 6*a1*k1*k2*k3*k_t3*m_a1*s3**2*w1 + 2*a1*k1*k2*k_t1*k_t3*m_a1*s3**2*w1 + 3*a1*k1*k2*k_t1*k_t3*m_a1*w1*w2**2 + 6*a1*k2*k3*k_t1*k_t3*m_a1*s3**2*w1 - 3*a2*f1*k1*k2*k3*k_t1*m_a2*w1*w2 - 3*a2*f1*k1*k2*k_t1*k_t3*m_a2*w1*w2 + 6*f1**2*k1*k2*k3*k_t3*m_a1*s3**2 + 6*f1**2*k1*k2*k3*k_t3*m_t1*s3**2 + 6*f1**2*k1*k2*k3*k_t3*m_t2*s3**2 + 6*f1**2*k1*k3*k_t1*k_t3*m_t2*s3**2 + 6*f1**2*k2*k3*k_t1*k_t3*m_a1*s3**2 + 6*f1**2*k2*k3*k_t1*k_t3*m_t2*s3**2 + 2*f1*k1*k2*k3*k_t1*m_a2*s3**2*w1 + 3*f1*k1*k2*k3*k_t1*m_a2*w1*w2**2 + 6*f1*k1*k2*k3*k_t1*m_t3*s3**2*w1 - 6*f1*k1*k2*k3*k_t3*m_a1*s3**2*w1 - 6*f1*k1*k2*k3*k_t3*m_t1*s3**2*w1 - 12*f1*k1*k2*k3*k_t3*m_t2*s3**2*w1 + 2*f1*k1*k2*k_t1*k_t3*m_a2*s3**2*w1 + 3*f1*k1*k2*k_t1*k_t3*m_a2*w1*w2**2 - 6*f1*k2*k3*k_t1*k_t3*m_a1*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 + 2*k1*k2*k3*k_t1*m_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*m_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t3*m_t2*s3**2*w1**2 + 2*k1*k2*k_t1*k_t3*m_t2*s3**2*w1**2 + 3*k1*k2*k_t1*k_t3*m_t2*w1**2*w2**2 + 6*k2*k3*k_t1*k_t3*m_t2*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  y_t3* = (-2*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 - 3*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3*w2 - 2*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w2 - 2*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 - 2*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 + 2*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 + 2*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 + 3*a2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3 + 3*a2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3 + 3*a2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3 + 3*a2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3 - 6*a2*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1 - 6*a2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1 + a2*g*k1*k2*k3*k_t1*k_t2*m_a2*s3*w1**2 - a2*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 + 3*a2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2 + a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*s3*w1**2 - a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 + 3*a2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2 - 2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 - 3*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3*w2 - 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 - 2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w2 - 6*f1**2*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 - 2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 - 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 - 2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 - 6*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 - 2*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 - 3*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3*w1*w2 + 2*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 + 4*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 + 6*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1*w2 + 2*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1*w2 + 12*f1*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 + 2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 3*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 + 4*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 + 6*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1*w2 + 12*f1*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 + 3*g*k1*k2*k3*k_t1*k_t2*m_t3*s3*w1**2*w2 - 3*g*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 - 2*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1**2*w2 - 2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2*w2 - 2*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1**2*w2 - 6*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 - 2*g*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 - 3*g*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 - 2*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1**2*w2 - 2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2*w2 - 6*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3**2*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3**2*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3**2*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3**2*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3**2*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3**2*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3**2*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3**2*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3**2*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3**2*s3**2*w1**2)\n  y_t4* = (-2*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 - 2*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 - 2*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 2*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 2*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 2*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - a2*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 - a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 - 2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 - 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 - 2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 - 6*f1**2*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 - 2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 - 2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 6*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 - 2*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 + 2*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 4*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 + 2*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 + 12*f1*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 + 2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 4*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 + 12*f1*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 - 3*g*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 - 2*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 - 2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 - 2*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 - 6*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 - 2*g*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 - 3*g*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 - 2*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 - 2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 - 6*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3**2*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3**2*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3**2*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3**2*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3**2*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3**2*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3**2*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3**2*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3**2*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3**2*s3**2*w1**2)\n  y_t5* = (-2*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 3*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3*w2 - 2*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w2 - 2*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 - 2*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 + 2*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 + 2*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 - 3*a2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3 - 3*a2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3 - 3*a2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3 - 3*a2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3 + 6*a2*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1 + 6*a2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1 - a2*g*k1*k2*k3*k_t1*k_t2*m_a2*s3*w1**2 - a2*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 - 3*a2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2 - a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*s3*w1**2 - a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 - 3*a2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2 - 2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 + 3*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3*w2 - 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 - 2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w2 - 6*f1**2*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 - 2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 - 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 - 2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 - 6*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 - 2*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3*w1*w2 + 2*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 3*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 + 4*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 - 6*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1*w2 + 2*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 - 3*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1*w2 + 12*f1*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 + 2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 + 4*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 - 6*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1*w2 + 12*f1*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 - 3*g*k1*k2*k3*k_t1*k_t2*m_t3*s3*w1**2*w2 - 3*g*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 - 2*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1**2*w2 - 2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2*w2 - 2*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 + 3*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1**2*w2 - 6*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 - 2*g*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 - 3*g*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 - 2*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1**2*w2 - 2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2*w2 - 6*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3**2*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3**2*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3**2*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3**2*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3**2*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3**2*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3**2*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3**2*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3**2*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3**2*s3**2*w1**2)\n  y_1* = (6*a1*f1*g*k1*k2*k3*k_t3*m_a1*s3**2 + 6*a1*f1*g*k1*k3*k_t2*k_t3*m_a1*s3**2 + 6*a1*f1*g*k2*k3*k_t1*k_t3*m_a1*s3**2 + 6*a1*f1*g*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 2*a1*g*k1*k2*k3*k_t2*m_a1*s3**2*w1 + 3*a1*g*k1*k2*k3*k_t2*m_a1*w1*w2**2 + 2*a1*g*k1*k2*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*g*k1*k2*k_t2*k_t3*m_a1*w1*w2**2 + 2*a1*g*k2*k3*k_t1*k_t2*m_a1*s3**2*w1 + 3*a1*g*k2*k3*k_t1*k_t2*m_a1*w1*w2**2 + 2*a1*g*k2*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*g*k2*k_t1*k_t2*k_t3*m_a1*w1*w2**2 - 3*a2*f1*g*k1*k2*k3*k_t2*m_a2*w1*w2 - 3*a2*f1*g*k1*k2*k_t2*k_t3*m_a2*w1*w2 - 3*a2*f1*g*k2*k3*k_t1*k_t2*m_a2*w1*w2 - 3*a2*f1*g*k2*k_t1*k_t2*k_t3*m_a2*w1*w2 + 3*a2*g*k1*k2*k3*k_t2*m_a2*w1**2*w2 + 3*a2*g*k1*k2*k_t2*k_t3*m_a2*w1**2*w2 + 3*a2*g*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 + 3*a2*g*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 - 6*f1**2*g*k1*k2*k3*k_t3*m_a1*s3**2 - 6*f1**2*g*k1*k2*k3*k_t3*m_t1*s3**2 - 6*f1**2*g*k1*k2*k3*k_t3*m_t2*s3**2 - 6*f1**2*g*k1*k3*k_t2*k_t3*m_a1*s3**2 - 6*f1**2*g*k1*k3*k_t2*k_t3*m_t1*s3**2 - 6*f1**2*g*k2*k3*k_t1*k_t3*m_a1*s3**2 - 6*f1**2*g*k2*k3*k_t1*k_t3*m_t2*s3**2 - 6*f1**2*g*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 2*f1*g*k1*k2*k3*k_t2*m_a2*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t2*m_a2*w1*w2**2 + 6*f1*g*k1*k2*k3*k_t2*m_t3*s3**2*w1 + 6*f1*g*k1*k2*k3*k_t3*m_t2*s3**2*w1 + 2*f1*g*k1*k2*k_t2*k_t3*m_a2*s3**2*w1 + 3*f1*g*k1*k2*k_t2*k_t3*m_a2*w1*w2**2 + 2*f1*g*k2*k3*k_t1*k_t2*m_a2*s3**2*w1 + 3*f1*g*k2*k3*k_t1*k_t2*m_a2*w1*w2**2 + 6*f1*g*k2*k3*k_t1*k_t2*m_t3*s3**2*w1 + 6*f1*g*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 + 2*f1*g*k2*k_t1*k_t2*k_t3*m_a2*s3**2*w1 + 3*f1*g*k2*k_t1*k_t2*k_t3*m_a2*w1*w2**2 - 2*g*k1*k2*k3*k_t2*m_a1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*m_a1*w1**2*w2**2 - 2*g*k1*k2*k3*k_t2*m_a2*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*m_a2*w1**2*w2**2 - 2*g*k1*k2*k3*k_t2*m_t1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*m_t1*w1**2*w2**2 - 6*g*k1*k2*k3*k_t2*m_t3*s3**2*w1**2 - 2*g*k1*k2*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*g*k1*k2*k_t2*k_t3*m_a1*w1**2*w2**2 - 2*g*k1*k2*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*g*k1*k2*k_t2*k_t3*m_a2*w1**2*w2**2 - 2*g*k1*k2*k_t2*k_t3*m_t1*s3**2*w1**2 - 3*g*k1*k2*k_t2*k_t3*m_t1*w1**2*w2**2 - 2*g*k2*k3*k_t1*k_t2*m_a1*s3**2*w1**2 - 3*g*k2*k3*k_t1*k_t2*m_a1*w1**2*w2**2 - 2*g*k2*k3*k_t1*k_t2*m_a2*s3**2*w1**2 - 3*g*k2*k3*k_t1*k_t2*m_a2*w1**2*w2**2 - 6*g*k2*k3*k_t1*k_t2*m_t3*s3**2*w1**2 - 2*g*k2*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*g*k2*k_t1*k_t2*k_t3*m_a1*w1**2*w2**2 - 2*g*k2*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*g*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  theta1* = (2*a1*g*k1*k2*k3*k_t1*m_a1*s3**2 + 3*a1*g*k1*k2*k3*k_t1*m_a1*w2**2 + 2*a1*g*k1*k2*k3*k_t2*m_a1*s3**2 + 3*a1*g*k1*k2*k3*k_t2*m_a1*w2**2 + 6*a1*g*k1*k2*k3*k_t3*m_a1*s3**2 + 2*a1*g*k1*k2*k_t1*k_t3*m_a1*s3**2 + 3*a1*g*k1*k2*k_t1*k_t3*m_a1*w2**2 + 2*a1*g*k1*k2*k_t2*k_t3*m_a1*s3**2 + 3*a1*g*k1*k2*k_t2*k_t3*m_a1*w2**2 + 2*a1*g*k1*k3*k_t1*k_t2*m_a1*s3**2 + 3*a1*g*k1*k3*k_t1*k_t2*m_a1*w2**2 + 6*a1*g*k1*k3*k_t2*k_t3*m_a1*s3**2 + 2*a1*g*k1*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*g*k1*k_t1*k_t2*k_t3*m_a1*w2**2 + 2*a1*g*k2*k3*k_t1*k_t2*m_a1*s3**2 + 3*a1*g*k2*k3*k_t1*k_t2*m_a1*w2**2 + 6*a1*g*k2*k3*k_t1*k_t3*m_a1*s3**2 + 2*a1*g*k2*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*g*k2*k_t1*k_t2*k_t3*m_a1*w2**2 + 6*a1*g*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 3*a2*f1*g*k1*k2*k3*k_t1*m_a2*w2 - 3*a2*f1*g*k1*k2*k3*k_t2*m_a2*w2 - 3*a2*f1*g*k1*k2*k_t1*k_t3*m_a2*w2 - 3*a2*f1*g*k1*k2*k_t2*k_t3*m_a2*w2 - 3*a2*f1*g*k1*k3*k_t1*k_t2*m_a2*w2 - 3*a2*f1*g*k1*k_t1*k_t2*k_t3*m_a2*w2 - 3*a2*f1*g*k2*k3*k_t1*k_t2*m_a2*w2 - 3*a2*f1*g*k2*k_t1*k_t2*k_t3*m_a2*w2 + 3*a2*g*k1*k2*k3*k_t2*m_a2*w1*w2 + 3*a2*g*k1*k2*k_t2*k_t3*m_a2*w1*w2 + 3*a2*g*k2*k3*k_t1*k_t2*m_a2*w1*w2 + 3*a2*g*k2*k_t1*k_t2*k_t3*m_a2*w1*w2 + 2*f1*g*k1*k2*k3*k_t1*m_a2*s3**2 + 3*f1*g*k1*k2*k3*k_t1*m_a2*w2**2 + 6*f1*g*k1*k2*k3*k_t1*m_t3*s3**2 + 2*f1*g*k1*k2*k3*k_t2*m_a2*s3**2 + 3*f1*g*k1*k2*k3*k_t2*m_a2*w2**2 + 6*f1*g*k1*k2*k3*k_t2*m_t3*s3**2 - 6*f1*g*k1*k2*k3*k_t3*m_a1*s3**2 - 6*f1*g*k1*k2*k3*k_t3*m_t1*s3**2 - 6*f1*g*k1*k2*k3*k_t3*m_t2*s3**2 + 2*f1*g*k1*k2*k_t1*k_t3*m_a2*s3**2 + 3*f1*g*k1*k2*k_t1*k_t3*m_a2*w2**2 + 2*f1*g*k1*k2*k_t2*k_t3*m_a2*s3**2 + 3*f1*g*k1*k2*k_t2*k_t3*m_a2*w2**2 + 2*f1*g*k1*k3*k_t1*k_t2*m_a2*s3**2 + 3*f1*g*k1*k3*k_t1*k_t2*m_a2*w2**2 + 6*f1*g*k1*k3*k_t1*k_t2*m_t3*s3**2 - 6*f1*g*k1*k3*k_t2*k_t3*m_a1*s3**2 - 6*f1*g*k1*k3*k_t2*k_t3*m_t1*s3**2 + 2*f1*g*k1*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1*g*k1*k_t1*k_t2*k_t3*m_a2*w2**2 + 2*f1*g*k2*k3*k_t1*k_t2*m_a2*s3**2 + 3*f1*g*k2*k3*k_t1*k_t2*m_a2*w2**2 + 6*f1*g*k2*k3*k_t1*k_t2*m_t3*s3**2 - 6*f1*g*k2*k3*k_t1*k_t3*m_a1*s3**2 - 6*f1*g*k2*k3*k_t1*k_t3*m_t2*s3**2 + 2*f1*g*k2*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1*g*k2*k_t1*k_t2*k_t3*m_a2*w2**2 - 6*f1*g*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 2*g*k1*k2*k3*k_t1*m_t2*s3**2*w1 + 3*g*k1*k2*k3*k_t1*m_t2*w1*w2**2 - 2*g*k1*k2*k3*k_t2*m_a1*s3**2*w1 - 3*g*k1*k2*k3*k_t2*m_a1*w1*w2**2 - 2*g*k1*k2*k3*k_t2*m_a2*s3**2*w1 - 3*g*k1*k2*k3*k_t2*m_a2*w1*w2**2 - 2*g*k1*k2*k3*k_t2*m_t1*s3**2*w1 - 3*g*k1*k2*k3*k_t2*m_t1*w1*w2**2 - 6*g*k1*k2*k3*k_t2*m_t3*s3**2*w1 + 6*g*k1*k2*k3*k_t3*m_t2*s3**2*w1 + 2*g*k1*k2*k_t1*k_t3*m_t2*s3**2*w1 + 3*g*k1*k2*k_t1*k_t3*m_t2*w1*w2**2 - 2*g*k1*k2*k_t2*k_t3*m_a1*s3**2*w1 - 3*g*k1*k2*k_t2*k_t3*m_a1*w1*w2**2 - 2*g*k1*k2*k_t2*k_t3*m_a2*s3**2*w1 - 3*g*k1*k2*k_t2*k_t3*m_a2*w1*w2**2 - 2*g*k1*k2*k_t2*k_t3*m_t1*s3**2*w1 - 3*g*k1*k2*k_t2*k_t3*m_t1*w1*w2**2 - 2*g*k2*k3*k_t1*k_t2*m_a1*s3**2*w1 - 3*g*k2*k3*k_t1*k_t2*m_a1*w1*w2**2 - 2*g*k2*k3*k_t1*k_t2*m_a2*s3**2*w1 - 3*g*k2*k3*k_t1*k_t2*m_a2*w1*w2**2 - 6*g*k2*k3*k_t1*k_t2*m_t3*s3**2*w1 + 6*g*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 - 2*g*k2*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*g*k2*k_t1*k_t2*k_t3*m_a1*w1*w2**2 - 2*g*k2*k_t1*k_t2*k_t3*m_a2*s3**2*w1 - 3*g*k2*k_t1*k_t2*k_t3*m_a2*w1*w2**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  theta2* = (-3*a1*f1*g*k1*k2*k3**2*k_t1*k_t3*m_a1*w2 - 3*a1*f1*g*k1*k2*k3**2*k_t2*k_t3*m_a1*w2 - 3*a1*f1*g*k1*k2*k3*k_t1*k_t3**2*m_a1*w2 - 3*a1*f1*g*k1*k2*k3*k_t2*k_t3**2*m_a1*w2 - 3*a1*f1*g*k1*k3**2*k_t1*k_t2*k_t3*m_a1*w2 - 3*a1*f1*g*k1*k3*k_t1*k_t2*k_t3**2*m_a1*w2 - 3*a1*f1*g*k2*k3**2*k_t1*k_t2*k_t3*m_a1*w2 - 3*a1*f1*g*k2*k3*k_t1*k_t2*k_t3**2*m_a1*w2 + 3*a1*g*k1*k2*k3**2*k_t2*k_t3*m_a1*w1*w2 + 3*a1*g*k1*k2*k3*k_t2*k_t3**2*m_a1*w1*w2 + 3*a1*g*k2*k3**2*k_t1*k_t2*k_t3*m_a1*w1*w2 + 3*a1*g*k2*k3*k_t1*k_t2*k_t3**2*m_a1*w1*w2 + 3*a2*f1**2*g*k1*k2*k3**2*k_t1*k_t3*m_a2 + 3*a2*f1**2*g*k1*k2*k3**2*k_t2*k_t3*m_a2 + 3*a2*f1**2*g*k1*k2*k3*k_t1*k_t3**2*m_a2 + 3*a2*f1**2*g*k1*k2*k3*k_t2*k_t3**2*m_a2 + 3*a2*f1**2*g*k1*k3**2*k_t1*k_t2*k_t3*m_a2 + 3*a2*f1**2*g*k1*k3*k_t1*k_t2*k_t3**2*m_a2 + 3*a2*f1**2*g*k2*k3**2*k_t1*k_t2*k_t3*m_a2 + 3*a2*f1**2*g*k2*k3*k_t1*k_t2*k_t3**2*m_a2 - 6*a2*f1*g*k1*k2*k3**2*k_t2*k_t3*m_a2*w1 - 6*a2*f1*g*k1*k2*k3*k_t2*k_t3**2*m_a2*w1 - 6*a2*f1*g*k2*k3**2*k_t1*k_t2*k_t3*m_a2*w1 - 6*a2*f1*g*k2*k3*k_t1*k_t2*k_t3**2*m_a2*w1 + a2*g*k1*k2*k3**2*k_t1*k_t2*m_a2*w1**2 + 3*a2*g*k1*k2*k3**2*k_t2*k_t3*m_a2*w1**2 + 2*a2*g*k1*k2*k3*k_t1*k_t2*k_t3*m_a2*w1**2 + 3*a2*g*k1*k2*k3*k_t2*k_t3**2*m_a2*w1**2 + a2*g*k1*k2*k_t1*k_t2*k_t3**2*m_a2*w1**2 + 3*a2*g*k2*k3**2*k_t1*k_t2*k_t3*m_a2*w1**2 + 3*a2*g*k2*k3*k_t1*k_t2*k_t3**2*m_a2*w1**2 - 3*f1**2*g*k1*k2*k3**2*k_t1*k_t3*m_a2*w2 - 3*f1**2*g*k1*k2*k3**2*k_t2*k_t3*m_a2*w2 - 3*f1**2*g*k1*k2*k3*k_t1*k_t3**2*m_a2*w2 - 3*f1**2*g*k1*k2*k3*k_t2*k_t3**2*m_a2*w2 - 3*f1**2*g*k1*k3**2*k_t1*k_t2*k_t3*m_a2*w2 - 3*f1**2*g*k1*k3*k_t1*k_t2*k_t3**2*m_a2*w2 - 3*f1**2*g*k2*k3**2*k_t1*k_t2*k_t3*m_a2*w2 - 3*f1**2*g*k2*k3*k_t1*k_t2*k_t3**2*m_a2*w2 - 3*f1*g*k1*k2*k3**2*k_t1*k_t3*m_t2*w1*w2 + 3*f1*g*k1*k2*k3**2*k_t2*k_t3*m_a1*w1*w2 + 6*f1*g*k1*k2*k3**2*k_t2*k_t3*m_a2*w1*w2 + 3*f1*g*k1*k2*k3**2*k_t2*k_t3*m_t1*w1*w2 - 3*f1*g*k1*k2*k3*k_t1*k_t3**2*m_t2*w1*w2 + 3*f1*g*k1*k2*k3*k_t2*k_t3**2*m_a1*w1*w2 + 6*f1*g*k1*k2*k3*k_t2*k_t3**2*m_a2*w1*w2 + 3*f1*g*k1*k2*k3*k_t2*k_t3**2*m_t1*w1*w2 + 3*f1*g*k2*k3**2*k_t1*k_t2*k_t3*m_a1*w1*w2 + 6*f1*g*k2*k3**2*k_t1*k_t2*k_t3*m_a2*w1*w2 + 3*f1*g*k2*k3*k_t1*k_t2*k_t3**2*m_a1*w1*w2 + 6*f1*g*k2*k3*k_t1*k_t2*k_t3**2*m_a2*w1*w2 + 3*g*k1*k2*k3**2*k_t1*k_t2*m_t3*w1**2*w2 - 3*g*k1*k2*k3**2*k_t2*k_t3*m_a1*w1**2*w2 - 3*g*k1*k2*k3**2*k_t2*k_t3*m_a2*w1**2*w2 - 3*g*k1*k2*k3**2*k_t2*k_t3*m_t1*w1**2*w2 + 3*g*k1*k2*k3*k_t1*k_t2*k_t3*m_t3*w1**2*w2 - 3*g*k1*k2*k3*k_t2*k_t3**2*m_a1*w1**2*w2 - 3*g*k1*k2*k3*k_t2*k_t3**2*m_a2*w1**2*w2 - 3*g*k1*k2*k3*k_t2*k_t3**2*m_t1*w1**2*w2 - 3*g*k2*k3**2*k_t1*k_t2*k_t3*m_a1*w1**2*w2 - 3*g*k2*k3**2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 - 3*g*k2*k3*k_t1*k_t2*k_t3**2*m_a1*w1**2*w2 - 3*g*k2*k3*k_t1*k_t2*k_t3**2*m_a2*w1**2*w2)/(6*f1**2*k1*k2*k3**2*k_t1*k_t3**2*s3**2 + 6*f1**2*k1*k2*k3**2*k_t2*k_t3**2*s3**2 + 6*f1**2*k1*k3**2*k_t1*k_t2*k_t3**2*s3**2 + 6*f1**2*k2*k3**2*k_t1*k_t2*k_t3**2*s3**2 - 12*f1*k1*k2*k3**2*k_t2*k_t3**2*s3**2*w1 - 12*f1*k2*k3**2*k_t1*k_t2*k_t3**2*s3**2*w1 + 2*k1*k2*k3**2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k3**2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k1*k2*k3**2*k_t2*k_t3**2*s3**2*w1**2 + 2*k1*k2*k3*k_t1*k_t2*k_t3**2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*k_t3**2*w1**2*w2**2 + 6*k2*k3**2*k_t1*k_t2*k_t3**2*s3**2*w1**2)\n  F_s1 = g*k_t1*(-6*a1*f1*k1*k2*k3*k_t3*m_a1*s3**2 - 6*a1*f1*k1*k3*k_t2*k_t3*m_a1*s3**2 - 2*a1*k1*k2*k3*k_t2*m_a1*s3**2*w1 - 3*a1*k1*k2*k3*k_t2*m_a1*w1*w2**2 - 2*a1*k1*k2*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*k1*k2*k_t2*k_t3*m_a1*w1*w2**2 + 3*a2*f1*k1*k2*k3*k_t2*m_a2*w1*w2 + 3*a2*f1*k1*k2*k_t2*k_t3*m_a2*w1*w2 - 3*a2*k1*k2*k3*k_t2*m_a2*w1**2*w2 - 3*a2*k1*k2*k_t2*k_t3*m_a2*w1**2*w2 + 6*f1**2*k1*k2*k3*k_t3*m_a1*s3**2 + 6*f1**2*k1*k2*k3*k_t3*m_t1*s3**2 + 6*f1**2*k1*k2*k3*k_t3*m_t2*s3**2 + 6*f1**2*k1*k3*k_t2*k_t3*m_a1*s3**2 + 6*f1**2*k1*k3*k_t2*k_t3*m_t1*s3**2 + 6*f1**2*k2*k3*k_t2*k_t3*m_t1*s3**2 - 2*f1*k1*k2*k3*k_t2*m_a2*s3**2*w1 - 3*f1*k1*k2*k3*k_t2*m_a2*w1*w2**2 - 6*f1*k1*k2*k3*k_t2*m_t3*s3**2*w1 - 6*f1*k1*k2*k3*k_t3*m_t2*s3**2*w1 - 2*f1*k1*k2*k_t2*k_t3*m_a2*s3**2*w1 - 3*f1*k1*k2*k_t2*k_t3*m_a2*w1*w2**2 - 12*f1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 + 2*k1*k2*k3*k_t2*m_a1*s3**2*w1**2 + 3*k1*k2*k3*k_t2*m_a1*w1**2*w2**2 + 2*k1*k2*k3*k_t2*m_a2*s3**2*w1**2 + 3*k1*k2*k3*k_t2*m_a2*w1**2*w2**2 + 2*k1*k2*k3*k_t2*m_t1*s3**2*w1**2 + 3*k1*k2*k3*k_t2*m_t1*w1**2*w2**2 + 6*k1*k2*k3*k_t2*m_t3*s3**2*w1**2 + 2*k1*k2*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*k1*k2*k_t2*k_t3*m_a1*w1**2*w2**2 + 2*k1*k2*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*k1*k2*k_t2*k_t3*m_a2*w1**2*w2**2 + 2*k1*k2*k_t2*k_t3*m_t1*s3**2*w1**2 + 3*k1*k2*k_t2*k_t3*m_t1*w1**2*w2**2 + 6*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  F_s2 = g*k_t2*(-6*a1*f1*k1*k2*k3*k_t3*m_a1*s3**2 - 6*a1*f1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 2*a1*k1*k2*k3*k_t1*m_a1*s3**2*w1 + 3*a1*k1*k2*k3*k_t1*m_a1*w1*w2**2 + 6*a1*k1*k2*k3*k_t3*m_a1*s3**2*w1 + 2*a1*k1*k2*k_t1*k_t3*m_a1*s3**2*w1 + 3*a1*k1*k2*k_t1*k_t3*m_a1*w1*w2**2 + 6*a1*k2*k3*k_t1*k_t3*m_a1*s3**2*w1 - 3*a2*f1*k1*k2*k3*k_t1*m_a2*w1*w2 - 3*a2*f1*k1*k2*k_t1*k_t3*m_a2*w1*w2 + 6*f1**2*k1*k2*k3*k_t3*m_a1*s3**2 + 6*f1**2*k1*k2*k3*k_t3*m_t1*s3**2 + 6*f1**2*k1*k2*k3*k_t3*m_t2*s3**2 + 6*f1**2*k1*k3*k_t1*k_t3*m_t2*s3**2 + 6*f1**2*k2*k3*k_t1*k_t3*m_a1*s3**2 + 6*f1**2*k2*k3*k_t1*k_t3*m_t2*s3**2 + 2*f1*k1*k2*k3*k_t1*m_a2*s3**2*w1 + 3*f1*k1*k2*k3*k_t1*m_a2*w1*w2**2 + 6*f1*k1*k2*k3*k_t1*m_t3*s3**2*w1 - 6*f1*k1*k2*k3*k_t3*m_a1*s3**2*w1 - 6*f1*k1*k2*k3*k_t3*m_t1*s3**2*w1 - 12*f1*k1*k2*k3*k_t3*m_t2*s3**2*w1 + 2*f1*k1*k2*k_t1*k_t3*m_a2*s3**2*w1 + 3*f1*k1*k2*k_t1*k_t3*m_a2*w1*w2**2 - 6*f1*k2*k3*k_t1*k_t3*m_a1*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 + 2*k1*k2*k3*k_t1*m_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*m_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t3*m_t2*s3**2*w1**2 + 2*k1*k2*k_t1*k_t3*m_t2*s3**2*w1**2 + 3*k1*k2*k_t1*k_t3*m_t2*w1**2*w2**2 + 6*k2*k3*k_t1*k_t3*m_t2*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  F_s3 = g*(2*a1*f1*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 3*a1*f1*k1*k2*k3*k_t1*k_t3*m_a1*s3*w2 + 2*a1*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*k1*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 - 2*a1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 2*a1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 - 3*a2*f1**2*k1*k2*k3*k_t1*k_t3*m_a2*s3 - 3*a2*f1**2*k1*k2*k3*k_t2*k_t3*m_a2*s3 - 3*a2*f1**2*k1*k3*k_t1*k_t2*k_t3*m_a2*s3 - 3*a2*f1**2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3 + 6*a2*f1*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1 + 6*a2*f1*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1 - a2*k1*k2*k3*k_t1*k_t2*m_a2*s3*w1**2 + a2*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 - 3*a2*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2 - a2*k1*k2*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + a2*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 - 3*a2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + 2*f1**2*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 + 3*f1**2*k1*k2*k3*k_t1*k_t3*m_a2*s3*w2 + 6*f1**2*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 + 2*f1**2*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*k1*k2*k3*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*k1*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 + 3*f1*k1*k2*k3*k_t1*k_t3*m_t2*s3*w1*w2 - 2*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 3*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 - 6*f1*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1*w2 - 2*f1*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 - 3*f1*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1*w2 - 12*f1*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 - 2*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 - 6*f1*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1*w2 - 12*f1*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 - 3*k1*k2*k3*k_t1*k_t2*m_t3*s3*w1**2*w2 + 3*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 + 2*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2*w2 + 2*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 + 3*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1**2*w2 + 6*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 + 2*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2*w2 + 6*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  F_s4 = g*(2*a1*f1*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 2*a1*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 + 2*a1*f1*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 2*a1*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 2*a1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 2*a1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + a2*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 + a2*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 + 2*f1**2*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 + 6*f1**2*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 + 2*f1**2*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 - 2*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 4*f1*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 - 2*f1*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 - 12*f1*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 - 2*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 4*f1*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 + 3*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 + 2*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 + 2*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 + 2*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 + 6*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 + 2*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 + 2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 + 6*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\n  F_s5 = g*(2*a1*f1*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 - 3*a1*f1*k1*k2*k3*k_t1*k_t3*m_a1*s3*w2 + 2*a1*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*k1*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 - 2*a1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 2*a1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 + 3*a2*f1**2*k1*k2*k3*k_t1*k_t3*m_a2*s3 + 3*a2*f1**2*k1*k2*k3*k_t2*k_t3*m_a2*s3 + 3*a2*f1**2*k1*k3*k_t1*k_t2*k_t3*m_a2*s3 + 3*a2*f1**2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3 - 6*a2*f1*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1 - 6*a2*f1*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1 + a2*k1*k2*k3*k_t1*k_t2*m_a2*s3*w1**2 + a2*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 + 3*a2*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2 + a2*k1*k2*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + a2*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 + 3*a2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + 2*f1**2*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 - 3*f1**2*k1*k2*k3*k_t1*k_t3*m_a2*s3*w2 + 6*f1**2*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 + 2*f1**2*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*k1*k2*k3*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*k1*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 - 3*f1*k1*k2*k3*k_t1*k_t3*m_t2*s3*w1*w2 - 2*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 3*f1*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 + 6*f1*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1*w2 - 2*f1*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 + 3*f1*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1*w2 - 12*f1*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 - 2*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 3*f1*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 + 6*f1*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1*w2 - 12*f1*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 + 3*k1*k2*k3*k_t1*k_t2*m_t3*s3*w1**2*w2 + 3*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 + 2*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2*w2 + 2*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 - 3*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1**2*w2 + 6*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 + 2*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2*w2 + 6*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2)\nEquations of motion (about static equilibrium, every tyre on the road; mode i of the beam, any i):\n  [y_t1]  -Lambda_1*c_t1*slope_1*u_dot - Lambda_1*c_t1*velocity_1 - Lambda_1*deflection_1*k_t1 - c1*y_1_dot - c_t1*dr_1*u_dot - k1*y_1 - k_t1*r_1 + m_t1*y_t1_ddot + y_t1*(k1 + k_t1) + y_t1_dot*(c1 + c_t1) = 0\n  [y_t2]  -Lambda_2*c_t2*slope_2*u_dot - Lambda_2*c_t2*velocity_2 - Lambda_2*deflection_2*k_t2 + c2*theta1_dot*w1 - c2*y_1_dot - c_t2*dr_2*u_dot + k2*theta1*w1 - k2*y_1 - k_t2*r_2 + m_t2*y_t2_ddot + y_t2*(k2 + k_t2) + y_t2_dot*(c2 + c_t2) = 0\n  [y_t3]  -Lambda_3*c_t3*slope_3*u_dot - Lambda_3*c_t3*velocity_3 - Lambda_3*deflection_3*k_t3 + c3*f1*theta1_dot - c3*theta2_dot*(s3 - w2) - c3*y_1_dot - c_t3*dr_3*u_dot + f1*k3*theta1 - k3*theta2*(s3 - w2) - k3*y_1 - k_t3*r_3 + m_t3*y_t3_ddot + y_t3*(k3 + k_t3) + y_t3_dot*(c3 + c_t3) = 0\n  [y_t4]  -Lambda_4*c_t3*slope_4*u_dot - Lambda_4*c_t3*velocity_4 - Lambda_4*deflection_4*k_t3 + c3*f1*theta1_dot + c3*theta2_dot*w2 - c3*y_1_dot - c_t3*dr_4*u_dot + f1*k3*theta1 + k3*theta2*w2 - k3*y_1 - k_t3*r_4 + m_t3*y_t4_ddot + y_t4*(k3 + k_t3) + y_t4_dot*(c3 + c_t3) = 0\n  [y_t5]  -Lambda_5*c_t3*slope_5*u_dot - Lambda_5*c_t3*velocity_5 - Lambda_5*deflection_5*k_t3 + c3*f1*theta1_dot + c3*theta2_dot*(s3 + w2) - c3*y_1_dot - c_t3*dr_5*u_dot + f1*k3*theta1 + k3*theta2*(s3 + w2) - k3*y_1 - k_t3*r_5 + m_t3*y_t5_ddot + y_t5*(k3 + k_t3) + y_t5_dot*(c3 + c_t3) = 0\n  [y_1]  -a2*m_a2*theta2_ddot - c1*y_t1_dot - c2*y_t2_dot - 3*c3*theta2_dot*w2 - c3*y_t3_dot - c3*y_t4_dot - c3*y_t5_dot - k1*y_t1 - k2*y_t2 - 3*k3*theta2*w2 - k3*y_t3 - k3*y_t4 - k3*y_t5 + theta1*(-3*f1*k3 - k2*w1) + theta1_ddot*(-a1*m_a1 - f1*m_a2) + theta1_dot*(-c2*w1 - 3*c3*f1) + y_1*(k1 + k2 + 3*k3) + y_1_ddot*(m_a1 + m_a2) + y_1_dot*(c1 + c2 + 3*c3) = 0\n  [theta1]  a2*f1*m_a2*theta2_ddot + c2*w1*y_t2_dot + 3*c3*f1*theta2_dot*w2 + c3*f1*y_t3_dot + c3*f1*y_t4_dot + c3*f1*y_t5_dot + 3*f1*k3*theta2*w2 + f1*k3*y_t3 + f1*k3*y_t4 + f1*k3*y_t5 + k2*w1*y_t2 + theta1*(3*f1**2*k3 + k2*w1**2) + theta1_ddot*(J1 + a1**2*m_a1 + f1**2*m_a2) + theta1_dot*(c2*w1**2 + 3*c3*f1**2) + y_1*(-3*f1*k3 - k2*w1) + y_1_ddot*(-a1*m_a1 - f1*m_a2) + y_1_dot*(-c2*w1 - 3*c3*f1) = 0\n  [theta2]  a2*f1*m_a2*theta1_ddot - a2*m_a2*y_1_ddot + 3*c3*f1*theta1_dot*w2 + c3*theta2_dot*(2*s3**2 + 3*w2**2) - 3*c3*w2*y_1_dot + c3*w2*y_t4_dot - c3*y_t3_dot*(s3 - w2) + c3*y_t5_dot*(s3 + w2) + 3*f1*k3*theta1*w2 + k3*theta2*(2*s3**2 + 3*w2**2) - 3*k3*w2*y_1 + k3*w2*y_t4 - k3*y_t3*(s3 - w2) + k3*y_t5*(s3 + w2) + theta2_ddot*(J2 + a2**2*m_a2) = 0\n  [q_i]  F_s2*Lambda_2*phi_2 + Lambda_1**2*c_t1*phi_1*slope_1*u_dot + Lambda_1**2*c_t1*phi_1*velocity_1 + Lambda_1**2*deflection_1*k_t1*phi_1 + Lambda_1*c_t1*dr_1*phi_1*u_dot - Lambda_1*c_t1*phi_1*y_t1_dot + Lambda_1*k_t1*phi_1*r_1 - Lambda_1*k_t1*phi_1*y_t1 + Lambda_1*phi_1*(-6*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 - 6*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 2*a1*g*k1*k2*k3*k_t1*k_t2*m_a1*s3**2*w1 - 3*a1*g*k1*k2*k3*k_t1*k_t2*m_a1*w1*w2**2 - 2*a1*g*k1*k2*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*g*k1*k2*k_t1*k_t2*k_t3*m_a1*w1*w2**2 + 3*a2*f1*g*k1*k2*k3*k_t1*k_t2*m_a2*w1*w2 + 3*a2*f1*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1*w2 - 3*a2*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 - 3*a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 + 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t1*s3**2 + 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2 + 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_t1*s3**2 + 6*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_t1*s3**2 - 2*f1*g*k1*k2*k3*k_t1*k_t2*m_a2*s3**2*w1 - 3*f1*g*k1*k2*k3*k_t1*k_t2*m_a2*w1*w2**2 - 6*f1*g*k1*k2*k3*k_t1*k_t2*m_t3*s3**2*w1 - 6*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 - 2*f1*g*k1*k2*k_t1*k_t2*k_t3*m_a2*s3**2*w1 - 3*f1*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1*w2**2 - 12*f1*g*k2*k3*k_t1*k_t2*k_t3*m_t1*s3**2*w1 + 2*g*k1*k2*k3*k_t1*k_t2*m_a1*s3**2*w1**2 + 3*g*k1*k2*k3*k_t1*k_t2*m_a1*w1**2*w2**2 + 2*g*k1*k2*k3*k_t1*k_t2*m_a2*s3**2*w1**2 + 3*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2**2 + 2*g*k1*k2*k3*k_t1*k_t2*m_t1*s3**2*w1**2 + 3*g*k1*k2*k3*k_t1*k_t2*m_t1*w1**2*w2**2 + 6*g*k1*k2*k3*k_t1*k_t2*m_t3*s3**2*w1**2 + 2*g*k1*k2*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*g*k1*k2*k_t1*k_t2*k_t3*m_a1*w1**2*w2**2 + 2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2**2 + 2*g*k1*k2*k_t1*k_t2*k_t3*m_t1*s3**2*w1**2 + 3*g*k1*k2*k_t1*k_t2*k_t3*m_t1*w1**2*w2**2 + 6*g*k2*k3*k_t1*k_t2*k_t3*m_t1*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2) + Lambda_2**2*c_t2*phi_2*slope_2*u_dot + Lambda_2**2*c_t2*phi_2*velocity_2 + Lambda_2**2*deflection_2*k_t2*phi_2 + Lambda_2*c_t2*dr_2*phi_2*u_dot - Lambda_2*c_t2*phi_2*y_t2_dot + Lambda_2*k_t2*phi_2*r_2 - Lambda_2*k_t2*phi_2*y_t2 + Lambda_3**2*c_t3*phi_3*slope_3*u_dot + Lambda_3**2*c_t3*phi_3*velocity_3 + Lambda_3**2*deflection_3*k_t3*phi_3 + Lambda_3*c_t3*dr_3*phi_3*u_dot - Lambda_3*c_t3*phi_3*y_t3_dot + Lambda_3*k_t3*phi_3*r_3 - Lambda_3*k_t3*phi_3*y_t3 + Lambda_3*phi_3*(2*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 3*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3*w2 + 2*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 3*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 - 2*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 2*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 - 3*a2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3 - 3*a2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3 - 3*a2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3 - 3*a2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3 + 6*a2*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1 + 6*a2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1 - a2*g*k1*k2*k3*k_t1*k_t2*m_a2*s3*w1**2 + a2*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 - 3*a2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2 - a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 - 3*a2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + 2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 + 3*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3*w2 + 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 + 2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 3*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3*w1*w2 - 2*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 3*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 - 6*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1*w2 - 2*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 - 3*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1*w2 - 12*f1*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 - 2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 3*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 - 6*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1*w2 - 12*f1*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 - 3*g*k1*k2*k3*k_t1*k_t2*m_t3*s3*w1**2*w2 + 3*g*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 + 2*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2*w2 + 2*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 + 3*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1**2*w2 + 6*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 + 2*g*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 + 3*g*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 + 2*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 + 3*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 + 3*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2*w2 + 6*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2) + Lambda_4**2*c_t3*phi_4*slope_4*u_dot + Lambda_4**2*c_t3*phi_4*velocity_4 + Lambda_4**2*deflection_4*k_t3*phi_4 + Lambda_4*c_t3*dr_4*phi_4*u_dot - Lambda_4*c_t3*phi_4*y_t4_dot + Lambda_4*k_t3*phi_4*r_4 - Lambda_4*k_t3*phi_4*y_t4 + Lambda_4*phi_4*(2*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 + 2*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 + 2*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 + 2*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 2*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 2*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + a2*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 + a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 + 2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 + 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 + 2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 + 6*f1**2*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 + 6*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 - 2*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 - 4*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 - 2*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 - 12*f1*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 - 2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 - 4*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 - 12*f1*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 + 3*g*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 + 2*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 + 2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 + 2*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 + 6*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 + 2*g*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 + 3*g*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 + 2*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 + 2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 + 6*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2) + Lambda_5**2*c_t3*phi_5*slope_5*u_dot + Lambda_5**2*c_t3*phi_5*velocity_5 + Lambda_5**2*deflection_5*k_t3*phi_5 + Lambda_5*c_t3*dr_5*phi_5*u_dot - Lambda_5*c_t3*phi_5*y_t5_dot + Lambda_5*k_t3*phi_5*r_5 - Lambda_5*k_t3*phi_5*y_t5 + Lambda_5*phi_5*(2*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3**2 - 3*a1*f1*g*k1*k2*k3*k_t1*k_t3*m_a1*s3*w2 + 2*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 + 2*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2 - 3*a1*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w2 - 2*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 2*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 3*a1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 + 3*a2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3 + 3*a2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3 + 3*a2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3 + 3*a2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3 - 6*a2*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1 - 6*a2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1 + a2*g*k1*k2*k3*k_t1*k_t2*m_a2*s3*w1**2 + a2*g*k1*k2*k3*k_t1*k_t2*m_a2*w1**2*w2 + 3*a2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2 + a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + a2*g*k1*k2*k_t1*k_t2*k_t3*m_a2*w1**2*w2 + 3*a2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2 + 2*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3**2 - 3*f1**2*g*k1*k2*k3*k_t1*k_t3*m_a2*s3*w2 + 6*f1**2*g*k1*k2*k3*k_t1*k_t3*m_t3*s3**2 + 2*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*g*k1*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2 - 3*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w2 + 6*f1**2*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2 + 2*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3**2*w1 - 3*f1*g*k1*k2*k3*k_t1*k_t3*m_t2*s3*w1*w2 - 2*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1 + 6*f1*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1*w2 - 2*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1 + 3*f1*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1*w2 - 12*f1*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1 - 2*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1 + 3*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1*w2 - 4*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1 + 6*f1*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1*w2 - 12*f1*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1 + 3*g*k1*k2*k3*k_t1*k_t2*m_t3*s3*w1**2*w2 + 3*g*k1*k2*k3*k_t1*k_t2*m_t3*w1**2*w2**2 + 2*g*k1*k2*k3*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*g*k1*k2*k3*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*k_t3*m_a2*s3*w1**2*w2 + 2*g*k1*k2*k3*k_t2*k_t3*m_t1*s3**2*w1**2 - 3*g*k1*k2*k3*k_t2*k_t3*m_t1*s3*w1**2*w2 + 6*g*k1*k2*k3*k_t2*k_t3*m_t3*s3**2*w1**2 + 2*g*k1*k2*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2 + 3*g*k1*k2*k_t1*k_t2*k_t3*m_t3*w1**2*w2**2 + 2*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3**2*w1**2 - 3*g*k2*k3*k_t1*k_t2*k_t3*m_a1*s3*w1**2*w2 + 2*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3**2*w1**2 - 3*g*k2*k3*k_t1*k_t2*k_t3*m_a2*s3*w1**2*w2 + 6*g*k2*k3*k_t1*k_t2*k_t3*m_t3*s3**2*w1**2)/(6*f1**2*k1*k2*k3*k_t1*k_t3*s3**2 + 6*f1**2*k1*k2*k3*k_t2*k_t3*s3**2 + 6*f1**2*k1*k3*k_t1*k_t2*k_t3*s3**2 + 6*f1**2*k2*k3*k_t1*k_t2*k_t3*s3**2 - 12*f1*k1*k2*k3*k_t2*k_t3*s3**2*w1 - 12*f1*k2*k3*k_t1*k_t2*k_t3*s3**2*w1 + 2*k1*k2*k3*k_t1*k_t2*s3**2*w1**2 + 3*k1*k2*k3*k_t1*k_t2*w1**2*w2**2 + 6*k1*k2*k3*k_t2*k_t3*s3**2*w1**2 + 2*k1*k2*k_t1*k_t2*k_t3*s3**2*w1**2 + 3*k1*k2*k_t1*k_t2*k_t3*w1**2*w2**2 + 6*k2*k3*k_t1*k_t2*k_t3*s3**2*w1**2) + damping_i*q_i_dot + omega2_i*q_i + q_i_ddot = 0'
EQUATIONS_LATEX = "% energies (w_k: road surface under contact k)\nT = \\frac{J_1 \\dot{\\theta_1}^{2}}{2} + \\frac{J_2 \\dot{\\theta_2}^{2}}{2} + \\frac{m_{a1} \\left(- a_1 \\dot{\\theta_1} + \\dot{y_1}\\right)^{2}}{2} + \\frac{m_{a2} \\left(- a_2 \\dot{\\theta_2} - f_1 \\dot{\\theta_1} + \\dot{y_1}\\right)^{2}}{2} + \\frac{m_{t1} \\dot{y_{t1}}^{2}}{2} + \\frac{m_{t2} \\dot{y_{t2}}^{2}}{2} + \\frac{m_{t3} \\dot{y_{t3}}^{2}}{2} + \\frac{m_{t3} \\dot{y_{t4}}^{2}}{2} + \\frac{m_{t3} \\dot{y_{t5}}^{2}}{2}\nV = g \\left(m_{a1} \\left(- a_1 \\theta_1 + y_1\\right) + m_{a2} \\left(- a_2 \\theta_2 - f_1 \\theta_1 + y_1\\right) + m_{t1} y_{t1} + m_{t2} y_{t2} + m_{t3} y_{t3} + m_{t3} y_{t4} + m_{t3} y_{t5}\\right) + \\frac{k_1 \\left(y_1 - y_{t1}\\right)^{2}}{2} + \\frac{k_2 \\left(- \\theta_1 w_1 + y_1 - y_{t2}\\right)^{2}}{2} + \\frac{k_3 \\left(- f_1 \\theta_1 - \\theta_2 w_2 + y_1 - y_{t4}\\right)^{2}}{2} + \\frac{k_3 \\left(- f_1 \\theta_1 - \\theta_2 \\left(- s_3 + w_2\\right) + y_1 - y_{t3}\\right)^{2}}{2} + \\frac{k_3 \\left(- f_1 \\theta_1 - \\theta_2 \\left(s_3 + w_2\\right) + y_1 - y_{t5}\\right)^{2}}{2}\nR = \\frac{c_1 \\left(\\dot{y_1} - \\dot{y_{t1}}\\right)^{2}}{2} + \\frac{c_2 \\left(- \\dot{\\theta_1} w_1 + \\dot{y_1} - \\dot{y_{t2}}\\right)^{2}}{2} + \\frac{c_3 \\left(- f_1 \\dot{\\theta_1} - \\dot{\\theta_2} w_2 + \\dot{y_1} - \\dot{y_{t4}}\\right)^{2}}{2} + \\frac{c_3 \\left(- f_1 \\dot{\\theta_1} - \\dot{\\theta_2} \\left(- s_3 + w_2\\right) + \\dot{y_1} - \\dot{y_{t3}}\\right)^{2}}{2} + \\frac{c_3 \\left(- f_1 \\dot{\\theta_1} - \\dot{\\theta_2} \\left(s_3 + w_2\\right) + \\dot{y_1} - \\dot{y_{t5}}\\right)^{2}}{2}\nV_{tyre,1} = \\frac{\\gamma_{1} k_{t1} \\left(- w_{1} + y_{t1}\\right)^{2}}{2}\nR_{tyre,1} = \\frac{c_{t1} \\gamma_{1} \\left(- \\dot{w}_{1} + \\dot{y_{t1}}\\right)^{2}}{2}\nV_{tyre,2} = \\frac{\\gamma_{2} k_{t2} \\left(- w_{2} + y_{t2}\\right)^{2}}{2}\nR_{tyre,2} = \\frac{c_{t2} \\gamma_{2} \\left(- \\dot{w}_{2} + \\dot{y_{t2}}\\right)^{2}}{2}\nV_{tyre,3} = \\frac{\\gamma_{3} k_{t3} \\left(- w_{3} + y_{t3}\\right)^{2}}{2}\nR_{tyre,3} = \\frac{c_{t3} \\gamma_{3} \\left(- \\dot{w}_{3} + \\dot{y_{t3}}\\right)^{2}}{2}\nV_{tyre,4} = \\frac{\\gamma_{4} k_{t3} \\left(- w_{4} + y_{t4}\\right)^{2}}{2}\nR_{tyre,4} = \\frac{c_{t3} \\gamma_{4} \\left(- \\dot{w}_{4} + \\dot{y_{t4}}\\right)^{2}}{2}\nV_{tyre,5} = \\frac{\\gamma_{5} k_{t3} \\left(- w_{5} + y_{t5}\\right)^{2}}{2}\nR_{tyre,5} = \\frac{c_{t3} \\gamma_{5} \\left(- \\dot{w}_{5} + \\dot{y_{t5}}\\right)^{2}}{2}\n% static equilibrium\ny_t1* = \\frac{6 a_1 f_1 g k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} + 6 a_1 f_1 g k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 g k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} w_1 + 3 a_1 g k_1 k_2 k_3 k_{t2} m_{a1} w_1 w_2^{2} + 2 a_1 g k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 g k_1 k_2 k_{t2} k_{t3} m_{a1} w_1 w_2^{2} - 3 a_2 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2 - 3 a_2 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2 + 3 a_2 g k_1 k_2 k_3 k_{t2} m_{a2} w_1^{2} w_2 + 3 a_2 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 6 f_1^{2} g k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} - 6 f_1^{2} g k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} - 6 f_1^{2} g k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} - 6 f_1^{2} g k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 6 f_1^{2} g k_1 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} - 6 f_1^{2} g k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} + 2 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2^{2} + 6 f_1 g k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} w_1 + 6 f_1 g k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1 + 2 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2^{2} + 12 f_1 g k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 - 2 g k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} m_{a1} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} m_{a2} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{t1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} m_{t1} w_1^{2} w_2^{2} - 6 g k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} w_1^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t2} k_{t3} m_{a1} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t2} k_{t3} m_{t1} w_1^{2} w_2^{2} - 6 g k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2}}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\ny_t2* = - \\frac{g \\left(- 6 a_1 f_1 k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} - 6 a_1 f_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 2 a_1 k_1 k_2 k_3 k_{t1} m_{a1} s_3^{2} w_1 + 3 a_1 k_1 k_2 k_3 k_{t1} m_{a1} w_1 w_2^{2} + 6 a_1 k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} w_1 + 2 a_1 k_1 k_2 k_{t1} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 k_1 k_2 k_{t1} k_{t3} m_{a1} w_1 w_2^{2} + 6 a_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_2 f_1 k_1 k_2 k_3 k_{t1} m_{a2} w_1 w_2 - 3 a_2 f_1 k_1 k_2 k_{t1} k_{t3} m_{a2} w_1 w_2 + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} + 2 f_1 k_1 k_2 k_3 k_{t1} m_{a2} s_3^{2} w_1 + 3 f_1 k_1 k_2 k_3 k_{t1} m_{a2} w_1 w_2^{2} + 6 f_1 k_1 k_2 k_3 k_{t1} m_{t3} s_3^{2} w_1 - 6 f_1 k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} w_1 - 6 f_1 k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} w_1 - 12 f_1 k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1 + 2 f_1 k_1 k_2 k_{t1} k_{t3} m_{a2} s_3^{2} w_1 + 3 f_1 k_1 k_2 k_{t1} k_{t3} m_{a2} w_1 w_2^{2} - 6 f_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} m_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} m_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t3} m_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t3} m_{t2} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\ny_t3* = \\frac{- 2 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3 w_2 - 2 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 2 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 - 6 a_2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 - 6 a_2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 + a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3 w_1^{2} - a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 + 3 a_2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} - a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 3 a_2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} - 2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3 w_1 w_2 + 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 4 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 6 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 + 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1 w_2 + 12 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 4 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 6 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 + 12 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3 w_1^{2} w_2 - 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1^{2} w_2 - 6 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} - 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} - 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 - 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 - 6 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3}^{2} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2}}\ny_t4* = \\frac{- 2 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} - 2 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 2 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 2 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 2 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 - a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} - 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} - 6 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 6 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 4 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 + 12 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 4 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 12 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} - 6 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} - 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} - 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 6 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3}^{2} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2}}\ny_t5* = \\frac{- 2 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3 w_2 - 2 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 2 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 + 6 a_2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 + 6 a_2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 - a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3 w_1^{2} - a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 - 3 a_2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} - a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} - a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 3 a_2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} - 2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 - 6 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} - 2 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3 w_1 w_2 + 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 4 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 6 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 + 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1 w_2 + 12 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 4 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 6 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 + 12 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3 w_1^{2} w_2 - 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 - 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1^{2} w_2 - 6 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} - 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} - 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 - 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 - 6 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3}^{2} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2}}\ny_1* = \\frac{6 a_1 f_1 g k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} + 6 a_1 f_1 g k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 6 a_1 f_1 g k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 6 a_1 f_1 g k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 g k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} w_1 + 3 a_1 g k_1 k_2 k_3 k_{t2} m_{a1} w_1 w_2^{2} + 2 a_1 g k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 g k_1 k_2 k_{t2} k_{t3} m_{a1} w_1 w_2^{2} + 2 a_1 g k_2 k_3 k_{t1} k_{t2} m_{a1} s_3^{2} w_1 + 3 a_1 g k_2 k_3 k_{t1} k_{t2} m_{a1} w_1 w_2^{2} + 2 a_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} w_1 w_2^{2} - 3 a_2 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2 - 3 a_2 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2 - 3 a_2 f_1 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_1 w_2 - 3 a_2 f_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1 w_2 + 3 a_2 g k_1 k_2 k_3 k_{t2} m_{a2} w_1^{2} w_2 + 3 a_2 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 3 a_2 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 + 3 a_2 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 6 f_1^{2} g k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} - 6 f_1^{2} g k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} - 6 f_1^{2} g k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} - 6 f_1^{2} g k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 6 f_1^{2} g k_1 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} - 6 f_1^{2} g k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} - 6 f_1^{2} g k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} - 6 f_1^{2} g k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 2 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2^{2} + 6 f_1 g k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} w_1 + 6 f_1 g k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1 + 2 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2^{2} + 2 f_1 g k_2 k_3 k_{t1} k_{t2} m_{a2} s_3^{2} w_1 + 3 f_1 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_1 w_2^{2} + 6 f_1 g k_2 k_3 k_{t1} k_{t2} m_{t3} s_3^{2} w_1 + 6 f_1 g k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 2 f_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 3 f_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1 w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} m_{a1} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} m_{a2} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{t1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} m_{t1} w_1^{2} w_2^{2} - 6 g k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} w_1^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t2} k_{t3} m_{a1} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1^{2} w_2^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_{t2} k_{t3} m_{t1} w_1^{2} w_2^{2} - 2 g k_2 k_3 k_{t1} k_{t2} m_{a1} s_3^{2} w_1^{2} - 3 g k_2 k_3 k_{t1} k_{t2} m_{a1} w_1^{2} w_2^{2} - 2 g k_2 k_3 k_{t1} k_{t2} m_{a2} s_3^{2} w_1^{2} - 3 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2^{2} - 6 g k_2 k_3 k_{t1} k_{t2} m_{t3} s_3^{2} w_1^{2} - 2 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} w_1^{2} w_2^{2} - 2 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2^{2}}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\ntheta1* = \\frac{2 a_1 g k_1 k_2 k_3 k_{t1} m_{a1} s_3^{2} + 3 a_1 g k_1 k_2 k_3 k_{t1} m_{a1} w_2^{2} + 2 a_1 g k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} + 3 a_1 g k_1 k_2 k_3 k_{t2} m_{a1} w_2^{2} + 6 a_1 g k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} + 2 a_1 g k_1 k_2 k_{t1} k_{t3} m_{a1} s_3^{2} + 3 a_1 g k_1 k_2 k_{t1} k_{t3} m_{a1} w_2^{2} + 2 a_1 g k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 g k_1 k_2 k_{t2} k_{t3} m_{a1} w_2^{2} + 2 a_1 g k_1 k_3 k_{t1} k_{t2} m_{a1} s_3^{2} + 3 a_1 g k_1 k_3 k_{t1} k_{t2} m_{a1} w_2^{2} + 6 a_1 g k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 g k_1 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 g k_1 k_{t1} k_{t2} k_{t3} m_{a1} w_2^{2} + 2 a_1 g k_2 k_3 k_{t1} k_{t2} m_{a1} s_3^{2} + 3 a_1 g k_2 k_3 k_{t1} k_{t2} m_{a1} w_2^{2} + 6 a_1 g k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 2 a_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} w_2^{2} + 6 a_1 g k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_2 f_1 g k_1 k_2 k_3 k_{t1} m_{a2} w_2 - 3 a_2 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} w_2 - 3 a_2 f_1 g k_1 k_2 k_{t1} k_{t3} m_{a2} w_2 - 3 a_2 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_2 - 3 a_2 f_1 g k_1 k_3 k_{t1} k_{t2} m_{a2} w_2 - 3 a_2 f_1 g k_1 k_{t1} k_{t2} k_{t3} m_{a2} w_2 - 3 a_2 f_1 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_2 - 3 a_2 f_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_2 + 3 a_2 g k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2 + 3 a_2 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2 + 3 a_2 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_1 w_2 + 3 a_2 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1 w_2 + 2 f_1 g k_1 k_2 k_3 k_{t1} m_{a2} s_3^{2} + 3 f_1 g k_1 k_2 k_3 k_{t1} m_{a2} w_2^{2} + 6 f_1 g k_1 k_2 k_3 k_{t1} m_{t3} s_3^{2} + 2 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} + 3 f_1 g k_1 k_2 k_3 k_{t2} m_{a2} w_2^{2} + 6 f_1 g k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} - 6 f_1 g k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} - 6 f_1 g k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} - 6 f_1 g k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} + 2 f_1 g k_1 k_2 k_{t1} k_{t3} m_{a2} s_3^{2} + 3 f_1 g k_1 k_2 k_{t1} k_{t3} m_{a2} w_2^{2} + 2 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_2^{2} + 2 f_1 g k_1 k_3 k_{t1} k_{t2} m_{a2} s_3^{2} + 3 f_1 g k_1 k_3 k_{t1} k_{t2} m_{a2} w_2^{2} + 6 f_1 g k_1 k_3 k_{t1} k_{t2} m_{t3} s_3^{2} - 6 f_1 g k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 6 f_1 g k_1 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} + 2 f_1 g k_1 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1 g k_1 k_{t1} k_{t2} k_{t3} m_{a2} w_2^{2} + 2 f_1 g k_2 k_3 k_{t1} k_{t2} m_{a2} s_3^{2} + 3 f_1 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_2^{2} + 6 f_1 g k_2 k_3 k_{t1} k_{t2} m_{t3} s_3^{2} - 6 f_1 g k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} - 6 f_1 g k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} + 2 f_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_2^{2} - 6 f_1 g k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 2 g k_1 k_2 k_3 k_{t1} m_{t2} s_3^{2} w_1 + 3 g k_1 k_2 k_3 k_{t1} m_{t2} w_1 w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} w_1 - 3 g k_1 k_2 k_3 k_{t2} m_{a1} w_1 w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} w_1 - 3 g k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2^{2} - 2 g k_1 k_2 k_3 k_{t2} m_{t1} s_3^{2} w_1 - 3 g k_1 k_2 k_3 k_{t2} m_{t1} w_1 w_2^{2} - 6 g k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} w_1 + 6 g k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1 + 2 g k_1 k_2 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 3 g k_1 k_2 k_{t1} k_{t3} m_{t2} w_1 w_2^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 g k_1 k_2 k_{t2} k_{t3} m_{a1} w_1 w_2^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 3 g k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2^{2} - 2 g k_1 k_2 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 - 3 g k_1 k_2 k_{t2} k_{t3} m_{t1} w_1 w_2^{2} - 2 g k_2 k_3 k_{t1} k_{t2} m_{a1} s_3^{2} w_1 - 3 g k_2 k_3 k_{t1} k_{t2} m_{a1} w_1 w_2^{2} - 2 g k_2 k_3 k_{t1} k_{t2} m_{a2} s_3^{2} w_1 - 3 g k_2 k_3 k_{t1} k_{t2} m_{a2} w_1 w_2^{2} - 6 g k_2 k_3 k_{t1} k_{t2} m_{t3} s_3^{2} w_1 + 6 g k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 - 2 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 g k_2 k_{t1} k_{t2} k_{t3} m_{a1} w_1 w_2^{2} - 2 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 3 g k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1 w_2^{2}}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\ntheta2* = \\frac{- 3 a_1 f_1 g k_1 k_2 k_3^{2} k_{t1} k_{t3} m_{a1} w_2 - 3 a_1 f_1 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a1} w_2 - 3 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3}^{2} m_{a1} w_2 - 3 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a1} w_2 - 3 a_1 f_1 g k_1 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a1} w_2 - 3 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a1} w_2 - 3 a_1 f_1 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a1} w_2 - 3 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a1} w_2 + 3 a_1 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a1} w_1 w_2 + 3 a_1 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a1} w_1 w_2 + 3 a_1 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a1} w_1 w_2 + 3 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a1} w_1 w_2 + 3 a_2 f_1^{2} g k_1 k_2 k_3^{2} k_{t1} k_{t3} m_{a2} + 3 a_2 f_1^{2} g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a2} + 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3}^{2} m_{a2} + 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a2} + 3 a_2 f_1^{2} g k_1 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} + 3 a_2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} + 3 a_2 f_1^{2} g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} + 3 a_2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} - 6 a_2 f_1 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a2} w_1 - 6 a_2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a2} w_1 - 6 a_2 f_1 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} w_1 - 6 a_2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} w_1 + a_2 g k_1 k_2 k_3^{2} k_{t1} k_{t2} m_{a2} w_1^{2} + 3 a_2 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a2} w_1^{2} + 2 a_2 g k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} + 3 a_2 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a2} w_1^{2} + a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3}^{2} m_{a2} w_1^{2} + 3 a_2 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} + 3 a_2 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} w_1^{2} - 3 f_1^{2} g k_1 k_2 k_3^{2} k_{t1} k_{t3} m_{a2} w_2 - 3 f_1^{2} g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a2} w_2 - 3 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3}^{2} m_{a2} w_2 - 3 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a2} w_2 - 3 f_1^{2} g k_1 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} w_2 - 3 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} w_2 - 3 f_1^{2} g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} w_2 - 3 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} w_2 - 3 f_1 g k_1 k_2 k_3^{2} k_{t1} k_{t3} m_{t2} w_1 w_2 + 3 f_1 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a1} w_1 w_2 + 6 f_1 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a2} w_1 w_2 + 3 f_1 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{t1} w_1 w_2 - 3 f_1 g k_1 k_2 k_3 k_{t1} k_{t3}^{2} m_{t2} w_1 w_2 + 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a1} w_1 w_2 + 6 f_1 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a2} w_1 w_2 + 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{t1} w_1 w_2 + 3 f_1 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a1} w_1 w_2 + 6 f_1 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} w_1 w_2 + 3 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a1} w_1 w_2 + 6 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} w_1 w_2 + 3 g k_1 k_2 k_3^{2} k_{t1} k_{t2} m_{t3} w_1^{2} w_2 - 3 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a1} w_1^{2} w_2 - 3 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 3 g k_1 k_2 k_3^{2} k_{t2} k_{t3} m_{t1} w_1^{2} w_2 + 3 g k_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2 - 3 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a1} w_1^{2} w_2 - 3 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{a2} w_1^{2} w_2 - 3 g k_1 k_2 k_3 k_{t2} k_{t3}^{2} m_{t1} w_1^{2} w_2 - 3 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a1} w_1^{2} w_2 - 3 g k_2 k_3^{2} k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 3 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a1} w_1^{2} w_2 - 3 g k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} m_{a2} w_1^{2} w_2}{6 f_1^{2} k_1 k_2 k_3^{2} k_{t1} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3^{2} k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_1 k_3^{2} k_{t1} k_{t2} k_{t3}^{2} s_3^{2} + 6 f_1^{2} k_2 k_3^{2} k_{t1} k_{t2} k_{t3}^{2} s_3^{2} - 12 f_1 k_1 k_2 k_3^{2} k_{t2} k_{t3}^{2} s_3^{2} w_1 - 12 f_1 k_2 k_3^{2} k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1 + 2 k_1 k_2 k_3^{2} k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3^{2} k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3^{2} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 2 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} k_{t3}^{2} w_1^{2} w_2^{2} + 6 k_2 k_3^{2} k_{t1} k_{t2} k_{t3}^{2} s_3^{2} w_1^{2}}\nF_s1 = \\frac{g k_{t1} \\left(- 6 a_1 f_1 k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} - 6 a_1 f_1 k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 2 a_1 k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} w_1 - 3 a_1 k_1 k_2 k_3 k_{t2} m_{a1} w_1 w_2^{2} - 2 a_1 k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 k_1 k_2 k_{t2} k_{t3} m_{a1} w_1 w_2^{2} + 3 a_2 f_1 k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2 + 3 a_2 f_1 k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2 - 3 a_2 k_1 k_2 k_3 k_{t2} m_{a2} w_1^{2} w_2 - 3 a_2 k_1 k_2 k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} - 2 f_1 k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} w_1 - 3 f_1 k_1 k_2 k_3 k_{t2} m_{a2} w_1 w_2^{2} - 6 f_1 k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} w_1 - 6 f_1 k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1 - 2 f_1 k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 3 f_1 k_1 k_2 k_{t2} k_{t3} m_{a2} w_1 w_2^{2} - 12 f_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t2} m_{a1} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t2} m_{a1} w_1^{2} w_2^{2} + 2 k_1 k_2 k_3 k_{t2} m_{a2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t2} m_{a2} w_1^{2} w_2^{2} + 2 k_1 k_2 k_3 k_{t2} m_{t1} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t2} m_{t1} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} m_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t2} k_{t3} m_{a1} w_1^{2} w_2^{2} + 2 k_1 k_2 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t2} k_{t3} m_{a2} w_1^{2} w_2^{2} + 2 k_1 k_2 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t2} k_{t3} m_{t1} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\nF_s2 = \\frac{g k_{t2} \\left(- 6 a_1 f_1 k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} - 6 a_1 f_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 2 a_1 k_1 k_2 k_3 k_{t1} m_{a1} s_3^{2} w_1 + 3 a_1 k_1 k_2 k_3 k_{t1} m_{a1} w_1 w_2^{2} + 6 a_1 k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} w_1 + 2 a_1 k_1 k_2 k_{t1} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 k_1 k_2 k_{t1} k_{t3} m_{a1} w_1 w_2^{2} + 6 a_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_2 f_1 k_1 k_2 k_3 k_{t1} m_{a2} w_1 w_2 - 3 a_2 f_1 k_1 k_2 k_{t1} k_{t3} m_{a2} w_1 w_2 + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} + 2 f_1 k_1 k_2 k_3 k_{t1} m_{a2} s_3^{2} w_1 + 3 f_1 k_1 k_2 k_3 k_{t1} m_{a2} w_1 w_2^{2} + 6 f_1 k_1 k_2 k_3 k_{t1} m_{t3} s_3^{2} w_1 - 6 f_1 k_1 k_2 k_3 k_{t3} m_{a1} s_3^{2} w_1 - 6 f_1 k_1 k_2 k_3 k_{t3} m_{t1} s_3^{2} w_1 - 12 f_1 k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1 + 2 f_1 k_1 k_2 k_{t1} k_{t3} m_{a2} s_3^{2} w_1 + 3 f_1 k_1 k_2 k_{t1} k_{t3} m_{a2} w_1 w_2^{2} - 6 f_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} m_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} m_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t3} m_{t2} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t3} m_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t3} m_{t2} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\nF_s3 = \\frac{g \\left(2 a_1 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 2 a_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 3 a_2 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 + 6 a_2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 + 6 a_2 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 - a_2 k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3 w_1^{2} + a_2 k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 - 3 a_2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} - a_2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + a_2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 3 a_2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + 2 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 3 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3 w_1 w_2 - 2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 6 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 - 3 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1 w_2 - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 2 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 6 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 3 k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3 w_1^{2} w_2 + 3 k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1^{2} w_2 + 6 k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} + 2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\nF_s4 = \\frac{g \\left(2 a_1 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 2 a_1 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 f_1 k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 2 a_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 2 a_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + a_2 k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 + a_2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 2 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 - 2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 4 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 2 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 4 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 3 k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} + 2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\nF_s5 = \\frac{g \\left(2 a_1 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 2 a_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 3 a_2 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 - 6 a_2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 - 6 a_2 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 + a_2 k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3 w_1^{2} + a_2 k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 + 3 a_2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + a_2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + a_2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 3 a_2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + 2 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 - 3 f_1 k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3 w_1 w_2 - 2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 6 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 2 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 + 3 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1 w_2 - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 2 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 6 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 3 k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3 w_1^{2} w_2 + 3 k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 2 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} - 3 k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1^{2} w_2 + 6 k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} + 2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}}\n% equations of motion\n- \\Lambda_{1} c_{t1} \\partial_x y(\\xi_{1}) \\dot{u} - \\Lambda_{1} c_{t1} \\partial_t y(\\xi_{1}) - \\Lambda_{1} y(\\xi_{1}) k_{t1} - c_1 \\dot{y_1} - c_{t1} r'(\\xi_{1}) \\dot{u} - k_1 y_1 - k_{t1} r(\\xi_{1}) + m_{t1} \\ddot{y_{t1}} + y_{t1} \\left(k_1 + k_{t1}\\right) + \\dot{y_{t1}} \\left(c_1 + c_{t1}\\right) = 0\n- \\Lambda_{2} c_{t2} \\partial_x y(\\xi_{2}) \\dot{u} - \\Lambda_{2} c_{t2} \\partial_t y(\\xi_{2}) - \\Lambda_{2} y(\\xi_{2}) k_{t2} + c_2 \\dot{\\theta_1} w_1 - c_2 \\dot{y_1} - c_{t2} r'(\\xi_{2}) \\dot{u} + k_2 \\theta_1 w_1 - k_2 y_1 - k_{t2} r(\\xi_{2}) + m_{t2} \\ddot{y_{t2}} + y_{t2} \\left(k_2 + k_{t2}\\right) + \\dot{y_{t2}} \\left(c_2 + c_{t2}\\right) = 0\n- \\Lambda_{3} c_{t3} \\partial_x y(\\xi_{3}) \\dot{u} - \\Lambda_{3} c_{t3} \\partial_t y(\\xi_{3}) - \\Lambda_{3} y(\\xi_{3}) k_{t3} + c_3 f_1 \\dot{\\theta_1} - c_3 \\dot{\\theta_2} \\left(s_3 - w_2\\right) - c_3 \\dot{y_1} - c_{t3} r'(\\xi_{3}) \\dot{u} + f_1 k_3 \\theta_1 - k_3 \\theta_2 \\left(s_3 - w_2\\right) - k_3 y_1 - k_{t3} r(\\xi_{3}) + m_{t3} \\ddot{y_{t3}} + y_{t3} \\left(k_3 + k_{t3}\\right) + \\dot{y_{t3}} \\left(c_3 + c_{t3}\\right) = 0\n- \\Lambda_{4} c_{t3} \\partial_x y(\\xi_{4}) \\dot{u} - \\Lambda_{4} c_{t3} \\partial_t y(\\xi_{4}) - \\Lambda_{4} y(\\xi_{4}) k_{t3} + c_3 f_1 \\dot{\\theta_1} + c_3 \\dot{\\theta_2} w_2 - c_3 \\dot{y_1} - c_{t3} r'(\\xi_{4}) \\dot{u} + f_1 k_3 \\theta_1 + k_3 \\theta_2 w_2 - k_3 y_1 - k_{t3} r(\\xi_{4}) + m_{t3} \\ddot{y_{t4}} + y_{t4} \\left(k_3 + k_{t3}\\right) + \\dot{y_{t4}} \\left(c_3 + c_{t3}\\right) = 0\n- \\Lambda_{5} c_{t3} \\partial_x y(\\xi_{5}) \\dot{u} - \\Lambda_{5} c_{t3} \\partial_t y(\\xi_{5}) - \\Lambda_{5} y(\\xi_{5}) k_{t3} + c_3 f_1 \\dot{\\theta_1} + c_3 \\dot{\\theta_2} \\left(s_3 + w_2\\right) - c_3 \\dot{y_1} - c_{t3} r'(\\xi_{5}) \\dot{u} + f_1 k_3 \\theta_1 + k_3 \\theta_2 \\left(s_3 + w_2\\right) - k_3 y_1 - k_{t3} r(\\xi_{5}) + m_{t3} \\ddot{y_{t5}} + y_{t5} \\left(k_3 + k_{t3}\\right) + \\dot{y_{t5}} \\left(c_3 + c_{t3}\\right) = 0\n- a_2 m_{a2} \\ddot{\\theta_2} - c_1 \\dot{y_{t1}} - c_2 \\dot{y_{t2}} - 3 c_3 \\dot{\\theta_2} w_2 - c_3 \\dot{y_{t3}} - c_3 \\dot{y_{t4}} - c_3 \\dot{y_{t5}} - k_1 y_{t1} - k_2 y_{t2} - 3 k_3 \\theta_2 w_2 - k_3 y_{t3} - k_3 y_{t4} - k_3 y_{t5} + \\theta_1 \\left(- 3 f_1 k_3 - k_2 w_1\\right) + \\ddot{\\theta_1} \\left(- a_1 m_{a1} - f_1 m_{a2}\\right) + \\dot{\\theta_1} \\left(- c_2 w_1 - 3 c_3 f_1\\right) + y_1 \\left(k_1 + k_2 + 3 k_3\\right) + \\ddot{y_1} \\left(m_{a1} + m_{a2}\\right) + \\dot{y_1} \\left(c_1 + c_2 + 3 c_3\\right) = 0\na_2 f_1 m_{a2} \\ddot{\\theta_2} + c_2 w_1 \\dot{y_{t2}} + 3 c_3 f_1 \\dot{\\theta_2} w_2 + c_3 f_1 \\dot{y_{t3}} + c_3 f_1 \\dot{y_{t4}} + c_3 f_1 \\dot{y_{t5}} + 3 f_1 k_3 \\theta_2 w_2 + f_1 k_3 y_{t3} + f_1 k_3 y_{t4} + f_1 k_3 y_{t5} + k_2 w_1 y_{t2} + \\theta_1 \\left(3 f_1^{2} k_3 + k_2 w_1^{2}\\right) + \\ddot{\\theta_1} \\left(J_1 + a_1^{2} m_{a1} + f_1^{2} m_{a2}\\right) + \\dot{\\theta_1} \\left(c_2 w_1^{2} + 3 c_3 f_1^{2}\\right) + y_1 \\left(- 3 f_1 k_3 - k_2 w_1\\right) + \\ddot{y_1} \\left(- a_1 m_{a1} - f_1 m_{a2}\\right) + \\dot{y_1} \\left(- c_2 w_1 - 3 c_3 f_1\\right) = 0\na_2 f_1 m_{a2} \\ddot{\\theta_1} - a_2 m_{a2} \\ddot{y_1} + 3 c_3 f_1 \\dot{\\theta_1} w_2 + c_3 \\dot{\\theta_2} \\left(2 s_3^{2} + 3 w_2^{2}\\right) - 3 c_3 w_2 \\dot{y_1} + c_3 w_2 \\dot{y_{t4}} - c_3 \\dot{y_{t3}} \\left(s_3 - w_2\\right) + c_3 \\dot{y_{t5}} \\left(s_3 + w_2\\right) + 3 f_1 k_3 \\theta_1 w_2 + k_3 \\theta_2 \\left(2 s_3^{2} + 3 w_2^{2}\\right) - 3 k_3 w_2 y_1 + k_3 w_2 y_{t4} - k_3 y_{t3} \\left(s_3 - w_2\\right) + k_3 y_{t5} \\left(s_3 + w_2\\right) + \\ddot{\\theta_2} \\left(J_2 + a_2^{2} m_{a2}\\right) = 0\nF_{s2} \\Lambda_{2} \\phi_{i}(\\xi_{2}) + \\Lambda_{1}^{2} c_{t1} \\phi_{i}(\\xi_{1}) \\partial_x y(\\xi_{1}) \\dot{u} + \\Lambda_{1}^{2} c_{t1} \\phi_{i}(\\xi_{1}) \\partial_t y(\\xi_{1}) + \\Lambda_{1}^{2} y(\\xi_{1}) k_{t1} \\phi_{i}(\\xi_{1}) + \\Lambda_{1} c_{t1} r'(\\xi_{1}) \\phi_{i}(\\xi_{1}) \\dot{u} - \\Lambda_{1} c_{t1} \\phi_{i}(\\xi_{1}) \\dot{y_{t1}} + \\Lambda_{1} k_{t1} \\phi_{i}(\\xi_{1}) r(\\xi_{1}) - \\Lambda_{1} k_{t1} \\phi_{i}(\\xi_{1}) y_{t1} + \\frac{\\Lambda_{1} \\phi_{i}(\\xi_{1}) \\left(- 6 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} - 6 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 2 a_1 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a1} s_3^{2} w_1 - 3 a_1 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a1} w_1 w_2^{2} - 2 a_1 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a1} w_1 w_2^{2} + 3 a_2 f_1 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1 w_2 + 3 a_2 f_1 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1 w_2 - 3 a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 - 3 a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t1} s_3^{2} + 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} + 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t1} s_3^{2} + 6 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t1} s_3^{2} - 2 f_1 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1 w_2^{2} - 6 f_1 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3^{2} w_1 - 6 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 - 2 f_1 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1 w_2^{2} - 12 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t1} s_3^{2} w_1 + 2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a1} w_1^{2} w_2^{2} + 2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2^{2} + 2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t1} w_1^{2} w_2^{2} + 6 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3^{2} w_1^{2} + 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a1} w_1^{2} w_2^{2} + 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2^{2} + 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t1} w_1^{2} w_2^{2} + 6 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}} + \\Lambda_{2}^{2} c_{t2} \\phi_{i}(\\xi_{2}) \\partial_x y(\\xi_{2}) \\dot{u} + \\Lambda_{2}^{2} c_{t2} \\phi_{i}(\\xi_{2}) \\partial_t y(\\xi_{2}) + \\Lambda_{2}^{2} y(\\xi_{2}) k_{t2} \\phi_{i}(\\xi_{2}) + \\Lambda_{2} c_{t2} r'(\\xi_{2}) \\phi_{i}(\\xi_{2}) \\dot{u} - \\Lambda_{2} c_{t2} \\phi_{i}(\\xi_{2}) \\dot{y_{t2}} + \\Lambda_{2} k_{t2} \\phi_{i}(\\xi_{2}) r(\\xi_{2}) - \\Lambda_{2} k_{t2} \\phi_{i}(\\xi_{2}) y_{t2} + \\Lambda_{3}^{2} c_{t3} \\phi_{i}(\\xi_{3}) \\partial_x y(\\xi_{3}) \\dot{u} + \\Lambda_{3}^{2} c_{t3} \\phi_{i}(\\xi_{3}) \\partial_t y(\\xi_{3}) + \\Lambda_{3}^{2} y(\\xi_{3}) k_{t3} \\phi_{i}(\\xi_{3}) + \\Lambda_{3} c_{t3} r'(\\xi_{3}) \\phi_{i}(\\xi_{3}) \\dot{u} - \\Lambda_{3} c_{t3} \\phi_{i}(\\xi_{3}) \\dot{y_{t3}} + \\Lambda_{3} k_{t3} \\phi_{i}(\\xi_{3}) r(\\xi_{3}) - \\Lambda_{3} k_{t3} \\phi_{i}(\\xi_{3}) y_{t3} + \\frac{\\Lambda_{3} \\phi_{i}(\\xi_{3}) \\left(2 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 3 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 2 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 - 3 a_2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 + 6 a_2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 + 6 a_2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 - a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3 w_1^{2} + a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 - 3 a_2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} - a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 - 3 a_2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + 2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 3 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3 w_1 w_2 - 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 6 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1 w_2 - 12 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 3 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 6 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 12 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3 w_1^{2} w_2 + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1^{2} w_2 + 6 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} + 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 6 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}} + \\Lambda_{4}^{2} c_{t3} \\phi_{i}(\\xi_{4}) \\partial_x y(\\xi_{4}) \\dot{u} + \\Lambda_{4}^{2} c_{t3} \\phi_{i}(\\xi_{4}) \\partial_t y(\\xi_{4}) + \\Lambda_{4}^{2} y(\\xi_{4}) k_{t3} \\phi_{i}(\\xi_{4}) + \\Lambda_{4} c_{t3} r'(\\xi_{4}) \\phi_{i}(\\xi_{4}) \\dot{u} - \\Lambda_{4} c_{t3} \\phi_{i}(\\xi_{4}) \\dot{y_{t4}} + \\Lambda_{4} k_{t3} \\phi_{i}(\\xi_{4}) r(\\xi_{4}) - \\Lambda_{4} k_{t3} \\phi_{i}(\\xi_{4}) y_{t4} + \\frac{\\Lambda_{4} \\phi_{i}(\\xi_{4}) \\left(2 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} + 2 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} + 2 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 2 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 2 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 + a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} + 6 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 - 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 4 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 - 12 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 - 4 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 - 12 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} + 6 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} + 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} + 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} + 6 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}} + \\Lambda_{5}^{2} c_{t3} \\phi_{i}(\\xi_{5}) \\partial_x y(\\xi_{5}) \\dot{u} + \\Lambda_{5}^{2} c_{t3} \\phi_{i}(\\xi_{5}) \\partial_t y(\\xi_{5}) + \\Lambda_{5}^{2} y(\\xi_{5}) k_{t3} \\phi_{i}(\\xi_{5}) + \\Lambda_{5} c_{t3} r'(\\xi_{5}) \\phi_{i}(\\xi_{5}) \\dot{u} - \\Lambda_{5} c_{t3} \\phi_{i}(\\xi_{5}) \\dot{y_{t5}} + \\Lambda_{5} k_{t3} \\phi_{i}(\\xi_{5}) r(\\xi_{5}) - \\Lambda_{5} k_{t3} \\phi_{i}(\\xi_{5}) y_{t5} + \\frac{\\Lambda_{5} \\phi_{i}(\\xi_{5}) \\left(2 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 + 2 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} - 3 a_1 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_2 - 2 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 2 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 a_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 + 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 + 3 a_2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 - 6 a_2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 - 6 a_2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 + a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} s_3 w_1^{2} + a_2 g k_1 k_2 k_3 k_{t1} k_{t2} m_{a2} w_1^{2} w_2 + 3 a_2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + a_2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{a2} w_1^{2} w_2 + 3 a_2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} + 2 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_1 k_2 k_3 k_{t1} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_1 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} - 3 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_2 + 6 f_1^{2} g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} + 2 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3^{2} w_1 - 3 f_1 g k_1 k_2 k_3 k_{t1} k_{t3} m_{t2} s_3 w_1 w_2 - 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 6 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 2 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1 + 3 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1 w_2 - 12 f_1 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1 - 2 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1 + 3 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1 w_2 - 4 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1 + 6 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1 w_2 - 12 f_1 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1 + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} s_3 w_1^{2} w_2 + 3 g k_1 k_2 k_3 k_{t1} k_{t2} m_{t3} w_1^{2} w_2^{2} + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 2 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3^{2} w_1^{2} - 3 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t1} s_3 w_1^{2} w_2 + 6 g k_1 k_2 k_3 k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 2 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2} + 3 g k_1 k_2 k_{t1} k_{t2} k_{t3} m_{t3} w_1^{2} w_2^{2} + 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3^{2} w_1^{2} - 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a1} s_3 w_1^{2} w_2 + 2 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3^{2} w_1^{2} - 3 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{a2} s_3 w_1^{2} w_2 + 6 g k_2 k_3 k_{t1} k_{t2} k_{t3} m_{t3} s_3^{2} w_1^{2}\\right)}{6 f_1^{2} k_1 k_2 k_3 k_{t1} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_1 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} + 6 f_1^{2} k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} - 12 f_1 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1 - 12 f_1 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1 + 2 k_1 k_2 k_3 k_{t1} k_{t2} s_3^{2} w_1^{2} + 3 k_1 k_2 k_3 k_{t1} k_{t2} w_1^{2} w_2^{2} + 6 k_1 k_2 k_3 k_{t2} k_{t3} s_3^{2} w_1^{2} + 2 k_1 k_2 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2} + 3 k_1 k_2 k_{t1} k_{t2} k_{t3} w_1^{2} w_2^{2} + 6 k_2 k_3 k_{t1} k_{t2} k_{t3} s_3^{2} w_1^{2}} + c_{i} \\dot{q_{i}} + \\omega_{i}^2 q_{i} + \\ddot{q_{i}} = 0"


def state_names(n_modes):
    """Names of the state vector's entries for n modes (order of eq. A.1)."""
    positions = list(VEHICLE_DOFS) + [f"q_{j}" for j in range(1, n_modes + 1)]
    return tuple(positions + [f"{name}_dot" for name in positions])


#: layout of the bridge array (see the module docstring)
HEADER = 4
#: per contact: (index in VEHICLE_DOFS of the mass on the tyre, tyre stiffness, tyre
#: damping) as parameter names, or (-1, "", "") for a direct contact
TYRE_PARAMETERS = ((0, "k_t1", "c_t1"), (1, "k_t2", "c_t2"), (2, "k_t3", "c_t3"), (3, "k_t3", "c_t3"), (4, "k_t3", "c_t3"), )


def surface_matrices(params):
    """(M, C, K, B, D, E) of the vehicle on a given surface W_k(t) under its contacts, every
    tyre on the road, DOFs from static equilibrium: M p'' + C p' + K p = B W + D W' + E W''
    (M, C, K: N_VEHICLE square; B, D, E: N_VEHICLE x N_CONTACTS; SI units). From a measured
    response, the surface under the contacts (the contact-point response) follows."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a1 = params[3]
    J1 = params[4]
    m_a2 = params[5]
    J2 = params[6]
    m_t1 = params[7]
    m_t2 = params[8]
    m_t3 = params[9]
    w1 = params[10]
    a1 = params[11]
    f1 = params[12]
    a2 = params[13]
    w2 = params[14]
    s3 = params[15]
    k1 = params[16]
    k2 = params[17]
    k3 = params[18]
    c1 = params[19]
    c2 = params[20]
    c3 = params[21]
    k_t1 = params[22]
    k_t2 = params[23]
    k_t3 = params[24]
    c_t1 = params[25]
    c_t2 = params[26]
    c_t3 = params[27]
    g = params[28]
    out = []
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    matrix[0, 0] = m_t1
    matrix[1, 1] = m_t2
    matrix[2, 2] = m_t3
    matrix[3, 3] = m_t3
    matrix[4, 4] = m_t3
    matrix[5, 5] = m_a1 + m_a2
    matrix[5, 6] = -a1*m_a1 - f1*m_a2
    matrix[5, 7] = -a2*m_a2
    matrix[6, 5] = -a1*m_a1 - f1*m_a2
    matrix[6, 6] = J1 + a1**2*m_a1 + f1**2*m_a2
    matrix[6, 7] = a2*f1*m_a2
    matrix[7, 5] = -a2*m_a2
    matrix[7, 6] = a2*f1*m_a2
    matrix[7, 7] = J2 + a2**2*m_a2
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    matrix[0, 0] = c1 + c_t1
    matrix[0, 5] = -c1
    matrix[1, 1] = c2 + c_t2
    matrix[1, 5] = -c2
    matrix[1, 6] = c2*w1
    matrix[2, 2] = c3 + c_t3
    matrix[2, 5] = -c3
    matrix[2, 6] = c3*f1
    matrix[2, 7] = (1/2)*c3*(-2*s3 + 2*w2)
    matrix[3, 3] = c3 + c_t3
    matrix[3, 5] = -c3
    matrix[3, 6] = c3*f1
    matrix[3, 7] = c3*w2
    matrix[4, 4] = c3 + c_t3
    matrix[4, 5] = -c3
    matrix[4, 6] = c3*f1
    matrix[4, 7] = (1/2)*c3*(2*s3 + 2*w2)
    matrix[5, 0] = -c1
    matrix[5, 1] = -c2
    matrix[5, 2] = -c3
    matrix[5, 3] = -c3
    matrix[5, 4] = -c3
    matrix[5, 5] = c1 + c2 + 3*c3
    matrix[5, 6] = -c2*w1 - 3*c3*f1
    matrix[5, 7] = -c3*w2 + (1/2)*c3*(-2*s3 - 2*w2) + (1/2)*c3*(2*s3 - 2*w2)
    matrix[6, 1] = c2*w1
    matrix[6, 2] = c3*f1
    matrix[6, 3] = c3*f1
    matrix[6, 4] = c3*f1
    matrix[6, 5] = -c2*w1 - 3*c3*f1
    matrix[6, 6] = c2*w1**2 + 3*c3*f1**2
    matrix[6, 7] = c3*f1*w2 - c3*f1*(-s3 - w2) - c3*f1*(s3 - w2)
    matrix[7, 2] = -1/2*c3*(2*s3 - 2*w2)
    matrix[7, 3] = c3*w2
    matrix[7, 4] = -1/2*c3*(-2*s3 - 2*w2)
    matrix[7, 5] = -c3*w2 + (1/2)*c3*(-2*s3 - 2*w2) + (1/2)*c3*(2*s3 - 2*w2)
    matrix[7, 6] = c3*f1*w2 - 1/2*c3*f1*(-2*s3 - 2*w2) - 1/2*c3*f1*(2*s3 - 2*w2)
    matrix[7, 7] = c3*w2**2 + (1/2)*c3*(-2*s3 - 2*w2)*(-s3 - w2) + (1/2)*c3*(s3 - w2)*(2*s3 - 2*w2)
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_VEHICLE))
    matrix[0, 0] = k1 + k_t1
    matrix[0, 5] = -k1
    matrix[1, 1] = k2 + k_t2
    matrix[1, 5] = -k2
    matrix[1, 6] = k2*w1
    matrix[2, 2] = k3 + k_t3
    matrix[2, 5] = -k3
    matrix[2, 6] = f1*k3
    matrix[2, 7] = (1/2)*k3*(-2*s3 + 2*w2)
    matrix[3, 3] = k3 + k_t3
    matrix[3, 5] = -k3
    matrix[3, 6] = f1*k3
    matrix[3, 7] = k3*w2
    matrix[4, 4] = k3 + k_t3
    matrix[4, 5] = -k3
    matrix[4, 6] = f1*k3
    matrix[4, 7] = (1/2)*k3*(2*s3 + 2*w2)
    matrix[5, 0] = -k1
    matrix[5, 1] = -k2
    matrix[5, 2] = -k3
    matrix[5, 3] = -k3
    matrix[5, 4] = -k3
    matrix[5, 5] = k1 + k2 + 3*k3
    matrix[5, 6] = -3*f1*k3 - k2*w1
    matrix[5, 7] = -k3*w2 + (1/2)*k3*(-2*s3 - 2*w2) + (1/2)*k3*(2*s3 - 2*w2)
    matrix[6, 1] = k2*w1
    matrix[6, 2] = f1*k3
    matrix[6, 3] = f1*k3
    matrix[6, 4] = f1*k3
    matrix[6, 5] = -3*f1*k3 - k2*w1
    matrix[6, 6] = 3*f1**2*k3 + k2*w1**2
    matrix[6, 7] = f1*k3*w2 - f1*k3*(-s3 - w2) - f1*k3*(s3 - w2)
    matrix[7, 2] = -1/2*k3*(2*s3 - 2*w2)
    matrix[7, 3] = k3*w2
    matrix[7, 4] = -1/2*k3*(-2*s3 - 2*w2)
    matrix[7, 5] = -k3*w2 + (1/2)*k3*(-2*s3 - 2*w2) + (1/2)*k3*(2*s3 - 2*w2)
    matrix[7, 6] = f1*k3*w2 - 1/2*f1*k3*(-2*s3 - 2*w2) - 1/2*f1*k3*(2*s3 - 2*w2)
    matrix[7, 7] = k3*w2**2 + (1/2)*k3*(-2*s3 - 2*w2)*(-s3 - w2) + (1/2)*k3*(s3 - w2)*(2*s3 - 2*w2)
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_CONTACTS))
    matrix[0, 0] = k_t1
    matrix[1, 1] = k_t2
    matrix[2, 2] = k_t3
    matrix[3, 3] = k_t3
    matrix[4, 4] = k_t3
    out.append(matrix)
    matrix = numpy.zeros((N_VEHICLE, N_CONTACTS))
    matrix[0, 0] = c_t1
    matrix[1, 1] = c_t2
    matrix[2, 2] = c_t3
    matrix[3, 3] = c_t3
    matrix[4, 4] = c_t3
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
    m_a1 = params[3]
    J1 = params[4]
    m_a2 = params[5]
    J2 = params[6]
    m_t1 = params[7]
    m_t2 = params[8]
    m_t3 = params[9]
    w1 = params[10]
    a1 = params[11]
    f1 = params[12]
    a2 = params[13]
    w2 = params[14]
    s3 = params[15]
    k1 = params[16]
    k2 = params[17]
    k3 = params[18]
    c1 = params[19]
    c2 = params[20]
    c3 = params[21]
    k_t1 = params[22]
    k_t2 = params[23]
    k_t3 = params[24]
    c_t1 = params[25]
    c_t2 = params[26]
    c_t3 = params[27]
    g = params[28]
    M[0, 0] = m_t1
    M[1, 1] = m_t2
    M[2, 2] = m_t3
    M[3, 3] = m_t3
    M[4, 4] = m_t3
    M[5, 5] = m_a1 + m_a2
    M[5, 6] = -a1*m_a1 - f1*m_a2
    M[5, 7] = -a2*m_a2
    M[6, 5] = -a1*m_a1 - f1*m_a2
    M[6, 6] = J1 + a1**2*m_a1 + f1**2*m_a2
    M[6, 7] = a2*f1*m_a2
    M[7, 5] = -a2*m_a2
    M[7, 6] = a2*f1*m_a2
    M[7, 7] = J2 + a2**2*m_a2
    return M




@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _constants(params):
    """The parameters and the terms of the parameters alone, computed once per run: a tuple
    the stages read from registers (a stage never reloads or recomputes them), of the
    terms the stages name (not the intermediates shared among the constants alone)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a1 = params[3]
    J1 = params[4]
    m_a2 = params[5]
    J2 = params[6]
    m_t1 = params[7]
    m_t2 = params[8]
    m_t3 = params[9]
    w1 = params[10]
    a1 = params[11]
    f1 = params[12]
    a2 = params[13]
    w2 = params[14]
    s3 = params[15]
    k1 = params[16]
    k2 = params[17]
    k3 = params[18]
    c1 = params[19]
    c2 = params[20]
    c3 = params[21]
    k_t1 = params[22]
    k_t2 = params[23]
    k_t3 = params[24]
    c_t1 = params[25]
    c_t2 = params[26]
    c_t3 = params[27]
    g = params[28]

    term_shared_0 = s3**2
    term_shared_1 = k3*term_shared_0
    term_shared_2 = k_t3*term_shared_1
    term_shared_3 = k1*k2
    term_shared_4 = term_shared_2*term_shared_3
    term_shared_5 = f1*w1
    term_shared_6 = 12*term_shared_5
    term_shared_7 = term_shared_4*term_shared_6
    term_shared_8 = k_t2*term_shared_7
    term_shared_9 = k_t1*k_t2
    term_shared_10 = k2*term_shared_2
    term_shared_11 = term_shared_10*term_shared_6
    term_shared_12 = term_shared_11*term_shared_9
    term_shared_13 = 6*term_shared_2
    term_shared_14 = f1**2
    term_shared_15 = k1*k2*k_t1
    term_shared_16 = term_shared_14*term_shared_15
    term_shared_17 = term_shared_13*term_shared_16
    term_shared_18 = k1*term_shared_14
    term_shared_19 = k2*term_shared_13
    term_shared_20 = k_t2*term_shared_19
    term_shared_21 = term_shared_18*term_shared_20
    term_shared_22 = term_shared_13*term_shared_18
    term_shared_23 = term_shared_22*term_shared_9
    term_shared_24 = k_t1*term_shared_20
    term_shared_25 = term_shared_14*term_shared_24
    term_shared_26 = w1**2
    term_shared_27 = term_shared_15*term_shared_26
    term_shared_28 = k_t2*term_shared_27
    term_shared_29 = 2*term_shared_1
    term_shared_30 = term_shared_28*term_shared_29
    term_shared_31 = 3*w2**2
    term_shared_32 = k3*term_shared_31
    term_shared_33 = term_shared_28*term_shared_32
    term_shared_34 = k1*term_shared_26
    term_shared_35 = term_shared_20*term_shared_34
    term_shared_36 = k_t3*term_shared_28
    term_shared_37 = 2*term_shared_0
    term_shared_38 = term_shared_36*term_shared_37
    term_shared_39 = term_shared_31*term_shared_36
    term_shared_40 = term_shared_24*term_shared_26
    term_shared_41 = 1.0/(-term_shared_12 + term_shared_17 + term_shared_21 + term_shared_23 + term_shared_25 + term_shared_30 + term_shared_33 + term_shared_35 + term_shared_38 + term_shared_39 + term_shared_40 - term_shared_8)
    term_shared_42 = g*k_t2
    term_shared_43 = a2*m_a2
    term_shared_44 = term_shared_43*w2
    term_shared_45 = k3*term_shared_44
    term_shared_46 = term_shared_15*term_shared_5
    term_shared_47 = 3*term_shared_46
    term_shared_48 = term_shared_45*term_shared_47
    term_shared_49 = k_t3*term_shared_44
    term_shared_50 = term_shared_47*term_shared_49
    term_shared_51 = g*term_shared_15
    term_shared_52 = a1*m_a1
    term_shared_53 = f1*term_shared_52
    term_shared_54 = term_shared_13*term_shared_53
    term_shared_55 = k_t1*term_shared_42
    term_shared_56 = k1*term_shared_55
    term_shared_57 = term_shared_52*w1
    term_shared_58 = term_shared_15*term_shared_57
    term_shared_59 = term_shared_29*term_shared_58
    term_shared_60 = term_shared_32*term_shared_58
    term_shared_61 = k_t3*term_shared_37
    term_shared_62 = term_shared_58*term_shared_61
    term_shared_63 = k_t3*term_shared_31
    term_shared_64 = term_shared_58*term_shared_63
    term_shared_65 = term_shared_27*term_shared_42
    term_shared_66 = term_shared_45*term_shared_65
    term_shared_67 = term_shared_49*term_shared_65
    term_shared_68 = m_a2*term_shared_29
    term_shared_69 = term_shared_46*term_shared_68
    term_shared_70 = m_a2*term_shared_46
    term_shared_71 = term_shared_32*term_shared_70
    term_shared_72 = 6*m_t3*term_shared_1
    term_shared_73 = term_shared_46*term_shared_72
    term_shared_74 = g*m_t2
    term_shared_75 = term_shared_46*term_shared_74
    term_shared_76 = term_shared_61*term_shared_70
    term_shared_77 = term_shared_63*term_shared_70
    term_shared_78 = term_shared_11*term_shared_55
    term_shared_79 = m_a1*term_shared_14
    term_shared_80 = term_shared_13*term_shared_79
    term_shared_81 = m_t1*term_shared_17
    term_shared_82 = term_shared_22*term_shared_55
    term_shared_83 = k_t1*term_shared_19
    term_shared_84 = m_t1*term_shared_42
    term_shared_85 = term_shared_83*term_shared_84
    term_shared_86 = term_shared_29*term_shared_65
    term_shared_87 = term_shared_32*term_shared_65
    term_shared_88 = term_shared_61*term_shared_65
    term_shared_89 = term_shared_63*term_shared_65
    term_shared_90 = g*term_shared_81 + m_a1*term_shared_86 + m_a1*term_shared_87 + m_a1*term_shared_88 + m_a1*term_shared_89 + m_a2*term_shared_87 + m_a2*term_shared_88 + m_a2*term_shared_89 - m_t1*term_shared_78 + m_t1*term_shared_82 + m_t1*term_shared_86 + m_t1*term_shared_87 + m_t1*term_shared_88 + m_t1*term_shared_89 - term_shared_13*term_shared_75 + term_shared_14*term_shared_85 + term_shared_17*term_shared_74 + term_shared_26*term_shared_85 + term_shared_42*term_shared_48 + term_shared_42*term_shared_50 - term_shared_42*term_shared_59 - term_shared_42*term_shared_60 - term_shared_42*term_shared_62 - term_shared_42*term_shared_64 - term_shared_42*term_shared_69 - term_shared_42*term_shared_71 - term_shared_42*term_shared_73 - term_shared_42*term_shared_76 - term_shared_42*term_shared_77 - term_shared_51*term_shared_54 + term_shared_51*term_shared_80 - term_shared_54*term_shared_56 + term_shared_56*term_shared_80 + term_shared_65*term_shared_68 + term_shared_65*term_shared_72 - 3*term_shared_66 - 3*term_shared_67
    term_shared_91 = 1.0/(m_t2)
    term_shared_92 = term_shared_19*term_shared_53
    term_shared_93 = k1*term_shared_19
    term_shared_94 = f1*m_a1*w1
    term_shared_95 = m_t1*term_shared_5
    term_shared_96 = k_t1*m_t2
    term_shared_97 = term_shared_19*term_shared_79
    term_shared_98 = term_shared_18*term_shared_19
    term_shared_99 = term_shared_19*term_shared_96
    term_shared_100 = m_t2*term_shared_27
    term_shared_101 = term_shared_19*term_shared_34
    term_shared_102 = k_t3*term_shared_100
    term_shared_103 = term_shared_41*term_shared_42*(-k1*term_shared_92 + k1*term_shared_97 - k_t1*term_shared_92 + k_t1*term_shared_97 + m_t1*term_shared_98 + m_t2*term_shared_101 - m_t2*term_shared_7 + m_t2*term_shared_98 + term_shared_100*term_shared_29 + term_shared_100*term_shared_32 + term_shared_102*term_shared_31 + term_shared_102*term_shared_37 - term_shared_11*term_shared_96 + term_shared_14*term_shared_99 + term_shared_22*term_shared_96 + term_shared_26*term_shared_99 - term_shared_48 - term_shared_50 + term_shared_57*term_shared_83 + term_shared_57*term_shared_93 + term_shared_59 + term_shared_60 + term_shared_62 + term_shared_64 + term_shared_69 + term_shared_71 + term_shared_73 + term_shared_76 + term_shared_77 - term_shared_83*term_shared_94 - term_shared_93*term_shared_94 - term_shared_93*term_shared_95)
    term_shared_104 = -f1
    term_shared_105 = s3*term_shared_43
    term_shared_106 = term_shared_105*term_shared_65
    term_shared_107 = k3*term_shared_106
    term_shared_108 = k_t3*term_shared_106
    term_shared_109 = g*term_shared_16
    term_shared_110 = 3*k3
    term_shared_111 = k_t3*term_shared_110
    term_shared_112 = term_shared_105*term_shared_111
    term_shared_113 = term_shared_109*term_shared_112
    term_shared_114 = k2*term_shared_42
    term_shared_115 = term_shared_112*term_shared_18
    term_shared_116 = term_shared_114*term_shared_115
    term_shared_117 = term_shared_115*term_shared_55
    term_shared_118 = k2*term_shared_55
    term_shared_119 = term_shared_118*term_shared_14
    term_shared_120 = term_shared_112*term_shared_119
    term_shared_121 = term_shared_114*term_shared_34
    term_shared_122 = term_shared_112*term_shared_121
    term_shared_123 = term_shared_118*term_shared_26
    term_shared_124 = term_shared_112*term_shared_123
    term_shared_125 = s3*w2
    term_shared_126 = m_t3*term_shared_110*term_shared_125*term_shared_65
    term_shared_127 = m_a2*w2
    term_shared_128 = s3*term_shared_127
    term_shared_129 = term_shared_111*term_shared_128
    term_shared_130 = term_shared_109*term_shared_129
    term_shared_131 = term_shared_129*term_shared_18
    term_shared_132 = term_shared_114*term_shared_131
    term_shared_133 = term_shared_131*term_shared_55
    term_shared_134 = term_shared_119*term_shared_129
    term_shared_135 = term_shared_111*term_shared_125
    term_shared_136 = m_a1*term_shared_135
    term_shared_137 = term_shared_121*term_shared_136
    term_shared_138 = term_shared_121*term_shared_129
    term_shared_139 = k2*term_shared_34*term_shared_84
    term_shared_140 = term_shared_135*term_shared_139
    term_shared_141 = term_shared_123*term_shared_136
    term_shared_142 = term_shared_123*term_shared_129
    term_shared_143 = term_shared_3*term_shared_42
    term_shared_144 = k3*k_t3
    term_shared_145 = 6*term_shared_144*term_shared_5
    term_shared_146 = term_shared_128*term_shared_145
    term_shared_147 = term_shared_143*term_shared_146
    term_shared_148 = term_shared_118*term_shared_146
    term_shared_149 = term_shared_135*term_shared_57
    term_shared_150 = term_shared_143*term_shared_149
    term_shared_151 = term_shared_118*term_shared_149
    term_shared_152 = term_shared_135*term_shared_143
    term_shared_153 = term_shared_152*term_shared_94
    term_shared_154 = term_shared_152*term_shared_95
    term_shared_155 = term_shared_118*term_shared_94
    term_shared_156 = term_shared_135*term_shared_155
    term_shared_157 = term_shared_135*term_shared_53
    term_shared_158 = term_shared_157*term_shared_51
    term_shared_159 = term_shared_152*term_shared_53
    term_shared_160 = term_shared_157*term_shared_56
    term_shared_161 = term_shared_118*term_shared_157
    term_shared_162 = term_shared_125*term_shared_144*term_shared_47*term_shared_74
    term_shared_163 = term_shared_105*term_shared_145
    term_shared_164 = term_shared_143*term_shared_163
    term_shared_165 = term_shared_118*term_shared_163
    term_shared_166 = 2*term_shared_53
    term_shared_167 = term_shared_166*term_shared_2
    term_shared_168 = term_shared_4*term_shared_42
    term_shared_169 = term_shared_10*term_shared_55
    term_shared_170 = k_t3*term_shared_29
    term_shared_171 = term_shared_170*term_shared_57
    term_shared_172 = term_shared_143*term_shared_170
    term_shared_173 = 4*m_a2*term_shared_5
    term_shared_174 = m_t3*term_shared_42
    term_shared_175 = k_t3*term_shared_68
    term_shared_176 = m_t3*term_shared_17
    term_shared_177 = term_shared_175*term_shared_18
    term_shared_178 = term_shared_118*term_shared_175
    term_shared_179 = term_shared_174*term_shared_83
    term_shared_180 = m_a1*term_shared_170
    term_shared_181 = g*term_shared_176 - m_t3*term_shared_78 + m_t3*term_shared_82 + m_t3*term_shared_87 + m_t3*term_shared_88 + m_t3*term_shared_89 + term_shared_101*term_shared_174 + term_shared_109*term_shared_175 + term_shared_114*term_shared_177 - term_shared_118*term_shared_171 + term_shared_121*term_shared_175 + term_shared_121*term_shared_180 + term_shared_123*term_shared_180 + term_shared_139*term_shared_170 + term_shared_14*term_shared_178 + term_shared_14*term_shared_179 - term_shared_143*term_shared_171 - term_shared_155*term_shared_170 + term_shared_166*term_shared_168 + term_shared_166*term_shared_169 + term_shared_167*term_shared_51 + term_shared_167*term_shared_56 - term_shared_168*term_shared_173 - term_shared_169*term_shared_173 + term_shared_170*term_shared_75 - term_shared_172*term_shared_94 - term_shared_172*term_shared_95 - term_shared_174*term_shared_7 + term_shared_174*term_shared_98 + term_shared_177*term_shared_55 + term_shared_178*term_shared_26 + term_shared_179*term_shared_26 + term_shared_66 + term_shared_67
    term_shared_182 = -term_shared_107 - term_shared_108 - term_shared_113 - term_shared_116 - term_shared_117 - term_shared_120 - term_shared_122 - term_shared_124 - term_shared_126 + term_shared_130 + term_shared_132 + term_shared_133 + term_shared_134 + term_shared_137 + term_shared_138 + term_shared_140 + term_shared_141 + term_shared_142 - term_shared_147 - term_shared_148 - term_shared_150 - term_shared_151 - term_shared_153 - term_shared_154 - term_shared_156 + term_shared_158 + term_shared_159 + term_shared_160 + term_shared_161 + term_shared_162 + term_shared_164 + term_shared_165 + term_shared_181
    term_shared_183 = 1.0/(-m_t3*term_shared_12 + m_t3*term_shared_21 + m_t3*term_shared_23 + m_t3*term_shared_25 + m_t3*term_shared_30 + m_t3*term_shared_33 + m_t3*term_shared_35 + m_t3*term_shared_38 + m_t3*term_shared_39 + m_t3*term_shared_40 - m_t3*term_shared_8 + term_shared_176)
    term_shared_184 = term_shared_107 + term_shared_108 + term_shared_113 + term_shared_116 + term_shared_117 + term_shared_120 + term_shared_122 + term_shared_124 + term_shared_126 - term_shared_130 - term_shared_132 - term_shared_133 - term_shared_134 - term_shared_137 - term_shared_138 - term_shared_140 - term_shared_141 - term_shared_142 + term_shared_147 + term_shared_148 + term_shared_150 + term_shared_151 + term_shared_153 + term_shared_154 + term_shared_156 - term_shared_158 - term_shared_159 - term_shared_160 - term_shared_161 - term_shared_162 - term_shared_164 - term_shared_165 + term_shared_181
    term_shared_185 = J1*J2
    term_shared_186 = a2**2
    term_shared_187 = m_a2*term_shared_186
    term_shared_188 = J1*term_shared_187
    term_shared_189 = a1**2*m_a1
    term_shared_190 = J2*term_shared_189
    term_shared_191 = J2*m_a2
    term_shared_192 = term_shared_14*term_shared_191
    term_shared_193 = 1.0/(m_a1*term_shared_185 + m_a1*term_shared_188 + m_a1*term_shared_192 + m_a2*term_shared_185 + m_a2*term_shared_190 - term_shared_166*term_shared_191)
    term_shared_194 = term_shared_185 + term_shared_187*term_shared_189 + term_shared_188 + term_shared_190 + term_shared_192
    term_shared_195 = J2 + term_shared_187 - term_shared_44
    term_shared_196 = -term_shared_195
    term_shared_197 = J1 + term_shared_189 - term_shared_53
    term_shared_198 = term_shared_193*term_shared_197
    term_shared_199 = a2*m_a2*s3 - term_shared_195
    term_shared_200 = term_shared_105 + term_shared_195
    term_shared_201 = J2*term_shared_52 + f1*term_shared_191 + term_shared_187*term_shared_52
    term_shared_202 = m_a1*term_shared_193*(a1 + term_shared_104)
    term_shared_203 = J1*w2
    term_shared_204 = m_a1*term_shared_203
    term_shared_205 = m_a2*term_shared_203
    term_shared_206 = J1*term_shared_43
    term_shared_207 = term_shared_127*term_shared_189
    term_shared_208 = term_shared_127*term_shared_79
    term_shared_209 = term_shared_166*term_shared_43
    term_shared_210 = term_shared_127*term_shared_166
    term_shared_211 = term_shared_189*term_shared_43
    term_shared_212 = term_shared_43*term_shared_79
    term_shared_213 = term_shared_204 + term_shared_205 - term_shared_206 + term_shared_207 + term_shared_208 + term_shared_209 - term_shared_210 - term_shared_211 - term_shared_212
    term_shared_214 = J1*s3
    term_shared_215 = m_a2*s3
    term_shared_216 = m_a1*term_shared_214 + m_a2*term_shared_214 - term_shared_166*term_shared_215 + term_shared_189*term_shared_215 + term_shared_215*term_shared_79
    term_const_0 = 1.0/(m_t1)
    term_const_1 = -k_t1
    term_const_2 = -c_t1
    term_const_3 = term_shared_41*term_shared_90
    term_const_4 = -term_shared_90/(-m_t1*term_shared_12 + m_t1*term_shared_21 + m_t1*term_shared_23 + m_t1*term_shared_25 + m_t1*term_shared_30 + m_t1*term_shared_33 + m_t1*term_shared_35 + m_t1*term_shared_38 + m_t1*term_shared_39 + m_t1*term_shared_40 - m_t1*term_shared_8 + term_shared_81)
    term_const_5 = -w1
    term_const_6 = term_shared_91
    term_const_7 = -k_t2
    term_const_8 = -c_t2
    term_const_9 = term_shared_103
    term_const_10 = -term_shared_103*term_shared_91
    term_const_11 = term_shared_104
    term_const_12 = -w2
    term_const_13 = 1.0/(m_t3)
    term_const_14 = -k_t3
    term_const_15 = -c_t3
    term_const_16 = term_shared_182*term_shared_41
    term_const_17 = -term_shared_182*term_shared_183
    term_const_18 = term_shared_181*term_shared_41
    term_const_19 = -term_shared_181*term_shared_183
    term_const_20 = -s3
    term_const_21 = term_shared_184*term_shared_41
    term_const_22 = -term_shared_183*term_shared_184
    term_const_23 = term_shared_193*(J2*a1*m_a1*w1 + J2*f1*m_a2*w1 + a1*m_a1*m_a2*term_shared_186*w1 - term_shared_194)
    term_const_24 = -term_shared_193*term_shared_194
    term_const_25 = term_shared_196*term_shared_198
    term_const_26 = term_shared_198*term_shared_199
    term_const_27 = -term_shared_198*term_shared_200
    term_const_28 = term_shared_193*(J2*m_a1*w1 + J2*m_a2*w1 + m_a1*m_a2*term_shared_186*w1 - term_shared_201)
    term_const_29 = -term_shared_193*term_shared_201
    term_const_30 = term_shared_196*term_shared_202
    term_const_31 = term_shared_199*term_shared_202
    term_const_32 = -term_shared_200*term_shared_202
    term_const_33 = term_shared_193*term_shared_213
    term_const_34 = term_shared_193*(term_shared_213 + term_shared_216)
    term_const_35 = -term_shared_193*(-term_shared_204 - term_shared_205 + term_shared_206 - term_shared_207 - term_shared_208 - term_shared_209 + term_shared_210 + term_shared_211 + term_shared_212 + term_shared_216)
    term_const_36 = term_shared_193*term_shared_43*(a1*m_a1*w1 - term_shared_197 - term_shared_94)
    term_const_37 = -term_shared_198*term_shared_43
    lift_term_shared_0 = 1.0/(m_t1)
    lift_term_shared_1 = k_t1*lift_term_shared_0
    lift_term_shared_2 = c_t1*lift_term_shared_0
    lift_term_shared_3 = f1*k1
    lift_term_shared_4 = k2*w1
    lift_term_shared_5 = lift_term_shared_3*lift_term_shared_4
    lift_term_shared_6 = s3**2
    lift_term_shared_7 = k3*lift_term_shared_6
    lift_term_shared_8 = k_t3*lift_term_shared_7
    lift_term_shared_9 = 12*lift_term_shared_8
    lift_term_shared_10 = lift_term_shared_5*lift_term_shared_9
    lift_term_shared_11 = k_t2*lift_term_shared_10
    lift_term_shared_12 = k_t1*k_t2
    lift_term_shared_13 = f1*lift_term_shared_4
    lift_term_shared_14 = lift_term_shared_13*lift_term_shared_9
    lift_term_shared_15 = lift_term_shared_12*lift_term_shared_14
    lift_term_shared_16 = 6*lift_term_shared_8
    lift_term_shared_17 = f1**2
    lift_term_shared_18 = k1*k2*k_t1
    lift_term_shared_19 = lift_term_shared_17*lift_term_shared_18
    lift_term_shared_20 = lift_term_shared_16*lift_term_shared_19
    lift_term_shared_21 = lift_term_shared_20*m_t1
    lift_term_shared_22 = k1*lift_term_shared_17
    lift_term_shared_23 = k2*lift_term_shared_16
    lift_term_shared_24 = k_t2*lift_term_shared_23
    lift_term_shared_25 = lift_term_shared_22*lift_term_shared_24
    lift_term_shared_26 = lift_term_shared_16*lift_term_shared_22
    lift_term_shared_27 = lift_term_shared_12*lift_term_shared_26
    lift_term_shared_28 = k_t1*lift_term_shared_24
    lift_term_shared_29 = lift_term_shared_17*lift_term_shared_28
    lift_term_shared_30 = w1**2
    lift_term_shared_31 = lift_term_shared_18*lift_term_shared_30
    lift_term_shared_32 = k_t2*lift_term_shared_31
    lift_term_shared_33 = 2*lift_term_shared_7
    lift_term_shared_34 = lift_term_shared_32*lift_term_shared_33
    lift_term_shared_35 = w2**2
    lift_term_shared_36 = 3*lift_term_shared_35
    lift_term_shared_37 = k3*lift_term_shared_36
    lift_term_shared_38 = lift_term_shared_32*lift_term_shared_37
    lift_term_shared_39 = k1*lift_term_shared_30
    lift_term_shared_40 = lift_term_shared_24*lift_term_shared_39
    lift_term_shared_41 = k_t3*lift_term_shared_32
    lift_term_shared_42 = 2*lift_term_shared_6
    lift_term_shared_43 = lift_term_shared_41*lift_term_shared_42
    lift_term_shared_44 = lift_term_shared_36*lift_term_shared_41
    lift_term_shared_45 = lift_term_shared_28*lift_term_shared_30
    lift_term_shared_46 = g*k_t2
    lift_term_shared_47 = lift_term_shared_18*w1
    lift_term_shared_48 = f1*m_a2
    lift_term_shared_49 = lift_term_shared_47*lift_term_shared_48
    lift_term_shared_50 = a2*k3
    lift_term_shared_51 = 3*w2
    lift_term_shared_52 = lift_term_shared_49*lift_term_shared_50*lift_term_shared_51
    lift_term_shared_53 = k_t3*lift_term_shared_47
    lift_term_shared_54 = a2*lift_term_shared_48*lift_term_shared_51*lift_term_shared_53
    lift_term_shared_55 = g*lift_term_shared_20
    lift_term_shared_56 = k_t1*m_a1
    lift_term_shared_57 = lift_term_shared_26*lift_term_shared_46
    lift_term_shared_58 = k_t1*m_t1
    lift_term_shared_59 = lift_term_shared_17*lift_term_shared_23
    lift_term_shared_60 = lift_term_shared_46*lift_term_shared_58
    lift_term_shared_61 = lift_term_shared_33*m_a1
    lift_term_shared_62 = lift_term_shared_31*lift_term_shared_46
    lift_term_shared_63 = lift_term_shared_37*lift_term_shared_62
    lift_term_shared_64 = lift_term_shared_33*lift_term_shared_62
    lift_term_shared_65 = 6*lift_term_shared_7*m_t3
    lift_term_shared_66 = k_t3*lift_term_shared_62
    lift_term_shared_67 = lift_term_shared_42*lift_term_shared_66
    lift_term_shared_68 = lift_term_shared_36*lift_term_shared_66
    lift_term_shared_69 = lift_term_shared_23*lift_term_shared_30
    lift_term_shared_70 = -6*a1*f1*g*k1*k2*k3*k_t1*k_t3*lift_term_shared_6*m_a1 - 6*a1*f1*g*k1*k3*k_t1*k_t2*k_t3*lift_term_shared_6*m_a1 - 3*a1*g*k1*k2*k3*k_t1*k_t2*lift_term_shared_35*m_a1*w1 - 2*a1*g*k1*k2*k3*k_t1*k_t2*lift_term_shared_6*m_a1*w1 - 3*a1*g*k1*k2*k_t1*k_t2*k_t3*lift_term_shared_35*m_a1*w1 - 2*a1*g*k1*k2*k_t1*k_t2*k_t3*lift_term_shared_6*m_a1*w1 - 3*a2*g*k1*k2*k3*k_t1*k_t2*lift_term_shared_30*m_a2*w2 - 3*a2*g*k1*k2*k_t1*k_t2*k_t3*lift_term_shared_30*m_a2*w2 - 3*f1*g*k1*k2*k3*k_t1*k_t2*lift_term_shared_35*m_a2*w1 - 2*f1*g*k1*k2*k3*k_t1*k_t2*lift_term_shared_6*m_a2*w1 - 6*f1*g*k1*k2*k3*k_t1*k_t2*lift_term_shared_6*m_t3*w1 - 6*f1*g*k1*k2*k3*k_t1*k_t3*lift_term_shared_6*m_t2*w1 - 3*f1*g*k1*k2*k_t1*k_t2*k_t3*lift_term_shared_35*m_a2*w1 - 2*f1*g*k1*k2*k_t1*k_t2*k_t3*lift_term_shared_6*m_a2*w1 - 12*f1*g*k2*k3*k_t1*k_t2*k_t3*lift_term_shared_6*m_t1*w1 + g*lift_term_shared_21 + lift_term_shared_46*lift_term_shared_52 + lift_term_shared_46*lift_term_shared_54 + lift_term_shared_55*m_a1 + lift_term_shared_55*m_t2 + lift_term_shared_56*lift_term_shared_57 + lift_term_shared_57*lift_term_shared_58 + lift_term_shared_59*lift_term_shared_60 + lift_term_shared_60*lift_term_shared_69 + lift_term_shared_61*lift_term_shared_62 + lift_term_shared_62*lift_term_shared_65 + lift_term_shared_63*m_a1 + lift_term_shared_63*m_a2 + lift_term_shared_63*m_t1 + lift_term_shared_64*m_a2 + lift_term_shared_64*m_t1 + lift_term_shared_67*m_a1 + lift_term_shared_67*m_a2 + lift_term_shared_67*m_t1 + lift_term_shared_68*m_a1 + lift_term_shared_68*m_a2 + lift_term_shared_68*m_t1
    lift_term_shared_71 = 1.0/(m_t2)
    lift_term_shared_72 = k_t2*lift_term_shared_71
    lift_term_shared_73 = c_t2*lift_term_shared_71
    lift_term_shared_74 = 1.0/(-lift_term_shared_11 - lift_term_shared_15 + lift_term_shared_20 + lift_term_shared_25 + lift_term_shared_27 + lift_term_shared_29 + lift_term_shared_34 + lift_term_shared_38 + lift_term_shared_40 + lift_term_shared_43 + lift_term_shared_44 + lift_term_shared_45)
    lift_term_shared_75 = a1*lift_term_shared_23
    lift_term_shared_76 = lift_term_shared_3*m_a1
    lift_term_shared_77 = f1*lift_term_shared_56
    lift_term_shared_78 = a1*lift_term_shared_61
    lift_term_shared_79 = a1*m_a1
    lift_term_shared_80 = lift_term_shared_75*w1
    lift_term_shared_81 = lift_term_shared_42*lift_term_shared_53
    lift_term_shared_82 = lift_term_shared_36*lift_term_shared_53
    lift_term_shared_83 = lift_term_shared_23*w1
    lift_term_shared_84 = k_t1*m_t2
    lift_term_shared_85 = lift_term_shared_22*lift_term_shared_23
    lift_term_shared_86 = lift_term_shared_31*m_t2
    lift_term_shared_87 = lift_term_shared_23*lift_term_shared_39
    lift_term_shared_88 = k_t3*lift_term_shared_86
    lift_term_shared_89 = lift_term_shared_74*(f1*lift_term_shared_47*lift_term_shared_65 + k1*lift_term_shared_80*m_a1 - lift_term_shared_10*m_t2 - lift_term_shared_14*lift_term_shared_84 + lift_term_shared_26*lift_term_shared_84 - lift_term_shared_3*lift_term_shared_83*m_t1 + lift_term_shared_33*lift_term_shared_49 + lift_term_shared_33*lift_term_shared_86 + lift_term_shared_36*lift_term_shared_88 + lift_term_shared_37*lift_term_shared_47*lift_term_shared_79 + lift_term_shared_37*lift_term_shared_49 + lift_term_shared_37*lift_term_shared_86 + lift_term_shared_42*lift_term_shared_88 + lift_term_shared_47*lift_term_shared_78 + lift_term_shared_48*lift_term_shared_81 + lift_term_shared_48*lift_term_shared_82 - lift_term_shared_52 - lift_term_shared_54 + lift_term_shared_56*lift_term_shared_59 + lift_term_shared_56*lift_term_shared_80 + lift_term_shared_59*lift_term_shared_84 + lift_term_shared_69*lift_term_shared_84 - lift_term_shared_75*lift_term_shared_76 - lift_term_shared_75*lift_term_shared_77 - lift_term_shared_76*lift_term_shared_83 - lift_term_shared_77*lift_term_shared_83 + lift_term_shared_79*lift_term_shared_81 + lift_term_shared_79*lift_term_shared_82 + lift_term_shared_85*m_a1 + lift_term_shared_85*m_t1 + lift_term_shared_85*m_t2 + lift_term_shared_87*m_t2)
    lift_term_shared_90 = 1.0/(m_t3)
    lift_term_shared_91 = k_t3*lift_term_shared_90
    lift_term_shared_92 = c_t3*lift_term_shared_90
    lift_term_shared_93 = lift_term_shared_20*m_t3
    lift_term_shared_94 = 1.0/(-lift_term_shared_11*m_t3 - lift_term_shared_15*m_t3 + lift_term_shared_25*m_t3 + lift_term_shared_27*m_t3 + lift_term_shared_29*m_t3 + lift_term_shared_34*m_t3 + lift_term_shared_38*m_t3 + lift_term_shared_40*m_t3 + lift_term_shared_43*m_t3 + lift_term_shared_44*m_t3 + lift_term_shared_45*m_t3 + lift_term_shared_93)
    lift_term_shared_95 = m_a2*s3
    lift_term_shared_96 = lift_term_shared_50*lift_term_shared_62
    lift_term_shared_97 = lift_term_shared_95*lift_term_shared_96
    lift_term_shared_98 = a2*lift_term_shared_66
    lift_term_shared_99 = lift_term_shared_95*lift_term_shared_98
    lift_term_shared_100 = g*lift_term_shared_19
    lift_term_shared_101 = k_t3*lift_term_shared_95
    lift_term_shared_102 = lift_term_shared_100*lift_term_shared_101
    lift_term_shared_103 = 3*lift_term_shared_50
    lift_term_shared_104 = lift_term_shared_102*lift_term_shared_103
    lift_term_shared_105 = k2*lift_term_shared_46
    lift_term_shared_106 = lift_term_shared_101*lift_term_shared_103
    lift_term_shared_107 = lift_term_shared_106*lift_term_shared_22
    lift_term_shared_108 = lift_term_shared_105*lift_term_shared_107
    lift_term_shared_109 = k_t1*lift_term_shared_46
    lift_term_shared_110 = lift_term_shared_107*lift_term_shared_109
    lift_term_shared_111 = lift_term_shared_105*lift_term_shared_17
    lift_term_shared_112 = k_t1*lift_term_shared_106
    lift_term_shared_113 = lift_term_shared_111*lift_term_shared_112
    lift_term_shared_114 = lift_term_shared_105*lift_term_shared_39
    lift_term_shared_115 = lift_term_shared_106*lift_term_shared_114
    lift_term_shared_116 = lift_term_shared_105*lift_term_shared_30
    lift_term_shared_117 = lift_term_shared_112*lift_term_shared_116
    lift_term_shared_118 = k3*lift_term_shared_51
    lift_term_shared_119 = lift_term_shared_118*s3
    lift_term_shared_120 = lift_term_shared_119*lift_term_shared_62*m_t3
    lift_term_shared_121 = lift_term_shared_102*lift_term_shared_118
    lift_term_shared_122 = lift_term_shared_101*lift_term_shared_118
    lift_term_shared_123 = lift_term_shared_122*lift_term_shared_22
    lift_term_shared_124 = lift_term_shared_105*lift_term_shared_123
    lift_term_shared_125 = lift_term_shared_109*lift_term_shared_123
    lift_term_shared_126 = k_t1*lift_term_shared_122
    lift_term_shared_127 = lift_term_shared_111*lift_term_shared_126
    lift_term_shared_128 = k_t3*lift_term_shared_119
    lift_term_shared_129 = lift_term_shared_128*m_a1
    lift_term_shared_130 = lift_term_shared_114*lift_term_shared_129
    lift_term_shared_131 = lift_term_shared_114*lift_term_shared_122
    lift_term_shared_132 = lift_term_shared_114*m_t1
    lift_term_shared_133 = lift_term_shared_128*lift_term_shared_132
    lift_term_shared_134 = lift_term_shared_128*lift_term_shared_56
    lift_term_shared_135 = lift_term_shared_116*lift_term_shared_134
    lift_term_shared_136 = lift_term_shared_116*lift_term_shared_126
    lift_term_shared_137 = lift_term_shared_46*lift_term_shared_5
    lift_term_shared_138 = 6*lift_term_shared_101
    lift_term_shared_139 = k3*lift_term_shared_138*w2
    lift_term_shared_140 = lift_term_shared_137*lift_term_shared_139
    lift_term_shared_141 = lift_term_shared_109*lift_term_shared_13
    lift_term_shared_142 = lift_term_shared_139*lift_term_shared_141
    lift_term_shared_143 = k1*lift_term_shared_128*lift_term_shared_4*lift_term_shared_46*lift_term_shared_79
    lift_term_shared_144 = a1*lift_term_shared_46
    lift_term_shared_145 = lift_term_shared_134*lift_term_shared_144*lift_term_shared_4
    lift_term_shared_146 = lift_term_shared_129*lift_term_shared_137
    lift_term_shared_147 = lift_term_shared_128*lift_term_shared_137*m_t1
    lift_term_shared_148 = lift_term_shared_13*lift_term_shared_134*lift_term_shared_46
    lift_term_shared_149 = f1*lift_term_shared_18
    lift_term_shared_150 = g*lift_term_shared_128*lift_term_shared_149*lift_term_shared_79
    lift_term_shared_151 = a1*lift_term_shared_105
    lift_term_shared_152 = lift_term_shared_128*lift_term_shared_151
    lift_term_shared_153 = lift_term_shared_152*lift_term_shared_76
    lift_term_shared_154 = lift_term_shared_144*lift_term_shared_3
    lift_term_shared_155 = lift_term_shared_128*lift_term_shared_154*lift_term_shared_56
    lift_term_shared_156 = lift_term_shared_152*lift_term_shared_77
    lift_term_shared_157 = f1*g*lift_term_shared_53*m_t2
    lift_term_shared_158 = lift_term_shared_119*lift_term_shared_157
    lift_term_shared_159 = lift_term_shared_138*lift_term_shared_50
    lift_term_shared_160 = lift_term_shared_137*lift_term_shared_159
    lift_term_shared_161 = lift_term_shared_141*lift_term_shared_159
    lift_term_shared_162 = m_a2*w2
    lift_term_shared_163 = k_t3*lift_term_shared_33
    lift_term_shared_164 = lift_term_shared_151*lift_term_shared_163
    lift_term_shared_165 = lift_term_shared_163*lift_term_shared_56
    lift_term_shared_166 = lift_term_shared_163*m_a2
    lift_term_shared_167 = lift_term_shared_166*lift_term_shared_22
    lift_term_shared_168 = lift_term_shared_46*m_t3
    lift_term_shared_169 = lift_term_shared_105*lift_term_shared_166
    lift_term_shared_170 = k_t1*lift_term_shared_169
    lift_term_shared_171 = k_t1*lift_term_shared_168
    lift_term_shared_172 = -2*a1*g*k1*k2*k3*k_t2*k_t3*lift_term_shared_6*m_a1*w1 - 2*a1*g*k2*k3*k_t1*k_t2*k_t3*lift_term_shared_6*m_a1*w1 - 2*f1*g*k1*k2*k3*k_t2*k_t3*lift_term_shared_6*m_a1*w1 - 4*f1*g*k1*k2*k3*k_t2*k_t3*lift_term_shared_6*m_a2*w1 - 2*f1*g*k1*k2*k3*k_t2*k_t3*lift_term_shared_6*m_t1*w1 - 12*f1*g*k1*k2*k3*k_t2*k_t3*lift_term_shared_6*m_t3*w1 - 2*f1*g*k2*k3*k_t1*k_t2*k_t3*lift_term_shared_6*m_a1*w1 - 4*f1*g*k2*k3*k_t1*k_t2*k_t3*lift_term_shared_6*m_a2*w1 - 12*f1*g*k2*k3*k_t1*k_t2*k_t3*lift_term_shared_6*m_t3*w1 + g*k_t3*lift_term_shared_149*lift_term_shared_78 + g*lift_term_shared_93 + k_t1*lift_term_shared_57*m_t3 + k_t3*lift_term_shared_114*lift_term_shared_61 + lift_term_shared_100*lift_term_shared_166 + lift_term_shared_105*lift_term_shared_167 + lift_term_shared_109*lift_term_shared_167 + lift_term_shared_116*lift_term_shared_165 + lift_term_shared_132*lift_term_shared_163 + lift_term_shared_154*lift_term_shared_165 + lift_term_shared_157*lift_term_shared_33 + lift_term_shared_162*lift_term_shared_96 + lift_term_shared_162*lift_term_shared_98 + lift_term_shared_164*lift_term_shared_76 + lift_term_shared_164*lift_term_shared_77 + lift_term_shared_168*lift_term_shared_85 + lift_term_shared_168*lift_term_shared_87 + lift_term_shared_169*lift_term_shared_39 + lift_term_shared_17*lift_term_shared_170 + lift_term_shared_170*lift_term_shared_30 + lift_term_shared_171*lift_term_shared_59 + lift_term_shared_171*lift_term_shared_69 + lift_term_shared_63*m_t3 + lift_term_shared_67*m_t3 + lift_term_shared_68*m_t3
    lift_term_shared_173 = -lift_term_shared_104 - lift_term_shared_108 - lift_term_shared_110 - lift_term_shared_113 - lift_term_shared_115 - lift_term_shared_117 - lift_term_shared_120 + lift_term_shared_121 + lift_term_shared_124 + lift_term_shared_125 + lift_term_shared_127 + lift_term_shared_130 + lift_term_shared_131 + lift_term_shared_133 + lift_term_shared_135 + lift_term_shared_136 - lift_term_shared_140 - lift_term_shared_142 - lift_term_shared_143 - lift_term_shared_145 - lift_term_shared_146 - lift_term_shared_147 - lift_term_shared_148 + lift_term_shared_150 + lift_term_shared_153 + lift_term_shared_155 + lift_term_shared_156 + lift_term_shared_158 + lift_term_shared_160 + lift_term_shared_161 + lift_term_shared_172 - lift_term_shared_97 - lift_term_shared_99
    lift_term_shared_174 = lift_term_shared_104 + lift_term_shared_108 + lift_term_shared_110 + lift_term_shared_113 + lift_term_shared_115 + lift_term_shared_117 + lift_term_shared_120 - lift_term_shared_121 - lift_term_shared_124 - lift_term_shared_125 - lift_term_shared_127 - lift_term_shared_130 - lift_term_shared_131 - lift_term_shared_133 - lift_term_shared_135 - lift_term_shared_136 + lift_term_shared_140 + lift_term_shared_142 + lift_term_shared_143 + lift_term_shared_145 + lift_term_shared_146 + lift_term_shared_147 + lift_term_shared_148 - lift_term_shared_150 - lift_term_shared_153 - lift_term_shared_155 - lift_term_shared_156 - lift_term_shared_158 - lift_term_shared_160 - lift_term_shared_161 + lift_term_shared_172 + lift_term_shared_97 + lift_term_shared_99
    lift_term_const_0 = lift_term_shared_1
    lift_term_const_1 = lift_term_shared_2
    lift_term_const_2 = -lift_term_shared_1
    lift_term_const_3 = -lift_term_shared_2
    lift_term_const_4 = -lift_term_shared_70/(-lift_term_shared_11*m_t1 - lift_term_shared_15*m_t1 + lift_term_shared_21 + lift_term_shared_25*m_t1 + lift_term_shared_27*m_t1 + lift_term_shared_29*m_t1 + lift_term_shared_34*m_t1 + lift_term_shared_38*m_t1 + lift_term_shared_40*m_t1 + lift_term_shared_43*m_t1 + lift_term_shared_44*m_t1 + lift_term_shared_45*m_t1)
    lift_term_const_5 = lift_term_shared_72
    lift_term_const_6 = lift_term_shared_73
    lift_term_const_7 = -lift_term_shared_72
    lift_term_const_8 = -lift_term_shared_73
    lift_term_const_9 = -g*lift_term_shared_72*lift_term_shared_89
    lift_term_const_10 = lift_term_shared_91
    lift_term_const_11 = lift_term_shared_92
    lift_term_const_12 = -lift_term_shared_91
    lift_term_const_13 = -lift_term_shared_92
    lift_term_const_14 = -lift_term_shared_173*lift_term_shared_94
    lift_term_const_15 = -lift_term_shared_172*lift_term_shared_94
    lift_term_const_16 = -lift_term_shared_174*lift_term_shared_94
    lift_term_const_17 = lift_term_shared_70*lift_term_shared_74
    lift_term_const_18 = -k_t1
    lift_term_const_19 = -c_t1
    lift_term_const_20 = -k_t2
    lift_term_const_21 = -c_t2
    lift_term_const_22 = lift_term_shared_46*lift_term_shared_89
    lift_term_const_23 = lift_term_shared_173*lift_term_shared_74
    lift_term_const_24 = -k_t3
    lift_term_const_25 = -c_t3
    lift_term_const_26 = lift_term_shared_172*lift_term_shared_74
    lift_term_const_27 = lift_term_shared_174*lift_term_shared_74
    out_term_shared_0 = f1*k1
    out_term_shared_1 = s3**2
    out_term_shared_2 = k3*out_term_shared_1
    out_term_shared_3 = k_t3*out_term_shared_2
    out_term_shared_4 = k2*w1
    out_term_shared_5 = out_term_shared_3*out_term_shared_4
    out_term_shared_6 = 12*out_term_shared_5
    out_term_shared_7 = out_term_shared_0*out_term_shared_6
    out_term_shared_8 = k_t1*k_t2
    out_term_shared_9 = f1*out_term_shared_6
    out_term_shared_10 = 6*out_term_shared_3
    out_term_shared_11 = f1**2
    out_term_shared_12 = k1*k2*k_t1
    out_term_shared_13 = out_term_shared_11*out_term_shared_12
    out_term_shared_14 = out_term_shared_10*out_term_shared_13
    out_term_shared_15 = k1*out_term_shared_11
    out_term_shared_16 = k2*out_term_shared_10
    out_term_shared_17 = k_t2*out_term_shared_16
    out_term_shared_18 = out_term_shared_10*out_term_shared_15
    out_term_shared_19 = k_t1*out_term_shared_17
    out_term_shared_20 = w1**2
    out_term_shared_21 = out_term_shared_12*out_term_shared_20
    out_term_shared_22 = k_t2*out_term_shared_21
    out_term_shared_23 = 2*out_term_shared_2
    out_term_shared_24 = 3*w2**2
    out_term_shared_25 = k3*out_term_shared_24
    out_term_shared_26 = k1*out_term_shared_20
    out_term_shared_27 = k_t3*out_term_shared_22
    out_term_shared_28 = 2*out_term_shared_1
    out_term_shared_29 = 1.0/(-k_t2*out_term_shared_7 + out_term_shared_11*out_term_shared_19 + out_term_shared_14 + out_term_shared_15*out_term_shared_17 + out_term_shared_17*out_term_shared_26 + out_term_shared_18*out_term_shared_8 + out_term_shared_19*out_term_shared_20 + out_term_shared_22*out_term_shared_23 + out_term_shared_22*out_term_shared_25 + out_term_shared_24*out_term_shared_27 + out_term_shared_27*out_term_shared_28 - out_term_shared_8*out_term_shared_9)
    out_term_shared_30 = g*k_t2
    out_term_shared_31 = out_term_shared_12*w1
    out_term_shared_32 = f1*m_a2
    out_term_shared_33 = out_term_shared_31*out_term_shared_32
    out_term_shared_34 = a2*w2
    out_term_shared_35 = 3*out_term_shared_34
    out_term_shared_36 = k3*out_term_shared_35
    out_term_shared_37 = out_term_shared_33*out_term_shared_36
    out_term_shared_38 = k_t3*out_term_shared_31
    out_term_shared_39 = out_term_shared_32*out_term_shared_35*out_term_shared_38
    out_term_shared_40 = g*out_term_shared_10
    out_term_shared_41 = a1*m_a1
    out_term_shared_42 = f1*out_term_shared_12
    out_term_shared_43 = out_term_shared_41*out_term_shared_42
    out_term_shared_44 = k_t1*m_a1
    out_term_shared_45 = out_term_shared_0*out_term_shared_30
    out_term_shared_46 = a1*out_term_shared_45
    out_term_shared_47 = out_term_shared_44*out_term_shared_46
    out_term_shared_48 = m_a1*out_term_shared_23
    out_term_shared_49 = a1*out_term_shared_48
    out_term_shared_50 = out_term_shared_31*out_term_shared_49
    out_term_shared_51 = out_term_shared_25*out_term_shared_31*out_term_shared_41
    out_term_shared_52 = out_term_shared_28*out_term_shared_38
    out_term_shared_53 = out_term_shared_41*out_term_shared_52
    out_term_shared_54 = out_term_shared_24*out_term_shared_38
    out_term_shared_55 = out_term_shared_41*out_term_shared_54
    out_term_shared_56 = out_term_shared_21*out_term_shared_30
    out_term_shared_57 = m_a2*out_term_shared_56
    out_term_shared_58 = out_term_shared_23*out_term_shared_33
    out_term_shared_59 = out_term_shared_25*out_term_shared_33
    out_term_shared_60 = f1*out_term_shared_31
    out_term_shared_61 = 6*m_t3*out_term_shared_2
    out_term_shared_62 = out_term_shared_60*out_term_shared_61
    out_term_shared_63 = out_term_shared_32*out_term_shared_52
    out_term_shared_64 = out_term_shared_32*out_term_shared_54
    out_term_shared_65 = k_t1*m_t1
    out_term_shared_66 = out_term_shared_30*out_term_shared_65
    out_term_shared_67 = g*out_term_shared_14
    out_term_shared_68 = out_term_shared_18*out_term_shared_30
    out_term_shared_69 = out_term_shared_11*out_term_shared_16
    out_term_shared_70 = m_a1*out_term_shared_56
    out_term_shared_71 = out_term_shared_23*out_term_shared_56
    out_term_shared_72 = out_term_shared_25*out_term_shared_56
    out_term_shared_73 = k_t3*out_term_shared_28
    out_term_shared_74 = k_t3*out_term_shared_24
    out_term_shared_75 = out_term_shared_56*out_term_shared_73
    out_term_shared_76 = out_term_shared_56*out_term_shared_74
    out_term_shared_77 = out_term_shared_16*out_term_shared_20
    out_term_shared_78 = a1*out_term_shared_16
    out_term_shared_79 = m_a1*out_term_shared_0
    out_term_shared_80 = f1*out_term_shared_44
    out_term_shared_81 = out_term_shared_78*w1
    out_term_shared_82 = out_term_shared_16*w1
    out_term_shared_83 = m_t1*out_term_shared_0
    out_term_shared_84 = k_t1*m_t2
    out_term_shared_85 = out_term_shared_15*out_term_shared_16
    out_term_shared_86 = m_t2*out_term_shared_21
    out_term_shared_87 = out_term_shared_16*out_term_shared_26
    out_term_shared_88 = k_t3*out_term_shared_86
    out_term_shared_89 = k3*s3
    out_term_shared_90 = a2*out_term_shared_57
    out_term_shared_91 = out_term_shared_89*out_term_shared_90
    out_term_shared_92 = k_t3*out_term_shared_90*s3
    out_term_shared_93 = g*out_term_shared_13
    out_term_shared_94 = 3*out_term_shared_89
    out_term_shared_95 = m_a2*out_term_shared_94
    out_term_shared_96 = a2*k_t3
    out_term_shared_97 = out_term_shared_95*out_term_shared_96
    out_term_shared_98 = out_term_shared_93*out_term_shared_97
    out_term_shared_99 = k2*out_term_shared_30
    out_term_shared_100 = out_term_shared_15*out_term_shared_97
    out_term_shared_101 = out_term_shared_100*out_term_shared_99
    out_term_shared_102 = k_t1*out_term_shared_30
    out_term_shared_103 = out_term_shared_100*out_term_shared_102
    out_term_shared_104 = k_t1*out_term_shared_97
    out_term_shared_105 = out_term_shared_11*out_term_shared_99
    out_term_shared_106 = out_term_shared_104*out_term_shared_105
    out_term_shared_107 = out_term_shared_26*out_term_shared_99
    out_term_shared_108 = k_t3*out_term_shared_107
    out_term_shared_109 = out_term_shared_108*out_term_shared_95
    out_term_shared_110 = a2*out_term_shared_109
    out_term_shared_111 = out_term_shared_20*out_term_shared_99
    out_term_shared_112 = out_term_shared_104*out_term_shared_111
    out_term_shared_113 = out_term_shared_94*w2
    out_term_shared_114 = m_t3*out_term_shared_113*out_term_shared_56
    out_term_shared_115 = k_t3*w2
    out_term_shared_116 = out_term_shared_115*out_term_shared_95
    out_term_shared_117 = out_term_shared_116*out_term_shared_93
    out_term_shared_118 = out_term_shared_116*out_term_shared_15
    out_term_shared_119 = out_term_shared_118*out_term_shared_99
    out_term_shared_120 = out_term_shared_102*out_term_shared_118
    out_term_shared_121 = k_t1*out_term_shared_116
    out_term_shared_122 = out_term_shared_105*out_term_shared_121
    out_term_shared_123 = out_term_shared_108*out_term_shared_113
    out_term_shared_124 = m_a1*out_term_shared_123
    out_term_shared_125 = out_term_shared_109*w2
    out_term_shared_126 = m_t1*out_term_shared_123
    out_term_shared_127 = k_t3*out_term_shared_113
    out_term_shared_128 = out_term_shared_127*out_term_shared_44
    out_term_shared_129 = out_term_shared_111*out_term_shared_128
    out_term_shared_130 = out_term_shared_111*out_term_shared_121
    out_term_shared_131 = m_a2*out_term_shared_45
    out_term_shared_132 = 6*out_term_shared_4*out_term_shared_89
    out_term_shared_133 = out_term_shared_115*out_term_shared_132
    out_term_shared_134 = out_term_shared_131*out_term_shared_133
    out_term_shared_135 = out_term_shared_102*out_term_shared_32
    out_term_shared_136 = out_term_shared_133*out_term_shared_135
    out_term_shared_137 = out_term_shared_30*out_term_shared_4
    out_term_shared_138 = k1*out_term_shared_137
    out_term_shared_139 = out_term_shared_127*out_term_shared_138*out_term_shared_41
    out_term_shared_140 = a1*out_term_shared_137
    out_term_shared_141 = out_term_shared_128*out_term_shared_140
    out_term_shared_142 = out_term_shared_127*out_term_shared_137
    out_term_shared_143 = out_term_shared_142*out_term_shared_79
    out_term_shared_144 = out_term_shared_142*out_term_shared_83
    out_term_shared_145 = out_term_shared_142*out_term_shared_80
    out_term_shared_146 = g*out_term_shared_127*out_term_shared_43
    out_term_shared_147 = a1*out_term_shared_99
    out_term_shared_148 = out_term_shared_127*out_term_shared_147
    out_term_shared_149 = out_term_shared_148*out_term_shared_79
    out_term_shared_150 = out_term_shared_127*out_term_shared_47
    out_term_shared_151 = out_term_shared_148*out_term_shared_80
    out_term_shared_152 = f1*g*m_t2*out_term_shared_38
    out_term_shared_153 = out_term_shared_113*out_term_shared_152
    out_term_shared_154 = out_term_shared_132*out_term_shared_96
    out_term_shared_155 = out_term_shared_131*out_term_shared_154
    out_term_shared_156 = out_term_shared_135*out_term_shared_154
    out_term_shared_157 = out_term_shared_34*out_term_shared_57
    out_term_shared_158 = k_t3*out_term_shared_49
    out_term_shared_159 = k_t3*out_term_shared_23
    out_term_shared_160 = out_term_shared_147*out_term_shared_159
    out_term_shared_161 = out_term_shared_159*out_term_shared_44
    out_term_shared_162 = out_term_shared_137*out_term_shared_159
    out_term_shared_163 = 4*out_term_shared_5
    out_term_shared_164 = m_t3*out_term_shared_30
    out_term_shared_165 = m_t3*out_term_shared_102
    out_term_shared_166 = m_a2*out_term_shared_159
    out_term_shared_167 = out_term_shared_15*out_term_shared_166
    out_term_shared_168 = out_term_shared_166*out_term_shared_99
    out_term_shared_169 = k_t1*out_term_shared_168
    out_term_shared_170 = g*out_term_shared_158*out_term_shared_42 + k3*out_term_shared_157 + k_t1*m_t3*out_term_shared_68 + k_t3*out_term_shared_157 + m_t1*out_term_shared_107*out_term_shared_159 + m_t3*out_term_shared_67 + m_t3*out_term_shared_72 + m_t3*out_term_shared_75 + m_t3*out_term_shared_76 + out_term_shared_102*out_term_shared_167 + out_term_shared_108*out_term_shared_48 + out_term_shared_11*out_term_shared_169 + out_term_shared_111*out_term_shared_161 - out_term_shared_131*out_term_shared_163 - out_term_shared_135*out_term_shared_163 - out_term_shared_138*out_term_shared_158 - out_term_shared_140*out_term_shared_161 + out_term_shared_152*out_term_shared_23 + out_term_shared_160*out_term_shared_79 + out_term_shared_160*out_term_shared_80 + out_term_shared_161*out_term_shared_46 - out_term_shared_162*out_term_shared_79 - out_term_shared_162*out_term_shared_80 - out_term_shared_162*out_term_shared_83 - out_term_shared_164*out_term_shared_7 + out_term_shared_164*out_term_shared_85 + out_term_shared_164*out_term_shared_87 + out_term_shared_165*out_term_shared_69 + out_term_shared_165*out_term_shared_77 - out_term_shared_165*out_term_shared_9 + out_term_shared_166*out_term_shared_93 + out_term_shared_167*out_term_shared_99 + out_term_shared_168*out_term_shared_26 + out_term_shared_169*out_term_shared_20
    out_term_const_0 = -k_t1
    out_term_const_1 = -c_t1
    out_term_const_2 = out_term_shared_29*(-k_t3*out_term_shared_35*out_term_shared_57 + m_a1*out_term_shared_67 + m_a2*out_term_shared_71 + m_a2*out_term_shared_72 + m_a2*out_term_shared_75 + m_a2*out_term_shared_76 + m_t1*out_term_shared_67 + m_t1*out_term_shared_71 + m_t1*out_term_shared_72 + m_t1*out_term_shared_75 + m_t1*out_term_shared_76 - m_t2*out_term_shared_40*out_term_shared_60 + m_t2*out_term_shared_67 - out_term_shared_10*out_term_shared_47 + out_term_shared_25*out_term_shared_70 + out_term_shared_30*out_term_shared_37 + out_term_shared_30*out_term_shared_39 - out_term_shared_30*out_term_shared_50 - out_term_shared_30*out_term_shared_51 - out_term_shared_30*out_term_shared_53 - out_term_shared_30*out_term_shared_55 - out_term_shared_30*out_term_shared_58 - out_term_shared_30*out_term_shared_59 - out_term_shared_30*out_term_shared_62 - out_term_shared_30*out_term_shared_63 - out_term_shared_30*out_term_shared_64 - out_term_shared_36*out_term_shared_57 - out_term_shared_40*out_term_shared_43 + out_term_shared_44*out_term_shared_68 + out_term_shared_48*out_term_shared_56 + out_term_shared_56*out_term_shared_61 + out_term_shared_65*out_term_shared_68 + out_term_shared_66*out_term_shared_69 + out_term_shared_66*out_term_shared_77 - out_term_shared_66*out_term_shared_9 + out_term_shared_70*out_term_shared_73 + out_term_shared_70*out_term_shared_74)
    out_term_const_3 = -k_t2
    out_term_const_4 = -c_t2
    out_term_const_5 = out_term_shared_29*out_term_shared_30*(k1*m_a1*out_term_shared_81 + m_a1*out_term_shared_85 + m_t1*out_term_shared_85 - m_t2*out_term_shared_7 + m_t2*out_term_shared_85 + m_t2*out_term_shared_87 + out_term_shared_18*out_term_shared_84 + out_term_shared_23*out_term_shared_86 + out_term_shared_24*out_term_shared_88 + out_term_shared_25*out_term_shared_86 + out_term_shared_28*out_term_shared_88 - out_term_shared_37 - out_term_shared_39 + out_term_shared_44*out_term_shared_69 + out_term_shared_44*out_term_shared_81 + out_term_shared_50 + out_term_shared_51 + out_term_shared_53 + out_term_shared_55 + out_term_shared_58 + out_term_shared_59 + out_term_shared_62 + out_term_shared_63 + out_term_shared_64 + out_term_shared_69*out_term_shared_84 + out_term_shared_77*out_term_shared_84 - out_term_shared_78*out_term_shared_79 - out_term_shared_78*out_term_shared_80 - out_term_shared_79*out_term_shared_82 - out_term_shared_80*out_term_shared_82 - out_term_shared_82*out_term_shared_83 - out_term_shared_84*out_term_shared_9)
    out_term_const_6 = -k_t3
    out_term_const_7 = -c_t3
    out_term_const_8 = out_term_shared_29*(-out_term_shared_101 - out_term_shared_103 - out_term_shared_106 - out_term_shared_110 - out_term_shared_112 - out_term_shared_114 + out_term_shared_117 + out_term_shared_119 + out_term_shared_120 + out_term_shared_122 + out_term_shared_124 + out_term_shared_125 + out_term_shared_126 + out_term_shared_129 + out_term_shared_130 - out_term_shared_134 - out_term_shared_136 - out_term_shared_139 - out_term_shared_141 - out_term_shared_143 - out_term_shared_144 - out_term_shared_145 + out_term_shared_146 + out_term_shared_149 + out_term_shared_150 + out_term_shared_151 + out_term_shared_153 + out_term_shared_155 + out_term_shared_156 + out_term_shared_170 - out_term_shared_91 - out_term_shared_92 - out_term_shared_98)
    out_term_const_9 = out_term_shared_170*out_term_shared_29
    out_term_const_10 = out_term_shared_29*(out_term_shared_101 + out_term_shared_103 + out_term_shared_106 + out_term_shared_110 + out_term_shared_112 + out_term_shared_114 - out_term_shared_117 - out_term_shared_119 - out_term_shared_120 - out_term_shared_122 - out_term_shared_124 - out_term_shared_125 - out_term_shared_126 - out_term_shared_129 - out_term_shared_130 + out_term_shared_134 + out_term_shared_136 + out_term_shared_139 + out_term_shared_141 + out_term_shared_143 + out_term_shared_144 + out_term_shared_145 - out_term_shared_146 - out_term_shared_149 - out_term_shared_150 - out_term_shared_151 - out_term_shared_153 - out_term_shared_155 - out_term_shared_156 + out_term_shared_170 + out_term_shared_91 + out_term_shared_92 + out_term_shared_98)
    return (u0, v, a, m_a1, J1, m_a2, J2, m_t1, m_t2, m_t3, w1, a1, f1, a2, w2, s3, k1, k2, k3, c1, c2, c3, k_t1, k_t2, k_t3, c_t1, c_t2, c_t3, g, term_const_0, term_const_1, term_const_2, term_const_3, term_const_4, term_const_5, term_const_6, term_const_7, term_const_8, term_const_9, term_const_10, term_const_11, term_const_12, term_const_13, term_const_14, term_const_15, term_const_16, term_const_17, term_const_18, term_const_19, term_const_20, term_const_21, term_const_22, term_const_23, term_const_24, term_const_25, term_const_26, term_const_27, term_const_28, term_const_29, term_const_30, term_const_31, term_const_32, term_const_33, term_const_34, term_const_35, term_const_36, term_const_37, lift_term_const_0, lift_term_const_1, lift_term_const_2, lift_term_const_3, lift_term_const_4, lift_term_const_5, lift_term_const_6, lift_term_const_7, lift_term_const_8, lift_term_const_9, lift_term_const_10, lift_term_const_11, lift_term_const_12, lift_term_const_13, lift_term_const_14, lift_term_const_15, lift_term_const_16, lift_term_const_17, lift_term_const_18, lift_term_const_19, lift_term_const_20, lift_term_const_21, lift_term_const_22, lift_term_const_23, lift_term_const_24, lift_term_const_25, lift_term_const_26, lift_term_const_27, out_term_const_0, out_term_const_1, out_term_const_2, out_term_const_3, out_term_const_4, out_term_const_5, out_term_const_6, out_term_const_7, out_term_const_8, out_term_const_9, out_term_const_10, )


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def contact_position(t, params, k):
    """xi_k(t) = u0 + v t + a t^2 / 2 + offset_k, m."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a1 = params[3]
    J1 = params[4]
    m_a2 = params[5]
    J2 = params[6]
    m_t1 = params[7]
    m_t2 = params[8]
    m_t3 = params[9]
    w1 = params[10]
    a1 = params[11]
    f1 = params[12]
    a2 = params[13]
    w2 = params[14]
    s3 = params[15]
    k1 = params[16]
    k2 = params[17]
    k3 = params[18]
    c1 = params[19]
    c2 = params[20]
    c3 = params[21]
    k_t1 = params[22]
    k_t2 = params[23]
    k_t3 = params[24]
    c_t1 = params[25]
    c_t2 = params[26]
    c_t3 = params[27]
    g = params[28]

    u = u0 + v * t + 0.5 * a * t * t
    if k == 0:
        return u + 0
    if k == 1:
        return u + -w1
    if k == 2:
        return u + -f1 + s3 - w2
    if k == 3:
        return u + -f1 - w2
    if k == 4:
        return u + -f1 - s3 - w2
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
    (u0, v, a, m_a1, J1, m_a2, J2, m_t1, m_t2, m_t3, w1, a1, f1, a2, w2, s3, k1, k2, k3, c1, c2, c3, k_t1, k_t2, k_t3, c_t1, c_t2, c_t3, g, term_const_0, term_const_1, term_const_2, term_const_3, term_const_4, term_const_5, term_const_6, term_const_7, term_const_8, term_const_9, term_const_10, term_const_11, term_const_12, term_const_13, term_const_14, term_const_15, term_const_16, term_const_17, term_const_18, term_const_19, term_const_20, term_const_21, term_const_22, term_const_23, term_const_24, term_const_25, term_const_26, term_const_27, term_const_28, term_const_29, term_const_30, term_const_31, term_const_32, term_const_33, term_const_34, term_const_35, term_const_36, term_const_37, lift_term_const_0, lift_term_const_1, lift_term_const_2, lift_term_const_3, lift_term_const_4, lift_term_const_5, lift_term_const_6, lift_term_const_7, lift_term_const_8, lift_term_const_9, lift_term_const_10, lift_term_const_11, lift_term_const_12, lift_term_const_13, lift_term_const_14, lift_term_const_15, lift_term_const_16, lift_term_const_17, lift_term_const_18, lift_term_const_19, lift_term_const_20, lift_term_const_21, lift_term_const_22, lift_term_const_23, lift_term_const_24, lift_term_const_25, lift_term_const_26, lift_term_const_27, out_term_const_0, out_term_const_1, out_term_const_2, out_term_const_3, out_term_const_4, out_term_const_5, out_term_const_6, out_term_const_7, out_term_const_8, out_term_const_9, out_term_const_10, ) = const
    # motion and contacts
    u_dot = v + a * t
    u_ddot = a
    nq = N_VEHICLE + n_modes
    y_t1 = x[0]
    y_t1_dot = x[nq + 0]
    y_t2 = x[1]
    y_t2_dot = x[nq + 1]
    y_t3 = x[2]
    y_t3_dot = x[nq + 2]
    y_t4 = x[3]
    y_t4_dot = x[nq + 3]
    y_t5 = x[4]
    y_t5_dot = x[nq + 4]
    y_1 = x[5]
    y_1_dot = x[nq + 5]
    theta1 = x[6]
    theta1_dot = x[nq + 6]
    theta2 = x[7]
    theta2_dot = x[nq + 7]
    Lambda_1 = flags[0]
    gamma_1 = contact[0]
    r_1, dr_1 = road_at(road, contact_position(t, params, 0))
    deflection_1 = 0.0
    velocity_1 = 0.0
    slope_1 = 0.0
    Lambda_2 = flags[1]
    gamma_2 = contact[1]
    r_2, dr_2 = road_at(road, contact_position(t, params, 1))
    deflection_2 = 0.0
    velocity_2 = 0.0
    slope_2 = 0.0
    Lambda_3 = flags[2]
    gamma_3 = contact[2]
    r_3, dr_3 = road_at(road, contact_position(t, params, 2))
    deflection_3 = 0.0
    velocity_3 = 0.0
    slope_3 = 0.0
    Lambda_4 = flags[3]
    gamma_4 = contact[3]
    r_4, dr_4 = road_at(road, contact_position(t, params, 3))
    deflection_4 = 0.0
    velocity_4 = 0.0
    slope_4 = 0.0
    Lambda_5 = flags[4]
    gamma_5 = contact[4]
    r_5, dr_5 = road_at(road, contact_position(t, params, 4))
    deflection_5 = 0.0
    velocity_5 = 0.0
    slope_5 = 0.0
    for j in range(n_modes):
        q_j = x[N_VEHICLE + j]
        q_j_dot = x[nq + N_VEHICLE + j]
        deflection_1 += phi[0, j] * q_j
        velocity_1 += phi[0, j] * q_j_dot
        slope_1 += dphi[0, j] * q_j
        deflection_2 += phi[1, j] * q_j
        velocity_2 += phi[1, j] * q_j_dot
        slope_2 += dphi[1, j] * q_j
        deflection_3 += phi[2, j] * q_j
        velocity_3 += phi[2, j] * q_j_dot
        slope_3 += dphi[2, j] * q_j
        deflection_4 += phi[3, j] * q_j
        velocity_4 += phi[3, j] * q_j_dot
        slope_4 += dphi[3, j] * q_j
        deflection_5 += phi[4, j] * q_j
        velocity_5 += phi[4, j] * q_j_dot
        slope_5 += dphi[4, j] * q_j

    for j in range(nq):
        dxdt[j] = x[nq + j]
    # vehicle accelerations and mode-independent terms (190 operations)
    term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
    term_1 = Lambda_1*c_t1
    term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
    term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
    term_4 = Lambda_2*c_t2
    term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
    term_6 = Lambda_3*c_t3
    term_7 = c_t3*u_dot
    term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
    term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
    term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
    term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
    term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
    term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
    term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
    term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
    dxdt[nq + 0] = term_0*term_const_0 + term_2*term_const_0 + term_const_4
    dxdt[nq + 1] = term_3*term_const_6 + term_5*term_const_6 + term_const_10
    dxdt[nq + 2] = term_11*term_const_13 + term_8*term_const_13 + term_const_17
    dxdt[nq + 3] = term_12*term_const_13 + term_13*term_const_13 + term_const_19
    dxdt[nq + 4] = term_14*term_const_13 + term_15*term_const_13 + term_const_22
    dxdt[nq + 5] = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
    dxdt[nq + 6] = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
    dxdt[nq + 7] = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
    contact_load_1 = -Lambda_1*term_2
    contact_load_2 = -Lambda_2*term_5
    contact_load_3 = -Lambda_3*term_8
    contact_load_4 = -Lambda_4*term_13
    contact_load_5 = -Lambda_5*term_14
    if airborne:
        # tyres off the road (run.contact = "unilateral"): take their forces away
        airborne_1 = 1.0 - gamma_1
        airborne_2 = 1.0 - gamma_2
        airborne_3 = 1.0 - gamma_3
        airborne_4 = 1.0 - gamma_4
        airborne_5 = 1.0 - gamma_5
        lift_term_0 = Lambda_1*lift_term_const_3
        lift_term_1 = dr_1*u_dot
        lift_term_2 = slope_1*u_dot
        lift_term_3 = Lambda_2*lift_term_const_8
        lift_term_4 = dr_2*u_dot
        lift_term_5 = slope_2*u_dot
        lift_term_6 = Lambda_3*lift_term_const_13
        lift_term_7 = lift_term_const_13*u_dot
        lift_term_8 = slope_3*u_dot
        lift_term_9 = Lambda_1**2
        lift_term_10 = c_t1*lift_term_9
        lift_term_11 = Lambda_2**2
        lift_term_12 = c_t2*lift_term_11
        lift_term_13 = c_t3*u_dot
        lift_term_14 = Lambda_3**2
        lift_term_15 = c_t3*lift_term_14
        lift_term_16 = Lambda_4**2
        lift_term_17 = c_t3*lift_term_16
        lift_term_18 = Lambda_5**2
        lift_term_19 = c_t3*lift_term_18
        dxdt[nq + 0] += airborne_1*(Lambda_1*deflection_1*lift_term_const_2 + lift_term_0*lift_term_2 + lift_term_0*velocity_1 + lift_term_1*lift_term_const_3 + lift_term_const_0*y_t1 + lift_term_const_1*y_t1_dot + lift_term_const_2*r_1 + lift_term_const_4)
        dxdt[nq + 1] += airborne_2*(Lambda_2*deflection_2*lift_term_const_7 + lift_term_3*lift_term_5 + lift_term_3*velocity_2 + lift_term_4*lift_term_const_8 + lift_term_const_5*y_t2 + lift_term_const_6*y_t2_dot + lift_term_const_7*r_2 + lift_term_const_9)
        dxdt[nq + 2] += airborne_3*(Lambda_3*deflection_3*lift_term_const_12 + dr_3*lift_term_7 + lift_term_6*lift_term_8 + lift_term_6*velocity_3 + lift_term_const_10*y_t3 + lift_term_const_11*y_t3_dot + lift_term_const_12*r_3 + lift_term_const_14)
        dxdt[nq + 3] += airborne_4*(Lambda_4*deflection_4*lift_term_const_12 + Lambda_4*lift_term_7*slope_4 + Lambda_4*lift_term_const_13*velocity_4 + dr_4*lift_term_7 + lift_term_const_10*y_t4 + lift_term_const_11*y_t4_dot + lift_term_const_12*r_4 + lift_term_const_15)
        dxdt[nq + 4] += airborne_5*(Lambda_5*deflection_5*lift_term_const_12 + Lambda_5*lift_term_7*slope_5 + Lambda_5*lift_term_const_13*velocity_5 + dr_5*lift_term_7 + lift_term_const_10*y_t5 + lift_term_const_11*y_t5_dot + lift_term_const_12*r_5 + lift_term_const_16)
        contact_load_1 += airborne_1*(Lambda_1*c_t1*lift_term_1 + Lambda_1*k_t1*r_1 + Lambda_1*lift_term_const_17 + Lambda_1*lift_term_const_18*y_t1 + Lambda_1*lift_term_const_19*y_t1_dot + deflection_1*k_t1*lift_term_9 + lift_term_10*lift_term_2 + lift_term_10*velocity_1)
        contact_load_2 += airborne_2*(Lambda_2*c_t2*lift_term_4 + Lambda_2*k_t2*r_2 + Lambda_2*lift_term_const_20*y_t2 + Lambda_2*lift_term_const_21*y_t2_dot + Lambda_2*lift_term_const_22 + deflection_2*k_t2*lift_term_11 + lift_term_12*lift_term_5 + lift_term_12*velocity_2)
        contact_load_3 += airborne_3*(Lambda_3*dr_3*lift_term_13 + Lambda_3*k_t3*r_3 + Lambda_3*lift_term_const_23 + Lambda_3*lift_term_const_24*y_t3 + Lambda_3*lift_term_const_25*y_t3_dot + deflection_3*k_t3*lift_term_14 + lift_term_15*lift_term_8 + lift_term_15*velocity_3)
        contact_load_4 += airborne_4*(Lambda_4*dr_4*lift_term_13 + Lambda_4*k_t3*r_4 + Lambda_4*lift_term_const_24*y_t4 + Lambda_4*lift_term_const_25*y_t4_dot + Lambda_4*lift_term_const_26 + deflection_4*k_t3*lift_term_16 + lift_term_17*slope_4*u_dot + lift_term_17*velocity_4)
        contact_load_5 += airborne_5*(Lambda_5*dr_5*lift_term_13 + Lambda_5*k_t3*r_5 + Lambda_5*lift_term_const_24*y_t5 + Lambda_5*lift_term_const_25*y_t5_dot + Lambda_5*lift_term_const_27 + deflection_5*k_t3*lift_term_18 + lift_term_19*slope_5*u_dot + lift_term_19*velocity_5)
    # modal accelerations, one mode at a time (13 operations per mode)
    for j in range(n_modes):
        q_i = x[N_VEHICLE + j]
        q_i_dot = x[nq + N_VEHICLE + j]
        omega2_i = bridge[HEADER + j]
        damping_i = bridge[HEADER + n_all + j]
        phi_1 = phi[0, j]
        dphi_1 = dphi[0, j]
        phi_2 = phi[1, j]
        dphi_2 = dphi[1, j]
        phi_3 = phi[2, j]
        dphi_3 = dphi[2, j]
        phi_4 = phi[3, j]
        dphi_4 = dphi[3, j]
        phi_5 = phi[4, j]
        dphi_5 = dphi[4, j]
        dxdt[nq + N_VEHICLE + j] = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
    if row < 0:
        return
    # outputs (88 operations)
    out_term_0 = Lambda_1*c_t1
    out_term_1 = Lambda_2*c_t2
    out_term_2 = Lambda_3*c_t3
    out_term_3 = c_t3*u_dot
    out[row, 0] = gamma_1 * (Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    out[row, 1] = gamma_2 * (Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_1*slope_2*u_dot + out_term_1*velocity_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)
    out[row, 2] = gamma_3 * (Lambda_3*deflection_3*k_t3 + dr_3*out_term_3 + k_t3*r_3 + out_term_2*slope_3*u_dot + out_term_2*velocity_3 + out_term_const_6*y_t3 + out_term_const_7*y_t3_dot + out_term_const_8)
    out[row, 3] = gamma_4 * (Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*out_term_3*slope_4 + dr_4*out_term_3 + k_t3*r_4 + out_term_const_6*y_t4 + out_term_const_7*y_t4_dot + out_term_const_9)
    out[row, 4] = gamma_5 * (Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*out_term_3*slope_5 + dr_5*out_term_3 + k_t3*r_5 + out_term_const_10 + out_term_const_6*y_t5 + out_term_const_7*y_t5_dot)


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

    state = [y_t1, y_t2, y_t3, y_t4, y_t5, y_1, theta1, theta2, q_1..q_n, then their rates]; params in the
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
    forces = numpy.empty(5)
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
    s_0 = s * rotation[1, 0] + c * rotation[1, 1]
    c_0 = c * rotation[1, 0] - s * rotation[1, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_a1 = _lanes(s_0, s_1, s_2, s_3)
    cos_a1 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_a1 = _splat(s_3)
    stride_cos_a1 = _splat(c_3)
    s_0 = s * rotation[2, 0] + c * rotation[2, 1]
    c_0 = c * rotation[2, 0] - s * rotation[2, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_a2 = _lanes(s_0, s_1, s_2, s_3)
    cos_a2 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_a2 = _splat(s_3)
    stride_cos_a2 = _splat(c_3)
    s_0 = s * rotation[3, 0] + c * rotation[3, 1]
    c_0 = c * rotation[3, 0] - s * rotation[3, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_a3 = _lanes(s_0, s_1, s_2, s_3)
    cos_a3 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_a3 = _splat(s_3)
    stride_cos_a3 = _splat(c_3)
    s_0 = s * rotation[4, 0] + c * rotation[4, 1]
    c_0 = c * rotation[4, 0] - s * rotation[4, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_a4 = _lanes(s_0, s_1, s_2, s_3)
    cos_a4 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_a4 = _splat(s_3)
    stride_cos_a4 = _splat(c_3)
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
    s_0 = s * rotation[1, 0] + c * rotation[1, 1]
    c_0 = c * rotation[1, 0] - s * rotation[1, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_b1 = _lanes(s_0, s_1, s_2, s_3)
    cos_b1 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_b1 = _splat(s_3)
    stride_cos_b1 = _splat(c_3)
    s_0 = s * rotation[2, 0] + c * rotation[2, 1]
    c_0 = c * rotation[2, 0] - s * rotation[2, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_b2 = _lanes(s_0, s_1, s_2, s_3)
    cos_b2 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_b2 = _splat(s_3)
    stride_cos_b2 = _splat(c_3)
    s_0 = s * rotation[3, 0] + c * rotation[3, 1]
    c_0 = c * rotation[3, 0] - s * rotation[3, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_b3 = _lanes(s_0, s_1, s_2, s_3)
    cos_b3 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_b3 = _splat(s_3)
    stride_cos_b3 = _splat(c_3)
    s_0 = s * rotation[4, 0] + c * rotation[4, 1]
    c_0 = c * rotation[4, 0] - s * rotation[4, 1]
    s_1 = s_0 * c_0 + c_0 * s_0
    c_1 = c_0 * c_0 - s_0 * s_0
    s_2 = s_1 * c_0 + c_1 * s_0
    c_2 = c_1 * c_0 - s_1 * s_0
    s_3 = s_2 * c_0 + c_2 * s_0
    c_3 = c_2 * c_0 - s_2 * s_0
    sin_b4 = _lanes(s_0, s_1, s_2, s_3)
    cos_b4 = _lanes(c_0, c_1, c_2, c_3)
    stride_sin_b4 = _splat(s_3)
    stride_cos_b4 = _splat(c_3)
    for j in range(0, npad, LANES):
        scale_j = _load(scale, j)
        dscale_j = _load(dscale, j)
        _store2(shapes, a + 0, j, scale_j * sin_a0)
        _store2(shapes, a + 5, j, dscale_j * cos_a0)
        sin_next = sin_a0 * stride_cos_a0 + cos_a0 * stride_sin_a0
        cos_a0 = cos_a0 * stride_cos_a0 - sin_a0 * stride_sin_a0
        sin_a0 = sin_next
        _store2(shapes, a + 1, j, scale_j * sin_a1)
        _store2(shapes, a + 6, j, dscale_j * cos_a1)
        sin_next = sin_a1 * stride_cos_a1 + cos_a1 * stride_sin_a1
        cos_a1 = cos_a1 * stride_cos_a1 - sin_a1 * stride_sin_a1
        sin_a1 = sin_next
        _store2(shapes, a + 2, j, scale_j * sin_a2)
        _store2(shapes, a + 7, j, dscale_j * cos_a2)
        sin_next = sin_a2 * stride_cos_a2 + cos_a2 * stride_sin_a2
        cos_a2 = cos_a2 * stride_cos_a2 - sin_a2 * stride_sin_a2
        sin_a2 = sin_next
        _store2(shapes, a + 3, j, scale_j * sin_a3)
        _store2(shapes, a + 8, j, dscale_j * cos_a3)
        sin_next = sin_a3 * stride_cos_a3 + cos_a3 * stride_sin_a3
        cos_a3 = cos_a3 * stride_cos_a3 - sin_a3 * stride_sin_a3
        sin_a3 = sin_next
        _store2(shapes, a + 4, j, scale_j * sin_a4)
        _store2(shapes, a + 9, j, dscale_j * cos_a4)
        sin_next = sin_a4 * stride_cos_a4 + cos_a4 * stride_sin_a4
        cos_a4 = cos_a4 * stride_cos_a4 - sin_a4 * stride_sin_a4
        sin_a4 = sin_next
        _store2(shapes, b + 0, j, scale_j * sin_b0)
        _store2(shapes, b + 5, j, dscale_j * cos_b0)
        sin_next = sin_b0 * stride_cos_b0 + cos_b0 * stride_sin_b0
        cos_b0 = cos_b0 * stride_cos_b0 - sin_b0 * stride_sin_b0
        sin_b0 = sin_next
        _store2(shapes, b + 1, j, scale_j * sin_b1)
        _store2(shapes, b + 6, j, dscale_j * cos_b1)
        sin_next = sin_b1 * stride_cos_b1 + cos_b1 * stride_sin_b1
        cos_b1 = cos_b1 * stride_cos_b1 - sin_b1 * stride_sin_b1
        sin_b1 = sin_next
        _store2(shapes, b + 2, j, scale_j * sin_b2)
        _store2(shapes, b + 7, j, dscale_j * cos_b2)
        sin_next = sin_b2 * stride_cos_b2 + cos_b2 * stride_sin_b2
        cos_b2 = cos_b2 * stride_cos_b2 - sin_b2 * stride_sin_b2
        sin_b2 = sin_next
        _store2(shapes, b + 3, j, scale_j * sin_b3)
        _store2(shapes, b + 8, j, dscale_j * cos_b3)
        sin_next = sin_b3 * stride_cos_b3 + cos_b3 * stride_sin_b3
        cos_b3 = cos_b3 * stride_cos_b3 - sin_b3 * stride_sin_b3
        sin_b3 = sin_next
        _store2(shapes, b + 4, j, scale_j * sin_b4)
        _store2(shapes, b + 9, j, dscale_j * cos_b4)
        sin_next = sin_b4 * stride_cos_b4 + cos_b4 * stride_sin_b4
        cos_b4 = cos_b4 * stride_cos_b4 - sin_b4 * stride_sin_b4
        sin_b4 = sin_next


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
    (u0, v, a, m_a1, J1, m_a2, J2, m_t1, m_t2, m_t3, w1, a1, f1, a2, w2, s3, k1, k2, k3, c1, c2, c3, k_t1, k_t2, k_t3, c_t1, c_t2, c_t3, g, term_const_0, term_const_1, term_const_2, term_const_3, term_const_4, term_const_5, term_const_6, term_const_7, term_const_8, term_const_9, term_const_10, term_const_11, term_const_12, term_const_13, term_const_14, term_const_15, term_const_16, term_const_17, term_const_18, term_const_19, term_const_20, term_const_21, term_const_22, term_const_23, term_const_24, term_const_25, term_const_26, term_const_27, term_const_28, term_const_29, term_const_30, term_const_31, term_const_32, term_const_33, term_const_34, term_const_35, term_const_36, term_const_37, lift_term_const_0, lift_term_const_1, lift_term_const_2, lift_term_const_3, lift_term_const_4, lift_term_const_5, lift_term_const_6, lift_term_const_7, lift_term_const_8, lift_term_const_9, lift_term_const_10, lift_term_const_11, lift_term_const_12, lift_term_const_13, lift_term_const_14, lift_term_const_15, lift_term_const_16, lift_term_const_17, lift_term_const_18, lift_term_const_19, lift_term_const_20, lift_term_const_21, lift_term_const_22, lift_term_const_23, lift_term_const_24, lift_term_const_25, lift_term_const_26, lift_term_const_27, out_term_const_0, out_term_const_1, out_term_const_2, out_term_const_3, out_term_const_4, out_term_const_5, out_term_const_6, out_term_const_7, out_term_const_8, out_term_const_9, out_term_const_10, ) = _constants(params)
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
    rotation[1, 1], rotation[1, 0] = _sincos(numpy.pi * ((-w1) - (0)) / L)
    rotation[2, 1], rotation[2, 0] = _sincos(numpy.pi * ((-f1 + s3 - w2) - (0)) / L)
    rotation[3, 1], rotation[3, 0] = _sincos(numpy.pi * ((-f1 - w2) - (0)) / L)
    rotation[4, 1], rotation[4, 0] = _sincos(numpy.pi * ((-f1 - s3 - w2) - (0)) / L)
    # the vehicle's state at the step's start and at the stage
    start_0 = state0[0]
    start_rate_0 = state0[nq + 0]
    y_t1 = start_0
    y_t1_dot = start_rate_0
    start_1 = state0[1]
    start_rate_1 = state0[nq + 1]
    y_t2 = start_1
    y_t2_dot = start_rate_1
    start_2 = state0[2]
    start_rate_2 = state0[nq + 2]
    y_t3 = start_2
    y_t3_dot = start_rate_2
    start_3 = state0[3]
    start_rate_3 = state0[nq + 3]
    y_t4 = start_3
    y_t4_dot = start_rate_3
    start_4 = state0[4]
    start_rate_4 = state0[nq + 4]
    y_t5 = start_4
    y_t5_dot = start_rate_4
    start_5 = state0[5]
    start_rate_5 = state0[nq + 5]
    y_1 = start_5
    y_1_dot = start_rate_5
    start_6 = state0[6]
    start_rate_6 = state0[nq + 6]
    theta1 = start_6
    theta1_dot = start_rate_6
    start_7 = state0[7]
    start_rate_7 = state0[nq + 7]
    theta2 = start_7
    theta2_dot = start_rate_7
    # the start of the first step: shapes, road, flags, contact sums
    t = time[0]
    u = u0 + v * t + 0.5 * a * t * t
    if sine:
        _sine_blocks(u + 0, u + 0, bridge, scale, dscale, rotation, shapes, first, first)
    else:
        positions[0] = u + 0
        positions[1] = u + -w1
        positions[2] = u + -f1 + s3 - w2
        positions[3] = u + -f1 - w2
        positions[4] = u + -f1 - s3 - w2
        for k in range(N_CONTACTS):
            _table_blocks(positions[k], bridge, n_modes, shapes, first, k)
    road_end_1, road_slope_end_1 = road_at(road, u + 0)
    xi = u + 0
    Lambda_1 = 1.0 if 0.0 < xi < L else 0.0
    gamma_1 = 1.0
    road_end_2, road_slope_end_2 = road_at(road, u + -w1)
    xi = u + -w1
    Lambda_2 = 1.0 if 0.0 < xi < L else 0.0
    gamma_2 = 1.0
    road_end_3, road_slope_end_3 = road_at(road, u + -f1 + s3 - w2)
    xi = u + -f1 + s3 - w2
    Lambda_3 = 1.0 if 0.0 < xi < L else 0.0
    gamma_3 = 1.0
    road_end_4, road_slope_end_4 = road_at(road, u + -f1 - w2)
    xi = u + -f1 - w2
    Lambda_4 = 1.0 if 0.0 < xi < L else 0.0
    gamma_4 = 1.0
    road_end_5, road_slope_end_5 = road_at(road, u + -f1 - s3 - w2)
    xi = u + -f1 - s3 - w2
    Lambda_5 = 1.0 if 0.0 < xi < L else 0.0
    gamma_5 = 1.0
    deflection_1_lanes = _splat(0.0)
    velocity_1_lanes = _splat(0.0)
    slope_1_lanes = _splat(0.0)
    deflection_2_lanes = _splat(0.0)
    velocity_2_lanes = _splat(0.0)
    slope_2_lanes = _splat(0.0)
    deflection_3_lanes = _splat(0.0)
    velocity_3_lanes = _splat(0.0)
    slope_3_lanes = _splat(0.0)
    deflection_4_lanes = _splat(0.0)
    velocity_4_lanes = _splat(0.0)
    slope_4_lanes = _splat(0.0)
    deflection_5_lanes = _splat(0.0)
    velocity_5_lanes = _splat(0.0)
    slope_5_lanes = _splat(0.0)
    for j in range(0, npad, LANES):
        position = _load(xq, j)
        rate = _load(xqd, j)
        deflection_1_lanes = deflection_1_lanes + _load2(shapes, first + 0, j) * position
        velocity_1_lanes = velocity_1_lanes + _load2(shapes, first + 0, j) * rate
        slope_1_lanes = slope_1_lanes + _load2(shapes, first + 5, j) * position
        deflection_2_lanes = deflection_2_lanes + _load2(shapes, first + 1, j) * position
        velocity_2_lanes = velocity_2_lanes + _load2(shapes, first + 1, j) * rate
        slope_2_lanes = slope_2_lanes + _load2(shapes, first + 6, j) * position
        deflection_3_lanes = deflection_3_lanes + _load2(shapes, first + 2, j) * position
        velocity_3_lanes = velocity_3_lanes + _load2(shapes, first + 2, j) * rate
        slope_3_lanes = slope_3_lanes + _load2(shapes, first + 7, j) * position
        deflection_4_lanes = deflection_4_lanes + _load2(shapes, first + 3, j) * position
        velocity_4_lanes = velocity_4_lanes + _load2(shapes, first + 3, j) * rate
        slope_4_lanes = slope_4_lanes + _load2(shapes, first + 8, j) * position
        deflection_5_lanes = deflection_5_lanes + _load2(shapes, first + 4, j) * position
        velocity_5_lanes = velocity_5_lanes + _load2(shapes, first + 4, j) * rate
        slope_5_lanes = slope_5_lanes + _load2(shapes, first + 9, j) * position
    deflection_1 = _total(deflection_1_lanes)
    velocity_1 = _total(velocity_1_lanes)
    slope_1 = _total(slope_1_lanes)
    deflection_2 = _total(deflection_2_lanes)
    velocity_2 = _total(velocity_2_lanes)
    slope_2 = _total(slope_2_lanes)
    deflection_3 = _total(deflection_3_lanes)
    velocity_3 = _total(velocity_3_lanes)
    slope_3 = _total(slope_3_lanes)
    deflection_4 = _total(deflection_4_lanes)
    velocity_4 = _total(velocity_4_lanes)
    slope_4 = _total(slope_4_lanes)
    deflection_5 = _total(deflection_5_lanes)
    velocity_5 = _total(velocity_5_lanes)
    slope_5 = _total(slope_5_lanes)
    u_ddot = a
    n_steps = time.shape[0] - 1
    for s in range(n_steps + 1):
        t = time[s]
        states[s, 0] = start_0
        states[s, nq + 0] = start_rate_0
        states[s, 1] = start_1
        states[s, nq + 1] = start_rate_1
        states[s, 2] = start_2
        states[s, nq + 2] = start_rate_2
        states[s, 3] = start_3
        states[s, nq + 3] = start_rate_3
        states[s, 4] = start_4
        states[s, nq + 4] = start_rate_4
        states[s, 5] = start_5
        states[s, nq + 5] = start_rate_5
        states[s, 6] = start_6
        states[s, nq + 6] = start_rate_6
        states[s, 7] = start_7
        states[s, nq + 7] = start_rate_7
        for j in range(n_modes):
            states[s, N_VEHICLE + j] = xq[j]
        for j in range(n_modes):
            states[s, nq + N_VEHICLE + j] = xqd[j]
        road_start_1 = road_end_1
        road_slope_start_1 = road_slope_end_1
        road_start_2 = road_end_2
        road_slope_start_2 = road_slope_end_2
        road_start_3 = road_end_3
        road_slope_start_3 = road_slope_end_3
        road_start_4 = road_end_4
        road_slope_start_4 = road_slope_end_4
        road_start_5 = road_end_5
        road_slope_start_5 = road_slope_end_5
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
            xi = u_mid + -w1
            Lambda_2 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_2, road_slope_mid_2 = road_at(road, xi)
            road_end_2, road_slope_end_2 = road_at(road, u_end + -w1)
            xi = u_mid + -f1 + s3 - w2
            Lambda_3 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_3, road_slope_mid_3 = road_at(road, xi)
            road_end_3, road_slope_end_3 = road_at(road, u_end + -f1 + s3 - w2)
            xi = u_mid + -f1 - w2
            Lambda_4 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_4, road_slope_mid_4 = road_at(road, xi)
            road_end_4, road_slope_end_4 = road_at(road, u_end + -f1 - w2)
            xi = u_mid + -f1 - s3 - w2
            Lambda_5 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_5, road_slope_mid_5 = road_at(road, xi)
            road_end_5, road_slope_end_5 = road_at(road, u_end + -f1 - s3 - w2)
            if sine:
                _sine_blocks(u_mid + 0, u_end + 0, bridge, scale, dscale, rotation, shapes, middle, final)
            else:
                positions[0] = u_mid + 0
                positions[5] = u_end + 0
                positions[1] = u_mid + -w1
                positions[6] = u_end + -w1
                positions[2] = u_mid + -f1 + s3 - w2
                positions[7] = u_end + -f1 + s3 - w2
                positions[3] = u_mid + -f1 - w2
                positions[8] = u_end + -f1 - w2
                positions[4] = u_mid + -f1 - s3 - w2
                positions[9] = u_end + -f1 - s3 - w2
                for k in range(2 * N_CONTACTS):
                    _table_blocks(positions[k], bridge, n_modes, shapes,
                                  middle if k < N_CONTACTS else final, k % N_CONTACTS)
        # stage 1 at t (with the outputs and accelerations of time[s]; at the grid's last
        # row these alone, under the last step's flags)
        u_dot = u_dot_start
        r_1 = road_start_1
        dr_1 = road_slope_start_1
        r_2 = road_start_2
        dr_2 = road_slope_start_2
        r_3 = road_start_3
        dr_3 = road_slope_start_3
        r_4 = road_start_4
        dr_4 = road_slope_start_4
        r_5 = road_start_5
        dr_5 = road_slope_start_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14
        accelerations[s, 0] = vehicle_acceleration_0
        accelerations[s, 1] = vehicle_acceleration_1
        accelerations[s, 2] = vehicle_acceleration_2
        accelerations[s, 3] = vehicle_acceleration_3
        accelerations[s, 4] = vehicle_acceleration_4
        accelerations[s, 5] = vehicle_acceleration_5
        accelerations[s, 6] = vehicle_acceleration_6
        accelerations[s, 7] = vehicle_acceleration_7
        # outputs at time[s]
        out_term_0 = Lambda_1*c_t1
        out_term_1 = Lambda_2*c_t2
        out_term_2 = Lambda_3*c_t3
        out_term_3 = c_t3*u_dot
        outputs[s, 0] = gamma_1 * (Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
        outputs[s, 1] = gamma_2 * (Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_1*slope_2*u_dot + out_term_1*velocity_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)
        outputs[s, 2] = gamma_3 * (Lambda_3*deflection_3*k_t3 + dr_3*out_term_3 + k_t3*r_3 + out_term_2*slope_3*u_dot + out_term_2*velocity_3 + out_term_const_6*y_t3 + out_term_const_7*y_t3_dot + out_term_const_8)
        outputs[s, 3] = gamma_4 * (Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*out_term_3*slope_4 + dr_4*out_term_3 + k_t3*r_4 + out_term_const_6*y_t4 + out_term_const_7*y_t4_dot + out_term_const_9)
        outputs[s, 4] = gamma_5 * (Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*out_term_3*slope_5 + dr_5*out_term_3 + k_t3*r_5 + out_term_const_10 + out_term_const_6*y_t5 + out_term_const_7*y_t5_dot)

        if s == n_steps:
            for j in range(n_modes):
                q_i = xq[j]
                q_i_dot = xqd[j]
                omega2_i = omega2[j]
                damping_i = damping[j]
                phi_1 = shapes[first + 0, j]
                dphi_1 = shapes[first + 5, j]
                phi_2 = shapes[first + 1, j]
                dphi_2 = shapes[first + 6, j]
                phi_3 = shapes[first + 2, j]
                dphi_3 = shapes[first + 7, j]
                phi_4 = shapes[first + 3, j]
                dphi_4 = shapes[first + 8, j]
                phi_5 = shapes[first + 4, j]
                dphi_5 = shapes[first + 9, j]
                accelerations[s, N_VEHICLE + j] = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            break
        increment_0 = y_t1_dot
        increment_rate_0 = vehicle_acceleration_0
        y_t1 = start_0 + half * y_t1_dot
        y_t1_dot = start_rate_0 + half * vehicle_acceleration_0
        increment_1 = y_t2_dot
        increment_rate_1 = vehicle_acceleration_1
        y_t2 = start_1 + half * y_t2_dot
        y_t2_dot = start_rate_1 + half * vehicle_acceleration_1
        increment_2 = y_t3_dot
        increment_rate_2 = vehicle_acceleration_2
        y_t3 = start_2 + half * y_t3_dot
        y_t3_dot = start_rate_2 + half * vehicle_acceleration_2
        increment_3 = y_t4_dot
        increment_rate_3 = vehicle_acceleration_3
        y_t4 = start_3 + half * y_t4_dot
        y_t4_dot = start_rate_3 + half * vehicle_acceleration_3
        increment_4 = y_t5_dot
        increment_rate_4 = vehicle_acceleration_4
        y_t5 = start_4 + half * y_t5_dot
        y_t5_dot = start_rate_4 + half * vehicle_acceleration_4
        increment_5 = y_1_dot
        increment_rate_5 = vehicle_acceleration_5
        y_1 = start_5 + half * y_1_dot
        y_1_dot = start_rate_5 + half * vehicle_acceleration_5
        increment_6 = theta1_dot
        increment_rate_6 = vehicle_acceleration_6
        theta1 = start_6 + half * theta1_dot
        theta1_dot = start_rate_6 + half * vehicle_acceleration_6
        increment_7 = theta2_dot
        increment_rate_7 = vehicle_acceleration_7
        theta2 = start_7 + half * theta2_dot
        theta2_dot = start_rate_7 + half * vehicle_acceleration_7

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        deflection_2_lanes = _splat(0.0)
        velocity_2_lanes = _splat(0.0)
        slope_2_lanes = _splat(0.0)
        deflection_3_lanes = _splat(0.0)
        velocity_3_lanes = _splat(0.0)
        slope_3_lanes = _splat(0.0)
        deflection_4_lanes = _splat(0.0)
        velocity_4_lanes = _splat(0.0)
        slope_4_lanes = _splat(0.0)
        deflection_5_lanes = _splat(0.0)
        velocity_5_lanes = _splat(0.0)
        slope_5_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(xq, j)
            q_i_dot = _load(xqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, first + 0, j)
            dphi_1 = _load2(shapes, first + 5, j)
            phi_2 = _load2(shapes, first + 1, j)
            dphi_2 = _load2(shapes, first + 6, j)
            phi_3 = _load2(shapes, first + 2, j)
            dphi_3 = _load2(shapes, first + 7, j)
            phi_4 = _load2(shapes, first + 3, j)
            dphi_4 = _load2(shapes, first + 8, j)
            phi_5 = _load2(shapes, first + 4, j)
            dphi_5 = _load2(shapes, first + 9, j)
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            _store(qdd, j, mode_acceleration)
            _store(increment_q, j, q_i_dot)
            _store(increment_qd, j, mode_acceleration)
            position = q_i + half * q_i_dot
            rate = _load(xqd, j) + half * mode_acceleration
            _store(zq, j, position)
            _store(zqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, middle + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, middle + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, middle + 5, j) * position
            deflection_2_lanes = deflection_2_lanes + _load2(shapes, middle + 1, j) * position
            velocity_2_lanes = velocity_2_lanes + _load2(shapes, middle + 1, j) * rate
            slope_2_lanes = slope_2_lanes + _load2(shapes, middle + 6, j) * position
            deflection_3_lanes = deflection_3_lanes + _load2(shapes, middle + 2, j) * position
            velocity_3_lanes = velocity_3_lanes + _load2(shapes, middle + 2, j) * rate
            slope_3_lanes = slope_3_lanes + _load2(shapes, middle + 7, j) * position
            deflection_4_lanes = deflection_4_lanes + _load2(shapes, middle + 3, j) * position
            velocity_4_lanes = velocity_4_lanes + _load2(shapes, middle + 3, j) * rate
            slope_4_lanes = slope_4_lanes + _load2(shapes, middle + 8, j) * position
            deflection_5_lanes = deflection_5_lanes + _load2(shapes, middle + 4, j) * position
            velocity_5_lanes = velocity_5_lanes + _load2(shapes, middle + 4, j) * rate
            slope_5_lanes = slope_5_lanes + _load2(shapes, middle + 9, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)
        deflection_2 = _total(deflection_2_lanes)
        velocity_2 = _total(velocity_2_lanes)
        slope_2 = _total(slope_2_lanes)
        deflection_3 = _total(deflection_3_lanes)
        velocity_3 = _total(velocity_3_lanes)
        slope_3 = _total(slope_3_lanes)
        deflection_4 = _total(deflection_4_lanes)
        velocity_4 = _total(velocity_4_lanes)
        slope_4 = _total(slope_4_lanes)
        deflection_5 = _total(deflection_5_lanes)
        velocity_5 = _total(velocity_5_lanes)
        slope_5 = _total(slope_5_lanes)

        for j in range(n_modes):
            accelerations[s, N_VEHICLE + j] = qdd[j]
        # stage 2 at t + dt/2
        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        r_2 = road_mid_2
        dr_2 = road_slope_mid_2
        r_3 = road_mid_3
        dr_3 = road_slope_mid_3
        r_4 = road_mid_4
        dr_4 = road_slope_mid_4
        r_5 = road_mid_5
        dr_5 = road_slope_mid_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14

        increment_0 += 2.0 * y_t1_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_t1 = start_0 + half * y_t1_dot
        y_t1_dot = start_rate_0 + half * vehicle_acceleration_0
        increment_1 += 2.0 * y_t2_dot
        increment_rate_1 += 2.0 * vehicle_acceleration_1
        y_t2 = start_1 + half * y_t2_dot
        y_t2_dot = start_rate_1 + half * vehicle_acceleration_1
        increment_2 += 2.0 * y_t3_dot
        increment_rate_2 += 2.0 * vehicle_acceleration_2
        y_t3 = start_2 + half * y_t3_dot
        y_t3_dot = start_rate_2 + half * vehicle_acceleration_2
        increment_3 += 2.0 * y_t4_dot
        increment_rate_3 += 2.0 * vehicle_acceleration_3
        y_t4 = start_3 + half * y_t4_dot
        y_t4_dot = start_rate_3 + half * vehicle_acceleration_3
        increment_4 += 2.0 * y_t5_dot
        increment_rate_4 += 2.0 * vehicle_acceleration_4
        y_t5 = start_4 + half * y_t5_dot
        y_t5_dot = start_rate_4 + half * vehicle_acceleration_4
        increment_5 += 2.0 * y_1_dot
        increment_rate_5 += 2.0 * vehicle_acceleration_5
        y_1 = start_5 + half * y_1_dot
        y_1_dot = start_rate_5 + half * vehicle_acceleration_5
        increment_6 += 2.0 * theta1_dot
        increment_rate_6 += 2.0 * vehicle_acceleration_6
        theta1 = start_6 + half * theta1_dot
        theta1_dot = start_rate_6 + half * vehicle_acceleration_6
        increment_7 += 2.0 * theta2_dot
        increment_rate_7 += 2.0 * vehicle_acceleration_7
        theta2 = start_7 + half * theta2_dot
        theta2_dot = start_rate_7 + half * vehicle_acceleration_7

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        deflection_2_lanes = _splat(0.0)
        velocity_2_lanes = _splat(0.0)
        slope_2_lanes = _splat(0.0)
        deflection_3_lanes = _splat(0.0)
        velocity_3_lanes = _splat(0.0)
        slope_3_lanes = _splat(0.0)
        deflection_4_lanes = _splat(0.0)
        velocity_4_lanes = _splat(0.0)
        slope_4_lanes = _splat(0.0)
        deflection_5_lanes = _splat(0.0)
        velocity_5_lanes = _splat(0.0)
        slope_5_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(zq, j)
            q_i_dot = _load(zqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, middle + 0, j)
            dphi_1 = _load2(shapes, middle + 5, j)
            phi_2 = _load2(shapes, middle + 1, j)
            dphi_2 = _load2(shapes, middle + 6, j)
            phi_3 = _load2(shapes, middle + 2, j)
            dphi_3 = _load2(shapes, middle + 7, j)
            phi_4 = _load2(shapes, middle + 3, j)
            dphi_4 = _load2(shapes, middle + 8, j)
            phi_5 = _load2(shapes, middle + 4, j)
            dphi_5 = _load2(shapes, middle + 9, j)
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            _store(increment_q, j, _load(increment_q, j) + 2.0 * q_i_dot)
            _store(increment_qd, j, _load(increment_qd, j) + 2.0 * mode_acceleration)
            position = _load(xq, j) + half * q_i_dot
            rate = _load(xqd, j) + half * mode_acceleration
            _store(zq, j, position)
            _store(zqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, middle + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, middle + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, middle + 5, j) * position
            deflection_2_lanes = deflection_2_lanes + _load2(shapes, middle + 1, j) * position
            velocity_2_lanes = velocity_2_lanes + _load2(shapes, middle + 1, j) * rate
            slope_2_lanes = slope_2_lanes + _load2(shapes, middle + 6, j) * position
            deflection_3_lanes = deflection_3_lanes + _load2(shapes, middle + 2, j) * position
            velocity_3_lanes = velocity_3_lanes + _load2(shapes, middle + 2, j) * rate
            slope_3_lanes = slope_3_lanes + _load2(shapes, middle + 7, j) * position
            deflection_4_lanes = deflection_4_lanes + _load2(shapes, middle + 3, j) * position
            velocity_4_lanes = velocity_4_lanes + _load2(shapes, middle + 3, j) * rate
            slope_4_lanes = slope_4_lanes + _load2(shapes, middle + 8, j) * position
            deflection_5_lanes = deflection_5_lanes + _load2(shapes, middle + 4, j) * position
            velocity_5_lanes = velocity_5_lanes + _load2(shapes, middle + 4, j) * rate
            slope_5_lanes = slope_5_lanes + _load2(shapes, middle + 9, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)
        deflection_2 = _total(deflection_2_lanes)
        velocity_2 = _total(velocity_2_lanes)
        slope_2 = _total(slope_2_lanes)
        deflection_3 = _total(deflection_3_lanes)
        velocity_3 = _total(velocity_3_lanes)
        slope_3 = _total(slope_3_lanes)
        deflection_4 = _total(deflection_4_lanes)
        velocity_4 = _total(velocity_4_lanes)
        slope_4 = _total(slope_4_lanes)
        deflection_5 = _total(deflection_5_lanes)
        velocity_5 = _total(velocity_5_lanes)
        slope_5 = _total(slope_5_lanes)

        # stage 3 at t + dt/2
        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        r_2 = road_mid_2
        dr_2 = road_slope_mid_2
        r_3 = road_mid_3
        dr_3 = road_slope_mid_3
        r_4 = road_mid_4
        dr_4 = road_slope_mid_4
        r_5 = road_mid_5
        dr_5 = road_slope_mid_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14

        increment_0 += 2.0 * y_t1_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_t1 = start_0 + dt * y_t1_dot
        y_t1_dot = start_rate_0 + dt * vehicle_acceleration_0
        increment_1 += 2.0 * y_t2_dot
        increment_rate_1 += 2.0 * vehicle_acceleration_1
        y_t2 = start_1 + dt * y_t2_dot
        y_t2_dot = start_rate_1 + dt * vehicle_acceleration_1
        increment_2 += 2.0 * y_t3_dot
        increment_rate_2 += 2.0 * vehicle_acceleration_2
        y_t3 = start_2 + dt * y_t3_dot
        y_t3_dot = start_rate_2 + dt * vehicle_acceleration_2
        increment_3 += 2.0 * y_t4_dot
        increment_rate_3 += 2.0 * vehicle_acceleration_3
        y_t4 = start_3 + dt * y_t4_dot
        y_t4_dot = start_rate_3 + dt * vehicle_acceleration_3
        increment_4 += 2.0 * y_t5_dot
        increment_rate_4 += 2.0 * vehicle_acceleration_4
        y_t5 = start_4 + dt * y_t5_dot
        y_t5_dot = start_rate_4 + dt * vehicle_acceleration_4
        increment_5 += 2.0 * y_1_dot
        increment_rate_5 += 2.0 * vehicle_acceleration_5
        y_1 = start_5 + dt * y_1_dot
        y_1_dot = start_rate_5 + dt * vehicle_acceleration_5
        increment_6 += 2.0 * theta1_dot
        increment_rate_6 += 2.0 * vehicle_acceleration_6
        theta1 = start_6 + dt * theta1_dot
        theta1_dot = start_rate_6 + dt * vehicle_acceleration_6
        increment_7 += 2.0 * theta2_dot
        increment_rate_7 += 2.0 * vehicle_acceleration_7
        theta2 = start_7 + dt * theta2_dot
        theta2_dot = start_rate_7 + dt * vehicle_acceleration_7

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        deflection_2_lanes = _splat(0.0)
        velocity_2_lanes = _splat(0.0)
        slope_2_lanes = _splat(0.0)
        deflection_3_lanes = _splat(0.0)
        velocity_3_lanes = _splat(0.0)
        slope_3_lanes = _splat(0.0)
        deflection_4_lanes = _splat(0.0)
        velocity_4_lanes = _splat(0.0)
        slope_4_lanes = _splat(0.0)
        deflection_5_lanes = _splat(0.0)
        velocity_5_lanes = _splat(0.0)
        slope_5_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(zq, j)
            q_i_dot = _load(zqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, middle + 0, j)
            dphi_1 = _load2(shapes, middle + 5, j)
            phi_2 = _load2(shapes, middle + 1, j)
            dphi_2 = _load2(shapes, middle + 6, j)
            phi_3 = _load2(shapes, middle + 2, j)
            dphi_3 = _load2(shapes, middle + 7, j)
            phi_4 = _load2(shapes, middle + 3, j)
            dphi_4 = _load2(shapes, middle + 8, j)
            phi_5 = _load2(shapes, middle + 4, j)
            dphi_5 = _load2(shapes, middle + 9, j)
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            _store(increment_q, j, _load(increment_q, j) + 2.0 * q_i_dot)
            _store(increment_qd, j, _load(increment_qd, j) + 2.0 * mode_acceleration)
            position = _load(xq, j) + dt * q_i_dot
            rate = _load(xqd, j) + dt * mode_acceleration
            _store(zq, j, position)
            _store(zqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, final + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, final + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, final + 5, j) * position
            deflection_2_lanes = deflection_2_lanes + _load2(shapes, final + 1, j) * position
            velocity_2_lanes = velocity_2_lanes + _load2(shapes, final + 1, j) * rate
            slope_2_lanes = slope_2_lanes + _load2(shapes, final + 6, j) * position
            deflection_3_lanes = deflection_3_lanes + _load2(shapes, final + 2, j) * position
            velocity_3_lanes = velocity_3_lanes + _load2(shapes, final + 2, j) * rate
            slope_3_lanes = slope_3_lanes + _load2(shapes, final + 7, j) * position
            deflection_4_lanes = deflection_4_lanes + _load2(shapes, final + 3, j) * position
            velocity_4_lanes = velocity_4_lanes + _load2(shapes, final + 3, j) * rate
            slope_4_lanes = slope_4_lanes + _load2(shapes, final + 8, j) * position
            deflection_5_lanes = deflection_5_lanes + _load2(shapes, final + 4, j) * position
            velocity_5_lanes = velocity_5_lanes + _load2(shapes, final + 4, j) * rate
            slope_5_lanes = slope_5_lanes + _load2(shapes, final + 9, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)
        deflection_2 = _total(deflection_2_lanes)
        velocity_2 = _total(velocity_2_lanes)
        slope_2 = _total(slope_2_lanes)
        deflection_3 = _total(deflection_3_lanes)
        velocity_3 = _total(velocity_3_lanes)
        slope_3 = _total(slope_3_lanes)
        deflection_4 = _total(deflection_4_lanes)
        velocity_4 = _total(velocity_4_lanes)
        slope_4 = _total(slope_4_lanes)
        deflection_5 = _total(deflection_5_lanes)
        velocity_5 = _total(velocity_5_lanes)
        slope_5 = _total(slope_5_lanes)

        # stage 4 at t + dt: the new state, and the sums of the next step's first stage
        u_dot = u_dot_end
        r_1 = road_end_1
        dr_1 = road_slope_end_1
        r_2 = road_end_2
        dr_2 = road_slope_end_2
        r_3 = road_end_3
        dr_3 = road_slope_end_3
        r_4 = road_end_4
        dr_4 = road_slope_end_4
        r_5 = road_end_5
        dr_5 = road_slope_end_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14

        start_0 = start_0 + sixth * (increment_0 + y_t1_dot)
        start_rate_0 = start_rate_0 + sixth * (increment_rate_0 + vehicle_acceleration_0)
        y_t1 = start_0
        y_t1_dot = start_rate_0
        start_1 = start_1 + sixth * (increment_1 + y_t2_dot)
        start_rate_1 = start_rate_1 + sixth * (increment_rate_1 + vehicle_acceleration_1)
        y_t2 = start_1
        y_t2_dot = start_rate_1
        start_2 = start_2 + sixth * (increment_2 + y_t3_dot)
        start_rate_2 = start_rate_2 + sixth * (increment_rate_2 + vehicle_acceleration_2)
        y_t3 = start_2
        y_t3_dot = start_rate_2
        start_3 = start_3 + sixth * (increment_3 + y_t4_dot)
        start_rate_3 = start_rate_3 + sixth * (increment_rate_3 + vehicle_acceleration_3)
        y_t4 = start_3
        y_t4_dot = start_rate_3
        start_4 = start_4 + sixth * (increment_4 + y_t5_dot)
        start_rate_4 = start_rate_4 + sixth * (increment_rate_4 + vehicle_acceleration_4)
        y_t5 = start_4
        y_t5_dot = start_rate_4
        start_5 = start_5 + sixth * (increment_5 + y_1_dot)
        start_rate_5 = start_rate_5 + sixth * (increment_rate_5 + vehicle_acceleration_5)
        y_1 = start_5
        y_1_dot = start_rate_5
        start_6 = start_6 + sixth * (increment_6 + theta1_dot)
        start_rate_6 = start_rate_6 + sixth * (increment_rate_6 + vehicle_acceleration_6)
        theta1 = start_6
        theta1_dot = start_rate_6
        start_7 = start_7 + sixth * (increment_7 + theta2_dot)
        start_rate_7 = start_rate_7 + sixth * (increment_rate_7 + vehicle_acceleration_7)
        theta2 = start_7
        theta2_dot = start_rate_7

        deflection_1_lanes = _splat(0.0)
        velocity_1_lanes = _splat(0.0)
        slope_1_lanes = _splat(0.0)
        deflection_2_lanes = _splat(0.0)
        velocity_2_lanes = _splat(0.0)
        slope_2_lanes = _splat(0.0)
        deflection_3_lanes = _splat(0.0)
        velocity_3_lanes = _splat(0.0)
        slope_3_lanes = _splat(0.0)
        deflection_4_lanes = _splat(0.0)
        velocity_4_lanes = _splat(0.0)
        slope_4_lanes = _splat(0.0)
        deflection_5_lanes = _splat(0.0)
        velocity_5_lanes = _splat(0.0)
        slope_5_lanes = _splat(0.0)
        for j in range(0, npad, LANES):
            q_i = _load(zq, j)
            q_i_dot = _load(zqd, j)
            omega2_i = _load(omega2, j)
            damping_i = _load(damping, j)
            phi_1 = _load2(shapes, final + 0, j)
            dphi_1 = _load2(shapes, final + 5, j)
            phi_2 = _load2(shapes, final + 1, j)
            dphi_2 = _load2(shapes, final + 6, j)
            phi_3 = _load2(shapes, final + 2, j)
            dphi_3 = _load2(shapes, final + 7, j)
            phi_4 = _load2(shapes, final + 3, j)
            dphi_4 = _load2(shapes, final + 8, j)
            phi_5 = _load2(shapes, final + 4, j)
            dphi_5 = _load2(shapes, final + 9, j)
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            position = _load(xq, j) + sixth * (_load(increment_q, j) + q_i_dot)
            rate = _load(xqd, j) + sixth * (_load(increment_qd, j) + mode_acceleration)
            _store(xq, j, position)
            _store(xqd, j, rate)
            deflection_1_lanes = deflection_1_lanes + _load2(shapes, final + 0, j) * position
            velocity_1_lanes = velocity_1_lanes + _load2(shapes, final + 0, j) * rate
            slope_1_lanes = slope_1_lanes + _load2(shapes, final + 5, j) * position
            deflection_2_lanes = deflection_2_lanes + _load2(shapes, final + 1, j) * position
            velocity_2_lanes = velocity_2_lanes + _load2(shapes, final + 1, j) * rate
            slope_2_lanes = slope_2_lanes + _load2(shapes, final + 6, j) * position
            deflection_3_lanes = deflection_3_lanes + _load2(shapes, final + 2, j) * position
            velocity_3_lanes = velocity_3_lanes + _load2(shapes, final + 2, j) * rate
            slope_3_lanes = slope_3_lanes + _load2(shapes, final + 7, j) * position
            deflection_4_lanes = deflection_4_lanes + _load2(shapes, final + 3, j) * position
            velocity_4_lanes = velocity_4_lanes + _load2(shapes, final + 3, j) * rate
            slope_4_lanes = slope_4_lanes + _load2(shapes, final + 8, j) * position
            deflection_5_lanes = deflection_5_lanes + _load2(shapes, final + 4, j) * position
            velocity_5_lanes = velocity_5_lanes + _load2(shapes, final + 4, j) * rate
            slope_5_lanes = slope_5_lanes + _load2(shapes, final + 9, j) * position
        deflection_1 = _total(deflection_1_lanes)
        velocity_1 = _total(velocity_1_lanes)
        slope_1 = _total(slope_1_lanes)
        deflection_2 = _total(deflection_2_lanes)
        velocity_2 = _total(velocity_2_lanes)
        slope_2 = _total(slope_2_lanes)
        deflection_3 = _total(deflection_3_lanes)
        velocity_3 = _total(velocity_3_lanes)
        slope_3 = _total(slope_3_lanes)
        deflection_4 = _total(deflection_4_lanes)
        velocity_4 = _total(velocity_4_lanes)
        slope_4 = _total(slope_4_lanes)
        deflection_5 = _total(deflection_5_lanes)
        velocity_5 = _total(velocity_5_lanes)
        slope_5 = _total(slope_5_lanes)

        bad = False
        bad = bad | (not (abs(start_0) <= limits[0]))  # true for NaN too
        bad = bad | (not (abs(start_rate_0) <= limits[nq + 0]))
        bad = bad | (not (abs(start_1) <= limits[1]))  # true for NaN too
        bad = bad | (not (abs(start_rate_1) <= limits[nq + 1]))
        bad = bad | (not (abs(start_2) <= limits[2]))  # true for NaN too
        bad = bad | (not (abs(start_rate_2) <= limits[nq + 2]))
        bad = bad | (not (abs(start_3) <= limits[3]))  # true for NaN too
        bad = bad | (not (abs(start_rate_3) <= limits[nq + 3]))
        bad = bad | (not (abs(start_4) <= limits[4]))  # true for NaN too
        bad = bad | (not (abs(start_rate_4) <= limits[nq + 4]))
        bad = bad | (not (abs(start_5) <= limits[5]))  # true for NaN too
        bad = bad | (not (abs(start_rate_5) <= limits[nq + 5]))
        bad = bad | (not (abs(start_6) <= limits[6]))  # true for NaN too
        bad = bad | (not (abs(start_rate_6) <= limits[nq + 6]))
        bad = bad | (not (abs(start_7) <= limits[7]))  # true for NaN too
        bad = bad | (not (abs(start_rate_7) <= limits[nq + 7]))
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
SHARED_PARAMETERS = ("a", "f1", "s3", "u0", "v", "w1", "w2", )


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
    m_a1 = _lanes(constants_0[3], constants_1[3], constants_2[3], constants_3[3])
    J1 = _lanes(constants_0[4], constants_1[4], constants_2[4], constants_3[4])
    m_a2 = _lanes(constants_0[5], constants_1[5], constants_2[5], constants_3[5])
    J2 = _lanes(constants_0[6], constants_1[6], constants_2[6], constants_3[6])
    m_t1 = _lanes(constants_0[7], constants_1[7], constants_2[7], constants_3[7])
    m_t2 = _lanes(constants_0[8], constants_1[8], constants_2[8], constants_3[8])
    m_t3 = _lanes(constants_0[9], constants_1[9], constants_2[9], constants_3[9])
    w1 = constants_0[10]
    a1 = _lanes(constants_0[11], constants_1[11], constants_2[11], constants_3[11])
    f1 = constants_0[12]
    a2 = _lanes(constants_0[13], constants_1[13], constants_2[13], constants_3[13])
    w2 = constants_0[14]
    s3 = constants_0[15]
    k1 = _lanes(constants_0[16], constants_1[16], constants_2[16], constants_3[16])
    k2 = _lanes(constants_0[17], constants_1[17], constants_2[17], constants_3[17])
    k3 = _lanes(constants_0[18], constants_1[18], constants_2[18], constants_3[18])
    c1 = _lanes(constants_0[19], constants_1[19], constants_2[19], constants_3[19])
    c2 = _lanes(constants_0[20], constants_1[20], constants_2[20], constants_3[20])
    c3 = _lanes(constants_0[21], constants_1[21], constants_2[21], constants_3[21])
    k_t1 = _lanes(constants_0[22], constants_1[22], constants_2[22], constants_3[22])
    k_t2 = _lanes(constants_0[23], constants_1[23], constants_2[23], constants_3[23])
    k_t3 = _lanes(constants_0[24], constants_1[24], constants_2[24], constants_3[24])
    c_t1 = _lanes(constants_0[25], constants_1[25], constants_2[25], constants_3[25])
    c_t2 = _lanes(constants_0[26], constants_1[26], constants_2[26], constants_3[26])
    c_t3 = _lanes(constants_0[27], constants_1[27], constants_2[27], constants_3[27])
    g = _lanes(constants_0[28], constants_1[28], constants_2[28], constants_3[28])
    term_const_0 = _lanes(constants_0[29], constants_1[29], constants_2[29], constants_3[29])
    term_const_1 = _lanes(constants_0[30], constants_1[30], constants_2[30], constants_3[30])
    term_const_2 = _lanes(constants_0[31], constants_1[31], constants_2[31], constants_3[31])
    term_const_3 = _lanes(constants_0[32], constants_1[32], constants_2[32], constants_3[32])
    term_const_4 = _lanes(constants_0[33], constants_1[33], constants_2[33], constants_3[33])
    term_const_5 = _lanes(constants_0[34], constants_1[34], constants_2[34], constants_3[34])
    term_const_6 = _lanes(constants_0[35], constants_1[35], constants_2[35], constants_3[35])
    term_const_7 = _lanes(constants_0[36], constants_1[36], constants_2[36], constants_3[36])
    term_const_8 = _lanes(constants_0[37], constants_1[37], constants_2[37], constants_3[37])
    term_const_9 = _lanes(constants_0[38], constants_1[38], constants_2[38], constants_3[38])
    term_const_10 = _lanes(constants_0[39], constants_1[39], constants_2[39], constants_3[39])
    term_const_11 = _lanes(constants_0[40], constants_1[40], constants_2[40], constants_3[40])
    term_const_12 = _lanes(constants_0[41], constants_1[41], constants_2[41], constants_3[41])
    term_const_13 = _lanes(constants_0[42], constants_1[42], constants_2[42], constants_3[42])
    term_const_14 = _lanes(constants_0[43], constants_1[43], constants_2[43], constants_3[43])
    term_const_15 = _lanes(constants_0[44], constants_1[44], constants_2[44], constants_3[44])
    term_const_16 = _lanes(constants_0[45], constants_1[45], constants_2[45], constants_3[45])
    term_const_17 = _lanes(constants_0[46], constants_1[46], constants_2[46], constants_3[46])
    term_const_18 = _lanes(constants_0[47], constants_1[47], constants_2[47], constants_3[47])
    term_const_19 = _lanes(constants_0[48], constants_1[48], constants_2[48], constants_3[48])
    term_const_20 = _lanes(constants_0[49], constants_1[49], constants_2[49], constants_3[49])
    term_const_21 = _lanes(constants_0[50], constants_1[50], constants_2[50], constants_3[50])
    term_const_22 = _lanes(constants_0[51], constants_1[51], constants_2[51], constants_3[51])
    term_const_23 = _lanes(constants_0[52], constants_1[52], constants_2[52], constants_3[52])
    term_const_24 = _lanes(constants_0[53], constants_1[53], constants_2[53], constants_3[53])
    term_const_25 = _lanes(constants_0[54], constants_1[54], constants_2[54], constants_3[54])
    term_const_26 = _lanes(constants_0[55], constants_1[55], constants_2[55], constants_3[55])
    term_const_27 = _lanes(constants_0[56], constants_1[56], constants_2[56], constants_3[56])
    term_const_28 = _lanes(constants_0[57], constants_1[57], constants_2[57], constants_3[57])
    term_const_29 = _lanes(constants_0[58], constants_1[58], constants_2[58], constants_3[58])
    term_const_30 = _lanes(constants_0[59], constants_1[59], constants_2[59], constants_3[59])
    term_const_31 = _lanes(constants_0[60], constants_1[60], constants_2[60], constants_3[60])
    term_const_32 = _lanes(constants_0[61], constants_1[61], constants_2[61], constants_3[61])
    term_const_33 = _lanes(constants_0[62], constants_1[62], constants_2[62], constants_3[62])
    term_const_34 = _lanes(constants_0[63], constants_1[63], constants_2[63], constants_3[63])
    term_const_35 = _lanes(constants_0[64], constants_1[64], constants_2[64], constants_3[64])
    term_const_36 = _lanes(constants_0[65], constants_1[65], constants_2[65], constants_3[65])
    term_const_37 = _lanes(constants_0[66], constants_1[66], constants_2[66], constants_3[66])
    lift_term_const_0 = _lanes(constants_0[67], constants_1[67], constants_2[67], constants_3[67])
    lift_term_const_1 = _lanes(constants_0[68], constants_1[68], constants_2[68], constants_3[68])
    lift_term_const_2 = _lanes(constants_0[69], constants_1[69], constants_2[69], constants_3[69])
    lift_term_const_3 = _lanes(constants_0[70], constants_1[70], constants_2[70], constants_3[70])
    lift_term_const_4 = _lanes(constants_0[71], constants_1[71], constants_2[71], constants_3[71])
    lift_term_const_5 = _lanes(constants_0[72], constants_1[72], constants_2[72], constants_3[72])
    lift_term_const_6 = _lanes(constants_0[73], constants_1[73], constants_2[73], constants_3[73])
    lift_term_const_7 = _lanes(constants_0[74], constants_1[74], constants_2[74], constants_3[74])
    lift_term_const_8 = _lanes(constants_0[75], constants_1[75], constants_2[75], constants_3[75])
    lift_term_const_9 = _lanes(constants_0[76], constants_1[76], constants_2[76], constants_3[76])
    lift_term_const_10 = _lanes(constants_0[77], constants_1[77], constants_2[77], constants_3[77])
    lift_term_const_11 = _lanes(constants_0[78], constants_1[78], constants_2[78], constants_3[78])
    lift_term_const_12 = _lanes(constants_0[79], constants_1[79], constants_2[79], constants_3[79])
    lift_term_const_13 = _lanes(constants_0[80], constants_1[80], constants_2[80], constants_3[80])
    lift_term_const_14 = _lanes(constants_0[81], constants_1[81], constants_2[81], constants_3[81])
    lift_term_const_15 = _lanes(constants_0[82], constants_1[82], constants_2[82], constants_3[82])
    lift_term_const_16 = _lanes(constants_0[83], constants_1[83], constants_2[83], constants_3[83])
    lift_term_const_17 = _lanes(constants_0[84], constants_1[84], constants_2[84], constants_3[84])
    lift_term_const_18 = _lanes(constants_0[85], constants_1[85], constants_2[85], constants_3[85])
    lift_term_const_19 = _lanes(constants_0[86], constants_1[86], constants_2[86], constants_3[86])
    lift_term_const_20 = _lanes(constants_0[87], constants_1[87], constants_2[87], constants_3[87])
    lift_term_const_21 = _lanes(constants_0[88], constants_1[88], constants_2[88], constants_3[88])
    lift_term_const_22 = _lanes(constants_0[89], constants_1[89], constants_2[89], constants_3[89])
    lift_term_const_23 = _lanes(constants_0[90], constants_1[90], constants_2[90], constants_3[90])
    lift_term_const_24 = _lanes(constants_0[91], constants_1[91], constants_2[91], constants_3[91])
    lift_term_const_25 = _lanes(constants_0[92], constants_1[92], constants_2[92], constants_3[92])
    lift_term_const_26 = _lanes(constants_0[93], constants_1[93], constants_2[93], constants_3[93])
    lift_term_const_27 = _lanes(constants_0[94], constants_1[94], constants_2[94], constants_3[94])
    out_term_const_0 = _lanes(constants_0[95], constants_1[95], constants_2[95], constants_3[95])
    out_term_const_1 = _lanes(constants_0[96], constants_1[96], constants_2[96], constants_3[96])
    out_term_const_2 = _lanes(constants_0[97], constants_1[97], constants_2[97], constants_3[97])
    out_term_const_3 = _lanes(constants_0[98], constants_1[98], constants_2[98], constants_3[98])
    out_term_const_4 = _lanes(constants_0[99], constants_1[99], constants_2[99], constants_3[99])
    out_term_const_5 = _lanes(constants_0[100], constants_1[100], constants_2[100], constants_3[100])
    out_term_const_6 = _lanes(constants_0[101], constants_1[101], constants_2[101], constants_3[101])
    out_term_const_7 = _lanes(constants_0[102], constants_1[102], constants_2[102], constants_3[102])
    out_term_const_8 = _lanes(constants_0[103], constants_1[103], constants_2[103], constants_3[103])
    out_term_const_9 = _lanes(constants_0[104], constants_1[104], constants_2[104], constants_3[104])
    out_term_const_10 = _lanes(constants_0[105], constants_1[105], constants_2[105], constants_3[105])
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
    rotation[1, 1], rotation[1, 0] = _sincos(numpy.pi * ((-w1) - (0)) / L)
    rotation[2, 1], rotation[2, 0] = _sincos(numpy.pi * ((-f1 + s3 - w2) - (0)) / L)
    rotation[3, 1], rotation[3, 0] = _sincos(numpy.pi * ((-f1 - w2) - (0)) / L)
    rotation[4, 1], rotation[4, 0] = _sincos(numpy.pi * ((-f1 - s3 - w2) - (0)) / L)
    start_0 = _lanes(state0[0, 0], state0[1, 0], state0[2, 0], state0[3, 0])
    start_rate_0 = _lanes(state0[0, nq + 0], state0[1, nq + 0], state0[2, nq + 0], state0[3, nq + 0])
    y_t1 = start_0
    y_t1_dot = start_rate_0
    start_1 = _lanes(state0[0, 1], state0[1, 1], state0[2, 1], state0[3, 1])
    start_rate_1 = _lanes(state0[0, nq + 1], state0[1, nq + 1], state0[2, nq + 1], state0[3, nq + 1])
    y_t2 = start_1
    y_t2_dot = start_rate_1
    start_2 = _lanes(state0[0, 2], state0[1, 2], state0[2, 2], state0[3, 2])
    start_rate_2 = _lanes(state0[0, nq + 2], state0[1, nq + 2], state0[2, nq + 2], state0[3, nq + 2])
    y_t3 = start_2
    y_t3_dot = start_rate_2
    start_3 = _lanes(state0[0, 3], state0[1, 3], state0[2, 3], state0[3, 3])
    start_rate_3 = _lanes(state0[0, nq + 3], state0[1, nq + 3], state0[2, nq + 3], state0[3, nq + 3])
    y_t4 = start_3
    y_t4_dot = start_rate_3
    start_4 = _lanes(state0[0, 4], state0[1, 4], state0[2, 4], state0[3, 4])
    start_rate_4 = _lanes(state0[0, nq + 4], state0[1, nq + 4], state0[2, nq + 4], state0[3, nq + 4])
    y_t5 = start_4
    y_t5_dot = start_rate_4
    start_5 = _lanes(state0[0, 5], state0[1, 5], state0[2, 5], state0[3, 5])
    start_rate_5 = _lanes(state0[0, nq + 5], state0[1, nq + 5], state0[2, nq + 5], state0[3, nq + 5])
    y_1 = start_5
    y_1_dot = start_rate_5
    start_6 = _lanes(state0[0, 6], state0[1, 6], state0[2, 6], state0[3, 6])
    start_rate_6 = _lanes(state0[0, nq + 6], state0[1, nq + 6], state0[2, nq + 6], state0[3, nq + 6])
    theta1 = start_6
    theta1_dot = start_rate_6
    start_7 = _lanes(state0[0, 7], state0[1, 7], state0[2, 7], state0[3, 7])
    start_rate_7 = _lanes(state0[0, nq + 7], state0[1, nq + 7], state0[2, nq + 7], state0[3, nq + 7])
    theta2 = start_7
    theta2_dot = start_rate_7
    t = time[0]
    u = u0 + v * t + 0.5 * a * t * t
    if sine:
        _sine_blocks(u + 0, u + 0, bridge, scale, dscale, rotation, shapes, first, first)
    else:
        positions[0] = u + 0
        positions[1] = u + -w1
        positions[2] = u + -f1 + s3 - w2
        positions[3] = u + -f1 - w2
        positions[4] = u + -f1 - s3 - w2
        for k in range(N_CONTACTS):
            _table_blocks(positions[k], bridge, n_modes, shapes, first, k)
    road_end_1, road_slope_end_1 = _road_cases(road, u + 0)

    xi = u + 0
    Lambda_1 = 1.0 if 0.0 < xi < L else 0.0
    gamma_1 = 1.0
    road_end_2, road_slope_end_2 = _road_cases(road, u + -w1)

    xi = u + -w1
    Lambda_2 = 1.0 if 0.0 < xi < L else 0.0
    gamma_2 = 1.0
    road_end_3, road_slope_end_3 = _road_cases(road, u + -f1 + s3 - w2)

    xi = u + -f1 + s3 - w2
    Lambda_3 = 1.0 if 0.0 < xi < L else 0.0
    gamma_3 = 1.0
    road_end_4, road_slope_end_4 = _road_cases(road, u + -f1 - w2)

    xi = u + -f1 - w2
    Lambda_4 = 1.0 if 0.0 < xi < L else 0.0
    gamma_4 = 1.0
    road_end_5, road_slope_end_5 = _road_cases(road, u + -f1 - s3 - w2)

    xi = u + -f1 - s3 - w2
    Lambda_5 = 1.0 if 0.0 < xi < L else 0.0
    gamma_5 = 1.0
    # the contact sums' LANES partial sums, a row each (LANES rows per sum)
    partial = numpy.zeros((15 * LANES, CASES))
    for j in range(npad):
        position = _load2(xq, j, 0)
        rate = _load2(xqd, j, 0)
        lane = j % LANES
        _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[first + 0, j] * position)
        _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[first + 0, j] * rate)
        _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[first + 5, j] * position)
        _store2(partial, 12 + lane, 0, _load2(partial, 12 + lane, 0) + shapes[first + 1, j] * position)
        _store2(partial, 16 + lane, 0, _load2(partial, 16 + lane, 0) + shapes[first + 1, j] * rate)
        _store2(partial, 20 + lane, 0, _load2(partial, 20 + lane, 0) + shapes[first + 6, j] * position)
        _store2(partial, 24 + lane, 0, _load2(partial, 24 + lane, 0) + shapes[first + 2, j] * position)
        _store2(partial, 28 + lane, 0, _load2(partial, 28 + lane, 0) + shapes[first + 2, j] * rate)
        _store2(partial, 32 + lane, 0, _load2(partial, 32 + lane, 0) + shapes[first + 7, j] * position)
        _store2(partial, 36 + lane, 0, _load2(partial, 36 + lane, 0) + shapes[first + 3, j] * position)
        _store2(partial, 40 + lane, 0, _load2(partial, 40 + lane, 0) + shapes[first + 3, j] * rate)
        _store2(partial, 44 + lane, 0, _load2(partial, 44 + lane, 0) + shapes[first + 8, j] * position)
        _store2(partial, 48 + lane, 0, _load2(partial, 48 + lane, 0) + shapes[first + 4, j] * position)
        _store2(partial, 52 + lane, 0, _load2(partial, 52 + lane, 0) + shapes[first + 4, j] * rate)
        _store2(partial, 56 + lane, 0, _load2(partial, 56 + lane, 0) + shapes[first + 9, j] * position)
    deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                      + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
    velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                      + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
    slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                      + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))
    deflection_2 = ((_load2(partial, 12, 0) + _load2(partial, 13, 0))
                      + (_load2(partial, 14, 0) + _load2(partial, 15, 0)))
    velocity_2 = ((_load2(partial, 16, 0) + _load2(partial, 17, 0))
                      + (_load2(partial, 18, 0) + _load2(partial, 19, 0)))
    slope_2 = ((_load2(partial, 20, 0) + _load2(partial, 21, 0))
                      + (_load2(partial, 22, 0) + _load2(partial, 23, 0)))
    deflection_3 = ((_load2(partial, 24, 0) + _load2(partial, 25, 0))
                      + (_load2(partial, 26, 0) + _load2(partial, 27, 0)))
    velocity_3 = ((_load2(partial, 28, 0) + _load2(partial, 29, 0))
                      + (_load2(partial, 30, 0) + _load2(partial, 31, 0)))
    slope_3 = ((_load2(partial, 32, 0) + _load2(partial, 33, 0))
                      + (_load2(partial, 34, 0) + _load2(partial, 35, 0)))
    deflection_4 = ((_load2(partial, 36, 0) + _load2(partial, 37, 0))
                      + (_load2(partial, 38, 0) + _load2(partial, 39, 0)))
    velocity_4 = ((_load2(partial, 40, 0) + _load2(partial, 41, 0))
                      + (_load2(partial, 42, 0) + _load2(partial, 43, 0)))
    slope_4 = ((_load2(partial, 44, 0) + _load2(partial, 45, 0))
                      + (_load2(partial, 46, 0) + _load2(partial, 47, 0)))
    deflection_5 = ((_load2(partial, 48, 0) + _load2(partial, 49, 0))
                      + (_load2(partial, 50, 0) + _load2(partial, 51, 0)))
    velocity_5 = ((_load2(partial, 52, 0) + _load2(partial, 53, 0))
                      + (_load2(partial, 54, 0) + _load2(partial, 55, 0)))
    slope_5 = ((_load2(partial, 56, 0) + _load2(partial, 57, 0))
                      + (_load2(partial, 58, 0) + _load2(partial, 59, 0)))
    u_ddot = a
    n_steps = time.shape[0] - 1
    for s in range(n_steps + 1):
        t = time[s]
        _store2(states, s, CASES * 0, start_0)
        _store2(states, s, CASES * (nq + 0), start_rate_0)
        _store2(states, s, CASES * 1, start_1)
        _store2(states, s, CASES * (nq + 1), start_rate_1)
        _store2(states, s, CASES * 2, start_2)
        _store2(states, s, CASES * (nq + 2), start_rate_2)
        _store2(states, s, CASES * 3, start_3)
        _store2(states, s, CASES * (nq + 3), start_rate_3)
        _store2(states, s, CASES * 4, start_4)
        _store2(states, s, CASES * (nq + 4), start_rate_4)
        _store2(states, s, CASES * 5, start_5)
        _store2(states, s, CASES * (nq + 5), start_rate_5)
        _store2(states, s, CASES * 6, start_6)
        _store2(states, s, CASES * (nq + 6), start_rate_6)
        _store2(states, s, CASES * 7, start_7)
        _store2(states, s, CASES * (nq + 7), start_rate_7)
        for j in range(n_modes):
            _store2(states, s, CASES * (N_VEHICLE + j), _load2(xq, j, 0))
            _store2(states, s, CASES * (nq + N_VEHICLE + j), _load2(xqd, j, 0))
        road_start_1 = road_end_1
        road_slope_start_1 = road_slope_end_1
        road_start_2 = road_end_2
        road_slope_start_2 = road_slope_end_2
        road_start_3 = road_end_3
        road_slope_start_3 = road_slope_end_3
        road_start_4 = road_end_4
        road_slope_start_4 = road_slope_end_4
        road_start_5 = road_end_5
        road_slope_start_5 = road_slope_end_5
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

            xi = u_mid + -w1
            Lambda_2 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_2, road_slope_mid_2 = _road_cases(road, xi)

            road_end_2, road_slope_end_2 = _road_cases(road, u_end + -w1)

            xi = u_mid + -f1 + s3 - w2
            Lambda_3 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_3, road_slope_mid_3 = _road_cases(road, xi)

            road_end_3, road_slope_end_3 = _road_cases(road, u_end + -f1 + s3 - w2)

            xi = u_mid + -f1 - w2
            Lambda_4 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_4, road_slope_mid_4 = _road_cases(road, xi)

            road_end_4, road_slope_end_4 = _road_cases(road, u_end + -f1 - w2)

            xi = u_mid + -f1 - s3 - w2
            Lambda_5 = 1.0 if 0.0 < xi < L else 0.0
            road_mid_5, road_slope_mid_5 = _road_cases(road, xi)

            road_end_5, road_slope_end_5 = _road_cases(road, u_end + -f1 - s3 - w2)

            if sine:
                _sine_blocks(u_mid + 0, u_end + 0, bridge, scale, dscale, rotation, shapes, middle, final)
            else:
                positions[0] = u_mid + 0
                positions[5] = u_end + 0
                positions[1] = u_mid + -w1
                positions[6] = u_end + -w1
                positions[2] = u_mid + -f1 + s3 - w2
                positions[7] = u_end + -f1 + s3 - w2
                positions[3] = u_mid + -f1 - w2
                positions[8] = u_end + -f1 - w2
                positions[4] = u_mid + -f1 - s3 - w2
                positions[9] = u_end + -f1 - s3 - w2
                for k in range(2 * N_CONTACTS):
                    _table_blocks(positions[k], bridge, n_modes, shapes,
                                  middle if k < N_CONTACTS else final, k % N_CONTACTS)
        u_dot = u_dot_start
        r_1 = road_start_1
        dr_1 = road_slope_start_1
        r_2 = road_start_2
        dr_2 = road_slope_start_2
        r_3 = road_start_3
        dr_3 = road_slope_start_3
        r_4 = road_start_4
        dr_4 = road_slope_start_4
        r_5 = road_start_5
        dr_5 = road_slope_start_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14
        _store2(accelerations, s, CASES * 0, vehicle_acceleration_0)
        _store2(accelerations, s, CASES * 1, vehicle_acceleration_1)
        _store2(accelerations, s, CASES * 2, vehicle_acceleration_2)
        _store2(accelerations, s, CASES * 3, vehicle_acceleration_3)
        _store2(accelerations, s, CASES * 4, vehicle_acceleration_4)
        _store2(accelerations, s, CASES * 5, vehicle_acceleration_5)
        _store2(accelerations, s, CASES * 6, vehicle_acceleration_6)
        _store2(accelerations, s, CASES * 7, vehicle_acceleration_7)
        # outputs at time[s]
        out_term_0 = Lambda_1*c_t1
        out_term_1 = Lambda_2*c_t2
        out_term_2 = Lambda_3*c_t3
        out_term_3 = c_t3*u_dot
        _store2(outputs, s, CASES * 0, gamma_1 * _splat(1.0) * (Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2))
        _store2(outputs, s, CASES * 1, gamma_2 * _splat(1.0) * (Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_1*slope_2*u_dot + out_term_1*velocity_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5))
        _store2(outputs, s, CASES * 2, gamma_3 * _splat(1.0) * (Lambda_3*deflection_3*k_t3 + dr_3*out_term_3 + k_t3*r_3 + out_term_2*slope_3*u_dot + out_term_2*velocity_3 + out_term_const_6*y_t3 + out_term_const_7*y_t3_dot + out_term_const_8))
        _store2(outputs, s, CASES * 3, gamma_4 * _splat(1.0) * (Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*out_term_3*slope_4 + dr_4*out_term_3 + k_t3*r_4 + out_term_const_6*y_t4 + out_term_const_7*y_t4_dot + out_term_const_9))
        _store2(outputs, s, CASES * 4, gamma_5 * _splat(1.0) * (Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*out_term_3*slope_5 + dr_5*out_term_3 + k_t3*r_5 + out_term_const_10 + out_term_const_6*y_t5 + out_term_const_7*y_t5_dot))

        if s == n_steps:
            for j in range(n_modes):
                q_i = _load2(xq, j, 0)
                q_i_dot = _load2(xqd, j, 0)
                omega2_i = _load2(omega2, j, 0)
                damping_i = _load2(damping, j, 0)
                phi_1 = shapes[first + 0, j]
                dphi_1 = shapes[first + 5, j]
                phi_2 = shapes[first + 1, j]
                dphi_2 = shapes[first + 6, j]
                phi_3 = shapes[first + 2, j]
                dphi_3 = shapes[first + 7, j]
                phi_4 = shapes[first + 3, j]
                dphi_4 = shapes[first + 8, j]
                phi_5 = shapes[first + 4, j]
                dphi_5 = shapes[first + 9, j]
                _store2(accelerations, s, CASES * (N_VEHICLE + j), contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i)
            break
        increment_0 = y_t1_dot
        increment_rate_0 = vehicle_acceleration_0
        y_t1 = start_0 + half * y_t1_dot
        y_t1_dot = start_rate_0 + half * vehicle_acceleration_0
        increment_1 = y_t2_dot
        increment_rate_1 = vehicle_acceleration_1
        y_t2 = start_1 + half * y_t2_dot
        y_t2_dot = start_rate_1 + half * vehicle_acceleration_1
        increment_2 = y_t3_dot
        increment_rate_2 = vehicle_acceleration_2
        y_t3 = start_2 + half * y_t3_dot
        y_t3_dot = start_rate_2 + half * vehicle_acceleration_2
        increment_3 = y_t4_dot
        increment_rate_3 = vehicle_acceleration_3
        y_t4 = start_3 + half * y_t4_dot
        y_t4_dot = start_rate_3 + half * vehicle_acceleration_3
        increment_4 = y_t5_dot
        increment_rate_4 = vehicle_acceleration_4
        y_t5 = start_4 + half * y_t5_dot
        y_t5_dot = start_rate_4 + half * vehicle_acceleration_4
        increment_5 = y_1_dot
        increment_rate_5 = vehicle_acceleration_5
        y_1 = start_5 + half * y_1_dot
        y_1_dot = start_rate_5 + half * vehicle_acceleration_5
        increment_6 = theta1_dot
        increment_rate_6 = vehicle_acceleration_6
        theta1 = start_6 + half * theta1_dot
        theta1_dot = start_rate_6 + half * vehicle_acceleration_6
        increment_7 = theta2_dot
        increment_rate_7 = vehicle_acceleration_7
        theta2 = start_7 + half * theta2_dot
        theta2_dot = start_rate_7 + half * vehicle_acceleration_7

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(xq, j, 0)
            q_i_dot = _load2(xqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[first + 0, j]
            dphi_1 = shapes[first + 5, j]
            phi_2 = shapes[first + 1, j]
            dphi_2 = shapes[first + 6, j]
            phi_3 = shapes[first + 2, j]
            dphi_3 = shapes[first + 7, j]
            phi_4 = shapes[first + 3, j]
            dphi_4 = shapes[first + 8, j]
            phi_5 = shapes[first + 4, j]
            dphi_5 = shapes[first + 9, j]
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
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
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[middle + 5, j] * position)
            _store2(partial, 12 + lane, 0, _load2(partial, 12 + lane, 0) + shapes[middle + 1, j] * position)
            _store2(partial, 16 + lane, 0, _load2(partial, 16 + lane, 0) + shapes[middle + 1, j] * rate)
            _store2(partial, 20 + lane, 0, _load2(partial, 20 + lane, 0) + shapes[middle + 6, j] * position)
            _store2(partial, 24 + lane, 0, _load2(partial, 24 + lane, 0) + shapes[middle + 2, j] * position)
            _store2(partial, 28 + lane, 0, _load2(partial, 28 + lane, 0) + shapes[middle + 2, j] * rate)
            _store2(partial, 32 + lane, 0, _load2(partial, 32 + lane, 0) + shapes[middle + 7, j] * position)
            _store2(partial, 36 + lane, 0, _load2(partial, 36 + lane, 0) + shapes[middle + 3, j] * position)
            _store2(partial, 40 + lane, 0, _load2(partial, 40 + lane, 0) + shapes[middle + 3, j] * rate)
            _store2(partial, 44 + lane, 0, _load2(partial, 44 + lane, 0) + shapes[middle + 8, j] * position)
            _store2(partial, 48 + lane, 0, _load2(partial, 48 + lane, 0) + shapes[middle + 4, j] * position)
            _store2(partial, 52 + lane, 0, _load2(partial, 52 + lane, 0) + shapes[middle + 4, j] * rate)
            _store2(partial, 56 + lane, 0, _load2(partial, 56 + lane, 0) + shapes[middle + 9, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))
        deflection_2 = ((_load2(partial, 12, 0) + _load2(partial, 13, 0))
                          + (_load2(partial, 14, 0) + _load2(partial, 15, 0)))
        velocity_2 = ((_load2(partial, 16, 0) + _load2(partial, 17, 0))
                          + (_load2(partial, 18, 0) + _load2(partial, 19, 0)))
        slope_2 = ((_load2(partial, 20, 0) + _load2(partial, 21, 0))
                          + (_load2(partial, 22, 0) + _load2(partial, 23, 0)))
        deflection_3 = ((_load2(partial, 24, 0) + _load2(partial, 25, 0))
                          + (_load2(partial, 26, 0) + _load2(partial, 27, 0)))
        velocity_3 = ((_load2(partial, 28, 0) + _load2(partial, 29, 0))
                          + (_load2(partial, 30, 0) + _load2(partial, 31, 0)))
        slope_3 = ((_load2(partial, 32, 0) + _load2(partial, 33, 0))
                          + (_load2(partial, 34, 0) + _load2(partial, 35, 0)))
        deflection_4 = ((_load2(partial, 36, 0) + _load2(partial, 37, 0))
                          + (_load2(partial, 38, 0) + _load2(partial, 39, 0)))
        velocity_4 = ((_load2(partial, 40, 0) + _load2(partial, 41, 0))
                          + (_load2(partial, 42, 0) + _load2(partial, 43, 0)))
        slope_4 = ((_load2(partial, 44, 0) + _load2(partial, 45, 0))
                          + (_load2(partial, 46, 0) + _load2(partial, 47, 0)))
        deflection_5 = ((_load2(partial, 48, 0) + _load2(partial, 49, 0))
                          + (_load2(partial, 50, 0) + _load2(partial, 51, 0)))
        velocity_5 = ((_load2(partial, 52, 0) + _load2(partial, 53, 0))
                          + (_load2(partial, 54, 0) + _load2(partial, 55, 0)))
        slope_5 = ((_load2(partial, 56, 0) + _load2(partial, 57, 0))
                          + (_load2(partial, 58, 0) + _load2(partial, 59, 0)))

        for j in range(n_modes):
            _store2(accelerations, s, CASES * (N_VEHICLE + j), _load2(qdd, j, 0))
        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        r_2 = road_mid_2
        dr_2 = road_slope_mid_2
        r_3 = road_mid_3
        dr_3 = road_slope_mid_3
        r_4 = road_mid_4
        dr_4 = road_slope_mid_4
        r_5 = road_mid_5
        dr_5 = road_slope_mid_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14

        increment_0 += 2.0 * y_t1_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_t1 = start_0 + half * y_t1_dot
        y_t1_dot = start_rate_0 + half * vehicle_acceleration_0
        increment_1 += 2.0 * y_t2_dot
        increment_rate_1 += 2.0 * vehicle_acceleration_1
        y_t2 = start_1 + half * y_t2_dot
        y_t2_dot = start_rate_1 + half * vehicle_acceleration_1
        increment_2 += 2.0 * y_t3_dot
        increment_rate_2 += 2.0 * vehicle_acceleration_2
        y_t3 = start_2 + half * y_t3_dot
        y_t3_dot = start_rate_2 + half * vehicle_acceleration_2
        increment_3 += 2.0 * y_t4_dot
        increment_rate_3 += 2.0 * vehicle_acceleration_3
        y_t4 = start_3 + half * y_t4_dot
        y_t4_dot = start_rate_3 + half * vehicle_acceleration_3
        increment_4 += 2.0 * y_t5_dot
        increment_rate_4 += 2.0 * vehicle_acceleration_4
        y_t5 = start_4 + half * y_t5_dot
        y_t5_dot = start_rate_4 + half * vehicle_acceleration_4
        increment_5 += 2.0 * y_1_dot
        increment_rate_5 += 2.0 * vehicle_acceleration_5
        y_1 = start_5 + half * y_1_dot
        y_1_dot = start_rate_5 + half * vehicle_acceleration_5
        increment_6 += 2.0 * theta1_dot
        increment_rate_6 += 2.0 * vehicle_acceleration_6
        theta1 = start_6 + half * theta1_dot
        theta1_dot = start_rate_6 + half * vehicle_acceleration_6
        increment_7 += 2.0 * theta2_dot
        increment_rate_7 += 2.0 * vehicle_acceleration_7
        theta2 = start_7 + half * theta2_dot
        theta2_dot = start_rate_7 + half * vehicle_acceleration_7

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(zq, j, 0)
            q_i_dot = _load2(zqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[middle + 0, j]
            dphi_1 = shapes[middle + 5, j]
            phi_2 = shapes[middle + 1, j]
            dphi_2 = shapes[middle + 6, j]
            phi_3 = shapes[middle + 2, j]
            dphi_3 = shapes[middle + 7, j]
            phi_4 = shapes[middle + 3, j]
            dphi_4 = shapes[middle + 8, j]
            phi_5 = shapes[middle + 4, j]
            dphi_5 = shapes[middle + 9, j]
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            _store2(increment_q, j, 0, _load2(increment_q, j, 0) + 2.0 * q_i_dot)
            _store2(increment_qd, j, 0, _load2(increment_qd, j, 0) + 2.0 * mode_acceleration)
            position = _load2(xq, j, 0) + half * q_i_dot
            rate = _load2(xqd, j, 0) + half * mode_acceleration
            _store2(zq, j, 0, position)
            _store2(zqd, j, 0, rate)
            lane = j % LANES
            _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[middle + 0, j] * position)
            _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[middle + 0, j] * rate)
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[middle + 5, j] * position)
            _store2(partial, 12 + lane, 0, _load2(partial, 12 + lane, 0) + shapes[middle + 1, j] * position)
            _store2(partial, 16 + lane, 0, _load2(partial, 16 + lane, 0) + shapes[middle + 1, j] * rate)
            _store2(partial, 20 + lane, 0, _load2(partial, 20 + lane, 0) + shapes[middle + 6, j] * position)
            _store2(partial, 24 + lane, 0, _load2(partial, 24 + lane, 0) + shapes[middle + 2, j] * position)
            _store2(partial, 28 + lane, 0, _load2(partial, 28 + lane, 0) + shapes[middle + 2, j] * rate)
            _store2(partial, 32 + lane, 0, _load2(partial, 32 + lane, 0) + shapes[middle + 7, j] * position)
            _store2(partial, 36 + lane, 0, _load2(partial, 36 + lane, 0) + shapes[middle + 3, j] * position)
            _store2(partial, 40 + lane, 0, _load2(partial, 40 + lane, 0) + shapes[middle + 3, j] * rate)
            _store2(partial, 44 + lane, 0, _load2(partial, 44 + lane, 0) + shapes[middle + 8, j] * position)
            _store2(partial, 48 + lane, 0, _load2(partial, 48 + lane, 0) + shapes[middle + 4, j] * position)
            _store2(partial, 52 + lane, 0, _load2(partial, 52 + lane, 0) + shapes[middle + 4, j] * rate)
            _store2(partial, 56 + lane, 0, _load2(partial, 56 + lane, 0) + shapes[middle + 9, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))
        deflection_2 = ((_load2(partial, 12, 0) + _load2(partial, 13, 0))
                          + (_load2(partial, 14, 0) + _load2(partial, 15, 0)))
        velocity_2 = ((_load2(partial, 16, 0) + _load2(partial, 17, 0))
                          + (_load2(partial, 18, 0) + _load2(partial, 19, 0)))
        slope_2 = ((_load2(partial, 20, 0) + _load2(partial, 21, 0))
                          + (_load2(partial, 22, 0) + _load2(partial, 23, 0)))
        deflection_3 = ((_load2(partial, 24, 0) + _load2(partial, 25, 0))
                          + (_load2(partial, 26, 0) + _load2(partial, 27, 0)))
        velocity_3 = ((_load2(partial, 28, 0) + _load2(partial, 29, 0))
                          + (_load2(partial, 30, 0) + _load2(partial, 31, 0)))
        slope_3 = ((_load2(partial, 32, 0) + _load2(partial, 33, 0))
                          + (_load2(partial, 34, 0) + _load2(partial, 35, 0)))
        deflection_4 = ((_load2(partial, 36, 0) + _load2(partial, 37, 0))
                          + (_load2(partial, 38, 0) + _load2(partial, 39, 0)))
        velocity_4 = ((_load2(partial, 40, 0) + _load2(partial, 41, 0))
                          + (_load2(partial, 42, 0) + _load2(partial, 43, 0)))
        slope_4 = ((_load2(partial, 44, 0) + _load2(partial, 45, 0))
                          + (_load2(partial, 46, 0) + _load2(partial, 47, 0)))
        deflection_5 = ((_load2(partial, 48, 0) + _load2(partial, 49, 0))
                          + (_load2(partial, 50, 0) + _load2(partial, 51, 0)))
        velocity_5 = ((_load2(partial, 52, 0) + _load2(partial, 53, 0))
                          + (_load2(partial, 54, 0) + _load2(partial, 55, 0)))
        slope_5 = ((_load2(partial, 56, 0) + _load2(partial, 57, 0))
                          + (_load2(partial, 58, 0) + _load2(partial, 59, 0)))

        u_dot = u_dot_mid
        r_1 = road_mid_1
        dr_1 = road_slope_mid_1
        r_2 = road_mid_2
        dr_2 = road_slope_mid_2
        r_3 = road_mid_3
        dr_3 = road_slope_mid_3
        r_4 = road_mid_4
        dr_4 = road_slope_mid_4
        r_5 = road_mid_5
        dr_5 = road_slope_mid_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14

        increment_0 += 2.0 * y_t1_dot
        increment_rate_0 += 2.0 * vehicle_acceleration_0
        y_t1 = start_0 + dt * y_t1_dot
        y_t1_dot = start_rate_0 + dt * vehicle_acceleration_0
        increment_1 += 2.0 * y_t2_dot
        increment_rate_1 += 2.0 * vehicle_acceleration_1
        y_t2 = start_1 + dt * y_t2_dot
        y_t2_dot = start_rate_1 + dt * vehicle_acceleration_1
        increment_2 += 2.0 * y_t3_dot
        increment_rate_2 += 2.0 * vehicle_acceleration_2
        y_t3 = start_2 + dt * y_t3_dot
        y_t3_dot = start_rate_2 + dt * vehicle_acceleration_2
        increment_3 += 2.0 * y_t4_dot
        increment_rate_3 += 2.0 * vehicle_acceleration_3
        y_t4 = start_3 + dt * y_t4_dot
        y_t4_dot = start_rate_3 + dt * vehicle_acceleration_3
        increment_4 += 2.0 * y_t5_dot
        increment_rate_4 += 2.0 * vehicle_acceleration_4
        y_t5 = start_4 + dt * y_t5_dot
        y_t5_dot = start_rate_4 + dt * vehicle_acceleration_4
        increment_5 += 2.0 * y_1_dot
        increment_rate_5 += 2.0 * vehicle_acceleration_5
        y_1 = start_5 + dt * y_1_dot
        y_1_dot = start_rate_5 + dt * vehicle_acceleration_5
        increment_6 += 2.0 * theta1_dot
        increment_rate_6 += 2.0 * vehicle_acceleration_6
        theta1 = start_6 + dt * theta1_dot
        theta1_dot = start_rate_6 + dt * vehicle_acceleration_6
        increment_7 += 2.0 * theta2_dot
        increment_rate_7 += 2.0 * vehicle_acceleration_7
        theta2 = start_7 + dt * theta2_dot
        theta2_dot = start_rate_7 + dt * vehicle_acceleration_7

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(zq, j, 0)
            q_i_dot = _load2(zqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[middle + 0, j]
            dphi_1 = shapes[middle + 5, j]
            phi_2 = shapes[middle + 1, j]
            dphi_2 = shapes[middle + 6, j]
            phi_3 = shapes[middle + 2, j]
            dphi_3 = shapes[middle + 7, j]
            phi_4 = shapes[middle + 3, j]
            dphi_4 = shapes[middle + 8, j]
            phi_5 = shapes[middle + 4, j]
            dphi_5 = shapes[middle + 9, j]
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            _store2(increment_q, j, 0, _load2(increment_q, j, 0) + 2.0 * q_i_dot)
            _store2(increment_qd, j, 0, _load2(increment_qd, j, 0) + 2.0 * mode_acceleration)
            position = _load2(xq, j, 0) + dt * q_i_dot
            rate = _load2(xqd, j, 0) + dt * mode_acceleration
            _store2(zq, j, 0, position)
            _store2(zqd, j, 0, rate)
            lane = j % LANES
            _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[final + 0, j] * position)
            _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[final + 0, j] * rate)
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[final + 5, j] * position)
            _store2(partial, 12 + lane, 0, _load2(partial, 12 + lane, 0) + shapes[final + 1, j] * position)
            _store2(partial, 16 + lane, 0, _load2(partial, 16 + lane, 0) + shapes[final + 1, j] * rate)
            _store2(partial, 20 + lane, 0, _load2(partial, 20 + lane, 0) + shapes[final + 6, j] * position)
            _store2(partial, 24 + lane, 0, _load2(partial, 24 + lane, 0) + shapes[final + 2, j] * position)
            _store2(partial, 28 + lane, 0, _load2(partial, 28 + lane, 0) + shapes[final + 2, j] * rate)
            _store2(partial, 32 + lane, 0, _load2(partial, 32 + lane, 0) + shapes[final + 7, j] * position)
            _store2(partial, 36 + lane, 0, _load2(partial, 36 + lane, 0) + shapes[final + 3, j] * position)
            _store2(partial, 40 + lane, 0, _load2(partial, 40 + lane, 0) + shapes[final + 3, j] * rate)
            _store2(partial, 44 + lane, 0, _load2(partial, 44 + lane, 0) + shapes[final + 8, j] * position)
            _store2(partial, 48 + lane, 0, _load2(partial, 48 + lane, 0) + shapes[final + 4, j] * position)
            _store2(partial, 52 + lane, 0, _load2(partial, 52 + lane, 0) + shapes[final + 4, j] * rate)
            _store2(partial, 56 + lane, 0, _load2(partial, 56 + lane, 0) + shapes[final + 9, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))
        deflection_2 = ((_load2(partial, 12, 0) + _load2(partial, 13, 0))
                          + (_load2(partial, 14, 0) + _load2(partial, 15, 0)))
        velocity_2 = ((_load2(partial, 16, 0) + _load2(partial, 17, 0))
                          + (_load2(partial, 18, 0) + _load2(partial, 19, 0)))
        slope_2 = ((_load2(partial, 20, 0) + _load2(partial, 21, 0))
                          + (_load2(partial, 22, 0) + _load2(partial, 23, 0)))
        deflection_3 = ((_load2(partial, 24, 0) + _load2(partial, 25, 0))
                          + (_load2(partial, 26, 0) + _load2(partial, 27, 0)))
        velocity_3 = ((_load2(partial, 28, 0) + _load2(partial, 29, 0))
                          + (_load2(partial, 30, 0) + _load2(partial, 31, 0)))
        slope_3 = ((_load2(partial, 32, 0) + _load2(partial, 33, 0))
                          + (_load2(partial, 34, 0) + _load2(partial, 35, 0)))
        deflection_4 = ((_load2(partial, 36, 0) + _load2(partial, 37, 0))
                          + (_load2(partial, 38, 0) + _load2(partial, 39, 0)))
        velocity_4 = ((_load2(partial, 40, 0) + _load2(partial, 41, 0))
                          + (_load2(partial, 42, 0) + _load2(partial, 43, 0)))
        slope_4 = ((_load2(partial, 44, 0) + _load2(partial, 45, 0))
                          + (_load2(partial, 46, 0) + _load2(partial, 47, 0)))
        deflection_5 = ((_load2(partial, 48, 0) + _load2(partial, 49, 0))
                          + (_load2(partial, 50, 0) + _load2(partial, 51, 0)))
        velocity_5 = ((_load2(partial, 52, 0) + _load2(partial, 53, 0))
                          + (_load2(partial, 54, 0) + _load2(partial, 55, 0)))
        slope_5 = ((_load2(partial, 56, 0) + _load2(partial, 57, 0))
                          + (_load2(partial, 58, 0) + _load2(partial, 59, 0)))

        u_dot = u_dot_end
        r_1 = road_end_1
        dr_1 = road_slope_end_1
        r_2 = road_end_2
        dr_2 = road_slope_end_2
        r_3 = road_end_3
        dr_3 = road_slope_end_3
        r_4 = road_end_4
        dr_4 = road_slope_end_4
        r_5 = road_end_5
        dr_5 = road_slope_end_5
        term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
        term_1 = Lambda_1*c_t1
        term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
        term_3 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
        term_4 = Lambda_2*c_t2
        term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
        term_6 = Lambda_3*c_t3
        term_7 = c_t3*u_dot
        term_8 = Lambda_3*deflection_3*k_t3 + dr_3*term_7 + k_t3*r_3 + slope_3*term_6*u_dot + term_6*velocity_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
        term_9 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
        term_10 = term_const_11*theta1 + term_const_12*theta2 + y_1
        term_11 = c3*(s3*theta2_dot + term_9 - y_t3_dot) + k3*(s3*theta2 + term_10 - y_t3)
        term_12 = c3*(term_9 - y_t4_dot) + k3*(term_10 - y_t4)
        term_13 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*slope_4*term_7 + dr_4*term_7 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
        term_14 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*slope_5*term_7 + dr_5*term_7 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
        term_15 = c3*(term_9 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_10 + term_const_20*theta2 - y_t5)
        vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
        vehicle_acceleration_1 = term_3*term_const_6 + term_5*term_const_6 + term_const_10
        vehicle_acceleration_2 = term_11*term_const_13 + term_8*term_const_13 + term_const_17
        vehicle_acceleration_3 = term_12*term_const_13 + term_13*term_const_13 + term_const_19
        vehicle_acceleration_4 = term_14*term_const_13 + term_15*term_const_13 + term_const_22
        vehicle_acceleration_5 = term_0*term_const_24 + term_11*term_const_27 + term_12*term_const_25 + term_15*term_const_26 + term_3*term_const_23
        vehicle_acceleration_6 = term_0*term_const_29 + term_11*term_const_32 + term_12*term_const_30 + term_15*term_const_31 + term_3*term_const_28
        vehicle_acceleration_7 = term_0*term_const_37 + term_11*term_const_35 + term_12*term_const_33 + term_15*term_const_34 + term_3*term_const_36
        contact_load_1 = -Lambda_1*term_2
        contact_load_2 = -Lambda_2*term_5
        contact_load_3 = -Lambda_3*term_8
        contact_load_4 = -Lambda_4*term_13
        contact_load_5 = -Lambda_5*term_14

        start_0 = start_0 + sixth * (increment_0 + y_t1_dot)
        start_rate_0 = start_rate_0 + sixth * (increment_rate_0 + vehicle_acceleration_0)
        y_t1 = start_0
        y_t1_dot = start_rate_0
        start_1 = start_1 + sixth * (increment_1 + y_t2_dot)
        start_rate_1 = start_rate_1 + sixth * (increment_rate_1 + vehicle_acceleration_1)
        y_t2 = start_1
        y_t2_dot = start_rate_1
        start_2 = start_2 + sixth * (increment_2 + y_t3_dot)
        start_rate_2 = start_rate_2 + sixth * (increment_rate_2 + vehicle_acceleration_2)
        y_t3 = start_2
        y_t3_dot = start_rate_2
        start_3 = start_3 + sixth * (increment_3 + y_t4_dot)
        start_rate_3 = start_rate_3 + sixth * (increment_rate_3 + vehicle_acceleration_3)
        y_t4 = start_3
        y_t4_dot = start_rate_3
        start_4 = start_4 + sixth * (increment_4 + y_t5_dot)
        start_rate_4 = start_rate_4 + sixth * (increment_rate_4 + vehicle_acceleration_4)
        y_t5 = start_4
        y_t5_dot = start_rate_4
        start_5 = start_5 + sixth * (increment_5 + y_1_dot)
        start_rate_5 = start_rate_5 + sixth * (increment_rate_5 + vehicle_acceleration_5)
        y_1 = start_5
        y_1_dot = start_rate_5
        start_6 = start_6 + sixth * (increment_6 + theta1_dot)
        start_rate_6 = start_rate_6 + sixth * (increment_rate_6 + vehicle_acceleration_6)
        theta1 = start_6
        theta1_dot = start_rate_6
        start_7 = start_7 + sixth * (increment_7 + theta2_dot)
        start_rate_7 = start_rate_7 + sixth * (increment_rate_7 + vehicle_acceleration_7)
        theta2 = start_7
        theta2_dot = start_rate_7

        partial[:, :] = 0.0
        for j in range(npad):
            q_i = _load2(zq, j, 0)
            q_i_dot = _load2(zqd, j, 0)
            omega2_i = _load2(omega2, j, 0)
            damping_i = _load2(damping, j, 0)
            phi_1 = shapes[final + 0, j]
            dphi_1 = shapes[final + 5, j]
            phi_2 = shapes[final + 1, j]
            dphi_2 = shapes[final + 6, j]
            phi_3 = shapes[final + 2, j]
            dphi_3 = shapes[final + 7, j]
            phi_4 = shapes[final + 3, j]
            dphi_4 = shapes[final + 8, j]
            phi_5 = shapes[final + 4, j]
            dphi_5 = shapes[final + 9, j]
            mode_acceleration = contact_load_1*phi_1 + contact_load_2*phi_2 + contact_load_3*phi_3 + contact_load_4*phi_4 + contact_load_5*phi_5 - damping_i*q_i_dot - omega2_i*q_i
            position = _load2(xq, j, 0) + sixth * (_load2(increment_q, j, 0) + q_i_dot)
            rate = _load2(xqd, j, 0) + sixth * (_load2(increment_qd, j, 0) + mode_acceleration)
            _store2(xq, j, 0, position)
            _store2(xqd, j, 0, rate)
            lane = j % LANES
            _store2(partial, 0 + lane, 0, _load2(partial, 0 + lane, 0) + shapes[final + 0, j] * position)
            _store2(partial, 4 + lane, 0, _load2(partial, 4 + lane, 0) + shapes[final + 0, j] * rate)
            _store2(partial, 8 + lane, 0, _load2(partial, 8 + lane, 0) + shapes[final + 5, j] * position)
            _store2(partial, 12 + lane, 0, _load2(partial, 12 + lane, 0) + shapes[final + 1, j] * position)
            _store2(partial, 16 + lane, 0, _load2(partial, 16 + lane, 0) + shapes[final + 1, j] * rate)
            _store2(partial, 20 + lane, 0, _load2(partial, 20 + lane, 0) + shapes[final + 6, j] * position)
            _store2(partial, 24 + lane, 0, _load2(partial, 24 + lane, 0) + shapes[final + 2, j] * position)
            _store2(partial, 28 + lane, 0, _load2(partial, 28 + lane, 0) + shapes[final + 2, j] * rate)
            _store2(partial, 32 + lane, 0, _load2(partial, 32 + lane, 0) + shapes[final + 7, j] * position)
            _store2(partial, 36 + lane, 0, _load2(partial, 36 + lane, 0) + shapes[final + 3, j] * position)
            _store2(partial, 40 + lane, 0, _load2(partial, 40 + lane, 0) + shapes[final + 3, j] * rate)
            _store2(partial, 44 + lane, 0, _load2(partial, 44 + lane, 0) + shapes[final + 8, j] * position)
            _store2(partial, 48 + lane, 0, _load2(partial, 48 + lane, 0) + shapes[final + 4, j] * position)
            _store2(partial, 52 + lane, 0, _load2(partial, 52 + lane, 0) + shapes[final + 4, j] * rate)
            _store2(partial, 56 + lane, 0, _load2(partial, 56 + lane, 0) + shapes[final + 9, j] * position)
        deflection_1 = ((_load2(partial, 0, 0) + _load2(partial, 1, 0))
                          + (_load2(partial, 2, 0) + _load2(partial, 3, 0)))
        velocity_1 = ((_load2(partial, 4, 0) + _load2(partial, 5, 0))
                          + (_load2(partial, 6, 0) + _load2(partial, 7, 0)))
        slope_1 = ((_load2(partial, 8, 0) + _load2(partial, 9, 0))
                          + (_load2(partial, 10, 0) + _load2(partial, 11, 0)))
        deflection_2 = ((_load2(partial, 12, 0) + _load2(partial, 13, 0))
                          + (_load2(partial, 14, 0) + _load2(partial, 15, 0)))
        velocity_2 = ((_load2(partial, 16, 0) + _load2(partial, 17, 0))
                          + (_load2(partial, 18, 0) + _load2(partial, 19, 0)))
        slope_2 = ((_load2(partial, 20, 0) + _load2(partial, 21, 0))
                          + (_load2(partial, 22, 0) + _load2(partial, 23, 0)))
        deflection_3 = ((_load2(partial, 24, 0) + _load2(partial, 25, 0))
                          + (_load2(partial, 26, 0) + _load2(partial, 27, 0)))
        velocity_3 = ((_load2(partial, 28, 0) + _load2(partial, 29, 0))
                          + (_load2(partial, 30, 0) + _load2(partial, 31, 0)))
        slope_3 = ((_load2(partial, 32, 0) + _load2(partial, 33, 0))
                          + (_load2(partial, 34, 0) + _load2(partial, 35, 0)))
        deflection_4 = ((_load2(partial, 36, 0) + _load2(partial, 37, 0))
                          + (_load2(partial, 38, 0) + _load2(partial, 39, 0)))
        velocity_4 = ((_load2(partial, 40, 0) + _load2(partial, 41, 0))
                          + (_load2(partial, 42, 0) + _load2(partial, 43, 0)))
        slope_4 = ((_load2(partial, 44, 0) + _load2(partial, 45, 0))
                          + (_load2(partial, 46, 0) + _load2(partial, 47, 0)))
        deflection_5 = ((_load2(partial, 48, 0) + _load2(partial, 49, 0))
                          + (_load2(partial, 50, 0) + _load2(partial, 51, 0)))
        velocity_5 = ((_load2(partial, 52, 0) + _load2(partial, 53, 0))
                          + (_load2(partial, 54, 0) + _load2(partial, 55, 0)))
        slope_5 = ((_load2(partial, 56, 0) + _load2(partial, 57, 0))
                          + (_load2(partial, 58, 0) + _load2(partial, 59, 0)))

        # 1.0 in the lane of a case with a state entry past its limit (or NaN)
        beyond = _splat(0.0)
        beyond = _beyond(beyond, start_0, _load2(case_limits, 0, 0))
        beyond = _beyond(beyond, start_rate_0, _load2(case_limits, nq + 0, 0))
        beyond = _beyond(beyond, start_1, _load2(case_limits, 1, 0))
        beyond = _beyond(beyond, start_rate_1, _load2(case_limits, nq + 1, 0))
        beyond = _beyond(beyond, start_2, _load2(case_limits, 2, 0))
        beyond = _beyond(beyond, start_rate_2, _load2(case_limits, nq + 2, 0))
        beyond = _beyond(beyond, start_3, _load2(case_limits, 3, 0))
        beyond = _beyond(beyond, start_rate_3, _load2(case_limits, nq + 3, 0))
        beyond = _beyond(beyond, start_4, _load2(case_limits, 4, 0))
        beyond = _beyond(beyond, start_rate_4, _load2(case_limits, nq + 4, 0))
        beyond = _beyond(beyond, start_5, _load2(case_limits, 5, 0))
        beyond = _beyond(beyond, start_rate_5, _load2(case_limits, nq + 5, 0))
        beyond = _beyond(beyond, start_6, _load2(case_limits, 6, 0))
        beyond = _beyond(beyond, start_rate_6, _load2(case_limits, nq + 6, 0))
        beyond = _beyond(beyond, start_7, _load2(case_limits, 7, 0))
        beyond = _beyond(beyond, start_rate_7, _load2(case_limits, nq + 7, 0))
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
    forces = numpy.empty((window + 1, 1 * 5))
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
        static = numpy.empty(5)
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
    forces = numpy.empty((window + 1, 1 * 5))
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
        rest = numpy.zeros((2, 5))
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
    forces = numpy.empty((window + 1, CASES * 5))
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
        rest = numpy.zeros((2, 5))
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
