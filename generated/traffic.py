# vbi-generated: sha256=b1c889faa9fc84c107a5d029744a4c155391e49f92a65dddd56f1b74fb66196a
# GENERATED FILE: DO NOT EDIT. Rewritten by `make generate` from
#   models:   half_car, half_car_partial, half_car_4dof, half_car_4dof_partial, moving_force, moving_mass, moving_mass_partial, quarter_car, quarter_car_partial, sprung_mass, sprung_mass_partial, tractor_semitrailer, tractor_semitrailer_partial, truck_3axle, truck_3axle_partial (derivation/models/)
#   template: derivation/templates/traffic.py.j2 (with fastmath.py.j2, trig.py.j2, bridge_road.py.j2)
#   SymPy 1.14.0; sha256 above covers every model, the engine, the templates.
"""Numba kernels for traffic: several vehicles of any library models on one bridge at once.

Vehicles couple only through the bridge's modal equations: each vehicle's equations are
those of its own kernel (the same generated terms), given the beam under its contacts, and
each adds its contact loads to the modes,

    q_j'' + c_j q_j' + omega_j^2 q_j = sum_i sum_k [phi_j(x_ik) P_ik + phi_j'(x_ik) Q_ik]

(P the contact load, Q a contact moment where a model has one; a mass riding on the beam
adds its inertia, solved for all such contacts at once). A stage costs O(vehicles x
contacts x modes); any mix of models runs in the same compiled kernel.

State X = [p_1, p_2, ..., q_1..q_n, then their rates]: vehicle i's DOFs (its model's
VEHICLE_DOFS, from layout[i, DOF]) then the modes, as one vehicle's kernel.
Each vehicle moves along its own coordinate xi (m), u_i(t) = u0 + v t + a t^2 / 2 (its
params[i, 0:3], then its model's parameters in that model's PARAMETER_NAMES order): a
vehicle with direction +1 is at x = xi on the bridge, one with direction -1 (oncoming) at
x = L - xi, where it reads the slope d phi / d xi = -phi'(x) and its own road table (in
its own xi: vbi.traffic builds the reversed table of a shared road).
Contact c (of all vehicles, front first per vehicle) is at xi = u_i(t) + offsets[c] and on
the bridge (Lambda_c = 1) for 0 < xi < L; every tyre is on the road (bonded contact).

Bridge array: as the single-vehicle kernels (vbi.bridge.ModalBridge.kernel_array).
Road tables: roads[road_start[i]:road_start[i + 1]] for vehicle i, as the single kernels'.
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

INPUT_HASH = "b1c889faa9fc84c107a5d029744a4c155391e49f92a65dddd56f1b74fb66196a"
SYMPY_VERSION = "1.14.0"
#: the generated modules (models and their `_partial` twins) this kernel runs, by id
MODULES = ("half_car", "half_car_partial", "half_car_4dof", "half_car_4dof_partial", "moving_force", "moving_mass", "moving_mass_partial", "quarter_car", "quarter_car_partial", "sprung_mass", "sprung_mass_partial", "tractor_semitrailer", "tractor_semitrailer_partial", "truck_3axle", "truck_3axle_partial", )
N_VEHICLE = (6, 6, 4, 4, 0, 0, 0, 2, 2, 1, 1, 8, 8, 5, 5, )
N_CONTACTS = (2, 2, 2, 2, 1, 1, 1, 1, 1, 1, 1, 5, 5, 3, 3, )
N_OUTPUTS = (2, 2, 2, 2, 1, 1, 1, 1, 1, 1, 1, 5, 5, 3, 3, )
N_CONSTANTS = (61, 61, 48, 48, 5, 10, 8, 24, 24, 20, 20, 106, 106, 57, 57, )
MAX_CONSTANTS = 106
#: whether a module's equations read the beam's curvature or hold a mass on the beam
NEEDS_CURVATURE = (False, False, False, False, False, True, False, False, False, False, False, False, False, False, False, )
CONTACT_MASS = (False, False, False, False, False, True, True, False, False, False, False, False, False, False, False, )

#: columns of layout (int64, one row per vehicle)
MODULE, DOF, OUTPUT, CONTACT, DIRECTION = range(5)
#: columns of the per-contact kinematics: Lambda, the beam under the contact (deflection,
#: its rate, slope, slope rate, curvature, acceleration) and the road (height, slope,
#: curvature), all in the vehicle's own coordinate
(FLAG, DEFLECTION, VELOCITY, SLOPE, SLOPE_VELOCITY, CURVATURE, ACCELERATION, HEIGHT,
 ROAD_SLOPE, ROAD_CURVATURE) = range(10)

HEADER = 4

@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH, inline="always")
def road_segment_at(roads, start, stop, x):
    """(r(x), r'(x), r''(x)) of the road table roads[start:stop] (cubic Hermite, r''
    linear in a cell), clamped to the end values outside the table; m, m/m, 1/m."""
    x0 = roads[start]
    h = roads[start + 1]
    n_points = (stop - start - 2) // 2
    s = min(max((x - x0) / h, 0.0), n_points - 1.0)
    j = min(int(s), n_points - 2)
    tau = s - j
    r0 = roads[start + 2 + 2 * j]
    d0 = roads[start + 3 + 2 * j] * h
    r1 = roads[start + 4 + 2 * j]
    d1 = roads[start + 5 + 2 * j] * h
    tau2 = tau * tau
    tau3 = tau2 * tau
    height = ((2.0 * tau3 - 3.0 * tau2 + 1.0) * r0 + (tau3 - 2.0 * tau2 + tau) * d0
              + (-2.0 * tau3 + 3.0 * tau2) * r1 + (tau3 - tau2) * d1)
    slope = ((6.0 * tau2 - 6.0 * tau) * r0 + (3.0 * tau2 - 4.0 * tau + 1.0) * d0
             + (6.0 * tau - 6.0 * tau2) * r1 + (3.0 * tau2 - 2.0 * tau) * d1) / h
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
def _half_car_constants(params, const):
    """half_car: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    J = params[4]
    m_s1 = params[5]
    m_s2 = params[6]
    m_t1 = params[7]
    m_t2 = params[8]
    b1 = params[9]
    b2 = params[10]
    d1 = params[11]
    d2 = params[12]
    k1 = params[13]
    k2 = params[14]
    k_t1 = params[15]
    k_t2 = params[16]
    k_s1 = params[17]
    k_s2 = params[18]
    c1 = params[19]
    c2 = params[20]
    c_t1 = params[21]
    c_t2 = params[22]
    c_s1 = params[23]
    c_s2 = params[24]
    g = params[25]
    term_shared_0 = 1.0/(J)
    term_shared_1 = 1.0/(m_t1)
    term_shared_2 = d1*m_s1
    term_shared_3 = d2*m_s2
    term_shared_4 = g/(b1 + b2)
    term_shared_5 = term_shared_4*(b1*m_t1 + b2*m_a + b2*m_s1 + b2*m_s2 + b2*m_t1 + term_shared_2 - term_shared_3)
    term_shared_6 = 1.0/(m_t2)
    term_shared_7 = term_shared_4*(b1*m_a + b1*m_s1 + b1*m_s2 + b1*m_t2 + b2*m_t2 - term_shared_2 + term_shared_3)
    term_const_0 = -1/m_a
    term_const_1 = -d2
    term_const_2 = -b2
    term_const_3 = d2*term_shared_0
    term_const_4 = b2*term_shared_0
    term_const_5 = -d1*term_shared_0
    term_const_6 = -b1*term_shared_0
    term_const_7 = 1.0/(m_s1)
    term_const_8 = 1.0/(m_s2)
    term_const_9 = term_shared_1
    term_const_10 = -k_t1
    term_const_11 = -c_t1
    term_const_12 = term_shared_5
    term_const_13 = -term_shared_1*term_shared_5
    term_const_14 = term_shared_6
    term_const_15 = -k_t2
    term_const_16 = -c_t2
    term_const_17 = term_shared_7
    term_const_18 = -term_shared_6*term_shared_7
    lift_term_shared_0 = d1*m_s1
    lift_term_shared_1 = d2*m_s2
    lift_term_shared_2 = g/(b1 + b2)
    lift_term_shared_3 = lift_term_shared_2*(b1*m_t1 + b2*m_a + b2*m_s1 + b2*m_s2 + b2*m_t1 + lift_term_shared_0 - lift_term_shared_1)
    lift_term_shared_4 = lift_term_shared_2*(b1*m_a + b1*m_s1 + b1*m_s2 + b1*m_t2 + b2*m_t2 - lift_term_shared_0 + lift_term_shared_1)
    lift_term_const_0 = -k_t1
    lift_term_const_1 = -c_t1
    lift_term_const_2 = -lift_term_shared_3
    lift_term_const_3 = 1.0/(m_t1)
    lift_term_const_4 = -k_t2
    lift_term_const_5 = -c_t2
    lift_term_const_6 = -lift_term_shared_4
    lift_term_const_7 = 1.0/(m_t2)
    lift_term_const_8 = lift_term_shared_3
    lift_term_const_9 = lift_term_shared_4
    out_term_shared_0 = d1*m_s1
    out_term_shared_1 = d2*m_s2
    out_term_shared_2 = g/(b1 + b2)
    out_term_const_0 = -k_t1
    out_term_const_1 = -c_t1
    out_term_const_2 = out_term_shared_2*(b1*m_t1 + b2*m_a + b2*m_s1 + b2*m_s2 + b2*m_t1 + out_term_shared_0 - out_term_shared_1)
    out_term_const_3 = -k_t2
    out_term_const_4 = -c_t2
    out_term_const_5 = out_term_shared_2*(b1*m_a + b1*m_s1 + b1*m_s2 + b1*m_t2 + b2*m_t2 - out_term_shared_0 + out_term_shared_1)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = J
    const[5] = m_s1
    const[6] = m_s2
    const[7] = m_t1
    const[8] = m_t2
    const[9] = b1
    const[10] = b2
    const[11] = d1
    const[12] = d2
    const[13] = k1
    const[14] = k2
    const[15] = k_t1
    const[16] = k_t2
    const[17] = k_s1
    const[18] = k_s2
    const[19] = c1
    const[20] = c2
    const[21] = c_t1
    const[22] = c_t2
    const[23] = c_s1
    const[24] = c_s2
    const[25] = g
    const[26] = term_const_0
    const[27] = term_const_1
    const[28] = term_const_2
    const[29] = term_const_3
    const[30] = term_const_4
    const[31] = term_const_5
    const[32] = term_const_6
    const[33] = term_const_7
    const[34] = term_const_8
    const[35] = term_const_9
    const[36] = term_const_10
    const[37] = term_const_11
    const[38] = term_const_12
    const[39] = term_const_13
    const[40] = term_const_14
    const[41] = term_const_15
    const[42] = term_const_16
    const[43] = term_const_17
    const[44] = term_const_18
    const[45] = lift_term_const_0
    const[46] = lift_term_const_1
    const[47] = lift_term_const_2
    const[48] = lift_term_const_3
    const[49] = lift_term_const_4
    const[50] = lift_term_const_5
    const[51] = lift_term_const_6
    const[52] = lift_term_const_7
    const[53] = lift_term_const_8
    const[54] = lift_term_const_9
    const[55] = out_term_const_0
    const[56] = out_term_const_1
    const[57] = out_term_const_2
    const[58] = out_term_const_3
    const[59] = out_term_const_4
    const[60] = out_term_const_5


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                masses):
    """half_car as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # half_car: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    b1 = const[i, 9]
    d1 = const[i, 11]
    k1 = const[i, 13]
    k2 = const[i, 14]
    k_t1 = const[i, 15]
    k_t2 = const[i, 16]
    k_s1 = const[i, 17]
    k_s2 = const[i, 18]
    c1 = const[i, 19]
    c2 = const[i, 20]
    c_t1 = const[i, 21]
    c_t2 = const[i, 22]
    c_s1 = const[i, 23]
    c_s2 = const[i, 24]
    term_const_0 = const[i, 26]
    term_const_1 = const[i, 27]
    term_const_2 = const[i, 28]
    term_const_3 = const[i, 29]
    term_const_4 = const[i, 30]
    term_const_5 = const[i, 31]
    term_const_6 = const[i, 32]
    term_const_7 = const[i, 33]
    term_const_8 = const[i, 34]
    term_const_9 = const[i, 35]
    term_const_10 = const[i, 36]
    term_const_11 = const[i, 37]
    term_const_12 = const[i, 38]
    term_const_13 = const[i, 39]
    term_const_14 = const[i, 40]
    term_const_15 = const[i, 41]
    term_const_16 = const[i, 42]
    term_const_17 = const[i, 43]
    term_const_18 = const[i, 44]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_s1 = stage[dof + 2]
    y_s1_dot = stage[nq + dof + 2]
    y_s2 = stage[dof + 3]
    y_s2_dot = stage[nq + dof + 3]
    y_t1 = stage[dof + 4]
    y_t1_dot = stage[nq + dof + 4]
    y_t2 = stage[dof + 5]
    y_t2_dot = stage[nq + dof + 5]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    term_0 = c1*(b1*theta_dot + y_a_dot - y_t1_dot) + k1*(b1*theta + y_a - y_t1)
    term_1 = c2*(term_const_2*theta_dot + y_a_dot - y_t2_dot) + k2*(term_const_2*theta + y_a - y_t2)
    term_2 = c_s1*(d1*theta_dot + y_a_dot - y_s1_dot) + k_s1*(d1*theta + y_a - y_s1)
    term_3 = c_s2*(term_const_1*theta_dot + y_a_dot - y_s2_dot) + k_s2*(term_const_1*theta + y_a - y_s2)
    term_4 = Lambda_1*c_t1
    term_5 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_4*u_dot + term_4*velocity_1 + term_const_10*y_t1 + term_const_11*y_t1_dot + term_const_12
    term_6 = Lambda_2*c_t2
    term_7 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_6*u_dot + term_6*velocity_2 + term_const_15*y_t2 + term_const_16*y_t2_dot + term_const_17
    vehicle_acceleration_0 = term_0*term_const_0 + term_1*term_const_0 + term_2*term_const_0 + term_3*term_const_0
    vehicle_acceleration_1 = term_0*term_const_6 + term_1*term_const_4 + term_2*term_const_5 + term_3*term_const_3
    vehicle_acceleration_2 = term_2*term_const_7
    vehicle_acceleration_3 = term_3*term_const_8
    vehicle_acceleration_4 = term_0*term_const_9 + term_5*term_const_9 + term_const_13
    vehicle_acceleration_5 = term_1*term_const_14 + term_7*term_const_14 + term_const_18
    contact_load_1 = -Lambda_1*term_5
    contact_load_2 = -Lambda_2*term_7
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    slope[nq + dof + 4] = vehicle_acceleration_4
    slope[nq + dof + 5] = vehicle_acceleration_5
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """half_car as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # half_car: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 15]
    k_t2 = const[i, 16]
    c_t1 = const[i, 21]
    c_t2 = const[i, 22]
    out_term_const_0 = const[i, 55]
    out_term_const_1 = const[i, 56]
    out_term_const_2 = const[i, 57]
    out_term_const_3 = const[i, 58]
    out_term_const_4 = const[i, 59]
    out_term_const_5 = const[i, 60]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_s1 = stage[dof + 2]
    y_s1_dot = stage[nq + dof + 2]
    y_s2 = stage[dof + 3]
    y_s2_dot = stage[nq + dof + 3]
    y_t1 = stage[dof + 4]
    y_t1_dot = stage[nq + dof + 4]
    y_t2 = stage[dof + 5]
    y_t2_dot = stage[nq + dof + 5]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    out_term_0 = Lambda_1*c_t1
    out_term_1 = Lambda_2*c_t2
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_1*slope_2*u_dot + out_term_1*velocity_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_partial_constants(params, const):
    """half_car_partial: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    J = params[4]
    m_s1 = params[5]
    m_s2 = params[6]
    m_t1 = params[7]
    m_t2 = params[8]
    b1 = params[9]
    b2 = params[10]
    d1 = params[11]
    d2 = params[12]
    k1 = params[13]
    k2 = params[14]
    k_t1 = params[15]
    k_t2 = params[16]
    k_s1 = params[17]
    k_s2 = params[18]
    c1 = params[19]
    c2 = params[20]
    c_t1 = params[21]
    c_t2 = params[22]
    c_s1 = params[23]
    c_s2 = params[24]
    g = params[25]
    term_shared_0 = 1.0/(J)
    term_shared_1 = 1.0/(m_t1)
    term_shared_2 = d1*m_s1
    term_shared_3 = d2*m_s2
    term_shared_4 = g/(b1 + b2)
    term_shared_5 = term_shared_4*(b1*m_t1 + b2*m_a + b2*m_s1 + b2*m_s2 + b2*m_t1 + term_shared_2 - term_shared_3)
    term_shared_6 = 1.0/(m_t2)
    term_shared_7 = term_shared_4*(b1*m_a + b1*m_s1 + b1*m_s2 + b1*m_t2 + b2*m_t2 - term_shared_2 + term_shared_3)
    term_const_0 = -1/m_a
    term_const_1 = -d2
    term_const_2 = -b2
    term_const_3 = d2*term_shared_0
    term_const_4 = b2*term_shared_0
    term_const_5 = -d1*term_shared_0
    term_const_6 = -b1*term_shared_0
    term_const_7 = 1.0/(m_s1)
    term_const_8 = 1.0/(m_s2)
    term_const_9 = term_shared_1
    term_const_10 = -k_t1
    term_const_11 = -c_t1
    term_const_12 = term_shared_5
    term_const_13 = -term_shared_1*term_shared_5
    term_const_14 = term_shared_6
    term_const_15 = -k_t2
    term_const_16 = -c_t2
    term_const_17 = term_shared_7
    term_const_18 = -term_shared_6*term_shared_7
    lift_term_shared_0 = d1*m_s1
    lift_term_shared_1 = d2*m_s2
    lift_term_shared_2 = g/(b1 + b2)
    lift_term_shared_3 = lift_term_shared_2*(b1*m_t1 + b2*m_a + b2*m_s1 + b2*m_s2 + b2*m_t1 + lift_term_shared_0 - lift_term_shared_1)
    lift_term_shared_4 = lift_term_shared_2*(b1*m_a + b1*m_s1 + b1*m_s2 + b1*m_t2 + b2*m_t2 - lift_term_shared_0 + lift_term_shared_1)
    lift_term_const_0 = -k_t1
    lift_term_const_1 = -c_t1
    lift_term_const_2 = -lift_term_shared_3
    lift_term_const_3 = 1.0/(m_t1)
    lift_term_const_4 = -k_t2
    lift_term_const_5 = -c_t2
    lift_term_const_6 = -lift_term_shared_4
    lift_term_const_7 = 1.0/(m_t2)
    lift_term_const_8 = lift_term_shared_3
    lift_term_const_9 = lift_term_shared_4
    out_term_shared_0 = d1*m_s1
    out_term_shared_1 = d2*m_s2
    out_term_shared_2 = g/(b1 + b2)
    out_term_const_0 = -k_t1
    out_term_const_1 = -c_t1
    out_term_const_2 = out_term_shared_2*(b1*m_t1 + b2*m_a + b2*m_s1 + b2*m_s2 + b2*m_t1 + out_term_shared_0 - out_term_shared_1)
    out_term_const_3 = -k_t2
    out_term_const_4 = -c_t2
    out_term_const_5 = out_term_shared_2*(b1*m_a + b1*m_s1 + b1*m_s2 + b1*m_t2 + b2*m_t2 - out_term_shared_0 + out_term_shared_1)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = J
    const[5] = m_s1
    const[6] = m_s2
    const[7] = m_t1
    const[8] = m_t2
    const[9] = b1
    const[10] = b2
    const[11] = d1
    const[12] = d2
    const[13] = k1
    const[14] = k2
    const[15] = k_t1
    const[16] = k_t2
    const[17] = k_s1
    const[18] = k_s2
    const[19] = c1
    const[20] = c2
    const[21] = c_t1
    const[22] = c_t2
    const[23] = c_s1
    const[24] = c_s2
    const[25] = g
    const[26] = term_const_0
    const[27] = term_const_1
    const[28] = term_const_2
    const[29] = term_const_3
    const[30] = term_const_4
    const[31] = term_const_5
    const[32] = term_const_6
    const[33] = term_const_7
    const[34] = term_const_8
    const[35] = term_const_9
    const[36] = term_const_10
    const[37] = term_const_11
    const[38] = term_const_12
    const[39] = term_const_13
    const[40] = term_const_14
    const[41] = term_const_15
    const[42] = term_const_16
    const[43] = term_const_17
    const[44] = term_const_18
    const[45] = lift_term_const_0
    const[46] = lift_term_const_1
    const[47] = lift_term_const_2
    const[48] = lift_term_const_3
    const[49] = lift_term_const_4
    const[50] = lift_term_const_5
    const[51] = lift_term_const_6
    const[52] = lift_term_const_7
    const[53] = lift_term_const_8
    const[54] = lift_term_const_9
    const[55] = out_term_const_0
    const[56] = out_term_const_1
    const[57] = out_term_const_2
    const[58] = out_term_const_3
    const[59] = out_term_const_4
    const[60] = out_term_const_5


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                        masses):
    """half_car_partial as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # half_car_partial: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    b1 = const[i, 9]
    d1 = const[i, 11]
    k1 = const[i, 13]
    k2 = const[i, 14]
    k_t1 = const[i, 15]
    k_t2 = const[i, 16]
    k_s1 = const[i, 17]
    k_s2 = const[i, 18]
    c1 = const[i, 19]
    c2 = const[i, 20]
    c_t1 = const[i, 21]
    c_t2 = const[i, 22]
    c_s1 = const[i, 23]
    c_s2 = const[i, 24]
    term_const_0 = const[i, 26]
    term_const_1 = const[i, 27]
    term_const_2 = const[i, 28]
    term_const_3 = const[i, 29]
    term_const_4 = const[i, 30]
    term_const_5 = const[i, 31]
    term_const_6 = const[i, 32]
    term_const_7 = const[i, 33]
    term_const_8 = const[i, 34]
    term_const_9 = const[i, 35]
    term_const_10 = const[i, 36]
    term_const_11 = const[i, 37]
    term_const_12 = const[i, 38]
    term_const_13 = const[i, 39]
    term_const_14 = const[i, 40]
    term_const_15 = const[i, 41]
    term_const_16 = const[i, 42]
    term_const_17 = const[i, 43]
    term_const_18 = const[i, 44]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_s1 = stage[dof + 2]
    y_s1_dot = stage[nq + dof + 2]
    y_s2 = stage[dof + 3]
    y_s2_dot = stage[nq + dof + 3]
    y_t1 = stage[dof + 4]
    y_t1_dot = stage[nq + dof + 4]
    y_t2 = stage[dof + 5]
    y_t2_dot = stage[nq + dof + 5]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    term_0 = c1*(b1*theta_dot + y_a_dot - y_t1_dot) + k1*(b1*theta + y_a - y_t1)
    term_1 = c2*(term_const_2*theta_dot + y_a_dot - y_t2_dot) + k2*(term_const_2*theta + y_a - y_t2)
    term_2 = c_s1*(d1*theta_dot + y_a_dot - y_s1_dot) + k_s1*(d1*theta + y_a - y_s1)
    term_3 = c_s2*(term_const_1*theta_dot + y_a_dot - y_s2_dot) + k_s2*(term_const_1*theta + y_a - y_s2)
    term_4 = Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + term_const_10*y_t1 + term_const_11*y_t1_dot + term_const_12
    term_5 = Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + term_const_15*y_t2 + term_const_16*y_t2_dot + term_const_17
    vehicle_acceleration_0 = term_0*term_const_0 + term_1*term_const_0 + term_2*term_const_0 + term_3*term_const_0
    vehicle_acceleration_1 = term_0*term_const_6 + term_1*term_const_4 + term_2*term_const_5 + term_3*term_const_3
    vehicle_acceleration_2 = term_2*term_const_7
    vehicle_acceleration_3 = term_3*term_const_8
    vehicle_acceleration_4 = term_0*term_const_9 + term_4*term_const_9 + term_const_13
    vehicle_acceleration_5 = term_1*term_const_14 + term_5*term_const_14 + term_const_18
    contact_load_1 = -Lambda_1*term_4
    contact_load_2 = -Lambda_2*term_5
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    slope[nq + dof + 4] = vehicle_acceleration_4
    slope[nq + dof + 5] = vehicle_acceleration_5
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """half_car_partial as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # half_car_partial: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 15]
    k_t2 = const[i, 16]
    c_t1 = const[i, 21]
    c_t2 = const[i, 22]
    out_term_const_0 = const[i, 55]
    out_term_const_1 = const[i, 56]
    out_term_const_2 = const[i, 57]
    out_term_const_3 = const[i, 58]
    out_term_const_4 = const[i, 59]
    out_term_const_5 = const[i, 60]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_s1 = stage[dof + 2]
    y_s1_dot = stage[nq + dof + 2]
    y_s2 = stage[dof + 3]
    y_s2_dot = stage[nq + dof + 3]
    y_t1 = stage[dof + 4]
    y_t1_dot = stage[nq + dof + 4]
    y_t2 = stage[dof + 5]
    y_t2_dot = stage[nq + dof + 5]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_4dof_constants(params, const):
    """half_car_4dof: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    J = params[4]
    m_t1 = params[5]
    m_t2 = params[6]
    b1 = params[7]
    b2 = params[8]
    k1 = params[9]
    k2 = params[10]
    c1 = params[11]
    c2 = params[12]
    k_t1 = params[13]
    k_t2 = params[14]
    c_t1 = params[15]
    c_t2 = params[16]
    g = params[17]
    term_shared_0 = 1.0/(J)
    term_shared_1 = 1.0/(m_t1)
    term_shared_2 = g/(b1 + b2)
    term_shared_3 = term_shared_2*(b1*m_t1 + b2*m_a + b2*m_t1)
    term_shared_4 = 1.0/(m_t2)
    term_shared_5 = term_shared_2*(b1*m_a + b1*m_t2 + b2*m_t2)
    term_const_0 = -1/m_a
    term_const_1 = -b2
    term_const_2 = b2*term_shared_0
    term_const_3 = -b1*term_shared_0
    term_const_4 = term_shared_1
    term_const_5 = -k_t1
    term_const_6 = -c_t1
    term_const_7 = term_shared_3
    term_const_8 = -term_shared_1*term_shared_3
    term_const_9 = term_shared_4
    term_const_10 = -k_t2
    term_const_11 = -c_t2
    term_const_12 = term_shared_5
    term_const_13 = -term_shared_4*term_shared_5
    lift_term_shared_0 = g/(b1 + b2)
    lift_term_shared_1 = lift_term_shared_0*(b1*m_t1 + b2*m_a + b2*m_t1)
    lift_term_shared_2 = lift_term_shared_0*(b1*m_a + b1*m_t2 + b2*m_t2)
    lift_term_const_0 = -k_t1
    lift_term_const_1 = -c_t1
    lift_term_const_2 = -lift_term_shared_1
    lift_term_const_3 = 1.0/(m_t1)
    lift_term_const_4 = -k_t2
    lift_term_const_5 = -c_t2
    lift_term_const_6 = -lift_term_shared_2
    lift_term_const_7 = 1.0/(m_t2)
    lift_term_const_8 = lift_term_shared_1
    lift_term_const_9 = lift_term_shared_2
    out_term_shared_0 = g/(b1 + b2)
    out_term_const_0 = -k_t1
    out_term_const_1 = -c_t1
    out_term_const_2 = out_term_shared_0*(b1*m_t1 + b2*m_a + b2*m_t1)
    out_term_const_3 = -k_t2
    out_term_const_4 = -c_t2
    out_term_const_5 = out_term_shared_0*(b1*m_a + b1*m_t2 + b2*m_t2)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = J
    const[5] = m_t1
    const[6] = m_t2
    const[7] = b1
    const[8] = b2
    const[9] = k1
    const[10] = k2
    const[11] = c1
    const[12] = c2
    const[13] = k_t1
    const[14] = k_t2
    const[15] = c_t1
    const[16] = c_t2
    const[17] = g
    const[18] = term_const_0
    const[19] = term_const_1
    const[20] = term_const_2
    const[21] = term_const_3
    const[22] = term_const_4
    const[23] = term_const_5
    const[24] = term_const_6
    const[25] = term_const_7
    const[26] = term_const_8
    const[27] = term_const_9
    const[28] = term_const_10
    const[29] = term_const_11
    const[30] = term_const_12
    const[31] = term_const_13
    const[32] = lift_term_const_0
    const[33] = lift_term_const_1
    const[34] = lift_term_const_2
    const[35] = lift_term_const_3
    const[36] = lift_term_const_4
    const[37] = lift_term_const_5
    const[38] = lift_term_const_6
    const[39] = lift_term_const_7
    const[40] = lift_term_const_8
    const[41] = lift_term_const_9
    const[42] = out_term_const_0
    const[43] = out_term_const_1
    const[44] = out_term_const_2
    const[45] = out_term_const_3
    const[46] = out_term_const_4
    const[47] = out_term_const_5


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_4dof_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                     masses):
    """half_car_4dof as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # half_car_4dof: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    b1 = const[i, 7]
    k1 = const[i, 9]
    k2 = const[i, 10]
    c1 = const[i, 11]
    c2 = const[i, 12]
    k_t1 = const[i, 13]
    k_t2 = const[i, 14]
    c_t1 = const[i, 15]
    c_t2 = const[i, 16]
    term_const_0 = const[i, 18]
    term_const_1 = const[i, 19]
    term_const_2 = const[i, 20]
    term_const_3 = const[i, 21]
    term_const_4 = const[i, 22]
    term_const_5 = const[i, 23]
    term_const_6 = const[i, 24]
    term_const_7 = const[i, 25]
    term_const_8 = const[i, 26]
    term_const_9 = const[i, 27]
    term_const_10 = const[i, 28]
    term_const_11 = const[i, 29]
    term_const_12 = const[i, 30]
    term_const_13 = const[i, 31]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_t1 = stage[dof + 2]
    y_t1_dot = stage[nq + dof + 2]
    y_t2 = stage[dof + 3]
    y_t2_dot = stage[nq + dof + 3]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    term_0 = c1*(b1*theta_dot + y_a_dot - y_t1_dot) + k1*(b1*theta + y_a - y_t1)
    term_1 = c2*(term_const_1*theta_dot + y_a_dot - y_t2_dot) + k2*(term_const_1*theta + y_a - y_t2)
    term_2 = Lambda_1*c_t1
    term_3 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_2*u_dot + term_2*velocity_1 + term_const_5*y_t1 + term_const_6*y_t1_dot + term_const_7
    term_4 = Lambda_2*c_t2
    term_5 = Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + slope_2*term_4*u_dot + term_4*velocity_2 + term_const_10*y_t2 + term_const_11*y_t2_dot + term_const_12
    vehicle_acceleration_0 = term_0*term_const_0 + term_1*term_const_0
    vehicle_acceleration_1 = term_0*term_const_3 + term_1*term_const_2
    vehicle_acceleration_2 = term_0*term_const_4 + term_3*term_const_4 + term_const_8
    vehicle_acceleration_3 = term_1*term_const_9 + term_5*term_const_9 + term_const_13
    contact_load_1 = -Lambda_1*term_3
    contact_load_2 = -Lambda_2*term_5
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_4dof_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """half_car_4dof as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # half_car_4dof: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 13]
    k_t2 = const[i, 14]
    c_t1 = const[i, 15]
    c_t2 = const[i, 16]
    out_term_const_0 = const[i, 42]
    out_term_const_1 = const[i, 43]
    out_term_const_2 = const[i, 44]
    out_term_const_3 = const[i, 45]
    out_term_const_4 = const[i, 46]
    out_term_const_5 = const[i, 47]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_t1 = stage[dof + 2]
    y_t1_dot = stage[nq + dof + 2]
    y_t2 = stage[dof + 3]
    y_t2_dot = stage[nq + dof + 3]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    out_term_0 = Lambda_1*c_t1
    out_term_1 = Lambda_2*c_t2
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_1*slope_2*u_dot + out_term_1*velocity_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_4dof_partial_constants(params, const):
    """half_car_4dof_partial: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    J = params[4]
    m_t1 = params[5]
    m_t2 = params[6]
    b1 = params[7]
    b2 = params[8]
    k1 = params[9]
    k2 = params[10]
    c1 = params[11]
    c2 = params[12]
    k_t1 = params[13]
    k_t2 = params[14]
    c_t1 = params[15]
    c_t2 = params[16]
    g = params[17]
    term_shared_0 = 1.0/(J)
    term_shared_1 = 1.0/(m_t1)
    term_shared_2 = g/(b1 + b2)
    term_shared_3 = term_shared_2*(b1*m_t1 + b2*m_a + b2*m_t1)
    term_shared_4 = 1.0/(m_t2)
    term_shared_5 = term_shared_2*(b1*m_a + b1*m_t2 + b2*m_t2)
    term_const_0 = -1/m_a
    term_const_1 = -b2
    term_const_2 = b2*term_shared_0
    term_const_3 = -b1*term_shared_0
    term_const_4 = term_shared_1
    term_const_5 = -k_t1
    term_const_6 = -c_t1
    term_const_7 = term_shared_3
    term_const_8 = -term_shared_1*term_shared_3
    term_const_9 = term_shared_4
    term_const_10 = -k_t2
    term_const_11 = -c_t2
    term_const_12 = term_shared_5
    term_const_13 = -term_shared_4*term_shared_5
    lift_term_shared_0 = g/(b1 + b2)
    lift_term_shared_1 = lift_term_shared_0*(b1*m_t1 + b2*m_a + b2*m_t1)
    lift_term_shared_2 = lift_term_shared_0*(b1*m_a + b1*m_t2 + b2*m_t2)
    lift_term_const_0 = -k_t1
    lift_term_const_1 = -c_t1
    lift_term_const_2 = -lift_term_shared_1
    lift_term_const_3 = 1.0/(m_t1)
    lift_term_const_4 = -k_t2
    lift_term_const_5 = -c_t2
    lift_term_const_6 = -lift_term_shared_2
    lift_term_const_7 = 1.0/(m_t2)
    lift_term_const_8 = lift_term_shared_1
    lift_term_const_9 = lift_term_shared_2
    out_term_shared_0 = g/(b1 + b2)
    out_term_const_0 = -k_t1
    out_term_const_1 = -c_t1
    out_term_const_2 = out_term_shared_0*(b1*m_t1 + b2*m_a + b2*m_t1)
    out_term_const_3 = -k_t2
    out_term_const_4 = -c_t2
    out_term_const_5 = out_term_shared_0*(b1*m_a + b1*m_t2 + b2*m_t2)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = J
    const[5] = m_t1
    const[6] = m_t2
    const[7] = b1
    const[8] = b2
    const[9] = k1
    const[10] = k2
    const[11] = c1
    const[12] = c2
    const[13] = k_t1
    const[14] = k_t2
    const[15] = c_t1
    const[16] = c_t2
    const[17] = g
    const[18] = term_const_0
    const[19] = term_const_1
    const[20] = term_const_2
    const[21] = term_const_3
    const[22] = term_const_4
    const[23] = term_const_5
    const[24] = term_const_6
    const[25] = term_const_7
    const[26] = term_const_8
    const[27] = term_const_9
    const[28] = term_const_10
    const[29] = term_const_11
    const[30] = term_const_12
    const[31] = term_const_13
    const[32] = lift_term_const_0
    const[33] = lift_term_const_1
    const[34] = lift_term_const_2
    const[35] = lift_term_const_3
    const[36] = lift_term_const_4
    const[37] = lift_term_const_5
    const[38] = lift_term_const_6
    const[39] = lift_term_const_7
    const[40] = lift_term_const_8
    const[41] = lift_term_const_9
    const[42] = out_term_const_0
    const[43] = out_term_const_1
    const[44] = out_term_const_2
    const[45] = out_term_const_3
    const[46] = out_term_const_4
    const[47] = out_term_const_5


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_4dof_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                             masses):
    """half_car_4dof_partial as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # half_car_4dof_partial: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    b1 = const[i, 7]
    k1 = const[i, 9]
    k2 = const[i, 10]
    c1 = const[i, 11]
    c2 = const[i, 12]
    k_t1 = const[i, 13]
    k_t2 = const[i, 14]
    c_t1 = const[i, 15]
    c_t2 = const[i, 16]
    term_const_0 = const[i, 18]
    term_const_1 = const[i, 19]
    term_const_2 = const[i, 20]
    term_const_3 = const[i, 21]
    term_const_4 = const[i, 22]
    term_const_5 = const[i, 23]
    term_const_6 = const[i, 24]
    term_const_7 = const[i, 25]
    term_const_8 = const[i, 26]
    term_const_9 = const[i, 27]
    term_const_10 = const[i, 28]
    term_const_11 = const[i, 29]
    term_const_12 = const[i, 30]
    term_const_13 = const[i, 31]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_t1 = stage[dof + 2]
    y_t1_dot = stage[nq + dof + 2]
    y_t2 = stage[dof + 3]
    y_t2_dot = stage[nq + dof + 3]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    term_0 = c1*(b1*theta_dot + y_a_dot - y_t1_dot) + k1*(b1*theta + y_a - y_t1)
    term_1 = c2*(term_const_1*theta_dot + y_a_dot - y_t2_dot) + k2*(term_const_1*theta + y_a - y_t2)
    term_2 = Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + term_const_5*y_t1 + term_const_6*y_t1_dot + term_const_7
    term_3 = Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + term_const_10*y_t2 + term_const_11*y_t2_dot + term_const_12
    vehicle_acceleration_0 = term_0*term_const_0 + term_1*term_const_0
    vehicle_acceleration_1 = term_0*term_const_3 + term_1*term_const_2
    vehicle_acceleration_2 = term_0*term_const_4 + term_2*term_const_4 + term_const_8
    vehicle_acceleration_3 = term_1*term_const_9 + term_3*term_const_9 + term_const_13
    contact_load_1 = -Lambda_1*term_2
    contact_load_2 = -Lambda_2*term_3
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _half_car_4dof_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """half_car_4dof_partial as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # half_car_4dof_partial: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 13]
    k_t2 = const[i, 14]
    c_t1 = const[i, 15]
    c_t2 = const[i, 16]
    out_term_const_0 = const[i, 42]
    out_term_const_1 = const[i, 43]
    out_term_const_2 = const[i, 44]
    out_term_const_3 = const[i, 45]
    out_term_const_4 = const[i, 46]
    out_term_const_5 = const[i, 47]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    theta = stage[dof + 1]
    theta_dot = stage[nq + dof + 1]
    y_t1 = stage[dof + 2]
    y_t1_dot = stage[nq + dof + 2]
    y_t2 = stage[dof + 3]
    y_t2_dot = stage[nq + dof + 3]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]

    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_force_constants(params, const):
    """moving_force: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    P = params[3]
    term_const_0 = -P
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = P
    const[4] = term_const_0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_force_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                    masses):
    """moving_force as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # moving_force: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    term_const_0 = const[i, 4]
    u_dot = v + a * ts
    u_ddot = a
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    contact_load_1 = Lambda_1*term_const_0
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_force_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """moving_force as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # moving_force: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    P = const[i, 3]
    u_dot = v + a * ts
    u_ddot = a
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    outputs[s, o0 + 0] = P


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_mass_constants(params, const):
    """moving_mass: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    mass = params[3]
    g = params[4]
    term_const_0 = -g*mass
    term_const_1 = -mass
    term_const_2 = -2*mass
    out_term_const_0 = 2*mass
    out_term_const_1 = g*mass
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = mass
    const[4] = g
    const[5] = term_const_0
    const[6] = term_const_1
    const[7] = term_const_2
    const[8] = out_term_const_0
    const[9] = out_term_const_1


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_mass_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                   masses):
    """moving_mass as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # moving_mass: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    mass = const[i, 3]
    term_const_0 = const[i, 5]
    term_const_1 = const[i, 6]
    term_const_2 = const[i, 7]
    u_dot = v + a * ts
    u_ddot = a
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    ddr_1 = kinematics[c0 + 0, ROAD_CURVATURE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    slope_velocity_1 = kinematics[c0 + 0, SLOPE_VELOCITY]
    curvature_1 = kinematics[c0 + 0, CURVATURE]

    term_0 = Lambda_1*term_const_1
    term_1 = u_dot**2
    term_2 = Lambda_1**2
    term_3 = term_2*term_const_1
    contact_load_1 = Lambda_1*term_const_0 + curvature_1*term_1*term_3 + ddr_1*term_0*term_1 + dr_1*term_0*u_ddot + slope_1*term_3*u_ddot + slope_velocity_1*term_2*term_const_2*u_dot
    masses[c0 + 0, c0 + 0] = mass*term_2
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_mass_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """moving_mass as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # moving_mass: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    mass = const[i, 3]
    out_term_const_0 = const[i, 8]
    out_term_const_1 = const[i, 9]
    u_dot = v + a * ts
    u_ddot = a
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    ddr_1 = kinematics[c0 + 0, ROAD_CURVATURE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    slope_velocity_1 = kinematics[c0 + 0, SLOPE_VELOCITY]
    curvature_1 = kinematics[c0 + 0, CURVATURE]
    acceleration_1 = kinematics[c0 + 0, ACCELERATION]

    out_term_0 = Lambda_1*mass
    out_term_1 = u_dot**2
    outputs[s, o0 + 0] = Lambda_1*out_term_const_0*slope_velocity_1*u_dot + acceleration_1*out_term_0 + curvature_1*out_term_0*out_term_1 + ddr_1*mass*out_term_1 + dr_1*mass*u_ddot + out_term_0*slope_1*u_ddot + out_term_const_1


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_mass_partial_constants(params, const):
    """moving_mass_partial: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    mass = params[3]
    g = params[4]
    term_const_0 = -g*mass
    term_const_1 = -mass
    out_term_const_0 = g*mass
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = mass
    const[4] = g
    const[5] = term_const_0
    const[6] = term_const_1
    const[7] = out_term_const_0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_mass_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                           masses):
    """moving_mass_partial as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # moving_mass_partial: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    mass = const[i, 3]
    term_const_0 = const[i, 5]
    term_const_1 = const[i, 6]
    u_dot = v + a * ts
    u_ddot = a
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    ddr_1 = kinematics[c0 + 0, ROAD_CURVATURE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    slope_velocity_1 = kinematics[c0 + 0, SLOPE_VELOCITY]

    term_0 = Lambda_1*term_const_1
    term_1 = term_0*u_dot**2
    term_2 = Lambda_1**2
    term_3 = term_2*term_const_1*u_dot
    contact_load_1 = Lambda_1*term_const_0 + ddr_1*term_1 + dr_1*term_0*u_ddot + slope_velocity_1*term_3
    contact_moment_1 = dr_1*term_1 + term_3*velocity_1
    masses[c0 + 0, c0 + 0] = mass*term_2
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = contact_moment_1


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _moving_mass_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """moving_mass_partial as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # moving_mass_partial: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    mass = const[i, 3]
    out_term_const_0 = const[i, 7]
    u_dot = v + a * ts
    u_ddot = a
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    ddr_1 = kinematics[c0 + 0, ROAD_CURVATURE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    slope_velocity_1 = kinematics[c0 + 0, SLOPE_VELOCITY]
    acceleration_1 = kinematics[c0 + 0, ACCELERATION]

    outputs[s, o0 + 0] = Lambda_1*acceleration_1*mass + ddr_1*mass*u_dot**2 + dr_1*mass*u_ddot + out_term_const_0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _quarter_car_constants(params, const):
    """quarter_car: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    m_t = params[4]
    k_s = params[5]
    c_s = params[6]
    k_t = params[7]
    c_t = params[8]
    g = params[9]
    term_shared_0 = 1.0/(m_t)
    term_shared_1 = g*(m_a + m_t)
    term_const_0 = -1/m_a
    term_const_1 = term_shared_0
    term_const_2 = -k_t
    term_const_3 = -c_t
    term_const_4 = term_shared_1
    term_const_5 = -term_shared_0*term_shared_1
    lift_term_shared_0 = g*(m_a + m_t)
    lift_term_const_0 = -k_t
    lift_term_const_1 = -c_t
    lift_term_const_2 = -lift_term_shared_0
    lift_term_const_3 = 1.0/(m_t)
    lift_term_const_4 = lift_term_shared_0
    out_term_const_0 = -k_t
    out_term_const_1 = -c_t
    out_term_const_2 = g*(m_a + m_t)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = m_t
    const[5] = k_s
    const[6] = c_s
    const[7] = k_t
    const[8] = c_t
    const[9] = g
    const[10] = term_const_0
    const[11] = term_const_1
    const[12] = term_const_2
    const[13] = term_const_3
    const[14] = term_const_4
    const[15] = term_const_5
    const[16] = lift_term_const_0
    const[17] = lift_term_const_1
    const[18] = lift_term_const_2
    const[19] = lift_term_const_3
    const[20] = lift_term_const_4
    const[21] = out_term_const_0
    const[22] = out_term_const_1
    const[23] = out_term_const_2


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _quarter_car_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                   masses):
    """quarter_car as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # quarter_car: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    k_s = const[i, 5]
    c_s = const[i, 6]
    k_t = const[i, 7]
    c_t = const[i, 8]
    term_const_0 = const[i, 10]
    term_const_1 = const[i, 11]
    term_const_2 = const[i, 12]
    term_const_3 = const[i, 13]
    term_const_4 = const[i, 14]
    term_const_5 = const[i, 15]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    y_t = stage[dof + 1]
    y_t_dot = stage[nq + dof + 1]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    term_0 = c_s*(y_a_dot - y_t_dot) + k_s*(y_a - y_t)
    term_1 = Lambda_1*c_t
    term_2 = Lambda_1*deflection_1*k_t + c_t*dr_1*u_dot + k_t*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_2*y_t + term_const_3*y_t_dot + term_const_4
    vehicle_acceleration_0 = term_0*term_const_0
    vehicle_acceleration_1 = term_0*term_const_1 + term_2*term_const_1 + term_const_5
    contact_load_1 = -Lambda_1*term_2
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _quarter_car_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """quarter_car as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # quarter_car: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t = const[i, 7]
    c_t = const[i, 8]
    out_term_const_0 = const[i, 21]
    out_term_const_1 = const[i, 22]
    out_term_const_2 = const[i, 23]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    y_t = stage[dof + 1]
    y_t_dot = stage[nq + dof + 1]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    out_term_0 = Lambda_1*c_t
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*deflection_1*k_t + c_t*dr_1*u_dot + k_t*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t + out_term_const_1*y_t_dot + out_term_const_2)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _quarter_car_partial_constants(params, const):
    """quarter_car_partial: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    m_t = params[4]
    k_s = params[5]
    c_s = params[6]
    k_t = params[7]
    c_t = params[8]
    g = params[9]
    term_shared_0 = 1.0/(m_t)
    term_shared_1 = g*(m_a + m_t)
    term_const_0 = -1/m_a
    term_const_1 = term_shared_0
    term_const_2 = -k_t
    term_const_3 = -c_t
    term_const_4 = term_shared_1
    term_const_5 = -term_shared_0*term_shared_1
    lift_term_shared_0 = g*(m_a + m_t)
    lift_term_const_0 = -k_t
    lift_term_const_1 = -c_t
    lift_term_const_2 = -lift_term_shared_0
    lift_term_const_3 = 1.0/(m_t)
    lift_term_const_4 = lift_term_shared_0
    out_term_const_0 = -k_t
    out_term_const_1 = -c_t
    out_term_const_2 = g*(m_a + m_t)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = m_t
    const[5] = k_s
    const[6] = c_s
    const[7] = k_t
    const[8] = c_t
    const[9] = g
    const[10] = term_const_0
    const[11] = term_const_1
    const[12] = term_const_2
    const[13] = term_const_3
    const[14] = term_const_4
    const[15] = term_const_5
    const[16] = lift_term_const_0
    const[17] = lift_term_const_1
    const[18] = lift_term_const_2
    const[19] = lift_term_const_3
    const[20] = lift_term_const_4
    const[21] = out_term_const_0
    const[22] = out_term_const_1
    const[23] = out_term_const_2


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _quarter_car_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                           masses):
    """quarter_car_partial as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # quarter_car_partial: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    k_s = const[i, 5]
    c_s = const[i, 6]
    k_t = const[i, 7]
    c_t = const[i, 8]
    term_const_0 = const[i, 10]
    term_const_1 = const[i, 11]
    term_const_2 = const[i, 12]
    term_const_3 = const[i, 13]
    term_const_4 = const[i, 14]
    term_const_5 = const[i, 15]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    y_t = stage[dof + 1]
    y_t_dot = stage[nq + dof + 1]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    term_0 = c_s*(y_a_dot - y_t_dot) + k_s*(y_a - y_t)
    term_1 = Lambda_1*c_t*velocity_1 + Lambda_1*deflection_1*k_t + c_t*dr_1*u_dot + k_t*r_1 + term_const_2*y_t + term_const_3*y_t_dot + term_const_4
    vehicle_acceleration_0 = term_0*term_const_0
    vehicle_acceleration_1 = term_0*term_const_1 + term_1*term_const_1 + term_const_5
    contact_load_1 = -Lambda_1*term_1
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _quarter_car_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """quarter_car_partial as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # quarter_car_partial: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t = const[i, 7]
    c_t = const[i, 8]
    out_term_const_0 = const[i, 21]
    out_term_const_1 = const[i, 22]
    out_term_const_2 = const[i, 23]
    u_dot = v + a * ts
    u_ddot = a
    y_a = stage[dof + 0]
    y_a_dot = stage[nq + dof + 0]
    y_t = stage[dof + 1]
    y_t_dot = stage[nq + dof + 1]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*c_t*velocity_1 + Lambda_1*deflection_1*k_t + c_t*dr_1*u_dot + k_t*r_1 + out_term_const_0*y_t + out_term_const_1*y_t_dot + out_term_const_2)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _sprung_mass_constants(params, const):
    """sprung_mass: its parameters, then the terms of the parameters alone (once per run)."""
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
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_v
    const[4] = k_v
    const[5] = c_v
    const[6] = g
    const[7] = term_const_0
    const[8] = term_const_1
    const[9] = term_const_2
    const[10] = term_const_3
    const[11] = term_const_4
    const[12] = lift_term_const_0
    const[13] = lift_term_const_1
    const[14] = lift_term_const_2
    const[15] = lift_term_const_3
    const[16] = lift_term_const_4
    const[17] = out_term_const_0
    const[18] = out_term_const_1
    const[19] = out_term_const_2


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _sprung_mass_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                   masses):
    """sprung_mass as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # sprung_mass: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    k_v = const[i, 4]
    c_v = const[i, 5]
    term_const_0 = const[i, 7]
    term_const_1 = const[i, 8]
    term_const_2 = const[i, 9]
    term_const_3 = const[i, 10]
    term_const_4 = const[i, 11]
    u_dot = v + a * ts
    u_ddot = a
    y_v = stage[dof + 0]
    y_v_dot = stage[nq + dof + 0]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    term_0 = Lambda_1*c_v
    term_1 = Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + slope_1*term_0*u_dot + term_0*velocity_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
    vehicle_acceleration_0 = term_1*term_const_3 + term_const_4
    contact_load_1 = -Lambda_1*term_1
    slope[nq + dof + 0] = vehicle_acceleration_0
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _sprung_mass_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """sprung_mass as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # sprung_mass: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_v = const[i, 4]
    c_v = const[i, 5]
    out_term_const_0 = const[i, 17]
    out_term_const_1 = const[i, 18]
    out_term_const_2 = const[i, 19]
    u_dot = v + a * ts
    u_ddot = a
    y_v = stage[dof + 0]
    y_v_dot = stage[nq + dof + 0]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    out_term_0 = Lambda_1*c_v
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_v + out_term_const_1*y_v_dot + out_term_const_2)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _sprung_mass_partial_constants(params, const):
    """sprung_mass_partial: its parameters, then the terms of the parameters alone (once per run)."""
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
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_v
    const[4] = k_v
    const[5] = c_v
    const[6] = g
    const[7] = term_const_0
    const[8] = term_const_1
    const[9] = term_const_2
    const[10] = term_const_3
    const[11] = term_const_4
    const[12] = lift_term_const_0
    const[13] = lift_term_const_1
    const[14] = lift_term_const_2
    const[15] = lift_term_const_3
    const[16] = lift_term_const_4
    const[17] = out_term_const_0
    const[18] = out_term_const_1
    const[19] = out_term_const_2


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _sprung_mass_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                           masses):
    """sprung_mass_partial as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # sprung_mass_partial: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    k_v = const[i, 4]
    c_v = const[i, 5]
    term_const_0 = const[i, 7]
    term_const_1 = const[i, 8]
    term_const_2 = const[i, 9]
    term_const_3 = const[i, 10]
    term_const_4 = const[i, 11]
    u_dot = v + a * ts
    u_ddot = a
    y_v = stage[dof + 0]
    y_v_dot = stage[nq + dof + 0]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    term_0 = Lambda_1*c_v*velocity_1 + Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + term_const_0*y_v + term_const_1*y_v_dot + term_const_2
    vehicle_acceleration_0 = term_0*term_const_3 + term_const_4
    contact_load_1 = -Lambda_1*term_0
    slope[nq + dof + 0] = vehicle_acceleration_0
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _sprung_mass_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """sprung_mass_partial as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # sprung_mass_partial: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_v = const[i, 4]
    c_v = const[i, 5]
    out_term_const_0 = const[i, 17]
    out_term_const_1 = const[i, 18]
    out_term_const_2 = const[i, 19]
    u_dot = v + a * ts
    u_ddot = a
    y_v = stage[dof + 0]
    y_v_dot = stage[nq + dof + 0]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]

    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*c_v*velocity_1 + Lambda_1*deflection_1*k_v + c_v*dr_1*u_dot + k_v*r_1 + out_term_const_0*y_v + out_term_const_1*y_v_dot + out_term_const_2)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _tractor_semitrailer_constants(params, const):
    """tractor_semitrailer: its parameters, then the terms of the parameters alone (once per run)."""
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
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a1
    const[4] = J1
    const[5] = m_a2
    const[6] = J2
    const[7] = m_t1
    const[8] = m_t2
    const[9] = m_t3
    const[10] = w1
    const[11] = a1
    const[12] = f1
    const[13] = a2
    const[14] = w2
    const[15] = s3
    const[16] = k1
    const[17] = k2
    const[18] = k3
    const[19] = c1
    const[20] = c2
    const[21] = c3
    const[22] = k_t1
    const[23] = k_t2
    const[24] = k_t3
    const[25] = c_t1
    const[26] = c_t2
    const[27] = c_t3
    const[28] = g
    const[29] = term_const_0
    const[30] = term_const_1
    const[31] = term_const_2
    const[32] = term_const_3
    const[33] = term_const_4
    const[34] = term_const_5
    const[35] = term_const_6
    const[36] = term_const_7
    const[37] = term_const_8
    const[38] = term_const_9
    const[39] = term_const_10
    const[40] = term_const_11
    const[41] = term_const_12
    const[42] = term_const_13
    const[43] = term_const_14
    const[44] = term_const_15
    const[45] = term_const_16
    const[46] = term_const_17
    const[47] = term_const_18
    const[48] = term_const_19
    const[49] = term_const_20
    const[50] = term_const_21
    const[51] = term_const_22
    const[52] = term_const_23
    const[53] = term_const_24
    const[54] = term_const_25
    const[55] = term_const_26
    const[56] = term_const_27
    const[57] = term_const_28
    const[58] = term_const_29
    const[59] = term_const_30
    const[60] = term_const_31
    const[61] = term_const_32
    const[62] = term_const_33
    const[63] = term_const_34
    const[64] = term_const_35
    const[65] = term_const_36
    const[66] = term_const_37
    const[67] = lift_term_const_0
    const[68] = lift_term_const_1
    const[69] = lift_term_const_2
    const[70] = lift_term_const_3
    const[71] = lift_term_const_4
    const[72] = lift_term_const_5
    const[73] = lift_term_const_6
    const[74] = lift_term_const_7
    const[75] = lift_term_const_8
    const[76] = lift_term_const_9
    const[77] = lift_term_const_10
    const[78] = lift_term_const_11
    const[79] = lift_term_const_12
    const[80] = lift_term_const_13
    const[81] = lift_term_const_14
    const[82] = lift_term_const_15
    const[83] = lift_term_const_16
    const[84] = lift_term_const_17
    const[85] = lift_term_const_18
    const[86] = lift_term_const_19
    const[87] = lift_term_const_20
    const[88] = lift_term_const_21
    const[89] = lift_term_const_22
    const[90] = lift_term_const_23
    const[91] = lift_term_const_24
    const[92] = lift_term_const_25
    const[93] = lift_term_const_26
    const[94] = lift_term_const_27
    const[95] = out_term_const_0
    const[96] = out_term_const_1
    const[97] = out_term_const_2
    const[98] = out_term_const_3
    const[99] = out_term_const_4
    const[100] = out_term_const_5
    const[101] = out_term_const_6
    const[102] = out_term_const_7
    const[103] = out_term_const_8
    const[104] = out_term_const_9
    const[105] = out_term_const_10


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _tractor_semitrailer_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                           masses):
    """tractor_semitrailer as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # tractor_semitrailer: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    s3 = const[i, 15]
    k1 = const[i, 16]
    k2 = const[i, 17]
    k3 = const[i, 18]
    c1 = const[i, 19]
    c2 = const[i, 20]
    c3 = const[i, 21]
    k_t1 = const[i, 22]
    k_t2 = const[i, 23]
    k_t3 = const[i, 24]
    c_t1 = const[i, 25]
    c_t2 = const[i, 26]
    c_t3 = const[i, 27]
    term_const_0 = const[i, 29]
    term_const_1 = const[i, 30]
    term_const_2 = const[i, 31]
    term_const_3 = const[i, 32]
    term_const_4 = const[i, 33]
    term_const_5 = const[i, 34]
    term_const_6 = const[i, 35]
    term_const_7 = const[i, 36]
    term_const_8 = const[i, 37]
    term_const_9 = const[i, 38]
    term_const_10 = const[i, 39]
    term_const_11 = const[i, 40]
    term_const_12 = const[i, 41]
    term_const_13 = const[i, 42]
    term_const_14 = const[i, 43]
    term_const_15 = const[i, 44]
    term_const_16 = const[i, 45]
    term_const_17 = const[i, 46]
    term_const_18 = const[i, 47]
    term_const_19 = const[i, 48]
    term_const_20 = const[i, 49]
    term_const_21 = const[i, 50]
    term_const_22 = const[i, 51]
    term_const_23 = const[i, 52]
    term_const_24 = const[i, 53]
    term_const_25 = const[i, 54]
    term_const_26 = const[i, 55]
    term_const_27 = const[i, 56]
    term_const_28 = const[i, 57]
    term_const_29 = const[i, 58]
    term_const_30 = const[i, 59]
    term_const_31 = const[i, 60]
    term_const_32 = const[i, 61]
    term_const_33 = const[i, 62]
    term_const_34 = const[i, 63]
    term_const_35 = const[i, 64]
    term_const_36 = const[i, 65]
    term_const_37 = const[i, 66]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_t4 = stage[dof + 3]
    y_t4_dot = stage[nq + dof + 3]
    y_t5 = stage[dof + 4]
    y_t5_dot = stage[nq + dof + 4]
    y_1 = stage[dof + 5]
    y_1_dot = stage[nq + dof + 5]
    theta1 = stage[dof + 6]
    theta1_dot = stage[nq + dof + 6]
    theta2 = stage[dof + 7]
    theta2_dot = stage[nq + dof + 7]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]
    Lambda_4 = kinematics[c0 + 3, FLAG]
    gamma_4 = 1.0
    r_4 = kinematics[c0 + 3, HEIGHT]
    dr_4 = kinematics[c0 + 3, ROAD_SLOPE]
    deflection_4 = kinematics[c0 + 3, DEFLECTION]
    velocity_4 = kinematics[c0 + 3, VELOCITY]
    slope_4 = kinematics[c0 + 3, SLOPE]
    Lambda_5 = kinematics[c0 + 4, FLAG]
    gamma_5 = 1.0
    r_5 = kinematics[c0 + 4, HEIGHT]
    dr_5 = kinematics[c0 + 4, ROAD_SLOPE]
    deflection_5 = kinematics[c0 + 4, DEFLECTION]
    velocity_5 = kinematics[c0 + 4, VELOCITY]
    slope_5 = kinematics[c0 + 4, SLOPE]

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
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    slope[nq + dof + 4] = vehicle_acceleration_4
    slope[nq + dof + 5] = vehicle_acceleration_5
    slope[nq + dof + 6] = vehicle_acceleration_6
    slope[nq + dof + 7] = vehicle_acceleration_7
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0
    loads[c0 + 2] = contact_load_3
    moments[c0 + 2] = 0.0
    loads[c0 + 3] = contact_load_4
    moments[c0 + 3] = 0.0
    loads[c0 + 4] = contact_load_5
    moments[c0 + 4] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _tractor_semitrailer_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """tractor_semitrailer as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # tractor_semitrailer: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 22]
    k_t2 = const[i, 23]
    k_t3 = const[i, 24]
    c_t1 = const[i, 25]
    c_t2 = const[i, 26]
    c_t3 = const[i, 27]
    out_term_const_0 = const[i, 95]
    out_term_const_1 = const[i, 96]
    out_term_const_2 = const[i, 97]
    out_term_const_3 = const[i, 98]
    out_term_const_4 = const[i, 99]
    out_term_const_5 = const[i, 100]
    out_term_const_6 = const[i, 101]
    out_term_const_7 = const[i, 102]
    out_term_const_8 = const[i, 103]
    out_term_const_9 = const[i, 104]
    out_term_const_10 = const[i, 105]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_t4 = stage[dof + 3]
    y_t4_dot = stage[nq + dof + 3]
    y_t5 = stage[dof + 4]
    y_t5_dot = stage[nq + dof + 4]
    y_1 = stage[dof + 5]
    y_1_dot = stage[nq + dof + 5]
    theta1 = stage[dof + 6]
    theta1_dot = stage[nq + dof + 6]
    theta2 = stage[dof + 7]
    theta2_dot = stage[nq + dof + 7]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]
    Lambda_4 = kinematics[c0 + 3, FLAG]
    gamma_4 = 1.0
    r_4 = kinematics[c0 + 3, HEIGHT]
    dr_4 = kinematics[c0 + 3, ROAD_SLOPE]
    deflection_4 = kinematics[c0 + 3, DEFLECTION]
    velocity_4 = kinematics[c0 + 3, VELOCITY]
    slope_4 = kinematics[c0 + 3, SLOPE]
    Lambda_5 = kinematics[c0 + 4, FLAG]
    gamma_5 = 1.0
    r_5 = kinematics[c0 + 4, HEIGHT]
    dr_5 = kinematics[c0 + 4, ROAD_SLOPE]
    deflection_5 = kinematics[c0 + 4, DEFLECTION]
    velocity_5 = kinematics[c0 + 4, VELOCITY]
    slope_5 = kinematics[c0 + 4, SLOPE]

    out_term_0 = Lambda_1*c_t1
    out_term_1 = Lambda_2*c_t2
    out_term_2 = Lambda_3*c_t3
    out_term_3 = c_t3*u_dot
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_1*slope_2*u_dot + out_term_1*velocity_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)
    outputs[s, o0 + 2] = gamma_3 * (Lambda_3*deflection_3*k_t3 + dr_3*out_term_3 + k_t3*r_3 + out_term_2*slope_3*u_dot + out_term_2*velocity_3 + out_term_const_6*y_t3 + out_term_const_7*y_t3_dot + out_term_const_8)
    outputs[s, o0 + 3] = gamma_4 * (Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + Lambda_4*out_term_3*slope_4 + dr_4*out_term_3 + k_t3*r_4 + out_term_const_6*y_t4 + out_term_const_7*y_t4_dot + out_term_const_9)
    outputs[s, o0 + 4] = gamma_5 * (Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + Lambda_5*out_term_3*slope_5 + dr_5*out_term_3 + k_t3*r_5 + out_term_const_10 + out_term_const_6*y_t5 + out_term_const_7*y_t5_dot)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _tractor_semitrailer_partial_constants(params, const):
    """tractor_semitrailer_partial: its parameters, then the terms of the parameters alone (once per run)."""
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
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a1
    const[4] = J1
    const[5] = m_a2
    const[6] = J2
    const[7] = m_t1
    const[8] = m_t2
    const[9] = m_t3
    const[10] = w1
    const[11] = a1
    const[12] = f1
    const[13] = a2
    const[14] = w2
    const[15] = s3
    const[16] = k1
    const[17] = k2
    const[18] = k3
    const[19] = c1
    const[20] = c2
    const[21] = c3
    const[22] = k_t1
    const[23] = k_t2
    const[24] = k_t3
    const[25] = c_t1
    const[26] = c_t2
    const[27] = c_t3
    const[28] = g
    const[29] = term_const_0
    const[30] = term_const_1
    const[31] = term_const_2
    const[32] = term_const_3
    const[33] = term_const_4
    const[34] = term_const_5
    const[35] = term_const_6
    const[36] = term_const_7
    const[37] = term_const_8
    const[38] = term_const_9
    const[39] = term_const_10
    const[40] = term_const_11
    const[41] = term_const_12
    const[42] = term_const_13
    const[43] = term_const_14
    const[44] = term_const_15
    const[45] = term_const_16
    const[46] = term_const_17
    const[47] = term_const_18
    const[48] = term_const_19
    const[49] = term_const_20
    const[50] = term_const_21
    const[51] = term_const_22
    const[52] = term_const_23
    const[53] = term_const_24
    const[54] = term_const_25
    const[55] = term_const_26
    const[56] = term_const_27
    const[57] = term_const_28
    const[58] = term_const_29
    const[59] = term_const_30
    const[60] = term_const_31
    const[61] = term_const_32
    const[62] = term_const_33
    const[63] = term_const_34
    const[64] = term_const_35
    const[65] = term_const_36
    const[66] = term_const_37
    const[67] = lift_term_const_0
    const[68] = lift_term_const_1
    const[69] = lift_term_const_2
    const[70] = lift_term_const_3
    const[71] = lift_term_const_4
    const[72] = lift_term_const_5
    const[73] = lift_term_const_6
    const[74] = lift_term_const_7
    const[75] = lift_term_const_8
    const[76] = lift_term_const_9
    const[77] = lift_term_const_10
    const[78] = lift_term_const_11
    const[79] = lift_term_const_12
    const[80] = lift_term_const_13
    const[81] = lift_term_const_14
    const[82] = lift_term_const_15
    const[83] = lift_term_const_16
    const[84] = lift_term_const_17
    const[85] = lift_term_const_18
    const[86] = lift_term_const_19
    const[87] = lift_term_const_20
    const[88] = lift_term_const_21
    const[89] = lift_term_const_22
    const[90] = lift_term_const_23
    const[91] = lift_term_const_24
    const[92] = lift_term_const_25
    const[93] = lift_term_const_26
    const[94] = lift_term_const_27
    const[95] = out_term_const_0
    const[96] = out_term_const_1
    const[97] = out_term_const_2
    const[98] = out_term_const_3
    const[99] = out_term_const_4
    const[100] = out_term_const_5
    const[101] = out_term_const_6
    const[102] = out_term_const_7
    const[103] = out_term_const_8
    const[104] = out_term_const_9
    const[105] = out_term_const_10


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _tractor_semitrailer_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                                   masses):
    """tractor_semitrailer_partial as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # tractor_semitrailer_partial: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    s3 = const[i, 15]
    k1 = const[i, 16]
    k2 = const[i, 17]
    k3 = const[i, 18]
    c1 = const[i, 19]
    c2 = const[i, 20]
    c3 = const[i, 21]
    k_t1 = const[i, 22]
    k_t2 = const[i, 23]
    k_t3 = const[i, 24]
    c_t1 = const[i, 25]
    c_t2 = const[i, 26]
    c_t3 = const[i, 27]
    term_const_0 = const[i, 29]
    term_const_1 = const[i, 30]
    term_const_2 = const[i, 31]
    term_const_3 = const[i, 32]
    term_const_4 = const[i, 33]
    term_const_5 = const[i, 34]
    term_const_6 = const[i, 35]
    term_const_7 = const[i, 36]
    term_const_8 = const[i, 37]
    term_const_9 = const[i, 38]
    term_const_10 = const[i, 39]
    term_const_11 = const[i, 40]
    term_const_12 = const[i, 41]
    term_const_13 = const[i, 42]
    term_const_14 = const[i, 43]
    term_const_15 = const[i, 44]
    term_const_16 = const[i, 45]
    term_const_17 = const[i, 46]
    term_const_18 = const[i, 47]
    term_const_19 = const[i, 48]
    term_const_20 = const[i, 49]
    term_const_21 = const[i, 50]
    term_const_22 = const[i, 51]
    term_const_23 = const[i, 52]
    term_const_24 = const[i, 53]
    term_const_25 = const[i, 54]
    term_const_26 = const[i, 55]
    term_const_27 = const[i, 56]
    term_const_28 = const[i, 57]
    term_const_29 = const[i, 58]
    term_const_30 = const[i, 59]
    term_const_31 = const[i, 60]
    term_const_32 = const[i, 61]
    term_const_33 = const[i, 62]
    term_const_34 = const[i, 63]
    term_const_35 = const[i, 64]
    term_const_36 = const[i, 65]
    term_const_37 = const[i, 66]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_t4 = stage[dof + 3]
    y_t4_dot = stage[nq + dof + 3]
    y_t5 = stage[dof + 4]
    y_t5_dot = stage[nq + dof + 4]
    y_1 = stage[dof + 5]
    y_1_dot = stage[nq + dof + 5]
    theta1 = stage[dof + 6]
    theta1_dot = stage[nq + dof + 6]
    theta2 = stage[dof + 7]
    theta2_dot = stage[nq + dof + 7]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]
    Lambda_4 = kinematics[c0 + 3, FLAG]
    gamma_4 = 1.0
    r_4 = kinematics[c0 + 3, HEIGHT]
    dr_4 = kinematics[c0 + 3, ROAD_SLOPE]
    deflection_4 = kinematics[c0 + 3, DEFLECTION]
    velocity_4 = kinematics[c0 + 3, VELOCITY]
    slope_4 = kinematics[c0 + 3, SLOPE]
    Lambda_5 = kinematics[c0 + 4, FLAG]
    gamma_5 = 1.0
    r_5 = kinematics[c0 + 4, HEIGHT]
    dr_5 = kinematics[c0 + 4, ROAD_SLOPE]
    deflection_5 = kinematics[c0 + 4, DEFLECTION]
    velocity_5 = kinematics[c0 + 4, VELOCITY]
    slope_5 = kinematics[c0 + 4, SLOPE]

    term_0 = c1*(y_1_dot - y_t1_dot) + k1*(y_1 - y_t1)
    term_1 = Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
    term_2 = c2*(term_const_5*theta1_dot + y_1_dot - y_t2_dot) + k2*(term_const_5*theta1 + y_1 - y_t2)
    term_3 = Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + term_const_7*y_t2 + term_const_8*y_t2_dot + term_const_9
    term_4 = c_t3*u_dot
    term_5 = Lambda_3*c_t3*velocity_3 + Lambda_3*deflection_3*k_t3 + dr_3*term_4 + k_t3*r_3 + term_const_14*y_t3 + term_const_15*y_t3_dot + term_const_16
    term_6 = term_const_11*theta1_dot + term_const_12*theta2_dot + y_1_dot
    term_7 = term_const_11*theta1 + term_const_12*theta2 + y_1
    term_8 = c3*(s3*theta2_dot + term_6 - y_t3_dot) + k3*(s3*theta2 + term_7 - y_t3)
    term_9 = Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + dr_4*term_4 + k_t3*r_4 + term_const_14*y_t4 + term_const_15*y_t4_dot + term_const_18
    term_10 = c3*(term_6 - y_t4_dot) + k3*(term_7 - y_t4)
    term_11 = Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + dr_5*term_4 + k_t3*r_5 + term_const_14*y_t5 + term_const_15*y_t5_dot + term_const_21
    term_12 = c3*(term_6 + term_const_20*theta2_dot - y_t5_dot) + k3*(term_7 + term_const_20*theta2 - y_t5)
    vehicle_acceleration_0 = term_0*term_const_0 + term_1*term_const_0 + term_const_4
    vehicle_acceleration_1 = term_2*term_const_6 + term_3*term_const_6 + term_const_10
    vehicle_acceleration_2 = term_5*term_const_13 + term_8*term_const_13 + term_const_17
    vehicle_acceleration_3 = term_10*term_const_13 + term_9*term_const_13 + term_const_19
    vehicle_acceleration_4 = term_11*term_const_13 + term_12*term_const_13 + term_const_22
    vehicle_acceleration_5 = term_0*term_const_24 + term_10*term_const_25 + term_12*term_const_26 + term_2*term_const_23 + term_8*term_const_27
    vehicle_acceleration_6 = term_0*term_const_29 + term_10*term_const_30 + term_12*term_const_31 + term_2*term_const_28 + term_8*term_const_32
    vehicle_acceleration_7 = term_0*term_const_37 + term_10*term_const_33 + term_12*term_const_34 + term_2*term_const_36 + term_8*term_const_35
    contact_load_1 = -Lambda_1*term_1
    contact_load_2 = -Lambda_2*term_3
    contact_load_3 = -Lambda_3*term_5
    contact_load_4 = -Lambda_4*term_9
    contact_load_5 = -Lambda_5*term_11
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    slope[nq + dof + 4] = vehicle_acceleration_4
    slope[nq + dof + 5] = vehicle_acceleration_5
    slope[nq + dof + 6] = vehicle_acceleration_6
    slope[nq + dof + 7] = vehicle_acceleration_7
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0
    loads[c0 + 2] = contact_load_3
    moments[c0 + 2] = 0.0
    loads[c0 + 3] = contact_load_4
    moments[c0 + 3] = 0.0
    loads[c0 + 4] = contact_load_5
    moments[c0 + 4] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _tractor_semitrailer_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """tractor_semitrailer_partial as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # tractor_semitrailer_partial: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 22]
    k_t2 = const[i, 23]
    k_t3 = const[i, 24]
    c_t1 = const[i, 25]
    c_t2 = const[i, 26]
    c_t3 = const[i, 27]
    out_term_const_0 = const[i, 95]
    out_term_const_1 = const[i, 96]
    out_term_const_2 = const[i, 97]
    out_term_const_3 = const[i, 98]
    out_term_const_4 = const[i, 99]
    out_term_const_5 = const[i, 100]
    out_term_const_6 = const[i, 101]
    out_term_const_7 = const[i, 102]
    out_term_const_8 = const[i, 103]
    out_term_const_9 = const[i, 104]
    out_term_const_10 = const[i, 105]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_t4 = stage[dof + 3]
    y_t4_dot = stage[nq + dof + 3]
    y_t5 = stage[dof + 4]
    y_t5_dot = stage[nq + dof + 4]
    y_1 = stage[dof + 5]
    y_1_dot = stage[nq + dof + 5]
    theta1 = stage[dof + 6]
    theta1_dot = stage[nq + dof + 6]
    theta2 = stage[dof + 7]
    theta2_dot = stage[nq + dof + 7]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]
    Lambda_4 = kinematics[c0 + 3, FLAG]
    gamma_4 = 1.0
    r_4 = kinematics[c0 + 3, HEIGHT]
    dr_4 = kinematics[c0 + 3, ROAD_SLOPE]
    deflection_4 = kinematics[c0 + 3, DEFLECTION]
    velocity_4 = kinematics[c0 + 3, VELOCITY]
    slope_4 = kinematics[c0 + 3, SLOPE]
    Lambda_5 = kinematics[c0 + 4, FLAG]
    gamma_5 = 1.0
    r_5 = kinematics[c0 + 4, HEIGHT]
    dr_5 = kinematics[c0 + 4, ROAD_SLOPE]
    deflection_5 = kinematics[c0 + 4, DEFLECTION]
    velocity_5 = kinematics[c0 + 4, VELOCITY]
    slope_5 = kinematics[c0 + 4, SLOPE]

    out_term_0 = c_t3*u_dot
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + c_t2*dr_2*u_dot + k_t2*r_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)
    outputs[s, o0 + 2] = gamma_3 * (Lambda_3*c_t3*velocity_3 + Lambda_3*deflection_3*k_t3 + dr_3*out_term_0 + k_t3*r_3 + out_term_const_6*y_t3 + out_term_const_7*y_t3_dot + out_term_const_8)
    outputs[s, o0 + 3] = gamma_4 * (Lambda_4*c_t3*velocity_4 + Lambda_4*deflection_4*k_t3 + dr_4*out_term_0 + k_t3*r_4 + out_term_const_6*y_t4 + out_term_const_7*y_t4_dot + out_term_const_9)
    outputs[s, o0 + 4] = gamma_5 * (Lambda_5*c_t3*velocity_5 + Lambda_5*deflection_5*k_t3 + dr_5*out_term_0 + k_t3*r_5 + out_term_const_10 + out_term_const_6*y_t5 + out_term_const_7*y_t5_dot)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _truck_3axle_constants(params, const):
    """truck_3axle: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    J = params[4]
    m_t1 = params[5]
    m_t2 = params[6]
    b1 = params[7]
    b2 = params[8]
    s2 = params[9]
    k1 = params[10]
    k2 = params[11]
    c1 = params[12]
    c2 = params[13]
    k_t1 = params[14]
    k_t2 = params[15]
    c_t1 = params[16]
    c_t2 = params[17]
    g = params[18]
    term_shared_0 = 1.0/(m_t1)
    term_shared_1 = s2**2
    term_shared_2 = k1*term_shared_1
    term_shared_3 = k2*term_shared_2
    term_shared_4 = k_t2*term_shared_2
    term_shared_5 = m_a*term_shared_4
    term_shared_6 = m_t1*term_shared_4
    term_shared_7 = k2*m_a
    term_shared_8 = 4*k1
    term_shared_9 = b1*b2
    term_shared_10 = term_shared_8*term_shared_9
    term_shared_11 = 8*term_shared_9
    term_shared_12 = k1*term_shared_11
    term_shared_13 = m_t1*term_shared_12
    term_shared_14 = b1**2
    term_shared_15 = term_shared_14*term_shared_8
    term_shared_16 = m_t1*term_shared_15
    term_shared_17 = b2**2*term_shared_8
    term_shared_18 = k2*term_shared_17
    term_shared_19 = k_t2*term_shared_17
    term_shared_20 = k_t2*term_shared_1
    term_shared_21 = 2*k2
    term_shared_22 = m_t1*term_shared_21
    term_shared_23 = k2*k_t1
    term_shared_24 = k_t1*term_shared_4
    term_shared_25 = k1*term_shared_23
    term_shared_26 = term_shared_11*term_shared_25
    term_shared_27 = k_t1*k_t2
    term_shared_28 = term_shared_12*term_shared_27
    term_shared_29 = term_shared_15*term_shared_23
    term_shared_30 = term_shared_15*term_shared_27
    term_shared_31 = term_shared_17*term_shared_23
    term_shared_32 = term_shared_17*term_shared_27
    term_shared_33 = term_shared_21*term_shared_4
    term_shared_34 = 2*term_shared_23
    term_shared_35 = term_shared_20*term_shared_34
    term_shared_36 = g/(term_shared_2*term_shared_23 + term_shared_24 + term_shared_26 + term_shared_28 + term_shared_29 + term_shared_30 + term_shared_31 + term_shared_32 + term_shared_33 + term_shared_35)
    term_shared_37 = k_t1*term_shared_36*(k2*term_shared_13 + k2*term_shared_16 + k_t2*m_a*term_shared_10 + k_t2*term_shared_13 + k_t2*term_shared_16 + m_a*term_shared_18 + m_a*term_shared_19 + m_a*term_shared_3 + m_t1*term_shared_18 + m_t1*term_shared_19 + m_t1*term_shared_3 + 2*m_t2*term_shared_3 + term_shared_10*term_shared_7 + term_shared_20*term_shared_22 + term_shared_5 + term_shared_6)
    term_shared_38 = (1/2)*s2
    term_shared_39 = 1.0/(m_t2)
    term_shared_40 = m_a*term_shared_23
    term_shared_41 = b1*s2
    term_shared_42 = k1*term_shared_41
    term_shared_43 = term_shared_40*term_shared_42
    term_shared_44 = k1*m_a
    term_shared_45 = term_shared_27*term_shared_44
    term_shared_46 = term_shared_41*term_shared_45
    term_shared_47 = m_t2*term_shared_34*term_shared_42
    term_shared_48 = 2*b2
    term_shared_49 = s2*term_shared_48
    term_shared_50 = m_t2*term_shared_25*term_shared_49
    term_shared_51 = k_t2*term_shared_22*term_shared_42
    term_shared_52 = k_t2*term_shared_49
    term_shared_53 = k1*term_shared_52
    term_shared_54 = term_shared_53*term_shared_7
    term_shared_55 = k2*m_t1*term_shared_53
    term_shared_56 = term_shared_40*term_shared_52
    term_shared_57 = term_shared_14*term_shared_44
    term_shared_58 = b1*term_shared_48
    term_shared_59 = k1*term_shared_40*term_shared_58 + k2*term_shared_5 + k2*term_shared_6 + m_t2*term_shared_24 + m_t2*term_shared_26 + m_t2*term_shared_28 + m_t2*term_shared_29 + m_t2*term_shared_30 + m_t2*term_shared_31 + m_t2*term_shared_32 + m_t2*term_shared_33 + m_t2*term_shared_35 + term_shared_20*term_shared_40 + 2*term_shared_27*term_shared_57 + term_shared_34*term_shared_57 + term_shared_45*term_shared_58
    term_shared_60 = term_shared_36*(-term_shared_43 - term_shared_46 - term_shared_47 - term_shared_50 + term_shared_51 + term_shared_54 + term_shared_55 + term_shared_56 + term_shared_59)
    term_shared_61 = term_shared_36*(term_shared_43 + term_shared_46 + term_shared_47 + term_shared_50 - term_shared_51 - term_shared_54 - term_shared_55 - term_shared_56 + term_shared_59)
    term_shared_62 = 1.0/(J)
    term_shared_63 = (1/2)*term_shared_62
    term_const_0 = term_shared_0
    term_const_1 = -k_t1
    term_const_2 = -c_t1
    term_const_3 = term_shared_37
    term_const_4 = -term_shared_0*term_shared_37
    term_const_5 = term_shared_38
    term_const_6 = -b2
    term_const_7 = term_shared_39
    term_const_8 = -k_t2
    term_const_9 = -c_t2
    term_const_10 = term_shared_60
    term_const_11 = -term_shared_39*term_shared_60
    term_const_12 = -term_shared_38
    term_const_13 = term_shared_61
    term_const_14 = -term_shared_39*term_shared_61
    term_const_15 = -1/m_a
    term_const_16 = term_shared_63*(s2 + term_shared_48)
    term_const_17 = -b1*term_shared_62
    term_const_18 = -term_shared_63*(s2 - term_shared_48)
    lift_term_shared_0 = s2**2
    lift_term_shared_1 = k1*lift_term_shared_0
    lift_term_shared_2 = k2*lift_term_shared_1
    lift_term_shared_3 = k_t2*lift_term_shared_1
    lift_term_shared_4 = lift_term_shared_3*m_a
    lift_term_shared_5 = lift_term_shared_3*m_t1
    lift_term_shared_6 = 4*k1
    lift_term_shared_7 = b1*b2
    lift_term_shared_8 = lift_term_shared_6*lift_term_shared_7*m_a
    lift_term_shared_9 = k1*lift_term_shared_7
    lift_term_shared_10 = 8*lift_term_shared_9
    lift_term_shared_11 = lift_term_shared_10*m_t1
    lift_term_shared_12 = b1**2
    lift_term_shared_13 = lift_term_shared_12*lift_term_shared_6
    lift_term_shared_14 = lift_term_shared_13*m_t1
    lift_term_shared_15 = b2**2*lift_term_shared_6
    lift_term_shared_16 = k2*lift_term_shared_15
    lift_term_shared_17 = k_t2*lift_term_shared_15
    lift_term_shared_18 = k_t2*lift_term_shared_0
    lift_term_shared_19 = 2*k2
    lift_term_shared_20 = lift_term_shared_19*m_t1
    lift_term_shared_21 = k2*k_t1
    lift_term_shared_22 = k_t1*lift_term_shared_3
    lift_term_shared_23 = lift_term_shared_10*lift_term_shared_21
    lift_term_shared_24 = k_t1*k_t2
    lift_term_shared_25 = lift_term_shared_10*lift_term_shared_24
    lift_term_shared_26 = lift_term_shared_13*lift_term_shared_21
    lift_term_shared_27 = lift_term_shared_13*lift_term_shared_24
    lift_term_shared_28 = lift_term_shared_15*lift_term_shared_21
    lift_term_shared_29 = lift_term_shared_15*lift_term_shared_24
    lift_term_shared_30 = lift_term_shared_19*lift_term_shared_3
    lift_term_shared_31 = 2*lift_term_shared_21
    lift_term_shared_32 = lift_term_shared_18*lift_term_shared_31
    lift_term_shared_33 = g/(lift_term_shared_1*lift_term_shared_21 + lift_term_shared_22 + lift_term_shared_23 + lift_term_shared_25 + lift_term_shared_26 + lift_term_shared_27 + lift_term_shared_28 + lift_term_shared_29 + lift_term_shared_30 + lift_term_shared_32)
    lift_term_shared_34 = k_t1*lift_term_shared_33*(k2*lift_term_shared_11 + k2*lift_term_shared_14 + k2*lift_term_shared_8 + k_t2*lift_term_shared_11 + k_t2*lift_term_shared_14 + k_t2*lift_term_shared_8 + lift_term_shared_16*m_a + lift_term_shared_16*m_t1 + lift_term_shared_17*m_a + lift_term_shared_17*m_t1 + lift_term_shared_18*lift_term_shared_20 + lift_term_shared_2*m_a + lift_term_shared_2*m_t1 + 2*lift_term_shared_2*m_t2 + lift_term_shared_4 + lift_term_shared_5)
    lift_term_shared_35 = lift_term_shared_21*m_a
    lift_term_shared_36 = b1*s2
    lift_term_shared_37 = k1*lift_term_shared_36
    lift_term_shared_38 = lift_term_shared_35*lift_term_shared_37
    lift_term_shared_39 = k1*m_a
    lift_term_shared_40 = lift_term_shared_24*lift_term_shared_36*lift_term_shared_39
    lift_term_shared_41 = lift_term_shared_31*m_t2
    lift_term_shared_42 = lift_term_shared_37*lift_term_shared_41
    lift_term_shared_43 = b2*s2
    lift_term_shared_44 = k1*lift_term_shared_43
    lift_term_shared_45 = lift_term_shared_41*lift_term_shared_44
    lift_term_shared_46 = k_t2*lift_term_shared_20
    lift_term_shared_47 = lift_term_shared_37*lift_term_shared_46
    lift_term_shared_48 = k_t2*lift_term_shared_43
    lift_term_shared_49 = lift_term_shared_19*lift_term_shared_39*lift_term_shared_48
    lift_term_shared_50 = lift_term_shared_44*lift_term_shared_46
    lift_term_shared_51 = lift_term_shared_31*lift_term_shared_48*m_a
    lift_term_shared_52 = lift_term_shared_12*lift_term_shared_39
    lift_term_shared_53 = 2*lift_term_shared_24
    lift_term_shared_54 = lift_term_shared_9*m_a
    lift_term_shared_55 = k2*lift_term_shared_4 + k2*lift_term_shared_5 + lift_term_shared_18*lift_term_shared_35 + lift_term_shared_22*m_t2 + lift_term_shared_23*m_t2 + lift_term_shared_25*m_t2 + lift_term_shared_26*m_t2 + lift_term_shared_27*m_t2 + lift_term_shared_28*m_t2 + lift_term_shared_29*m_t2 + lift_term_shared_30*m_t2 + lift_term_shared_31*lift_term_shared_52 + lift_term_shared_31*lift_term_shared_54 + lift_term_shared_32*m_t2 + lift_term_shared_52*lift_term_shared_53 + lift_term_shared_53*lift_term_shared_54
    lift_term_shared_56 = lift_term_shared_33*(-lift_term_shared_38 - lift_term_shared_40 - lift_term_shared_42 - lift_term_shared_45 + lift_term_shared_47 + lift_term_shared_49 + lift_term_shared_50 + lift_term_shared_51 + lift_term_shared_55)
    lift_term_shared_57 = lift_term_shared_33*(lift_term_shared_38 + lift_term_shared_40 + lift_term_shared_42 + lift_term_shared_45 - lift_term_shared_47 - lift_term_shared_49 - lift_term_shared_50 - lift_term_shared_51 + lift_term_shared_55)
    lift_term_const_0 = -k_t1
    lift_term_const_1 = -c_t1
    lift_term_const_2 = -lift_term_shared_34
    lift_term_const_3 = 1.0/(m_t1)
    lift_term_const_4 = -k_t2
    lift_term_const_5 = -c_t2
    lift_term_const_6 = -lift_term_shared_56
    lift_term_const_7 = 1.0/(m_t2)
    lift_term_const_8 = -lift_term_shared_57
    lift_term_const_9 = lift_term_shared_34
    lift_term_const_10 = lift_term_shared_56
    lift_term_const_11 = lift_term_shared_57
    out_term_shared_0 = s2**2
    out_term_shared_1 = k1*out_term_shared_0
    out_term_shared_2 = k2*out_term_shared_1
    out_term_shared_3 = k_t2*out_term_shared_1
    out_term_shared_4 = m_a*out_term_shared_3
    out_term_shared_5 = m_t1*out_term_shared_3
    out_term_shared_6 = 4*k1
    out_term_shared_7 = b1*b2
    out_term_shared_8 = m_a*out_term_shared_6*out_term_shared_7
    out_term_shared_9 = k1*out_term_shared_7
    out_term_shared_10 = 8*out_term_shared_9
    out_term_shared_11 = m_t1*out_term_shared_10
    out_term_shared_12 = b1**2
    out_term_shared_13 = out_term_shared_12*out_term_shared_6
    out_term_shared_14 = m_t1*out_term_shared_13
    out_term_shared_15 = b2**2*out_term_shared_6
    out_term_shared_16 = k2*out_term_shared_15
    out_term_shared_17 = k_t2*out_term_shared_15
    out_term_shared_18 = k_t2*out_term_shared_0
    out_term_shared_19 = 2*k2
    out_term_shared_20 = m_t1*out_term_shared_19
    out_term_shared_21 = k2*k_t1
    out_term_shared_22 = k_t1*out_term_shared_3
    out_term_shared_23 = out_term_shared_10*out_term_shared_21
    out_term_shared_24 = k_t1*k_t2
    out_term_shared_25 = out_term_shared_10*out_term_shared_24
    out_term_shared_26 = out_term_shared_13*out_term_shared_21
    out_term_shared_27 = out_term_shared_13*out_term_shared_24
    out_term_shared_28 = out_term_shared_15*out_term_shared_21
    out_term_shared_29 = out_term_shared_15*out_term_shared_24
    out_term_shared_30 = out_term_shared_19*out_term_shared_3
    out_term_shared_31 = 2*out_term_shared_21
    out_term_shared_32 = out_term_shared_18*out_term_shared_31
    out_term_shared_33 = g/(out_term_shared_1*out_term_shared_21 + out_term_shared_22 + out_term_shared_23 + out_term_shared_25 + out_term_shared_26 + out_term_shared_27 + out_term_shared_28 + out_term_shared_29 + out_term_shared_30 + out_term_shared_32)
    out_term_shared_34 = m_a*out_term_shared_21
    out_term_shared_35 = b1*s2
    out_term_shared_36 = k1*out_term_shared_35
    out_term_shared_37 = out_term_shared_34*out_term_shared_36
    out_term_shared_38 = k1*m_a
    out_term_shared_39 = out_term_shared_24*out_term_shared_35*out_term_shared_38
    out_term_shared_40 = m_t2*out_term_shared_31
    out_term_shared_41 = out_term_shared_36*out_term_shared_40
    out_term_shared_42 = b2*s2
    out_term_shared_43 = k1*out_term_shared_42
    out_term_shared_44 = out_term_shared_40*out_term_shared_43
    out_term_shared_45 = k_t2*out_term_shared_20
    out_term_shared_46 = out_term_shared_36*out_term_shared_45
    out_term_shared_47 = k_t2*out_term_shared_42
    out_term_shared_48 = out_term_shared_19*out_term_shared_38*out_term_shared_47
    out_term_shared_49 = out_term_shared_43*out_term_shared_45
    out_term_shared_50 = m_a*out_term_shared_31*out_term_shared_47
    out_term_shared_51 = out_term_shared_12*out_term_shared_38
    out_term_shared_52 = 2*out_term_shared_24
    out_term_shared_53 = m_a*out_term_shared_9
    out_term_shared_54 = k2*out_term_shared_4 + k2*out_term_shared_5 + m_t2*out_term_shared_22 + m_t2*out_term_shared_23 + m_t2*out_term_shared_25 + m_t2*out_term_shared_26 + m_t2*out_term_shared_27 + m_t2*out_term_shared_28 + m_t2*out_term_shared_29 + m_t2*out_term_shared_30 + m_t2*out_term_shared_32 + out_term_shared_18*out_term_shared_34 + out_term_shared_31*out_term_shared_51 + out_term_shared_31*out_term_shared_53 + out_term_shared_51*out_term_shared_52 + out_term_shared_52*out_term_shared_53
    out_term_const_0 = -k_t1
    out_term_const_1 = -c_t1
    out_term_const_2 = k_t1*out_term_shared_33*(k2*out_term_shared_11 + k2*out_term_shared_14 + k2*out_term_shared_8 + k_t2*out_term_shared_11 + k_t2*out_term_shared_14 + k_t2*out_term_shared_8 + m_a*out_term_shared_16 + m_a*out_term_shared_17 + m_a*out_term_shared_2 + m_t1*out_term_shared_16 + m_t1*out_term_shared_17 + m_t1*out_term_shared_2 + 2*m_t2*out_term_shared_2 + out_term_shared_18*out_term_shared_20 + out_term_shared_4 + out_term_shared_5)
    out_term_const_3 = -k_t2
    out_term_const_4 = -c_t2
    out_term_const_5 = out_term_shared_33*(-out_term_shared_37 - out_term_shared_39 - out_term_shared_41 - out_term_shared_44 + out_term_shared_46 + out_term_shared_48 + out_term_shared_49 + out_term_shared_50 + out_term_shared_54)
    out_term_const_6 = out_term_shared_33*(out_term_shared_37 + out_term_shared_39 + out_term_shared_41 + out_term_shared_44 - out_term_shared_46 - out_term_shared_48 - out_term_shared_49 - out_term_shared_50 + out_term_shared_54)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = J
    const[5] = m_t1
    const[6] = m_t2
    const[7] = b1
    const[8] = b2
    const[9] = s2
    const[10] = k1
    const[11] = k2
    const[12] = c1
    const[13] = c2
    const[14] = k_t1
    const[15] = k_t2
    const[16] = c_t1
    const[17] = c_t2
    const[18] = g
    const[19] = term_const_0
    const[20] = term_const_1
    const[21] = term_const_2
    const[22] = term_const_3
    const[23] = term_const_4
    const[24] = term_const_5
    const[25] = term_const_6
    const[26] = term_const_7
    const[27] = term_const_8
    const[28] = term_const_9
    const[29] = term_const_10
    const[30] = term_const_11
    const[31] = term_const_12
    const[32] = term_const_13
    const[33] = term_const_14
    const[34] = term_const_15
    const[35] = term_const_16
    const[36] = term_const_17
    const[37] = term_const_18
    const[38] = lift_term_const_0
    const[39] = lift_term_const_1
    const[40] = lift_term_const_2
    const[41] = lift_term_const_3
    const[42] = lift_term_const_4
    const[43] = lift_term_const_5
    const[44] = lift_term_const_6
    const[45] = lift_term_const_7
    const[46] = lift_term_const_8
    const[47] = lift_term_const_9
    const[48] = lift_term_const_10
    const[49] = lift_term_const_11
    const[50] = out_term_const_0
    const[51] = out_term_const_1
    const[52] = out_term_const_2
    const[53] = out_term_const_3
    const[54] = out_term_const_4
    const[55] = out_term_const_5
    const[56] = out_term_const_6


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _truck_3axle_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                   masses):
    """truck_3axle as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # truck_3axle: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    b1 = const[i, 7]
    k1 = const[i, 10]
    k2 = const[i, 11]
    c1 = const[i, 12]
    c2 = const[i, 13]
    k_t1 = const[i, 14]
    k_t2 = const[i, 15]
    c_t1 = const[i, 16]
    c_t2 = const[i, 17]
    term_const_0 = const[i, 19]
    term_const_1 = const[i, 20]
    term_const_2 = const[i, 21]
    term_const_3 = const[i, 22]
    term_const_4 = const[i, 23]
    term_const_5 = const[i, 24]
    term_const_6 = const[i, 25]
    term_const_7 = const[i, 26]
    term_const_8 = const[i, 27]
    term_const_9 = const[i, 28]
    term_const_10 = const[i, 29]
    term_const_11 = const[i, 30]
    term_const_12 = const[i, 31]
    term_const_13 = const[i, 32]
    term_const_14 = const[i, 33]
    term_const_15 = const[i, 34]
    term_const_16 = const[i, 35]
    term_const_17 = const[i, 36]
    term_const_18 = const[i, 37]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_a = stage[dof + 3]
    y_a_dot = stage[nq + dof + 3]
    theta = stage[dof + 4]
    theta_dot = stage[nq + dof + 4]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]

    term_0 = c1*(b1*theta_dot + y_a_dot - y_t1_dot) + k1*(b1*theta + y_a - y_t1)
    term_1 = Lambda_1*c_t1
    term_2 = Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + slope_1*term_1*u_dot + term_1*velocity_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
    term_3 = term_const_6*theta_dot + y_a_dot
    term_4 = term_const_6*theta + y_a
    term_5 = c2*(term_3 + term_const_5*theta_dot - y_t2_dot) + k2*(term_4 + term_const_5*theta - y_t2)
    term_6 = Lambda_2*c_t2
    term_7 = c_t2*u_dot
    term_8 = Lambda_2*deflection_2*k_t2 + dr_2*term_7 + k_t2*r_2 + slope_2*term_6*u_dot + term_6*velocity_2 + term_const_10 + term_const_8*y_t2 + term_const_9*y_t2_dot
    term_9 = c2*(term_3 + term_const_12*theta_dot - y_t3_dot) + k2*(term_4 + term_const_12*theta - y_t3)
    term_10 = Lambda_3*c_t2*velocity_3 + Lambda_3*deflection_3*k_t2 + Lambda_3*slope_3*term_7 + dr_3*term_7 + k_t2*r_3 + term_const_13 + term_const_8*y_t3 + term_const_9*y_t3_dot
    vehicle_acceleration_0 = term_0*term_const_0 + term_2*term_const_0 + term_const_4
    vehicle_acceleration_1 = term_5*term_const_7 + term_8*term_const_7 + term_const_11
    vehicle_acceleration_2 = term_10*term_const_7 + term_9*term_const_7 + term_const_14
    vehicle_acceleration_3 = term_0*term_const_15 + term_5*term_const_15 + term_9*term_const_15
    vehicle_acceleration_4 = term_0*term_const_17 + term_5*term_const_18 + term_9*term_const_16
    contact_load_1 = -Lambda_1*term_2
    contact_load_2 = -Lambda_2*term_8
    contact_load_3 = -Lambda_3*term_10
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    slope[nq + dof + 4] = vehicle_acceleration_4
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0
    loads[c0 + 2] = contact_load_3
    moments[c0 + 2] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _truck_3axle_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """truck_3axle as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # truck_3axle: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 14]
    k_t2 = const[i, 15]
    c_t1 = const[i, 16]
    c_t2 = const[i, 17]
    out_term_const_0 = const[i, 50]
    out_term_const_1 = const[i, 51]
    out_term_const_2 = const[i, 52]
    out_term_const_3 = const[i, 53]
    out_term_const_4 = const[i, 54]
    out_term_const_5 = const[i, 55]
    out_term_const_6 = const[i, 56]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_a = stage[dof + 3]
    y_a_dot = stage[nq + dof + 3]
    theta = stage[dof + 4]
    theta_dot = stage[nq + dof + 4]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]

    out_term_0 = Lambda_1*c_t1
    out_term_1 = Lambda_2*c_t2
    out_term_2 = c_t2*u_dot
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_0*slope_1*u_dot + out_term_0*velocity_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*deflection_2*k_t2 + dr_2*out_term_2 + k_t2*r_2 + out_term_1*slope_2*u_dot + out_term_1*velocity_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)
    outputs[s, o0 + 2] = gamma_3 * (Lambda_3*c_t2*velocity_3 + Lambda_3*deflection_3*k_t2 + Lambda_3*out_term_2*slope_3 + dr_3*out_term_2 + k_t2*r_3 + out_term_const_3*y_t3 + out_term_const_4*y_t3_dot + out_term_const_6)


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _truck_3axle_partial_constants(params, const):
    """truck_3axle_partial: its parameters, then the terms of the parameters alone (once per run)."""
    u0 = params[0]
    v = params[1]
    a = params[2]
    m_a = params[3]
    J = params[4]
    m_t1 = params[5]
    m_t2 = params[6]
    b1 = params[7]
    b2 = params[8]
    s2 = params[9]
    k1 = params[10]
    k2 = params[11]
    c1 = params[12]
    c2 = params[13]
    k_t1 = params[14]
    k_t2 = params[15]
    c_t1 = params[16]
    c_t2 = params[17]
    g = params[18]
    term_shared_0 = 1.0/(m_t1)
    term_shared_1 = s2**2
    term_shared_2 = k1*term_shared_1
    term_shared_3 = k2*term_shared_2
    term_shared_4 = k_t2*term_shared_2
    term_shared_5 = m_a*term_shared_4
    term_shared_6 = m_t1*term_shared_4
    term_shared_7 = k2*m_a
    term_shared_8 = 4*k1
    term_shared_9 = b1*b2
    term_shared_10 = term_shared_8*term_shared_9
    term_shared_11 = 8*term_shared_9
    term_shared_12 = k1*term_shared_11
    term_shared_13 = m_t1*term_shared_12
    term_shared_14 = b1**2
    term_shared_15 = term_shared_14*term_shared_8
    term_shared_16 = m_t1*term_shared_15
    term_shared_17 = b2**2*term_shared_8
    term_shared_18 = k2*term_shared_17
    term_shared_19 = k_t2*term_shared_17
    term_shared_20 = k_t2*term_shared_1
    term_shared_21 = 2*k2
    term_shared_22 = m_t1*term_shared_21
    term_shared_23 = k2*k_t1
    term_shared_24 = k_t1*term_shared_4
    term_shared_25 = k1*term_shared_23
    term_shared_26 = term_shared_11*term_shared_25
    term_shared_27 = k_t1*k_t2
    term_shared_28 = term_shared_12*term_shared_27
    term_shared_29 = term_shared_15*term_shared_23
    term_shared_30 = term_shared_15*term_shared_27
    term_shared_31 = term_shared_17*term_shared_23
    term_shared_32 = term_shared_17*term_shared_27
    term_shared_33 = term_shared_21*term_shared_4
    term_shared_34 = 2*term_shared_23
    term_shared_35 = term_shared_20*term_shared_34
    term_shared_36 = g/(term_shared_2*term_shared_23 + term_shared_24 + term_shared_26 + term_shared_28 + term_shared_29 + term_shared_30 + term_shared_31 + term_shared_32 + term_shared_33 + term_shared_35)
    term_shared_37 = k_t1*term_shared_36*(k2*term_shared_13 + k2*term_shared_16 + k_t2*m_a*term_shared_10 + k_t2*term_shared_13 + k_t2*term_shared_16 + m_a*term_shared_18 + m_a*term_shared_19 + m_a*term_shared_3 + m_t1*term_shared_18 + m_t1*term_shared_19 + m_t1*term_shared_3 + 2*m_t2*term_shared_3 + term_shared_10*term_shared_7 + term_shared_20*term_shared_22 + term_shared_5 + term_shared_6)
    term_shared_38 = (1/2)*s2
    term_shared_39 = 1.0/(m_t2)
    term_shared_40 = m_a*term_shared_23
    term_shared_41 = b1*s2
    term_shared_42 = k1*term_shared_41
    term_shared_43 = term_shared_40*term_shared_42
    term_shared_44 = k1*m_a
    term_shared_45 = term_shared_27*term_shared_44
    term_shared_46 = term_shared_41*term_shared_45
    term_shared_47 = m_t2*term_shared_34*term_shared_42
    term_shared_48 = 2*b2
    term_shared_49 = s2*term_shared_48
    term_shared_50 = m_t2*term_shared_25*term_shared_49
    term_shared_51 = k_t2*term_shared_22*term_shared_42
    term_shared_52 = k_t2*term_shared_49
    term_shared_53 = k1*term_shared_52
    term_shared_54 = term_shared_53*term_shared_7
    term_shared_55 = k2*m_t1*term_shared_53
    term_shared_56 = term_shared_40*term_shared_52
    term_shared_57 = term_shared_14*term_shared_44
    term_shared_58 = b1*term_shared_48
    term_shared_59 = k1*term_shared_40*term_shared_58 + k2*term_shared_5 + k2*term_shared_6 + m_t2*term_shared_24 + m_t2*term_shared_26 + m_t2*term_shared_28 + m_t2*term_shared_29 + m_t2*term_shared_30 + m_t2*term_shared_31 + m_t2*term_shared_32 + m_t2*term_shared_33 + m_t2*term_shared_35 + term_shared_20*term_shared_40 + 2*term_shared_27*term_shared_57 + term_shared_34*term_shared_57 + term_shared_45*term_shared_58
    term_shared_60 = term_shared_36*(-term_shared_43 - term_shared_46 - term_shared_47 - term_shared_50 + term_shared_51 + term_shared_54 + term_shared_55 + term_shared_56 + term_shared_59)
    term_shared_61 = term_shared_36*(term_shared_43 + term_shared_46 + term_shared_47 + term_shared_50 - term_shared_51 - term_shared_54 - term_shared_55 - term_shared_56 + term_shared_59)
    term_shared_62 = 1.0/(J)
    term_shared_63 = (1/2)*term_shared_62
    term_const_0 = term_shared_0
    term_const_1 = -k_t1
    term_const_2 = -c_t1
    term_const_3 = term_shared_37
    term_const_4 = -term_shared_0*term_shared_37
    term_const_5 = term_shared_38
    term_const_6 = -b2
    term_const_7 = term_shared_39
    term_const_8 = -k_t2
    term_const_9 = -c_t2
    term_const_10 = term_shared_60
    term_const_11 = -term_shared_39*term_shared_60
    term_const_12 = -term_shared_38
    term_const_13 = term_shared_61
    term_const_14 = -term_shared_39*term_shared_61
    term_const_15 = -1/m_a
    term_const_16 = term_shared_63*(s2 + term_shared_48)
    term_const_17 = -b1*term_shared_62
    term_const_18 = -term_shared_63*(s2 - term_shared_48)
    lift_term_shared_0 = s2**2
    lift_term_shared_1 = k1*lift_term_shared_0
    lift_term_shared_2 = k2*lift_term_shared_1
    lift_term_shared_3 = k_t2*lift_term_shared_1
    lift_term_shared_4 = lift_term_shared_3*m_a
    lift_term_shared_5 = lift_term_shared_3*m_t1
    lift_term_shared_6 = 4*k1
    lift_term_shared_7 = b1*b2
    lift_term_shared_8 = lift_term_shared_6*lift_term_shared_7*m_a
    lift_term_shared_9 = k1*lift_term_shared_7
    lift_term_shared_10 = 8*lift_term_shared_9
    lift_term_shared_11 = lift_term_shared_10*m_t1
    lift_term_shared_12 = b1**2
    lift_term_shared_13 = lift_term_shared_12*lift_term_shared_6
    lift_term_shared_14 = lift_term_shared_13*m_t1
    lift_term_shared_15 = b2**2*lift_term_shared_6
    lift_term_shared_16 = k2*lift_term_shared_15
    lift_term_shared_17 = k_t2*lift_term_shared_15
    lift_term_shared_18 = k_t2*lift_term_shared_0
    lift_term_shared_19 = 2*k2
    lift_term_shared_20 = lift_term_shared_19*m_t1
    lift_term_shared_21 = k2*k_t1
    lift_term_shared_22 = k_t1*lift_term_shared_3
    lift_term_shared_23 = lift_term_shared_10*lift_term_shared_21
    lift_term_shared_24 = k_t1*k_t2
    lift_term_shared_25 = lift_term_shared_10*lift_term_shared_24
    lift_term_shared_26 = lift_term_shared_13*lift_term_shared_21
    lift_term_shared_27 = lift_term_shared_13*lift_term_shared_24
    lift_term_shared_28 = lift_term_shared_15*lift_term_shared_21
    lift_term_shared_29 = lift_term_shared_15*lift_term_shared_24
    lift_term_shared_30 = lift_term_shared_19*lift_term_shared_3
    lift_term_shared_31 = 2*lift_term_shared_21
    lift_term_shared_32 = lift_term_shared_18*lift_term_shared_31
    lift_term_shared_33 = g/(lift_term_shared_1*lift_term_shared_21 + lift_term_shared_22 + lift_term_shared_23 + lift_term_shared_25 + lift_term_shared_26 + lift_term_shared_27 + lift_term_shared_28 + lift_term_shared_29 + lift_term_shared_30 + lift_term_shared_32)
    lift_term_shared_34 = k_t1*lift_term_shared_33*(k2*lift_term_shared_11 + k2*lift_term_shared_14 + k2*lift_term_shared_8 + k_t2*lift_term_shared_11 + k_t2*lift_term_shared_14 + k_t2*lift_term_shared_8 + lift_term_shared_16*m_a + lift_term_shared_16*m_t1 + lift_term_shared_17*m_a + lift_term_shared_17*m_t1 + lift_term_shared_18*lift_term_shared_20 + lift_term_shared_2*m_a + lift_term_shared_2*m_t1 + 2*lift_term_shared_2*m_t2 + lift_term_shared_4 + lift_term_shared_5)
    lift_term_shared_35 = lift_term_shared_21*m_a
    lift_term_shared_36 = b1*s2
    lift_term_shared_37 = k1*lift_term_shared_36
    lift_term_shared_38 = lift_term_shared_35*lift_term_shared_37
    lift_term_shared_39 = k1*m_a
    lift_term_shared_40 = lift_term_shared_24*lift_term_shared_36*lift_term_shared_39
    lift_term_shared_41 = lift_term_shared_31*m_t2
    lift_term_shared_42 = lift_term_shared_37*lift_term_shared_41
    lift_term_shared_43 = b2*s2
    lift_term_shared_44 = k1*lift_term_shared_43
    lift_term_shared_45 = lift_term_shared_41*lift_term_shared_44
    lift_term_shared_46 = k_t2*lift_term_shared_20
    lift_term_shared_47 = lift_term_shared_37*lift_term_shared_46
    lift_term_shared_48 = k_t2*lift_term_shared_43
    lift_term_shared_49 = lift_term_shared_19*lift_term_shared_39*lift_term_shared_48
    lift_term_shared_50 = lift_term_shared_44*lift_term_shared_46
    lift_term_shared_51 = lift_term_shared_31*lift_term_shared_48*m_a
    lift_term_shared_52 = lift_term_shared_12*lift_term_shared_39
    lift_term_shared_53 = 2*lift_term_shared_24
    lift_term_shared_54 = lift_term_shared_9*m_a
    lift_term_shared_55 = k2*lift_term_shared_4 + k2*lift_term_shared_5 + lift_term_shared_18*lift_term_shared_35 + lift_term_shared_22*m_t2 + lift_term_shared_23*m_t2 + lift_term_shared_25*m_t2 + lift_term_shared_26*m_t2 + lift_term_shared_27*m_t2 + lift_term_shared_28*m_t2 + lift_term_shared_29*m_t2 + lift_term_shared_30*m_t2 + lift_term_shared_31*lift_term_shared_52 + lift_term_shared_31*lift_term_shared_54 + lift_term_shared_32*m_t2 + lift_term_shared_52*lift_term_shared_53 + lift_term_shared_53*lift_term_shared_54
    lift_term_shared_56 = lift_term_shared_33*(-lift_term_shared_38 - lift_term_shared_40 - lift_term_shared_42 - lift_term_shared_45 + lift_term_shared_47 + lift_term_shared_49 + lift_term_shared_50 + lift_term_shared_51 + lift_term_shared_55)
    lift_term_shared_57 = lift_term_shared_33*(lift_term_shared_38 + lift_term_shared_40 + lift_term_shared_42 + lift_term_shared_45 - lift_term_shared_47 - lift_term_shared_49 - lift_term_shared_50 - lift_term_shared_51 + lift_term_shared_55)
    lift_term_const_0 = -k_t1
    lift_term_const_1 = -c_t1
    lift_term_const_2 = -lift_term_shared_34
    lift_term_const_3 = 1.0/(m_t1)
    lift_term_const_4 = -k_t2
    lift_term_const_5 = -c_t2
    lift_term_const_6 = -lift_term_shared_56
    lift_term_const_7 = 1.0/(m_t2)
    lift_term_const_8 = -lift_term_shared_57
    lift_term_const_9 = lift_term_shared_34
    lift_term_const_10 = lift_term_shared_56
    lift_term_const_11 = lift_term_shared_57
    out_term_shared_0 = s2**2
    out_term_shared_1 = k1*out_term_shared_0
    out_term_shared_2 = k2*out_term_shared_1
    out_term_shared_3 = k_t2*out_term_shared_1
    out_term_shared_4 = m_a*out_term_shared_3
    out_term_shared_5 = m_t1*out_term_shared_3
    out_term_shared_6 = 4*k1
    out_term_shared_7 = b1*b2
    out_term_shared_8 = m_a*out_term_shared_6*out_term_shared_7
    out_term_shared_9 = k1*out_term_shared_7
    out_term_shared_10 = 8*out_term_shared_9
    out_term_shared_11 = m_t1*out_term_shared_10
    out_term_shared_12 = b1**2
    out_term_shared_13 = out_term_shared_12*out_term_shared_6
    out_term_shared_14 = m_t1*out_term_shared_13
    out_term_shared_15 = b2**2*out_term_shared_6
    out_term_shared_16 = k2*out_term_shared_15
    out_term_shared_17 = k_t2*out_term_shared_15
    out_term_shared_18 = k_t2*out_term_shared_0
    out_term_shared_19 = 2*k2
    out_term_shared_20 = m_t1*out_term_shared_19
    out_term_shared_21 = k2*k_t1
    out_term_shared_22 = k_t1*out_term_shared_3
    out_term_shared_23 = out_term_shared_10*out_term_shared_21
    out_term_shared_24 = k_t1*k_t2
    out_term_shared_25 = out_term_shared_10*out_term_shared_24
    out_term_shared_26 = out_term_shared_13*out_term_shared_21
    out_term_shared_27 = out_term_shared_13*out_term_shared_24
    out_term_shared_28 = out_term_shared_15*out_term_shared_21
    out_term_shared_29 = out_term_shared_15*out_term_shared_24
    out_term_shared_30 = out_term_shared_19*out_term_shared_3
    out_term_shared_31 = 2*out_term_shared_21
    out_term_shared_32 = out_term_shared_18*out_term_shared_31
    out_term_shared_33 = g/(out_term_shared_1*out_term_shared_21 + out_term_shared_22 + out_term_shared_23 + out_term_shared_25 + out_term_shared_26 + out_term_shared_27 + out_term_shared_28 + out_term_shared_29 + out_term_shared_30 + out_term_shared_32)
    out_term_shared_34 = m_a*out_term_shared_21
    out_term_shared_35 = b1*s2
    out_term_shared_36 = k1*out_term_shared_35
    out_term_shared_37 = out_term_shared_34*out_term_shared_36
    out_term_shared_38 = k1*m_a
    out_term_shared_39 = out_term_shared_24*out_term_shared_35*out_term_shared_38
    out_term_shared_40 = m_t2*out_term_shared_31
    out_term_shared_41 = out_term_shared_36*out_term_shared_40
    out_term_shared_42 = b2*s2
    out_term_shared_43 = k1*out_term_shared_42
    out_term_shared_44 = out_term_shared_40*out_term_shared_43
    out_term_shared_45 = k_t2*out_term_shared_20
    out_term_shared_46 = out_term_shared_36*out_term_shared_45
    out_term_shared_47 = k_t2*out_term_shared_42
    out_term_shared_48 = out_term_shared_19*out_term_shared_38*out_term_shared_47
    out_term_shared_49 = out_term_shared_43*out_term_shared_45
    out_term_shared_50 = m_a*out_term_shared_31*out_term_shared_47
    out_term_shared_51 = out_term_shared_12*out_term_shared_38
    out_term_shared_52 = 2*out_term_shared_24
    out_term_shared_53 = m_a*out_term_shared_9
    out_term_shared_54 = k2*out_term_shared_4 + k2*out_term_shared_5 + m_t2*out_term_shared_22 + m_t2*out_term_shared_23 + m_t2*out_term_shared_25 + m_t2*out_term_shared_26 + m_t2*out_term_shared_27 + m_t2*out_term_shared_28 + m_t2*out_term_shared_29 + m_t2*out_term_shared_30 + m_t2*out_term_shared_32 + out_term_shared_18*out_term_shared_34 + out_term_shared_31*out_term_shared_51 + out_term_shared_31*out_term_shared_53 + out_term_shared_51*out_term_shared_52 + out_term_shared_52*out_term_shared_53
    out_term_const_0 = -k_t1
    out_term_const_1 = -c_t1
    out_term_const_2 = k_t1*out_term_shared_33*(k2*out_term_shared_11 + k2*out_term_shared_14 + k2*out_term_shared_8 + k_t2*out_term_shared_11 + k_t2*out_term_shared_14 + k_t2*out_term_shared_8 + m_a*out_term_shared_16 + m_a*out_term_shared_17 + m_a*out_term_shared_2 + m_t1*out_term_shared_16 + m_t1*out_term_shared_17 + m_t1*out_term_shared_2 + 2*m_t2*out_term_shared_2 + out_term_shared_18*out_term_shared_20 + out_term_shared_4 + out_term_shared_5)
    out_term_const_3 = -k_t2
    out_term_const_4 = -c_t2
    out_term_const_5 = out_term_shared_33*(-out_term_shared_37 - out_term_shared_39 - out_term_shared_41 - out_term_shared_44 + out_term_shared_46 + out_term_shared_48 + out_term_shared_49 + out_term_shared_50 + out_term_shared_54)
    out_term_const_6 = out_term_shared_33*(out_term_shared_37 + out_term_shared_39 + out_term_shared_41 + out_term_shared_44 - out_term_shared_46 - out_term_shared_48 - out_term_shared_49 - out_term_shared_50 + out_term_shared_54)
    const[0] = u0
    const[1] = v
    const[2] = a
    const[3] = m_a
    const[4] = J
    const[5] = m_t1
    const[6] = m_t2
    const[7] = b1
    const[8] = b2
    const[9] = s2
    const[10] = k1
    const[11] = k2
    const[12] = c1
    const[13] = c2
    const[14] = k_t1
    const[15] = k_t2
    const[16] = c_t1
    const[17] = c_t2
    const[18] = g
    const[19] = term_const_0
    const[20] = term_const_1
    const[21] = term_const_2
    const[22] = term_const_3
    const[23] = term_const_4
    const[24] = term_const_5
    const[25] = term_const_6
    const[26] = term_const_7
    const[27] = term_const_8
    const[28] = term_const_9
    const[29] = term_const_10
    const[30] = term_const_11
    const[31] = term_const_12
    const[32] = term_const_13
    const[33] = term_const_14
    const[34] = term_const_15
    const[35] = term_const_16
    const[36] = term_const_17
    const[37] = term_const_18
    const[38] = lift_term_const_0
    const[39] = lift_term_const_1
    const[40] = lift_term_const_2
    const[41] = lift_term_const_3
    const[42] = lift_term_const_4
    const[43] = lift_term_const_5
    const[44] = lift_term_const_6
    const[45] = lift_term_const_7
    const[46] = lift_term_const_8
    const[47] = lift_term_const_9
    const[48] = lift_term_const_10
    const[49] = lift_term_const_11
    const[50] = out_term_const_0
    const[51] = out_term_const_1
    const[52] = out_term_const_2
    const[53] = out_term_const_3
    const[54] = out_term_const_4
    const[55] = out_term_const_5
    const[56] = out_term_const_6


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _truck_3axle_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads, moments,
                           masses):
    """truck_3axle_partial as vehicle i at time ts (s): its accelerations into slope[nq + dof:], its
    contact loads P_k (N), moments Q_k (N m) and masses (kg) at contacts c0, c0 + 1, ...
    (each model its own function: rk4 stays small enough to compile quickly)."""
    # truck_3axle_partial: its accelerations, contact loads P_k (N), moments Q_k (N m), masses (kg)
    v = const[i, 1]
    a = const[i, 2]
    b1 = const[i, 7]
    k1 = const[i, 10]
    k2 = const[i, 11]
    c1 = const[i, 12]
    c2 = const[i, 13]
    k_t1 = const[i, 14]
    k_t2 = const[i, 15]
    c_t1 = const[i, 16]
    c_t2 = const[i, 17]
    term_const_0 = const[i, 19]
    term_const_1 = const[i, 20]
    term_const_2 = const[i, 21]
    term_const_3 = const[i, 22]
    term_const_4 = const[i, 23]
    term_const_5 = const[i, 24]
    term_const_6 = const[i, 25]
    term_const_7 = const[i, 26]
    term_const_8 = const[i, 27]
    term_const_9 = const[i, 28]
    term_const_10 = const[i, 29]
    term_const_11 = const[i, 30]
    term_const_12 = const[i, 31]
    term_const_13 = const[i, 32]
    term_const_14 = const[i, 33]
    term_const_15 = const[i, 34]
    term_const_16 = const[i, 35]
    term_const_17 = const[i, 36]
    term_const_18 = const[i, 37]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_a = stage[dof + 3]
    y_a_dot = stage[nq + dof + 3]
    theta = stage[dof + 4]
    theta_dot = stage[nq + dof + 4]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]

    term_0 = c1*(b1*theta_dot + y_a_dot - y_t1_dot) + k1*(b1*theta + y_a - y_t1)
    term_1 = Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + term_const_1*y_t1 + term_const_2*y_t1_dot + term_const_3
    term_2 = c_t2*u_dot
    term_3 = Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + dr_2*term_2 + k_t2*r_2 + term_const_10 + term_const_8*y_t2 + term_const_9*y_t2_dot
    term_4 = term_const_6*theta_dot + y_a_dot
    term_5 = term_const_6*theta + y_a
    term_6 = c2*(term_4 + term_const_5*theta_dot - y_t2_dot) + k2*(term_5 + term_const_5*theta - y_t2)
    term_7 = Lambda_3*c_t2*velocity_3 + Lambda_3*deflection_3*k_t2 + dr_3*term_2 + k_t2*r_3 + term_const_13 + term_const_8*y_t3 + term_const_9*y_t3_dot
    term_8 = c2*(term_4 + term_const_12*theta_dot - y_t3_dot) + k2*(term_5 + term_const_12*theta - y_t3)
    vehicle_acceleration_0 = term_0*term_const_0 + term_1*term_const_0 + term_const_4
    vehicle_acceleration_1 = term_3*term_const_7 + term_6*term_const_7 + term_const_11
    vehicle_acceleration_2 = term_7*term_const_7 + term_8*term_const_7 + term_const_14
    vehicle_acceleration_3 = term_0*term_const_15 + term_6*term_const_15 + term_8*term_const_15
    vehicle_acceleration_4 = term_0*term_const_17 + term_6*term_const_18 + term_8*term_const_16
    contact_load_1 = -Lambda_1*term_1
    contact_load_2 = -Lambda_2*term_3
    contact_load_3 = -Lambda_3*term_7
    slope[nq + dof + 0] = vehicle_acceleration_0
    slope[nq + dof + 1] = vehicle_acceleration_1
    slope[nq + dof + 2] = vehicle_acceleration_2
    slope[nq + dof + 3] = vehicle_acceleration_3
    slope[nq + dof + 4] = vehicle_acceleration_4
    loads[c0 + 0] = contact_load_1
    moments[c0 + 0] = 0.0
    loads[c0 + 1] = contact_load_2
    moments[c0 + 1] = 0.0
    loads[c0 + 2] = contact_load_3
    moments[c0 + 2] = 0.0


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _truck_3axle_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0, outputs):
    """truck_3axle_partial as vehicle i: its OUTPUT_NAMES at time ts (s) into outputs[s, o0:]."""
    # truck_3axle_partial: OUTPUT_NAMES (contact forces in N, positive in compression, first)
    v = const[i, 1]
    a = const[i, 2]
    k_t1 = const[i, 14]
    k_t2 = const[i, 15]
    c_t1 = const[i, 16]
    c_t2 = const[i, 17]
    out_term_const_0 = const[i, 50]
    out_term_const_1 = const[i, 51]
    out_term_const_2 = const[i, 52]
    out_term_const_3 = const[i, 53]
    out_term_const_4 = const[i, 54]
    out_term_const_5 = const[i, 55]
    out_term_const_6 = const[i, 56]
    u_dot = v + a * ts
    u_ddot = a
    y_t1 = stage[dof + 0]
    y_t1_dot = stage[nq + dof + 0]
    y_t2 = stage[dof + 1]
    y_t2_dot = stage[nq + dof + 1]
    y_t3 = stage[dof + 2]
    y_t3_dot = stage[nq + dof + 2]
    y_a = stage[dof + 3]
    y_a_dot = stage[nq + dof + 3]
    theta = stage[dof + 4]
    theta_dot = stage[nq + dof + 4]
    Lambda_1 = kinematics[c0 + 0, FLAG]
    gamma_1 = 1.0
    r_1 = kinematics[c0 + 0, HEIGHT]
    dr_1 = kinematics[c0 + 0, ROAD_SLOPE]
    deflection_1 = kinematics[c0 + 0, DEFLECTION]
    velocity_1 = kinematics[c0 + 0, VELOCITY]
    slope_1 = kinematics[c0 + 0, SLOPE]
    Lambda_2 = kinematics[c0 + 1, FLAG]
    gamma_2 = 1.0
    r_2 = kinematics[c0 + 1, HEIGHT]
    dr_2 = kinematics[c0 + 1, ROAD_SLOPE]
    deflection_2 = kinematics[c0 + 1, DEFLECTION]
    velocity_2 = kinematics[c0 + 1, VELOCITY]
    slope_2 = kinematics[c0 + 1, SLOPE]
    Lambda_3 = kinematics[c0 + 2, FLAG]
    gamma_3 = 1.0
    r_3 = kinematics[c0 + 2, HEIGHT]
    dr_3 = kinematics[c0 + 2, ROAD_SLOPE]
    deflection_3 = kinematics[c0 + 2, DEFLECTION]
    velocity_3 = kinematics[c0 + 2, VELOCITY]
    slope_3 = kinematics[c0 + 2, SLOPE]

    out_term_0 = c_t2*u_dot
    outputs[s, o0 + 0] = gamma_1 * (Lambda_1*c_t1*velocity_1 + Lambda_1*deflection_1*k_t1 + c_t1*dr_1*u_dot + k_t1*r_1 + out_term_const_0*y_t1 + out_term_const_1*y_t1_dot + out_term_const_2)
    outputs[s, o0 + 1] = gamma_2 * (Lambda_2*c_t2*velocity_2 + Lambda_2*deflection_2*k_t2 + dr_2*out_term_0 + k_t2*r_2 + out_term_const_3*y_t2 + out_term_const_4*y_t2_dot + out_term_const_5)
    outputs[s, o0 + 2] = gamma_3 * (Lambda_3*c_t2*velocity_3 + Lambda_3*deflection_3*k_t2 + dr_3*out_term_0 + k_t2*r_3 + out_term_const_3*y_t3 + out_term_const_4*y_t3_dot + out_term_const_6)


#: each module's _<model>_constants, by module id
CONSTANTS = (_half_car_constants, _half_car_partial_constants, _half_car_4dof_constants, _half_car_4dof_partial_constants, _moving_force_constants, _moving_mass_constants, _moving_mass_partial_constants, _quarter_car_constants, _quarter_car_partial_constants, _sprung_mass_constants, _sprung_mass_partial_constants, _tractor_semitrailer_constants, _tractor_semitrailer_partial_constants, _truck_3axle_constants, _truck_3axle_partial_constants, )


def vehicle_constants(layout, params):
    """const[i]: the terms of vehicle i's parameters alone (params[i], its module
    layout[i, MODULE]), what rk4 reads, from Python: only the models in the traffic are
    compiled for it."""
    const = numpy.zeros((layout.shape[0], MAX_CONSTANTS))
    for i in range(layout.shape[0]):
        CONSTANTS[layout[i, MODULE]](params[i], const[i])
    return const


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def contact_vehicles(layout, n_contacts):
    """The vehicle (row of layout) of each contact."""
    owner = numpy.empty(n_contacts, numpy.int64)
    for i in range(layout.shape[0]):
        for k in range(N_CONTACTS[layout[i, MODULE]]):
            owner[layout[i, CONTACT] + k] = i
    return owner


@numba.njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def rk4(time, state0, layout, params, const, roads, road_start, offsets, bridge, limits,
        states, accelerations, outputs):
    """Integrate all vehicles and the bridge over the step grid `time` (s), classical RK4.

    layout[i] = (module id in MODULES, first DOF in the state, first output column,
    first contact, direction +1 or -1); params[i]: vehicle i's kernel parameters (its
    module's PARAMETER_NAMES order, padded); const = vehicle_constants(layout, params);
    offsets[c]: contact c's offset from its
    vehicle's u(t), m; roads[road_start[i]:road_start[i + 1]]: vehicle i's road table.
    states[s] = X(time[s]); accelerations[s] = the second derivatives of the positions at
    time[s]; outputs[s] = every vehicle's OUTPUT_NAMES, each from its layout[i, OUTPUT].
    Lambda_c is taken at each step's midpoint (a grid aligned to every contact's entry and
    exit never steps across a jump). limits: |X_m| <= limits[m], else the run stops.
    Returns -1, or the index of the first step whose state is past its limits or not
    finite.

    Each vehicle's equations and outputs are its model's own functions (_<model>_stage,
    _<model>_outputs), chosen by module id: one function holding every model's blocks took
    minutes to compile.
    """
    n = state0.shape[0]
    nq = n // 2
    n_vehicles = layout.shape[0]
    n_contacts = offsets.shape[0]
    nv = 0
    curvature = False
    has_mass = False
    for i in range(n_vehicles):
        nv += N_VEHICLE[layout[i, MODULE]]
        curvature = curvature or NEEDS_CURVATURE[layout[i, MODULE]]
        has_mass = has_mass or CONTACT_MASS[layout[i, MODULE]]
    n_modes = nq - nv
    L = bridge[0]
    n_all = int(bridge[1])
    owner = contact_vehicles(layout, n_contacts)
    x = state0.copy()
    stage = state0.copy()
    slope = numpy.zeros(n)
    increment = numpy.zeros(n)
    flags = numpy.zeros(n_contacts)
    kinematics = numpy.zeros((n_contacts, 10))
    loads = numpy.zeros(n_contacts)
    moments = numpy.zeros(n_contacts)
    masses = numpy.zeros((n_contacts, n_contacts))
    gram = numpy.zeros((n_contacts, n_contacts))
    system = numpy.zeros((n_contacts, n_contacts))
    beam_acceleration = numpy.zeros(n_contacts)
    # what the contacts see at the start, middle and end of a step, in rows slot *
    # n_contacts + c (the end of a step is the start of the next): positions xi (m, own
    # coordinate), where on the bridge (m), the road (height m, slope, curvature 1/m) and
    # phi_j, d phi_j / d xi, phi_j'' there
    xi = numpy.zeros(3 * n_contacts)
    where = numpy.zeros(3 * n_contacts)
    road = numpy.zeros((3 * n_contacts, 3))
    phi = numpy.zeros((3 * n_contacts, n_modes))
    dphi = numpy.zeros((3 * n_contacts, n_modes))
    ddphi = numpy.zeros((3 * n_contacts, n_modes))
    first, middle, final = 0, 1, 2
    n_steps = time.shape[0] - 1
    for s in range(n_steps + 1):
        t = time[s]
        last = s == n_steps
        dt = 0.0 if last else time[s + 1] - t
        for which in range(3):
            if which == 0 and s > 0:
                continue  # the start of this step is the end of the previous one
            if which > 0 and last:
                break
            slot = first if which == 0 else (middle if which == 1 else final)
            tt = t if which == 0 else (t + 0.5 * dt if which == 1 else t + dt)
            base = slot * n_contacts
            for c in range(n_contacts):
                i = owner[c]
                position = (params[i, 0] + params[i, 1] * tt + 0.5 * params[i, 2] * tt * tt
                            + offsets[c])
                xi[base + c] = position
                road[base + c, 0], road[base + c, 1], road[base + c, 2] = road_segment_at(
                    roads, road_start[i], road_start[i + 1], position)
                where[base + c] = position if layout[i, DIRECTION] > 0 else L - position
            # phi_j, phi_j' (and phi_j'' if curvature) at x = where[base + c] into row base + c
            if bridge[2] == 0.0:
                # the analytic span: amplitude sin(j pi x / L) by the angle-addition recurrence
                amplitude = bridge[3]
                wavenumber = numpy.pi / bridge[0]
                for c in range(n_contacts):
                    angle = wavenumber * where[base + c]
                    sine1, cosine1 = _sincos(angle)
                    sine = sine1
                    cosine = cosine1
                    for j in range(phi.shape[1]):
                        phi[base + c, j] = amplitude * sine
                        dphi[base + c, j] = amplitude * (j + 1) * wavenumber * cosine
                        if curvature:
                            ddphi[base + c, j] = -amplitude * ((j + 1) * wavenumber) ** 2 * sine
                        sine, cosine = sine * cosine1 + cosine * sine1, cosine * cosine1 - sine * sine1
            else:
                # a table of (phi_j, phi_j') at nodes: the cubic Hermite interpolant between the
                # nodes around x (binary search), x clamped to one element beyond the ends
                n_nodes = int(bridge[2])
                n_table = int(bridge[1])
                nodes = HEADER + 2 * n_table
                table = nodes + n_nodes
                for c in range(n_contacts):
                    at = min(max(where[base + c], 2.0 * bridge[nodes] - bridge[nodes + 1]),
                             2.0 * bridge[nodes + n_nodes - 1] - bridge[nodes + n_nodes - 2])
                    lo = 0
                    hi = n_nodes - 1
                    while hi - lo > 1:
                        half = (lo + hi) // 2
                        if bridge[nodes + half] <= at:
                            lo = half
                        else:
                            hi = half
                    h = bridge[nodes + hi] - bridge[nodes + lo]
                    tau = (at - bridge[nodes + lo]) / h
                    tau2 = tau * tau
                    tau3 = tau2 * tau
                    h00 = 2.0 * tau3 - 3.0 * tau2 + 1.0
                    h10 = (tau3 - 2.0 * tau2 + tau) * h
                    h01 = -2.0 * tau3 + 3.0 * tau2
                    h11 = (tau3 - tau2) * h
                    d00 = (6.0 * tau2 - 6.0 * tau) / h
                    d10 = 3.0 * tau2 - 4.0 * tau + 1.0
                    d01 = (6.0 * tau - 6.0 * tau2) / h
                    d11 = 3.0 * tau2 - 2.0 * tau
                    e00 = (12.0 * tau - 6.0) / (h * h)
                    e10 = (6.0 * tau - 4.0) / h
                    e01 = (6.0 - 12.0 * tau) / (h * h)
                    e11 = (6.0 * tau - 2.0) / h
                    a0 = table + 2 * lo * n_table
                    a1 = a0 + n_table
                    b0 = a0 + 2 * n_table
                    b1 = b0 + n_table
                    for j in range(phi.shape[1]):
                        phi[base + c, j] = (h00 * bridge[a0 + j] + h10 * bridge[a1 + j]
                                              + h01 * bridge[b0 + j] + h11 * bridge[b1 + j])
                        dphi[base + c, j] = (d00 * bridge[a0 + j] + d10 * bridge[a1 + j]
                                               + d01 * bridge[b0 + j] + d11 * bridge[b1 + j])
                        if curvature:
                            ddphi[base + c, j] = (e00 * bridge[a0 + j] + e10 * bridge[a1 + j]
                                                    + e01 * bridge[b0 + j] + e11 * bridge[b1 + j])
            for c in range(n_contacts):
                if layout[owner[c], DIRECTION] < 0:
                    for j in range(n_modes):
                        dphi[base + c, j] = -dphi[base + c, j]
        if not last:
            for c in range(n_contacts):
                flags[c] = 1.0 if 0.0 < xi[middle * n_contacts + c] < L else 0.0
        for m in range(n):
            states[s, m] = x[m]
            stage[m] = x[m]
        for stage_index in range(4):
            shift = 0.0 if stage_index == 0 else (0.5 * dt if stage_index < 3 else dt)
            weight = 1.0 if stage_index == 0 or stage_index == 3 else 2.0
            now = first if stage_index == 0 else (middle if stage_index < 3 else final)
            ts = t + shift
            base = now * n_contacts
            # the beam and the road under every contact
            for c in range(n_contacts):
                kinematics[c, FLAG] = flags[c]
                kinematics[c, HEIGHT] = road[base + c, 0]
                kinematics[c, ROAD_SLOPE] = road[base + c, 1]
                kinematics[c, ROAD_CURVATURE] = road[base + c, 2]
                deflection = 0.0
                velocity = 0.0
                beam_slope = 0.0
                slope_velocity = 0.0
                beam_curvature = 0.0
                for j in range(n_modes):
                    q_j = stage[nv + j]
                    q_j_dot = stage[nq + nv + j]
                    deflection += phi[base + c, j] * q_j
                    velocity += phi[base + c, j] * q_j_dot
                    beam_slope += dphi[base + c, j] * q_j
                    slope_velocity += dphi[base + c, j] * q_j_dot
                    beam_curvature += ddphi[base + c, j] * q_j
                kinematics[c, DEFLECTION] = deflection
                kinematics[c, VELOCITY] = velocity
                kinematics[c, SLOPE] = beam_slope
                kinematics[c, SLOPE_VELOCITY] = slope_velocity
                kinematics[c, CURVATURE] = beam_curvature
                kinematics[c, ACCELERATION] = 0.0
            for m in range(nq):
                slope[m] = stage[nq + m]
            # each vehicle's equations: its accelerations and its loads on the beam
            for i in range(n_vehicles):
                module = layout[i, MODULE]
                dof = layout[i, DOF]
                c0 = layout[i, CONTACT]
                if module == 0:
                    _half_car_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                    moments, masses)
                elif module == 1:
                    _half_car_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                            moments, masses)
                elif module == 2:
                    _half_car_4dof_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                         moments, masses)
                elif module == 3:
                    _half_car_4dof_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                                 moments, masses)
                elif module == 4:
                    _moving_force_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                        moments, masses)
                elif module == 5:
                    _moving_mass_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                       moments, masses)
                elif module == 6:
                    _moving_mass_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                               moments, masses)
                elif module == 7:
                    _quarter_car_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                       moments, masses)
                elif module == 8:
                    _quarter_car_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                               moments, masses)
                elif module == 9:
                    _sprung_mass_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                       moments, masses)
                elif module == 10:
                    _sprung_mass_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                               moments, masses)
                elif module == 11:
                    _tractor_semitrailer_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                               moments, masses)
                elif module == 12:
                    _tractor_semitrailer_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                                       moments, masses)
                elif module == 13:
                    _truck_3axle_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                       moments, masses)
                elif module == 14:
                    _truck_3axle_partial_stage(i, ts, const, stage, nq, dof, c0, kinematics, slope, loads,
                                               moments, masses)
            # the modes: q_j'' = -c_j q_j' - omega_j^2 q_j + sum_c (phi_jc P_c + phi'_jc Q_c)
            for j in range(n_modes):
                omega2 = bridge[HEADER + j]
                damping = bridge[HEADER + n_all + j]
                modal = -damping * stage[nq + nv + j] - omega2 * stage[nv + j]
                for c in range(n_contacts):
                    modal += phi[base + c, j] * loads[c] + dphi[base + c, j] * moments[c]
                slope[nq + nv + j] = modal
            if has_mass:
                # masses riding on the beam: (I + G M) A = b over all contacts, G_kl =
                # sum_j phi_jk phi_jl, b_k = sum_j phi_jk q_j''(A = 0), A the beam's
                # acceleration under the contacts (Sherman-Morrison-Woodbury, as the
                # single-vehicle kernels)
                for k in range(n_contacts):
                    beam_acceleration[k] = 0.0
                    for m in range(n_contacts):
                        gram[k, m] = 0.0
                for j in range(n_modes):
                    for k in range(n_contacts):
                        beam_acceleration[k] += phi[base + k, j] * slope[nq + nv + j]
                        for m in range(n_contacts):
                            gram[k, m] += phi[base + k, j] * phi[base + m, j]
                for k in range(n_contacts):
                    for m in range(n_contacts):
                        total = 1.0 if k == m else 0.0
                        for l in range(n_contacts):
                            total += gram[k, l] * masses[l, m]
                        system[k, m] = total
                _solve_small(system, beam_acceleration)
                for k in range(n_contacts):
                    inertia = 0.0
                    for m in range(n_contacts):
                        inertia += masses[k, m] * beam_acceleration[m]
                    for j in range(n_modes):
                        slope[nq + nv + j] -= phi[base + k, j] * inertia
                    kinematics[k, ACCELERATION] = beam_acceleration[k]
            if stage_index == 0:
                for m in range(nq):
                    accelerations[s, m] = slope[nq + m]
                for i in range(n_vehicles):
                    module = layout[i, MODULE]
                    dof = layout[i, DOF]
                    c0 = layout[i, CONTACT]
                    o0 = layout[i, OUTPUT]
                    if module == 0:
                        _half_car_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                          outputs)
                    elif module == 1:
                        _half_car_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                  outputs)
                    elif module == 2:
                        _half_car_4dof_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                               outputs)
                    elif module == 3:
                        _half_car_4dof_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                       outputs)
                    elif module == 4:
                        _moving_force_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                              outputs)
                    elif module == 5:
                        _moving_mass_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                             outputs)
                    elif module == 6:
                        _moving_mass_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                     outputs)
                    elif module == 7:
                        _quarter_car_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                             outputs)
                    elif module == 8:
                        _quarter_car_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                     outputs)
                    elif module == 9:
                        _sprung_mass_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                             outputs)
                    elif module == 10:
                        _sprung_mass_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                     outputs)
                    elif module == 11:
                        _tractor_semitrailer_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                     outputs)
                    elif module == 12:
                        _tractor_semitrailer_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                             outputs)
                    elif module == 13:
                        _truck_3axle_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                             outputs)
                    elif module == 14:
                        _truck_3axle_partial_outputs(i, ts, const, stage, nq, dof, c0, kinematics, s, o0,
                                                     outputs)
                if last:
                    break
            ahead = 0.5 * dt if stage_index < 2 else dt
            for m in range(n):
                increment[m] = (slope[m] * weight if stage_index == 0
                                else increment[m] + weight * slope[m])
                stage[m] = x[m] + ahead * slope[m]
        if last:
            break
        within = True
        for m in range(n):
            x[m] = x[m] + dt / 6.0 * increment[m]
            within = within and abs(x[m]) <= limits[m]  # false for NaN too
        if not within:
            return s + 1
        first, final = final, first
    return -1
