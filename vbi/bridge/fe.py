"""Finite-element Euler-Bernoulli beam: cubic Hermite elements, consistent mass.

Element e of length h, EI_e, mu_e, DOFs (w_i, theta_i, w_i+1, theta_i+1) (w up,
theta = dw/dx):

    K_e = EI_e / h^3 [[12, 6h, -12, 6h], [6h, 4h^2, -6h, 2h^2],
                      [-12, -6h, 12, -6h], [6h, 2h^2, -6h, 4h^2]]
    M_e = mu_e h / 420 [[156, 22h, 54, -13h], [22h, 4h^2, 13h, -3h^2],
                        [54, 13h, 156, -22h], [-13h, -3h^2, -22h, 4h^2]]

(Przemieniecki, Theory of Matrix Structural Analysis, 1968, sections 5.6 and 11.4.)
Supports remove DOFs (pinned: w; fixed: w, theta; sliding: theta; free: none); springs
add to K's diagonal. K phi = omega^2 M phi gives the n lowest modes (`scipy.linalg.eigh`
of (M, K) for small models, Lanczos on U^-T M U^-1 with K = U^T U above SPARSE_DOFS:
`_lanczos_modes`), normalised to phi^T M phi = 1 (= int mu phi^2 dx of the Hermite
interpolant) and signed so that each shape is positive where |phi| first reaches half
its largest nodal value; omega^2 is then each shape's Rayleigh quotient with the strain
energy summed element by element, free of K's rounding (`BeamModel.modes`). A mechanism
is found before any solve, from the supports and springs alone (`check_mechanism`).

Element boundaries sit at supports, springs, section and damage edges, so EI and mu are
constant in each element and the Hermite interpolant of the nodal (w, theta) is the FE
solution itself (y'' linear, y''' constant per element).

A static solve K u = F on the coarsest mesh with nodes inserted at the loads is exact for
Euler-Bernoulli statics: the nodal values are exact and between nodes the exact
deflection is a cubic, which Hermite interpolation reproduces (`BeamModel.static`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError
from .modal import ModalBridge, Sections, Support, _frozen, hermite

if TYPE_CHECKING:  # scipy is imported where a finite-element bridge is built
    import scipy.sparse

#: automatic meshes: elements per half-wavelength of the highest mode, per span
ELEMENTS_PER_HALF_WAVE = 10
ELEMENTS_PER_SPAN = 20
#: fewest elements per half-wavelength of the highest mode an explicit mesh may have
#: (its frequency is then within about 1e-3 of the converged value)
MIN_ELEMENTS_PER_HALF_WAVE = 3
#: models with more free DOFs use Lanczos (ARPACK) on the standard form `_lanczos_modes`
#: instead of dense eigh (subset of the n largest 1 / omega^2). Measured on this 2-core
#: machine, BeamModel.modes, min of 7, dense / Lanczos: 1.2 / 2.3 ms at 80 DOFs (4 modes),
#: 1.8 / 2.2 at 120, 2.7 / 2.5 at 160 (8 modes), 5.7 / 2.9 at 240, 17 / 3.5 at 320 (16
#: modes), 36 / 4.4 at 480; 20 ms at 1280 (64 modes; eigsh's generalised shift-invert
#: before: 31 to 42 ms): dense up to 160
SPARSE_DOFS = 160


@dataclass(frozen=True, eq=False)
class BeamModel:
    """A meshed beam: nodes (m), EI and mu per element, supports and springs at nodes."""

    nodes: np.ndarray  # (m,)
    EI: np.ndarray  # (m - 1,) N m^2
    mu: np.ndarray  # (m - 1,) kg/m
    supports: tuple[Support, ...]

    @property
    def elements(self) -> int:
        return self.EI.size

    def node_of(self, x: float) -> int:
        i = int(np.argmin(np.abs(self.nodes - x)))
        if abs(self.nodes[i] - x) > 1e-9 * self.nodes[-1]:
            raise ValueError(f"x = {x} m is not a node")
        return i

    def free_dofs(self) -> np.ndarray:
        """Indices of the unconstrained DOFs (2 i: w_i, 2 i + 1: theta_i)."""
        fixed = set()
        for s in self.supports:
            i = self.node_of(s.x)
            if s.fixes_deflection:
                fixed.add(2 * i)
            if s.fixes_rotation:
                fixed.add(2 * i + 1)
        return np.setdiff1d(np.arange(2 * self.nodes.size), sorted(fixed))

    def stiffness(self, dense: bool = False):
        """K of all DOFs (N/m, N, N m/rad), springs included: a CSR matrix, or with dense
        an array of the same entries (for the small models' eigh: scipy.sparse's
        bookkeeping is most of their solve)."""
        h = np.diff(self.nodes)
        springs = np.zeros(2 * self.nodes.size)
        for s in self.supports:
            i = self.node_of(s.x)
            springs[2 * i] += s.vertical
            springs[2 * i + 1] += s.rotational
        if dense:
            K = _assemble_dense(self.EI / h**3, _stiffness_pattern(h))
            K[np.diag_indices_from(K)] += springs
            return K
        import scipy.sparse
        K = _assemble(self.EI / h**3, _stiffness_pattern(h))
        return (K + scipy.sparse.diags(springs)).tocsr()

    def mass(self, mu=None, dense: bool = False):
        """Consistent M of all DOFs (kg, kg m, kg m^2); mu per element (default the
        beam's); CSR, or an array with dense."""
        h = np.diff(self.nodes)
        mu = self.mu if mu is None else mu
        if dense:
            return _assemble_dense(mu * h / 420, _mass_pattern(h))
        return _assemble(mu * h / 420, _mass_pattern(h)).tocsr()

    def modes(self, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(omega (n,) rad/s, shapes (m, n), slopes (m, n)) of the n lowest modes.

        Solved as M phi = (1 / omega^2) K phi for the largest 1 / omega^2 (Cholesky of K,
        not of M), then omega^2 taken as the Rayleigh quotient 2 U(phi) / phi^T M phi with
        the strain energy summed element by element (`strain_energy`). K's entries carry
        rounding errors of eps EI / h^3, which shift omega_1 by about eps / (k_1 h)^4
        relatively (1e-5 at 3200 elements of a 100 m beam); the quotient, second order
        in the shape's error, does not (1e-10 there)."""
        free = self.free_dofs()
        if free.size > SPARSE_DOFS:
            K = self.stiffness()[free][:, free]
            M = self.mass()[free][:, free]
            vectors = _lanczos_modes(K, M, n)
        else:
            import scipy.linalg
            N = free.size
            kept = np.ix_(free, free)
            M = self.mass(dense=True)[kept]
            _, vectors = scipy.linalg.eigh(M, self.stiffness(dense=True)[kept],
                                           subset_by_index=[N - n, N - 1])
        vectors /= np.sqrt(np.einsum("ij,ij->j", vectors, M @ vectors))
        full = np.zeros((2 * self.nodes.size, n))
        full[free] = vectors
        shapes, slopes = full[0::2], full[1::2]
        values = self.strain_energy(shapes, slopes) * 2
        order = np.argsort(values)
        shapes, slopes, values = shapes[:, order], slopes[:, order], values[order]
        first = np.argmax(np.abs(shapes) >= 0.5 * np.abs(shapes).max(axis=0), axis=0)
        sign = np.sign(shapes[first, np.arange(n)])
        return np.sqrt(values), shapes * sign, slopes * sign

    def strain_energy(self, w, theta) -> np.ndarray:
        """U = 1/2 sum_e EI_e / h_e (4 a^2 + 4 a b + 4 b^2) + springs' energy, J, per
        column of nodal (w, theta) (m, k): a, b are the end rotations less the chord's
        slope (w_i+1 - w_i) / h (the element's stiffness in its deformations; the rigid
        motion cancels in the differences, not in K's large entries)."""
        h = np.diff(self.nodes)[:, None]
        chord = (w[1:] - w[:-1]) / h
        a, b = theta[:-1] - chord, theta[1:] - chord
        energy = 0.5 * np.sum(self.EI[:, None] / h * (4 * a * a + 4 * a * b + 4 * b * b),
                              axis=0)
        for s in self.supports:
            i = self.node_of(s.x)
            energy += 0.5 * (s.vertical * w[i] ** 2 + s.rotational * theta[i] ** 2)
        return energy

    def coarsest(self) -> BeamModel:
        """The same beam on the fewest nodes: the ends, supports, springs and the
        boundaries where EI or mu changes (enough for exact statics)."""
        keep = np.zeros(self.nodes.size, dtype=bool)
        keep[[0, -1]] = True
        keep[[self.node_of(s.x) for s in self.supports]] = True
        keep[1:-1] |= (np.diff(self.EI) != 0) | (np.diff(self.mu) != 0)
        nodes = self.nodes[keep]
        parent = np.searchsorted(self.nodes, 0.5 * (nodes[:-1] + nodes[1:])) - 1
        return BeamModel(nodes, self.EI[parent], self.mu[parent], self.supports)

    def with_nodes(self, x) -> BeamModel:
        """The same beam with nodes added at x (m), elements split, properties kept."""
        x = np.asarray(x, dtype=float)
        tol = 1e-9 * self.nodes[-1]
        new = [p for p in np.unique(x) if np.min(np.abs(self.nodes - p)) > tol
               and self.nodes[0] < p < self.nodes[-1]]
        if not new:
            return self
        nodes = np.union1d(self.nodes, new)
        parent = np.searchsorted(self.nodes, 0.5 * (nodes[:-1] + nodes[1:])) - 1
        return BeamModel(nodes, self.EI[parent], self.mu[parent], self.supports)

    def static(self, loads, x_out) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(deflection y [m], moment M = EI y'' [N m, sagging +], shear V = dM/dx [N]) at
        x_out under point loads [(x_k, F_k)] (N, downward), from K u = F on the coarsest
        mesh with nodes added at the loads: exact, and well conditioned. Loads off the beam
        are ignored. At a load point V is the value just to its right."""
        import scipy.sparse.linalg
        loads = np.asarray(loads, dtype=float).reshape(-1, 2)
        loads = loads[(loads[:, 0] >= self.nodes[0]) & (loads[:, 0] <= self.nodes[-1])]
        x_out = np.atleast_1d(np.asarray(x_out, dtype=float))
        model = self.coarsest().with_nodes(loads[:, 0])
        force = np.zeros(2 * model.nodes.size)
        for x, F in loads:
            force[2 * model.node_of(x)] -= F
        free = model.free_dofs()
        u = np.zeros_like(force)
        u[free] = scipy.sparse.linalg.spsolve(model.stiffness()[free][:, free].tocsc(),
                                              force[free])
        w, theta = u[0::2, None], u[1::2, None]
        e = np.clip(np.searchsorted(model.nodes, x_out, side="right") - 1, 0,
                    model.elements - 1)
        y, y2, y3 = (hermite(model.nodes, w, theta, x_out, d)[:, 0] for d in (0, 2, 3))
        return y, model.EI[e] * y2, model.EI[e] * y3

    def half_waves(self, omega: float) -> np.ndarray:
        """Elements per half-wavelength pi / k_e, k_e = (omega^2 mu_e / EI_e)^(1/4),
        of a vibration at omega (rad/s), per element."""
        k = (omega**2 * self.mu / self.EI) ** 0.25
        return np.pi / k / np.diff(self.nodes)


def _lanczos_modes(K, M, n: int) -> np.ndarray:
    """Eigenvectors (free DOFs, n) of K phi = omega^2 M phi for the n lowest omega^2, by
    Lanczos (ARPACK) on the standard form

        A y = (1 / omega^2) y,   A = U^-T M U^-1,   K = U^T U (banded Cholesky),  phi = U^-1 y,

    for A's n largest eigenvalues. In the DOF order (w_i, theta_i) a beam's K and M have 3
    bands above the diagonal, so A y is two banded triangular solves and a banded product
    (BLAS tbsv, sbmv): one call back from ARPACK per Lanczos step, against three (B x, then
    the shift-invert solve) in eigsh's generalised shift-invert mode. n + 20 Lanczos
    vectors: 1/omega^2 falls as the 4th power of the mode number, so they converge in
    about one pass (measured at 64 modes, 1280 DOFs: 14 ms against 18 with eigsh's 2n + 1,
    and 31 ms for the generalised shift-invert). When K is not positive definite (its
    Cholesky fails), eigsh's shift-invert about 0 with its own sparse LU."""
    import scipy.linalg
    import scipy.sparse.linalg
    from scipy.linalg import blas, lapack

    size = K.shape[0]
    start = np.random.default_rng(0).standard_normal(size)  # reproducible
    bands, (stiffness, mass) = _band_storage(K, M)  # 3 bands for a beam in (w, theta) order
    try:
        factor = np.asfortranarray(scipy.linalg.cholesky_banded(stiffness, check_finite=False))
    except np.linalg.LinAlgError:
        _, vectors = scipy.sparse.linalg.eigsh(K.tocsc(), k=n, M=M.tocsc(), sigma=0.0,
                                               which="LM", v0=start)
        return vectors
    mass = np.asfortranarray(mass)

    def standard_form(y):
        """A y = U^-T (M (U^-1 y))"""
        z = blas.dtbsv(bands, factor, y.ravel())
        return blas.dtbsv(bands, factor, blas.dsbmv(bands, 1.0, mass, z), trans=1)

    A = scipy.sparse.linalg.LinearOperator((size, size), matvec=standard_form, dtype=float)
    _, y = scipy.sparse.linalg.eigsh(A, k=n, which="LA", v0=start, ncv=min(size, n + 20))
    vectors, info = lapack.dtbtrs(factor, y, uplo="U", trans="N", diag="N")
    if info:
        raise RuntimeError(f"LAPACK dtbtrs: info {info}")
    return vectors


def _band_storage(*matrices) -> tuple[int, list[np.ndarray]]:
    """(b, each matrix in LAPACK's upper band storage (b + 1, size)) of symmetric sparse
    matrices, b the most bands above the diagonal that any of them holds."""
    upper = []
    for A in matrices:
        coo = A.tocoo()  # no duplicate entries: K and M are CSR
        kept = coo.col >= coo.row
        upper.append((coo.row[kept], coo.col[kept], coo.data[kept]))
    bands = max((int((cols - rows).max()) for rows, cols, _ in upper if cols.size), default=0)
    stored = []
    for (rows, cols, data), A in zip(upper, matrices, strict=True):
        banded = np.zeros((bands + 1, A.shape[0]))
        banded[bands + rows - cols, cols] = data
        stored.append(banded)
    return bands, stored


def _stiffness_pattern(h):
    """(E, 4, 4) element stiffness over EI/h^3."""
    z = np.ones_like(h)
    return np.array([[12 * z, 6 * h, -12 * z, 6 * h],
                     [6 * h, 4 * h**2, -6 * h, 2 * h**2],
                     [-12 * z, -6 * h, 12 * z, -6 * h],
                     [6 * h, 2 * h**2, -6 * h, 4 * h**2]]).transpose(2, 0, 1)


def _mass_pattern(h):
    """(E, 4, 4) element consistent mass over mu h / 420."""
    z = np.ones_like(h)
    return np.array([[156 * z, 22 * h, 54 * z, -13 * h],
                     [22 * h, 4 * h**2, 13 * h, -3 * h**2],
                     [54 * z, 13 * h, 156 * z, -22 * h],
                     [-13 * h, -3 * h**2, -22 * h, 4 * h**2]]).transpose(2, 0, 1)


def _assemble(scale, pattern) -> scipy.sparse.coo_matrix:
    import scipy.sparse
    E = scale.size
    dofs = 2 * np.arange(E)[:, None] + np.arange(4)
    rows = np.repeat(dofs, 4, axis=1).ravel()
    cols = np.tile(dofs, (1, 4)).ravel()
    n = 2 * (E + 1)
    return scipy.sparse.coo_matrix(((scale[:, None, None] * pattern).ravel(), (rows, cols)),
                                   shape=(n, n))


def _assemble_dense(scale, pattern) -> np.ndarray:
    """_assemble's matrix as an array: each entry the same sum, in the same order (at most
    two elements share an entry: 0 + first + second)."""
    E = scale.size
    dofs = 2 * np.arange(E)[:, None] + np.arange(4)
    out = np.zeros((2 * (E + 1), 2 * (E + 1)))
    np.add.at(out, (np.repeat(dofs, 4, axis=1), np.tile(dofs, (1, 4))),
              (scale[:, None, None] * pattern).reshape(E, 16))
    return out


def mesh(breakpoints, h) -> np.ndarray:
    """Nodes: each interval between sorted breakpoints split into equal elements of at
    most h (a scalar or one value per interval), m."""
    breakpoints = np.asarray(breakpoints, dtype=float)
    lengths = np.diff(breakpoints)
    counts = np.maximum(1, np.ceil(lengths / np.broadcast_to(h, lengths.shape) - 1e-9))
    return _nodes(breakpoints, counts.astype(int))


def _nodes(breakpoints, counts) -> np.ndarray:
    parts = [np.linspace(a, b, c + 1)[:-1] for a, b, c in
             zip(breakpoints[:-1], breakpoints[1:], counts, strict=True)]
    return np.append(np.concatenate(parts), breakpoints[-1])


def split_elements(breakpoints, total: int) -> np.ndarray:
    """Nodes for `total` elements over the intervals between breakpoints, as uniform as
    possible (at least one per interval)."""
    breakpoints = np.asarray(breakpoints, dtype=float)
    lengths = np.diff(breakpoints)
    counts = np.maximum(1, np.floor(total * lengths / lengths.sum())).astype(int)
    while counts.sum() < total:
        counts[np.argmax(lengths / counts)] += 1
    while counts.sum() > total:
        shrinkable = np.where(counts > 1, lengths / counts, np.inf)
        counts[np.argmin(shrinkable)] -= 1
    return _nodes(breakpoints, counts)


def model_on(nodes, sections: Sections, supports) -> BeamModel:
    """The beam with EI, mu of each element taken at its middle."""
    middle = 0.5 * (nodes[:-1] + nodes[1:])
    return BeamModel(_frozen(nodes), _frozen(sections.EI_at(middle)),
                     _frozen(sections.mu_at(middle)), tuple(supports))


def check_mechanism(supports, length: float, field: str = "bridge.supports") -> None:
    """Refuse supports and springs that leave a rigid-body motion w = a + b x free:
    the beam's strain energy vanishes only for those, so this is exact."""
    rows = []
    for s in supports:
        if s.fixes_deflection or s.vertical > 0:
            rows.append([1.0, s.x / length])
        if s.fixes_rotation or s.rotational > 0:
            rows.append([0.0, 1.0])
    rank = np.linalg.matrix_rank(np.array(rows)) if rows else 0
    if rank == 2:
        return
    if rank == 0:
        motion = "a rigid vertical translation and a rigid rotation (modes 1 and 2)"
    else:
        a, b = np.linalg.svd(np.array(rows))[2][-1]
        motion = ("a rigid vertical translation" if abs(b) < 1e-12 else
                  f"a rigid rotation about x = {round(-a / b, 12) * length + 0.0:g} m")
        motion = f"mode 1 would be {motion}"
    raise InputError(f"{field}: the supports and springs leave the beam a mechanism "
                     f"({motion}, 0 Hz); fix its deflection at two points, or its "
                     "deflection and rotation at one")


def modal_bridge(sections: Sections, supports, breakpoints, n: int, elements: int = 0,
                 description: str = "", damping=None) -> ModalBridge:
    """The n lowest modes of the FE beam as a table ModalBridge.

    elements = 0: automatic, at least ELEMENTS_PER_SPAN per span (spans between the
    "pinned"/"fixed"/"sliding"/"free" support points) and ELEMENTS_PER_HALF_WAVE per
    local half-wavelength of mode n (pi / k, k = (omega_n^2 mu / EI)^(1/4); FE
    frequencies converge from above, so a coarse solve's omega_n is a safe estimate).
    Otherwise that many elements, refused if they resolve mode n with fewer than
    MIN_ELEMENTS_PER_HALF_WAVE per half-wavelength."""
    supports = tuple(supports)
    length = float(breakpoints[-1])
    check_mechanism(supports, length)
    if elements:
        if elements < len(breakpoints) - 1:
            raise InputError(
                f"bridge.elements: {elements} is fewer than the {len(breakpoints) - 1} "
                "segments between supports, springs, section and damage edges; use more "
                "or 0 (automatic)")
        model = model_on(split_elements(breakpoints, elements), sections, supports)
        omega, shapes, slopes = _solve(model, n, "bridge.elements", elements)
        per_half_wave = model.half_waves(omega[-1]).min()
        if per_half_wave < 0.99 * MIN_ELEMENTS_PER_HALF_WAVE:  # (FE omega_n is high)
            raise InputError(
                f"bridge.elements: {elements} elements resolve mode {n} "
                f"({omega[-1] / 2 / math.pi:.4g} Hz) with {per_half_wave:.3g} per "
                f"half-wavelength; at least {MIN_ELEMENTS_PER_HALF_WAVE} are needed "
                "(use more, or 0: automatic)")
    else:
        spans = np.diff([s.x for s in supports if s.kind != "spring"])
        h = min(spans.min() / ELEMENTS_PER_SPAN, length / (ELEMENTS_PER_HALF_WAVE * n))
        model = model_on(mesh(breakpoints, h), sections, supports)
        omega, shapes, slopes = _solve(model, n, "bridge.modes", n)
        if model.half_waves(omega[-1]).min() < 0.99 * ELEMENTS_PER_HALF_WAVE:
            middle = 0.5 * (model.nodes[:-1] + model.nodes[1:])
            h_element = np.diff(model.nodes) * model.half_waves(omega[-1]) / (
                ELEMENTS_PER_HALF_WAVE)
            interval = np.searchsorted(breakpoints, middle) - 1
            h = np.array([h_element[interval == i].min() for i in range(len(breakpoints) - 1)])
            model = model_on(mesh(breakpoints, np.minimum(h, spans.min() / ELEMENTS_PER_SPAN)),
                             sections, supports)
            omega, shapes, slopes = _solve(model, n, "bridge.modes", n)
    if not omega[0] > 0:
        raise InputError("bridge.supports: the beam has a zero-frequency mode 1 (a "
                         "mechanism); check the supports and springs")
    text = ", ".join(t for t in (description, f"FE {model.elements} elements") if t)
    c = np.zeros(n) if damping is None else np.broadcast_to(damping, (n,))
    return ModalBridge(length=length, omega=_frozen(omega), damping=_frozen(c),
                       nodes=model.nodes, shapes=_frozen(shapes), slopes=_frozen(slopes),
                       sections=sections, kind="table", description=text,
                       supports=supports, model=model)


def _solve(model: BeamModel, n: int, field: str, value):
    free = model.free_dofs().size
    if free <= n:
        raise InputError(f"{field}: {value} gives {model.elements} elements with {free} "
                         f"free DOFs, too few for {n} modes")
    return model.modes(n)
