"""The nonlinear two-DOF twist oscillator of Eq. (7.2) and its primary resonance (Section 7.2.2).

Model. Only the pinion and gear twists θ = (θp, θg) about E2 move; u = θ − θ_s(t) is the motion
about the static solution and s = u_p − u_g the dynamic part of the relative twist γ = γ_s + s:

    M ü + C u̇ + (B + K_e(s)) u = m̃(t),     M = diag(J_p^x, J_g^x),  B = diag(B₂₂, B₈₈),

with K(γ) = [[k_pt, k_ct], [k_ct, k_gt]](γ) the mesh-period means of the mesh matrix (Eq. 2.9, the
static solution with γ specified, Section 2.3.3), fitted as polynomials K(γ_s + s) = Σ_j K_j s^j.
``secant`` (the dissertation's reading of Eq. 7.2): K_e(s) = K(γ_s + s), the restoring moment is
the secant matrix times the motion. ``tangent``: K(γ) is the mean ∂g/∂θ (symmetric part) and the
moment is its integral along u, so K_e(s) = Σ_j K_j s^j / (j + 1). C is the modal damping of
(B + K_e(0), M) with ratio ζ. m̃(t) = Re Σ_n M_n e^{inΩt} (Ω = 2π f_mesh) are the fluctuating twist
moments: ``twist-moments`` Σ f_i A_p,i, Σ f_i A_g,i at γ = 0 (the blocked moments of
Section 7.2.2), or ``static-twist`` (B + K_e(0)) θ̃_s, the moments that reproduce the free static
twist fluctuation of the 12-DOF static solution (the excitation of the linear model, Eq. 3.19).

Reduction. φ, the twist mode of (B + K_e(0), M) (largest |φp − φg| per norm), is scaled to
φp − φg = 1, so that u = φ η gives s = η. Projecting, with m = φᵀMφ, ω₀² = φᵀ(B + K_e(0))φ / m:

    η̈ + 2ζω₀ η̇ + ω₀² η + Σ_{n≥2} α_n η^n = (φᵀM₁ / m) e^{iΩt} + c.c./2,   α_{j+1} = φᵀ K_e,j φ / m.

The quadratic term K₁ s u also drives the other mode ψ (ω_c, m_c, Δψ = ψp − ψg) with
c η², c = ψᵀK₁φ / m_c, which feeds back as b η ξ, b = (φᵀK₁ψ + Δψ φᵀK₁φ) / m. With η = a cos(Ωt −
β), first order averaging (Krylov–Bogoliubov) plus these second-order effects of the quadratic terms
(Nayfeh & Mook, Sec. 4.1: mean and 2nd harmonic of α₂η² and of ξ) give

    ν(a) = ω₀² + Σ_{odd n≥3} α_n a^{n−1} C(n, (n−1)/2) / 2^{n−1} − (5/6) α₂² a² / ω₀²
           − (b c / 2) a² [1/ω_c² + 1/(2(ω_c² − 4ω₀²))]
         = ω₀² + (3/4) α₃ a² − ... + (5/8) α₅ a⁴          (degree ≤ 4),

exact to O(a²) for a weak quadratic coupling (b = 2α₂, c = α₂, ω_c = ω₀ gives the −5/6 term;
the α₄ and α₂·α₃ terms of O(a⁴) and the other mode's own nonlinearity are dropped). The backbone is
ω(a) = √ν(a). The averaged equations with F = |φᵀM₁| / m, μ = ζω₀,

    a′ = −μ a + F sin β / (2Ω),     a β′ = [F cos β − (ν(a) − Ω²) a] / (2Ω),

have the fixed points a² [(ν(a) − Ω²)² + 4μ²Ω²] = F², a polynomial in a² solved for all its
positive roots at each Ω (up to three branches for a cubic ν). The Jacobian has trace −2μ and
determinant μ² + (ν − Ω²)² / (4Ω²) + (ν − Ω²) a ν′(a) / (4Ω²); a branch is stable where the
determinant is positive. The twist amplitude Γ adds the non-resonant mode's linear response to
the resonant one, Γ = |a e^{−iβ} e^{i arg φᵀM₁} + Δφ₂ φ₂ᵀM₁ / (k₂ − Ω² m₂ + iΩc₂)|, so that with
no nonlinearity Γ(Ω) is the exact linear response of Eq. (3.20) with modal damping.
Units: SI inside (rad, N·m/rad, kg·m², rad/s).
"""

from dataclasses import dataclass
from math import comb
from typing import Literal

import numpy as np
from numpy.polynomial import Polynomial
from scipy.linalg import eigh

from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.static_solution import solve_static
from gearvib.solver.vibration.modal_damping import modal_damping_matrix

TwistStiffness = Literal["secant", "tangent"]
Excitation = Literal["twist-moments", "static-twist"]
TWIST_ENTRIES = ((1, 1), (7, 7), (1, 7))
"""(k_pt, k_gt, k_ct) = mesh-matrix entries (θp, θp), (θg, θg), (θp, θg), Eq. (3.20)."""
ROOT_IMAG_TOL = 1e-7


@dataclass(frozen=True)
class TwistSample:
    """Mesh-period means at one specified relative twist (N·m/rad, order k_pt, k_gt, k_ct)."""

    twist_rad: float
    secant: np.ndarray
    tangent: np.ndarray
    converged: bool
    max_residual: float


def twist_sample(
    mesh: PairMesh, bearings: np.ndarray, torque_Nm: float, twist_rad: float, positions: int
) -> TwistSample:
    """Static solutions with γ = ``twist_rad`` at ``positions`` mesh phases; mean K entries."""
    secant, tangent, residuals = [], [], []
    converged, weights = True, None
    for phase in np.arange(positions) / positions:
        solution = solve_static(
            mesh, bearings, torque_Nm, float(phase), twist_rad=twist_rad, initial_weights=weights
        )
        weights = np.round(solution.weights)
        converged &= solution.converged
        residuals.append(solution.residual)
        s, t = (
            mesh.secant_stiffness(solution.q, float(phase)),
            mesh.tangent_stiffness(solution.q, float(phase)),
        )
        secant.append([s[i, j] for i, j in TWIST_ENTRIES])
        tangent.append([t[i, i] if i == j else 0.5 * (t[i, j] + t[j, i]) for i, j in TWIST_ENTRIES])
    return TwistSample(
        twist_rad,
        np.mean(secant, axis=0),
        np.mean(tangent, axis=0),
        bool(converged),
        max(residuals),
    )


def twist_moment_harmonics(
    mesh: PairMesh, bearings: np.ndarray, torque_Nm: float, positions: int, harmonics: int = 2
) -> np.ndarray:
    """Complex harmonics M_n (n = 1..harmonics, N·m) of Σ f_i A_p,i and Σ f_i A_g,i at γ = 0.

    Shape (harmonics, 2); m(t) = m̄ + Re Σ_n M_n e^{2πi n p} over the mesh phase p.
    """
    moments, weights = [], None
    for phase in np.arange(positions) / positions:
        solution = solve_static(
            mesh, bearings, torque_Nm, float(phase), twist_rad=0.0, initial_weights=weights
        )
        weights = np.round(solution.weights)
        moments.append([solution.state.pinion_twist_moment_Nm, solution.state.gear_twist_moment_Nm])
    spectrum = 2 * np.fft.rfft(np.array(moments), axis=0) / positions
    return spectrum[1 : harmonics + 1]


def static_twist_harmonics(q_static: np.ndarray, harmonics: int = 2) -> np.ndarray:
    """Complex harmonics (harmonics, 2) of θp, θg (rad) of a static solution over one mesh cycle."""
    spectrum = 2 * np.fft.rfft(q_static[:, [1, 7]], axis=0) / q_static.shape[0]
    return spectrum[1 : harmonics + 1]


@dataclass(frozen=True)
class TwistStiffnessFit:
    """Polynomials k(γ) = Σ_j c_j γ^j (γ in rad, rows k_pt, k_gt, k_ct) and their fit errors.

    Errors are relative to the largest sampled |k| of each entry.
    """

    coefficients: np.ndarray
    rms_error: np.ndarray
    max_error: np.ndarray


def fit_twist_stiffness(
    twists_rad: np.ndarray, values: np.ndarray, degree: int
) -> TwistStiffnessFit:
    """Polynomials of ``degree`` through ``values`` (n, 3) sampled at ``twists_rad`` (one at γ = 0).

    The constant term is the γ = 0 sample, so that the linear model is the small-motion one
    (Eq. 3.20); the higher coefficients are a least-squares fit of k(γ) − k(0).
    """
    twists = np.asarray(twists_rad, float)
    zero = int(np.argmin(np.abs(twists)))
    basis = twists[:, None] ** np.arange(1, degree + 1)
    coefficients, rms, worst = [], [], []
    for column in np.asarray(values, float).T:
        higher = np.linalg.lstsq(basis, column - column[zero], rcond=None)[0]
        coef = np.concatenate([[column[zero]], higher])
        error = (Polynomial(coef)(twists) - column) / np.abs(column).max()
        coefficients.append(coef)
        rms.append(float(np.sqrt(np.mean(error**2))))
        worst.append(float(np.abs(error).max()))
    return TwistStiffnessFit(np.array(coefficients), np.array(rms), np.array(worst))


@dataclass(frozen=True)
class TwistOscillator:
    """Eq. (7.2) about the static twist γ_s: K_e(s) = Σ_j matrices[j] s^j (module docstring)."""

    mass: np.ndarray
    bearings: np.ndarray
    matrices: np.ndarray
    damping: np.ndarray
    static_twist_rad: float

    def linear_stiffness(self) -> np.ndarray:
        """B + K_e(0), N·m/rad."""
        return self.bearings + self.matrices[0]

    def restoring_moment(self, u: np.ndarray) -> np.ndarray:
        """(B + K_e(s)) u for motions u (..., 2), s = u_p − u_g."""
        s = u[..., 0] - u[..., 1]
        powers = s[..., None] ** np.arange(self.matrices.shape[0])
        stiffness = self.bearings + np.einsum("...j,jab->...ab", powers, self.matrices)
        return np.einsum("...ab,...b->...a", stiffness, u)


def twist_oscillator(
    fit: TwistStiffnessFit,
    inertias_kg_m2: tuple[float, float],
    bearings_Nm_per_rad: tuple[float, float],
    static_twist_rad: float,
    stiffness: TwistStiffness,
    damping_ratio: float,
) -> TwistOscillator:
    """Re-expand the fit about γ_s, weight the powers for ``stiffness``, add modal damping."""
    shift = Polynomial([static_twist_rad, 1.0])
    degree = fit.coefficients.shape[1] - 1
    entries = np.zeros((3, degree + 1))
    for row, coef in enumerate(fit.coefficients):
        shifted = Polynomial(coef)(shift).coef
        entries[row, : shifted.size] = shifted
    if stiffness == "tangent":
        entries = entries / np.arange(1, degree + 2)
    matrices = np.array([[[kp, kc], [kc, kg]] for kp, kg, kc in entries.T])
    mass = np.diag(inertias_kg_m2)
    bearings = np.diag(bearings_Nm_per_rad)
    damping = modal_damping_matrix(mass, bearings + matrices[0], damping_ratio)
    return TwistOscillator(mass, bearings, matrices, damping, static_twist_rad)


@dataclass(frozen=True)
class TwistMode:
    """The reduced twist oscillator: φ with φp − φg =
    1, modal m, ω₀, α_n (n = 2..), the other mode."""

    shape: np.ndarray
    modal_mass: float
    omega0_rad_s: float
    damping_ratio: float
    alpha: np.ndarray
    other_shape: np.ndarray
    other_mass: float
    other_stiffness: float
    other_damping: float
    cross_coefficient: float = 0.0

    @property
    def frequency_Hz(self) -> float:
        """Linear twist natural frequency of the 2-DOF model, Hz."""
        return self.omega0_rad_s / (2 * np.pi)

    def stiffness_increment(self) -> Polynomial:
        """ν(a) − ω₀² as a polynomial in x = a² (rad², 1/s²)."""
        coef = np.zeros(max(2, (self.alpha.size + 2) // 2 + 1))
        for n, alpha in enumerate(self.alpha, start=2):
            if n % 2:
                coef[(n - 1) // 2] += alpha * comb(n, (n - 1) // 2) / 2 ** (n - 1)
        if self.alpha.size:
            coef[1] -= (
                5.0 / 6.0 * self.alpha[0] ** 2 / self.omega0_rad_s**2 + self.cross_coefficient
            )
        return Polynomial(coef)

    def backbone_rad_s(self, amplitude_rad: np.ndarray) -> np.ndarray:
        """ω(a) = √ν(a), rad/s (NaN where ν ≤ 0)."""
        nu = self.omega0_rad_s**2 + self.stiffness_increment()(np.asarray(amplitude_rad) ** 2)
        return np.sqrt(np.where(nu > 0, nu, np.nan))


def twist_mode(oscillator: TwistOscillator, damping_ratio: float) -> TwistMode:
    """Project Eq. (7.2) on the linear twist mode (module docstring)."""
    eigenvalues, shapes = eigh(oscillator.linear_stiffness(), oscillator.mass)
    relative = np.abs(shapes[0] - shapes[1]) / np.linalg.norm(shapes, axis=0)
    index = int(np.argmax(relative))
    phi = shapes[:, index] / (shapes[0, index] - shapes[1, index])
    other = shapes[:, 1 - index]
    mass = float(phi @ oscillator.mass @ phi)
    alpha = np.array([float(phi @ k @ phi) / mass for k in oscillator.matrices[1:]])
    other_mass = float(other @ oscillator.mass @ other)
    other_omega2 = float(eigenvalues[1 - index])
    cross = 0.0
    if alpha.size:
        quadratic = oscillator.matrices[1]
        b = float(phi @ quadratic @ other + (other[0] - other[1]) * (phi @ quadratic @ phi)) / mass
        c = float(other @ quadratic @ phi) / other_mass
        cross = 0.5 * b * c * (1 / other_omega2 + 0.5 / (other_omega2 - 4 * eigenvalues[index]))
    return TwistMode(
        shape=phi,
        modal_mass=mass,
        omega0_rad_s=float(np.sqrt(eigenvalues[index])),
        damping_ratio=damping_ratio,
        alpha=alpha,
        other_shape=other,
        other_mass=other_mass,
        other_stiffness=float(other @ oscillator.linear_stiffness() @ other),
        other_damping=float(other @ oscillator.damping @ other),
        cross_coefficient=cross,
    )


@dataclass(frozen=True)
class ResponseBranchPoint:
    """One fixed point of the averaged equations at one mesh frequency."""

    mesh_frequency_Hz: float
    modal_amplitude_rad: float
    phase_rad: float
    twist_amplitude_rad: float
    stable: bool


def primary_resonance(
    mode: TwistMode, moments: np.ndarray, mesh_frequency_Hz: float
) -> list[ResponseBranchPoint]:
    """All fixed points at one mesh frequency for
    first-harmonic moments ``moments`` (2,) complex."""
    force = complex(mode.shape @ moments)
    f_mod = abs(force) / mode.modal_mass
    omega = 2 * np.pi * mesh_frequency_Hz
    mu = mode.damping_ratio * mode.omega0_rad_s
    increment = mode.stiffness_increment()
    detuning = Polynomial([mode.omega0_rad_s**2 - omega**2]) + increment
    x = Polynomial([0.0, 1.0])
    equation = x * (detuning**2 + 4 * mu**2 * omega**2) - f_mod**2
    roots = equation.roots()
    scale = max(float(np.abs(roots).max()), 1e-300)
    real = [float(r.real) for r in roots if abs(r.imag) <= ROOT_IMAG_TOL * scale]
    positive = sorted(value for value in real if value > 0)
    other = mode.other_shape[0] - mode.other_shape[1]
    non_resonant = (
        other
        * complex(mode.other_shape @ moments)
        / (mode.other_stiffness - omega**2 * mode.other_mass + 1j * omega * mode.other_damping)
    )
    slope = increment.deriv()
    points = []
    for a2 in positive:
        a = float(np.sqrt(a2))
        nu_minus = float(detuning(a2))
        beta = float(np.arctan2(2 * mu * omega * a, nu_minus * a))
        nu_prime = float(2 * a * slope(a2))
        determinant = (
            mu**2 + nu_minus**2 / (4 * omega**2) + nu_minus * a * nu_prime / (4 * omega**2)
        )
        resonant = a * np.exp(1j * (np.angle(force) - beta))
        points.append(
            ResponseBranchPoint(
                mesh_frequency_Hz, a, beta, float(abs(resonant + non_resonant)), determinant > 0
            )
        )
    return points


def linear_twist_response(
    oscillator: TwistOscillator, moments: np.ndarray, mesh_frequency_Hz: float
) -> float:
    """|γ| (rad) of the linear Eq. (3.20) by a direct complex solve: (K − Ω²M + iΩC) Θ = M₁."""
    omega = 2 * np.pi * mesh_frequency_Hz
    dynamic = (
        oscillator.linear_stiffness() - omega**2 * oscillator.mass + 1j * omega * oscillator.damping
    )
    theta = np.linalg.solve(dynamic, moments)
    return float(abs(theta[0] - theta[1]))
