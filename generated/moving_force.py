# vbi-generated: sha256=1466c8a123d015209eb3c65af3c1deb834c2a3c3eef7ceb2ddd2d7d455e63467
# GENERATED FILE: DO NOT EDIT. Rewritten by `make generate` from
#   model:    derivation/models/moving_force.py (constant moving force)
#   template: derivation/templates/kernel.py.j2
#   option:   surface_velocity = total
#   SymPy 1.14.0; sha256 above covers the model, the engine, the templates, the options.
"""Numba kernels for the constant moving force on a simply supported beam.

Equations of motion (Lagrange, paper eq. 5), vehicle DOFs from static equilibrium:

    M x'' + C(t) x' + K(t) x = F(t),   i.e.  dX/dt = A(t) X + f(t)   (eq. 8)

State X = [p, q_1..q_n, p', q_1'..q_n'] (eq. A.1), length 2 (N_VEHICLE + n), with
p = () (none) in m (theta in rad) and q_j the modal
coordinates in m^(3/2): y(x, t) = sum_j phi_j(x) q_j, phi_j(x) = sqrt(2/L) sin(j pi x / L).
Vertical quantities are positive upward.

Parameters (one float64 array, in this order, SI units):
     0  L      [m]
     1  EI     [N m^2]
     2  rho    [kg/m]
     3  c      [N s/m^2]
     4  u0     [m]
     5  v      [m/s]
     6  a      [m/s^2]
     7  P      [N]

Motion u(t) = u0 + v t + a t^2 / 2; contact k sits at xi_k = u(t) + offset_k with
offsets (0) and is on the bridge (flag Lambda_k = 1) for 0 < xi_k < L.
Surface velocity: total derivative, eq. (10).

Road table (flat float64 array): [x0, h, r(x0), r'(x0), r(x0+h), r'(x0+h), ...], a
uniform grid in m read by cubic Hermite interpolation (`road_at`).

Functions: rhs, outputs, rk4 (fused fixed-step loop), contact_flags, road_at, mode_shapes.
"""

import numba
import numpy

MODEL = "moving_force"
SURFACE_VELOCITY = "total"
INPUT_HASH = "1466c8a123d015209eb3c65af3c1deb834c2a3c3eef7ceb2ddd2d7d455e63467"
SYMPY_VERSION = "1.14.0"
N_VEHICLE = 0
N_CONTACTS = 1
VEHICLE_DOFS = ()
PARAMETER_NAMES = ("L", "EI", "rho", "c", "u0", "v", "a", "P", )
PARAMETER_UNITS = ("m", "N m^2", "kg/m", "N s/m^2", "m", "m/s", "m/s^2", "N", )
OUTPUT_NAMES = ("contact_force", "midspan_deflection", )


def state_names(n_modes):
    """Names of the state vector's entries for n modes (order of eq. A.1)."""
    positions = list(VEHICLE_DOFS) + [f"q_{j}" for j in range(1, n_modes + 1)]
    return tuple(positions + [f"{name}_dot" for name in positions])




@numba.njit(cache=True)
def contact_position(t, params, k):
    """xi_k(t) = u0 + v t + a t^2 / 2 + offset_k, m."""
    L = params[0]
    EI = params[1]
    rho = params[2]
    c = params[3]
    u0 = params[4]
    v = params[5]
    a = params[6]
    P = params[7]

    u = u0 + v * t + 0.5 * a * t * t
    if k == 0:
        return u + 0
    return numpy.nan


@numba.njit(cache=True)
def contact_flags(t, params, flags):
    """Lambda_k(t) = 1 while contact k is on the bridge (0 < xi_k < L), else 0 (eq. 7)."""
    L = params[0]
    for k in range(N_CONTACTS):
        xi = contact_position(t, params, k)
        flags[k] = 1.0 if 0.0 < xi < L else 0.0


@numba.njit(cache=True)
def road_at(road, x):
    """(r(x), r'(x)) by cubic Hermite interpolation of the road table; m and m/m."""
    x0 = road[0]
    h = road[1]
    n_points = (road.shape[0] - 2) // 2
    s = (x - x0) / h
    if s <= 0.0:
        return road[2], road[3]
    if s >= n_points - 1:
        return road[2 * n_points], road[2 * n_points + 1]
    j = int(s)
    tau = s - j
    r0 = road[2 + 2 * j]
    d0 = road[3 + 2 * j] * h
    r1 = road[4 + 2 * j]
    d1 = road[5 + 2 * j] * h
    tau2 = tau * tau
    tau3 = tau2 * tau
    height = ((2.0 * tau3 - 3.0 * tau2 + 1.0) * r0 + (tau3 - 2.0 * tau2 + tau) * d0
              + (-2.0 * tau3 + 3.0 * tau2) * r1 + (tau3 - tau2) * d1)
    slope = ((6.0 * tau2 - 6.0 * tau) * r0 + (3.0 * tau2 - 4.0 * tau + 1.0) * d0
             + (6.0 * tau - 6.0 * tau2) * r1 + (3.0 * tau2 - 2.0 * tau) * d1) / h
    return height, slope


@numba.njit(cache=True)
def shape_at(x, L, phi, dphi):
    """phi_j(x) = sqrt(2/L) sin(j pi x / L) and phi_j'(x), j = 1..len(phi).

    Sine modes of derivation/beam.py, by the angle-addition recurrence (two trig calls
    for all modes); zero off the bridge.
    """
    n = phi.shape[0]
    if not 0.0 < x < L:
        for j in range(n):
            phi[j] = 0.0
            dphi[j] = 0.0
        return
    amplitude = numpy.sqrt(2.0 / L)
    angle = numpy.pi * x / L
    s1 = numpy.sin(angle)
    c1 = numpy.cos(angle)
    s = s1
    c = c1
    for j in range(n):
        phi[j] = amplitude * s
        dphi[j] = amplitude * (j + 1) * numpy.pi / L * c
        s, c = s * c1 + c * s1, c * c1 - s * s1


@numba.njit(cache=True)
def _evaluate(t, x, params, road, flags, dxdt, out, phi, dphi):
    """dX/dt into dxdt and, if out has room, OUTPUT_NAMES into out (one code path)."""
    n_modes = phi.shape[1]
    L = params[0]
    EI = params[1]
    rho = params[2]
    c = params[3]
    u0 = params[4]
    v = params[5]
    a = params[6]
    P = params[7]

    # motion and contacts
    u_dot = v + a * t
    u_ddot = a
    nq = N_VEHICLE + n_modes
    for k in range(N_CONTACTS):
        shape_at(contact_position(t, params, k), L, phi[k], dphi[k])
    Lambda_1 = flags[0]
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
    # vehicle accelerations and mode-independent terms (4 operations)
    term_0 = 1.0/(rho)
    contact_load_1 = -Lambda_1*P*term_0
    # modal accelerations, one mode at a time (13 operations per mode)
    for j in range(n_modes):
        mode = j + 1.0
        q_i = x[N_VEHICLE + j]
        q_i_dot = x[nq + N_VEHICLE + j]
        phi_1 = phi[0, j]
        dphi_1 = dphi[0, j]
        dxdt[nq + N_VEHICLE + j] = -numpy.pi**4*EI*mode**4*q_i*term_0/L**4 - c*q_i_dot*term_0 + contact_load_1*phi_1
    if out.shape[0] == 0:
        return
    # outputs (0 operations)
    out[0] = P
    shape_at(0.5 * L, L, phi[0], dphi[0])
    midspan = 0.0
    for j in range(n_modes):
        midspan += phi[0, j] * x[N_VEHICLE + j]
    out[1] = midspan


@numba.njit(cache=True)
def rhs(t, state, params, road, flags, dxdt):
    """dX/dt = A(t) X + f(t) at time t (s) into dxdt (eq. 8).

    state = [q_1..q_n, then their rates]; params in the
    order of PARAMETER_NAMES; road the road table; flags = Lambda_k (0 or 1) per contact.
    """
    n_modes = (state.shape[0] - 2 * N_VEHICLE) // 2
    phi = numpy.empty((N_CONTACTS, n_modes))
    dphi = numpy.empty((N_CONTACTS, n_modes))
    _evaluate(t, state, params, road, flags, dxdt, numpy.empty(0), phi, dphi)


@numba.njit(cache=True)
def outputs(t, state, params, road, flags, out):
    """OUTPUT_NAMES at time t into out: contact forces in N (static + dynamic, positive
    in compression) and the midspan deflection y(L/2, t) in m."""
    n_modes = (state.shape[0] - 2 * N_VEHICLE) // 2
    phi = numpy.empty((N_CONTACTS, n_modes))
    dphi = numpy.empty((N_CONTACTS, n_modes))
    _evaluate(t, state, params, road, flags, numpy.empty(state.shape[0]), out, phi, dphi)


@numba.njit(cache=True)
def rk4(time, state0, params, road, states, accelerations, outputs):
    """Integrate over the step grid `time` (s) with classical RK4; fills the histories.

    states[s] = X(time[s]); accelerations[s] = p'', q'' at time[s] (from the equations);
    outputs[s] = OUTPUT_NAMES at time[s]. Lambda_k is taken at each step's midpoint, so
    a grid aligned to the entry and exit instants never steps across a jump.
    Returns -1, or the index of the first step whose state is not finite.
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
    flags = numpy.empty(N_CONTACTS)
    phi = numpy.empty((N_CONTACTS, n_modes))
    dphi = numpy.empty((N_CONTACTS, n_modes))
    no_outputs = numpy.empty(0)
    n_steps = time.shape[0] - 1
    for s in range(n_steps + 1):
        t = time[s]
        dt = time[s + 1] - t if s < n_steps else 0.0
        if s < n_steps:
            contact_flags(t + 0.5 * dt, params, flags)
        for m in range(n):
            states[s, m] = x[m]
        # stages k1..k4 at t, t + dt/2, t + dt/2, t + dt (k1 with the outputs at t);
        # a single call site keeps the compile time short
        for j in range(4):
            shift = 0.0 if j == 0 else (0.5 * dt if j < 3 else dt)
            weight = 1.0 if j == 0 or j == 3 else 2.0
            out = outputs[s] if j == 0 else no_outputs
            _evaluate(t + shift, stage, params, road, flags, slope, out, phi, dphi)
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
        total = 0.0
        for m in range(n):
            x[m] += dt / 6.0 * increment[m]
            stage[m] = x[m]
            total += x[m]
        if not numpy.isfinite(total):
            return s + 1
    return -1
