"""A bridge as modal data: what the kernels, the runtime and the outputs read.

    y(x, t) = sum_j phi_j(x) q_j(t),   int_0^L mu(x) phi_j phi_k dx = delta_jk
    q_j'' + c_j q_j' + omega_j^2 q_j = sum_k phi_j(xi_k) F_k

y is positive upward; F_k is the vertical force on the beam at contact k (positive up,
so a vehicle's weight enters as -W). Shapes are mass-normalised (1/sqrt(kg)), so the
modal mass is 1 and omega_j^2 is the modal stiffness. M = EI(x) y'' (positive sagging),
V = dM/dx.

Two kinds:
- "sine": the simply supported uniform beam, phi_j = sqrt(2/(rho L)) sin(j pi x / L),
  exact everywhere (`nodes`/`shapes`/`slopes` then hold a sampling for plots and files);
- "table": (phi, phi') at nodes x_i, and between nodes the cubic Hermite interpolant of
  them. For the FE beam the nodes are the FE nodes and (phi, phi') the eigenvectors'
  nodal DOFs (w, theta): the interpolant is the elements' own shape functions, so phi''
  is linear and phi''' constant within an element. Outside [0, L] the end element's
  cubic is extended.

Kernel layout (`kernel_array`, read by the generated kernels; `shapes_from_array` is its
numba-free reference):

    [L, n, m, amplitude, omega^2 (n), c (n), nodes (m), table (m * 2 * n)]

"sine": m = 0, amplitude = sqrt(2/(rho L)); "table": amplitude = 0 and
table[(i * 2 + v) * n + j] = phi_j(x_i) (v = 0) or phi_j'(x_i) (v = 1). The table kernel
finds the element by binary search on the nodes, after clamping x to
[nodes[0] - h_0, nodes[-1] + h_last].
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: sample points per element for the maxima of sum_j phi_j^2 (see `max_shape_square`)
_SAMPLES_PER_ELEMENT = 16
#: margin on a sampled maximum: a resolved shape's maximum between samples 1/16 of an
#: element apart exceeds the largest sample by < 0.1 % (cosine: (pi / 160)^2 / 2)
_SAMPLE_MARGIN = 1.01
#: 4-point Gauss-Legendre rule on [0, 1]: exact for polynomials of degree <= 7
_GAUSS_POINTS, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(4)
_GAUSS_S, _GAUSS_W = 0.5 * (_GAUSS_POINTS + 1), 0.5 * _GAUSS_WEIGHTS

SUPPORT_KINDS = ("pinned", "fixed", "free", "sliding")


@dataclass(frozen=True)
class Support:
    """A support point or a spring to ground at x (m).

    kind: "pinned" (w = 0), "fixed" (w = 0, w' = 0), "free" (nothing), "sliding"
    (w' = 0: rotation fixed, vertical free), or "spring" with `vertical` (N/m) and
    `rotational` (N m/rad) stiffness."""

    x: float
    kind: str
    vertical: float = 0.0
    rotational: float = 0.0

    @property
    def fixes_deflection(self) -> bool:
        return self.kind in ("pinned", "fixed")

    @property
    def fixes_rotation(self) -> bool:
        return self.kind in ("fixed", "sliding")


@dataclass(frozen=True)
class Sections:
    """Piecewise-constant EI(x) (N m^2) and mu(x) (kg/m): segment s is
    [edges[s], edges[s + 1]); the last one includes x = L."""

    edges: np.ndarray  # (k + 1,)
    EI: np.ndarray  # (k,)
    mu: np.ndarray  # (k,)

    @classmethod
    def uniform(cls, L: float, EI: float, mu: float) -> Sections:
        return cls(_frozen([0.0, L]), _frozen([EI]), _frozen([mu]))

    def index(self, x) -> np.ndarray:
        """Segment of each x (right-continuous; clamped to the end segments)."""
        x = np.asarray(x, dtype=float)
        return np.clip(np.searchsorted(self.edges, x, side="right") - 1, 0, self.EI.size - 1)

    def EI_at(self, x) -> np.ndarray:
        return self.EI[self.index(x)]

    def mu_at(self, x) -> np.ndarray:
        return self.mu[self.index(x)]

    @property
    def is_uniform(self) -> bool:
        return bool(np.all(self.EI == self.EI[0]) and np.all(self.mu == self.mu[0]))


@dataclass(frozen=True, eq=False)
class ModalBridge:
    """n modes of a beam on 0 <= x <= L (module docstring: equations, kinds, layout)."""

    length: float  # L, m: contacts are on the bridge for 0 < x < L
    omega: np.ndarray  # (n,) undamped natural circular frequencies, rad/s, ascending
    damping: np.ndarray  # (n,) c_j (1/s): q_j'' + c_j q_j' + omega_j^2 q_j = Q_j
    nodes: np.ndarray  # (m,) x_i, m, strictly increasing, x_0 = 0, x_{m-1} = L
    shapes: np.ndarray  # (m, n) phi_j(x_i), 1/sqrt(kg)
    slopes: np.ndarray  # (m, n) phi_j'(x_i), 1/(m sqrt(kg))
    sections: Sections  # EI(x), mu(x)
    kind: str  # "sine" or "table"
    description: str  # one line for summaries
    supports: tuple[Support, ...] = ()  # supports and springs, for plots and outputs
    model: object = field(default=None, repr=False)  # the FE beam (fe.BeamModel) if any

    @property
    def n_modes(self) -> int:
        return self.omega.size

    @property
    def frequencies_hz(self) -> np.ndarray:
        return self.omega / (2 * np.pi)

    @property
    def damping_ratios(self) -> np.ndarray:
        """zeta_j = c_j / (2 omega_j)."""
        return self.damping / (2 * self.omega)

    @property
    def amplitude(self) -> float:
        """sqrt(2/(rho L)) of the sine kind, 1/sqrt(kg); 0 for a table."""
        if self.kind != "sine":
            return 0.0
        return float(np.sqrt(2 / (self.sections.mu[0] * self.length)))

    # ---- mode shapes --------------------------------------------------------------
    def shape(self, x, derivative: int = 0) -> np.ndarray:
        """phi_j^(d)(x), (len(x), n), d = 0..3 (per metre^d)."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if derivative not in (0, 1, 2, 3):
            raise ValueError(f"derivative must be 0..3, not {derivative}")
        if self.kind == "sine":
            k = np.arange(1, self.n_modes + 1) * np.pi / self.length
            arg = np.outer(x, k)
            trig = (np.sin, np.cos, lambda a: -np.sin(a), lambda a: -np.cos(a))[derivative]
            return self.amplitude * k**derivative * trig(arg)
        return hermite(self.nodes, self.shapes, self.slopes, x, derivative)

    def kernel_array(self) -> np.ndarray:
        """[L, n, m, amplitude, omega^2 (n), c (n), nodes (m), table (m * 2 * n)]."""
        n = self.n_modes
        if self.kind == "sine":
            nodes, table = np.empty(0), np.empty(0)
        else:
            nodes = self.nodes
            table = np.stack([self.shapes, self.slopes], axis=1).ravel()  # [(i, v, j)]
        head = [self.length, n, nodes.size, self.amplitude]
        return np.concatenate([head, self.omega**2, self.damping, nodes, table]).astype(float)

    def max_shape_square(self) -> tuple[float, float]:
        """(max_x sum_j phi_j(x)^2 [1/kg], max_x sum_j phi_j'(x)^2 [1/(m^2 kg)]) over
        0 <= x <= L, for RK4 stability bounds. Sine: the bounds n 2/(rho L) and
        sum_j (j pi / L)^2 2/(rho L) (the second attained at x = 0). Table: 16 samples per
        element, times 1.01 (the sampling error of a resolved shape is < 0.1 %)."""
        if self.kind == "sine":
            k = np.arange(1, self.n_modes + 1) * np.pi / self.length
            a2 = self.amplitude**2
            return float(self.n_modes * a2), float(a2 * np.sum(k**2))
        # per element e: sum_j phi_j^(d)(s)^2 = b(s)^T G_e b(s), b the 4 Hermite basis
        # functions (or their slopes) and G_e = C_e C_e^T the Gram matrix of the element's
        # (phi, phi') at its two nodes over the modes: the samples cost O(4 x 4), not O(n)
        s = np.linspace(0.0, 1.0, _SAMPLES_PER_ELEMENT + 1)
        h = np.diff(self.nodes)[:, None]
        ends = np.stack([self.shapes[:-1], self.slopes[:-1], self.shapes[1:], self.slopes[1:]],
                        axis=1)  # (elements, 4, n)
        gram = np.einsum("ekn,eln->ekl", ends, ends)
        out = []
        for d in (0, 1):
            b = np.stack(np.broadcast_arrays(*_hermite_basis(s[None, :], h, d)), axis=1)
            out.append(float(_SAMPLE_MARGIN * np.einsum("eks,ekl,els->es", b, gram, b).max()))
        return tuple(out)

    def integrals(self, weight=None) -> np.ndarray:
        """G_jk = int_0^L w(x) phi_j phi_k dx, (n, n): w = mu (kg/m) by default, the
        mass matrix (identity for mass-normalised shapes); w = 1 gives int phi_j phi_k dx.
        Exact (Gauss-Legendre, 4 points per piece between nodes and section edges)."""
        if self._orthonormal_sines(weight):
            return np.eye(self.n_modes)
        phi, weights = self._weighted_quadrature(weight)
        return phi.T @ (weights[:, None] * phi)

    def square_integrals(self, weight=None) -> np.ndarray:
        """int_0^L w(x) phi_j^2 dx, (n,): the diagonal of `integrals` (the same quadrature)
        without its n^2 products (the viscous damping of a table bridge, the check of a modes
        file's normalisation)."""
        if self._orthonormal_sines(weight):
            return np.ones(self.n_modes)
        phi, weights = self._weighted_quadrature(weight)
        return np.einsum("xj,x,xj->j", phi, weights, phi)

    def _orthonormal_sines(self, weight) -> bool:
        """The mass integrals of a uniform sine bridge: the identity, exactly."""
        return self.kind == "sine" and weight is None and self.sections.is_uniform

    def _weighted_quadrature(self, weight):
        """(phi at the quadrature points (points, n), each point's quadrature weight times
        w(x): mu by default)."""
        x, w = self.quadrature()
        return self.shape(x), w * (self.sections.mu_at(x) if weight is None else weight(x))

    def quadrature(self) -> tuple[np.ndarray, np.ndarray]:
        """Points and weights on [0, L], exact for piecewise polynomials of degree <= 7
        between nodes and section edges."""
        breaks = np.union1d(self.sections.edges, self.nodes if self.kind == "table"
                            else np.linspace(0, self.length, 8 * self.n_modes + 1))
        breaks = breaks[(breaks >= 0) & (breaks <= self.length)]
        h = np.diff(breaks)
        x = (breaks[:-1, None] + h[:, None] * _GAUSS_S).ravel()
        return x, (h[:, None] * _GAUSS_W).ravel()

    # ---- responses from modal coordinates -----------------------------------------
    def deflection(self, x, q) -> np.ndarray:
        """y(x) = sum_j phi_j(x) q_j, m: q (..., n) -> (..., len(x)). Pass q' or q'' for
        the velocity (m/s) or the acceleration (m/s^2)."""
        return np.asarray(q) @ self.shape(x).T

    velocity = deflection
    acceleration = deflection

    def moment(self, x, q) -> np.ndarray:
        """M(x) = EI(x) sum_j phi_j''(x) q_j, N m (positive sagging): q (..., n)."""
        return (np.asarray(q) @ self.shape(x, 2).T) * self.sections.EI_at(x)

    def shear(self, x, q) -> np.ndarray:
        """V(x) = dM/dx = EI(x) sum_j phi_j'''(x) q_j, N (EI constant within a section)."""
        return (np.asarray(q) @ self.shape(x, 3).T) * self.sections.EI_at(x)

    def static_coordinates(self, loads) -> np.ndarray:
        """q_j = -sum_k F_k phi_j(x_k) / omega_j^2 under point loads [(x_k, F_k)], F_k in N
        downward: the modal static solution with the bridge's own n modes. Loads off the
        bridge (x_k <= 0 or x_k >= L) contribute nothing."""
        loads = np.asarray(loads, dtype=float).reshape(-1, 2)
        on = (loads[:, 0] > 0) & (loads[:, 0] < self.length)
        return -(loads[on, 1] @ self.shape(loads[on, 0])) / self.omega**2

    def static_deflection(self, x_out, loads) -> np.ndarray:
        """y(x) = -sum_j phi_j(x) sum_k F_k phi_j(x_k) / omega_j^2, m (F_k downward)."""
        return self.deflection(x_out, self.static_coordinates(loads))

    def static_moment(self, x_out, loads) -> np.ndarray:
        """M(x) = EI(x) y''(x) of `static_deflection`, N m (positive sagging)."""
        return self.moment(x_out, self.static_coordinates(loads))


def hermite(nodes, values, slopes, x, derivative: int = 0) -> np.ndarray:
    """d-th derivative of the cubic Hermite interpolant of (values, slopes) (m, n) on
    `nodes` at x, (len(x), n); outside the nodes the end element's cubic continues."""
    x = np.asarray(x, dtype=float)
    i = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
    h = nodes[i + 1] - nodes[i]
    s = (x - nodes[i]) / h
    n1, n2, n3, n4 = _hermite_basis(s, h, derivative)
    # n1 v_i + n2 s_i + n3 v_i+1 + n4 s_i+1, summed in that order, in two buffers
    out = values.take(i, axis=0)
    out *= n1[:, None]
    term = slopes.take(i, axis=0)
    term *= n2[:, None]
    out += term
    np.multiply(values.take(i + 1, axis=0), n3[:, None], out=term)
    out += term
    np.multiply(slopes.take(i + 1, axis=0), n4[:, None], out=term)
    out += term
    return out


def _hermite_basis(s, h, derivative):
    """Hermite cubics N1..N4 (value, slope at the left node; value, slope at the right)
    and their x-derivatives, s = (x - x_i) / h."""
    if derivative == 0:
        return (1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3),
                3 * s**2 - 2 * s**3, h * (s**3 - s**2))
    if derivative == 1:
        return ((6 * s**2 - 6 * s) / h, 1 - 4 * s + 3 * s**2,
                (6 * s - 6 * s**2) / h, 3 * s**2 - 2 * s)
    if derivative == 2:
        return ((12 * s - 6) / h**2, (6 * s - 4) / h, (6 - 12 * s) / h**2, (6 * s - 2) / h)
    one = np.ones_like(s)
    return 12 * one / h**3, 6 * one / h**2, -12 * one / h**3, 6 * one / h**2


def shapes_from_array(bridge_array, x):
    """(phi, phi', phi'') at x, each (len(x), n), from a `kernel_array`: the arithmetic
    the kernels do, without numba (the test reference for them)."""
    a = np.asarray(bridge_array, dtype=float)
    x = np.atleast_1d(np.asarray(x, dtype=float))
    L, n, m, amplitude = a[0], int(a[1]), int(a[2]), a[3]
    if m == 0:
        k = np.arange(1, n + 1) * np.pi / L
        arg = np.outer(x, k)
        sin, cos = np.sin(arg), np.cos(arg)
        return amplitude * sin, amplitude * k * cos, -amplitude * k**2 * sin
    nodes = a[4 + 2 * n: 4 + 2 * n + m]
    table = a[4 + 2 * n + m:].reshape(m, 2, n)
    x = np.clip(x, nodes[0] - (nodes[1] - nodes[0]), nodes[-1] + (nodes[-1] - nodes[-2]))
    return tuple(hermite(nodes, table[:, 0], table[:, 1], x, d) for d in (0, 1, 2))


def _frozen(values) -> np.ndarray:
    """A read-only float64 copy (bridges are cached and shared)."""
    out = np.array(values, dtype=float)
    out.setflags(write=False)
    return out
