"""Surrogate of the equivalent stiffness model (the future work of Section 7.2.1, Eq. 7.1).

k_m, k_t, b̄, c̄ — and the two quantities the equivalent model needs besides them to reproduce
the modification forces, the stiffness-weighted mean separation h̄ and the modification moment
M_h (docs/readings.md#r2-5) — are fitted as

    Σ_{a ≤ D_δ, d ≤ D_γ, f < 2H+1} c_adf P_a(x_δ) P_d(x_γ) F_f(τ),
    F = (1, cos 2πτ, sin 2πτ, …, cos 2πHτ, sin 2πHτ),

with Legendre polynomials P in the mesh deflection δ̄ = F/k_m and the relative twist
γ = θ_p − θ_g, each scaled to x ∈ [−1, 1] over its fitted range (x = 2(v − lo)/(hi − lo) − 1,
clipped outside), and a Fourier series in the mesh phase τ (mesh periods), by least squares.

Sampling. Because A_p,i + A_g,i is the same at every contact point, the local deflections are
δ_i = s − A_p,i γ − h_i cos ψ with one scalar approach s (Eq. 2.1 with w_i·q = s − A_p,i γ for
θ_g = 0): the contact state, hence every equivalent quantity, is a function of (s, γ, τ). For
each (γ, τ) of a tensor grid, s is found (Brent) so that the mesh deflection F/k_m of the exact
contact state equals each target δ̄ — the same states as static solutions with only the pinion
rotation free and θ_p = γ (Section 2.3.3), without the torque search. The fit error is reported
relative to each quantity's RMS over the samples.
"""

from dataclasses import dataclass
from math import cos, pi

import numpy as np
from numpy.polynomial import legendre
from scipy.optimize import brentq

from gearvib.solver.mesh.equivalent_stiffness import THETA_P, moment_arms
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.spring_network import segment_forces

FITTED = (
    "k_m_N_per_m",
    "k_t_Nm_per_rad",
    "b_bar_m",
    "c_bar_m",
    "mean_separation_m",
    "modification_moment_Nm",
)
BETA_P = 2


@dataclass(frozen=True)
class SurrogateBasis:
    """Polynomial degrees, harmonics and the fitted input ranges (SI)."""

    deflection_degree: int
    twist_degree: int
    harmonics: int
    deflection_range_m: tuple[float, float]
    twist_range_rad: tuple[float, float]

    @property
    def shape(self) -> tuple[int, int, int]:
        """(D_δ + 1, D_γ + 1, 2H + 1): the coefficient array of one quantity."""
        return self.deflection_degree + 1, self.twist_degree + 1, 2 * self.harmonics + 1

    def matrix(self, deflection: np.ndarray, twist: np.ndarray, phase: np.ndarray) -> np.ndarray:
        """Design matrix (n_samples × n_terms), terms in the row-major order of :attr:`shape`."""
        p_d = legendre.legvander(
            scaled(deflection, self.deflection_range_m), self.deflection_degree
        )
        p_g = legendre.legvander(scaled(twist, self.twist_range_rad), self.twist_degree)
        fourier = [np.ones_like(phase)]
        for h in range(1, self.harmonics + 1):
            fourier += [np.cos(2 * pi * h * phase), np.sin(2 * pi * h * phase)]
        f = np.stack(fourier, axis=1)
        return np.einsum("na,nd,nf->nadf", p_d, p_g, f).reshape(deflection.shape[0], -1)


def scaled(x: np.ndarray, bounds: tuple[float, float]) -> np.ndarray:
    """x mapped to [−1, 1] over ``bounds`` and clipped (0 for a degenerate range)."""
    lo, hi = bounds
    return np.clip(2 * (x - lo) / (hi - lo) - 1, -1, 1) if hi > lo else np.zeros_like(x)


@dataclass(frozen=True)
class SurrogateFit:
    """Coefficients per quantity (arrays of ``basis.shape``) and the relative fit errors."""

    basis: SurrogateBasis
    coefficients: dict[str, np.ndarray]
    rms_value: dict[str, float]
    rms_error: dict[str, float]
    max_error: dict[str, float]
    samples: int

    def evaluate_many(
        self, deflection_m: np.ndarray, twist_rad: np.ndarray, phase: np.ndarray
    ) -> dict[str, np.ndarray]:
        """The fitted quantities at arrays of (δ̄, γ, τ)."""
        rows = self.basis.matrix(
            np.asarray(deflection_m, float), np.asarray(twist_rad, float), np.asarray(phase, float)
        )
        return {name: rows @ c.ravel() for name, c in self.coefficients.items()}

    def evaluate(self, deflection_m: float, twist_rad: float, phase: float) -> dict[str, float]:
        """The fitted quantities at one (δ̄, γ, τ)."""
        values = self.evaluate_many(
            np.array([deflection_m]), np.array([twist_rad]), np.array([phase])
        )
        return {name: float(v[0]) for name, v in values.items()}

    def coefficient_array(self) -> np.ndarray:
        """All coefficients, (len(FITTED), D_δ + 1, D_γ + 1, 2H + 1), for the numba kernel."""
        return np.ascontiguousarray(np.stack([self.coefficients[name] for name in FITTED]))


def state_at(mesh: PairMesh, approach_m: float, twist_rad: float) -> np.ndarray:
    """q with θ_p = γ, θ_g = 0 and the pinion rotation giving the approach s (m)."""
    q = np.zeros(12)
    q[THETA_P] = twist_rad
    q[BETA_P] = approach_m / (
        mesh.frame.base_radius_pinion_m * cos(mesh.frame.base_helix_angle_rad)
    )
    return q


def approach_for_deflection(
    mesh: PairMesh, position: float, twist_rad: float, deflections_m: np.ndarray
) -> np.ndarray:
    """Approach s (m) at which the exact contact state has mesh deflection F/k_m = each target."""
    system = mesh.position_system(position)
    a_p, _ = moment_arms(mesh.frame, system.b_m, system.c_m)
    used = system.length_m > 0
    base = (-a_p * twist_rad + system.offset_m)[used]
    length = system.length_m[used]
    force, stiffness = np.zeros_like(base), np.zeros_like(base)
    law = 0 if mesh.network == "eq-2.30" else 1

    def deflection(s: float) -> float:
        segment_forces(s + base, length, mesh.k_c, mesh.k_b, law, force, stiffness)
        k_m = stiffness.sum()
        return float(force.sum() / k_m) if k_m > 0 else s + float(base.max())

    first_touch = -float(base.max())
    approaches = np.empty(len(deflections_m))
    for index, target in enumerate(deflections_m):
        approaches[index] = brentq(
            lambda s, t=float(target): deflection(s) - t,
            first_touch,
            target - float(base.min()),
            xtol=1e-16,
            rtol=1e-13,
        )
    return approaches


def surrogate_samples(
    mesh: PairMesh, deflections_m: np.ndarray, twist_rad: float, phases: np.ndarray
) -> dict[str, np.ndarray]:
    """Exact equivalent quantities (FITTED) on the grid deflections × phases at one twist (SI)."""
    cos_psi = cos(mesh.frame.base_helix_angle_rad)
    rows: dict[str, list[float]] = {
        name: [] for name in (*FITTED, "deflection_m", "twist_rad", "phase")
    }
    for phase in phases:
        for s in approach_for_deflection(mesh, float(phase), twist_rad, deflections_m):
            state = mesh.state(state_at(mesh, float(s), twist_rad), float(phase))
            rows["deflection_m"].append(state.mesh_deflection_m)
            rows["twist_rad"].append(twist_rad)
            rows["phase"].append(float(phase))
            rows["mean_separation_m"].append((state.approach_m - state.mesh_deflection_m) / cos_psi)
            for name in FITTED:
                if name != "mean_separation_m":
                    rows[name].append(float(getattr(state, name)))
    return {name: np.array(values) for name, values in rows.items()}


def fit_samples(samples: dict[str, np.ndarray], grid: "SurrogateGrid") -> SurrogateFit:
    """Least-squares coefficients and fit errors (relative to each quantity's RMS).

    The samples lie on the tensor grid twists × phases × deflections (that order, as
    :func:`surrogate_samples` per twist yields them), so the design matrix is a Kronecker product
    and its least-squares solution the product of the three 1-D pseudo-inverses.
    """
    basis = grid.basis
    p_d = legendre.legvander(
        scaled(grid.deflections_m, basis.deflection_range_m), basis.deflection_degree
    )
    p_g = legendre.legvander(scaled(grid.twists_rad, basis.twist_range_rad), basis.twist_degree)
    fourier = basis.matrix(np.zeros_like(grid.phases), np.zeros_like(grid.phases), grid.phases)[
        :, : basis.shape[2]
    ]
    inverses = [np.linalg.pinv(m) for m in (p_g, fourier, p_d)]
    shape = (grid.twists_rad.size, grid.phases.size, grid.deflections_m.size)
    coefficients, rms_value, rms_error, max_error = {}, {}, {}, {}
    for name in FITTED:
        target = np.asarray(samples[name], float).reshape(shape)
        c = np.einsum("gt,fp,ad,tpd->agf", *inverses, target, optimize=True)
        error = np.einsum("tg,pf,da,agf->tpd", p_g, fourier, p_d, c, optimize=True) - target
        scale = max(float(np.sqrt(np.mean(target**2))), 1e-300)
        coefficients[name] = c
        rms_value[name] = scale
        rms_error[name] = float(np.sqrt(np.mean(error**2)) / scale)
        max_error[name] = float(np.abs(error).max() / scale)
    return SurrogateFit(
        basis, coefficients, rms_value, rms_error, max_error, samples=int(np.prod(shape))
    )


def lobatto_nodes(lo: float, hi: float, count: int) -> np.ndarray:
    """Chebyshev–Lobatto nodes on [lo, hi] (both ends included; the midpoint for count = 1)."""
    if count == 1:
        return np.array([0.5 * (lo + hi)])
    return lo + (hi - lo) * 0.5 * (1 - np.cos(np.pi * np.arange(count) / (count - 1)))


@dataclass(frozen=True)
class SurrogateRanges:
    """What is fitted: ranges (SI), sample counts and basis degrees of the surrogate.

    Deflections and twists are sampled on ``deflection_points`` and ``twist_points`` Lobatto
    nodes of their ranges (one twist, the range start, when the range is empty), times
    ``positions`` equally spaced mesh phases; the basis has Legendre degrees
    ``deflection_degree`` and ``twist_degree`` and ``harmonics`` Fourier harmonics.
    """

    deflection_range_m: tuple[float, float]
    twist_range_rad: tuple[float, float]
    deflection_points: int
    twist_points: int
    positions: int
    deflection_degree: int
    twist_degree: int
    harmonics: int


@dataclass(frozen=True)
class SurrogateGrid:
    """Sampling grid (SI) and the basis fitted on it."""

    deflections_m: np.ndarray
    twists_rad: np.ndarray
    phases: np.ndarray
    basis: SurrogateBasis


def surrogate_grid(ranges: SurrogateRanges) -> SurrogateGrid:
    """The grid and basis of ``ranges`` (deflections and twists on Lobatto nodes)."""
    deflection, twist = ranges.deflection_range_m, ranges.twist_range_rad
    return SurrogateGrid(
        deflections_m=lobatto_nodes(*deflection, ranges.deflection_points),
        twists_rad=lobatto_nodes(*twist, ranges.twist_points)
        if twist[1] > twist[0]
        else np.array([twist[0]]),
        phases=np.arange(ranges.positions) / ranges.positions,
        basis=SurrogateBasis(
            ranges.deflection_degree, ranges.twist_degree, ranges.harmonics, deflection, twist
        ),
    )


def merge_samples(parts: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
    """Concatenate sample sets (e.g. one per twist chunk)."""
    return {name: np.concatenate([np.asarray(p[name], float) for p in parts]) for name in parts[0]}


def fit_surrogate(mesh: PairMesh, ranges: SurrogateRanges) -> SurrogateFit:
    """Sample the grid of ``ranges`` on ``mesh`` and fit."""
    grid = surrogate_grid(ranges)
    parts = [
        surrogate_samples(mesh, grid.deflections_m, float(t), grid.phases) for t in grid.twists_rad
    ]
    return fit_samples(merge_samples(parts), grid)
