"""Reduced eigenproblems of Section 5.3.3 for tuned sets with p ≥ 3 equally spaced planets.

* rotational-axial, Eq. (5.76) (12×12): u = (β_h, z_h for h = s, r, c; v_1);
* translational-tilting, Eq. (5.97) (24×24): u = (φ_h, θ_h, x_h, y_h; v_1; w_1); its eigenvalues
  come in equal pairs, one pair per degenerate mode pair;
* planet, Eq. (5.105) (6×6): K_1 v_1 = λ M_1 v_1, each of multiplicity p − 3.

Only the blocks of one planet are needed. K_{h,1} and K_1 come from the energy of a single planet
at α = 0 (so no printed sub-matrix is used; ground bearings kept apart). The sums over planets in
the central blocks follow from rotating that single-planet contribution C(0): a planet at α
contributes Q(α)ᵀ C(0) Q(α), Q turning the in-plane components of the central coordinates by α, and
for p ≥ 3 equally spaced planets Σ_i Q(α_i)ᵀ C Q(α_i) = (p/4) Σ over α = 0, π/2, π, 3π/2 (Eqs. 5.70,
5.92). Planet coordinates are scaled by √p (R-A) and √(p/2) (T-T) so the problems are symmetric; the
full shapes rebuilt through Eq. (5.57) with the Y of Eqs. (5.66), (5.80), (5.98) are then
mass-normalised.
"""

from dataclasses import replace
from math import cos, pi, sin, sqrt

import numpy as np
import scipy.linalg as sl

from gearvib.solver.planetary.mass import body_mass_diagonal
from gearvib.solver.planetary.mode_classification import ROTATION_R, ClassifiedModes, ModeType
from gearvib.solver.planetary.model import BODY_NAMES_CENTRAL, PlanetaryModel
from gearvib.solver.planetary.modes import ModalSolution, rigid_mask
from gearvib.solver.planetary.stiffness import planetary_springs

RA_DOFS = np.array([2, 5, 8, 11, 14, 17])
TT_DOFS = np.array([0, 1, 3, 4, 6, 7, 9, 10, 12, 13, 15, 16])


def reduced_applicable(model: PlanetaryModel) -> bool:
    """Tuned, p ≥ 3, equally spaced: the stipulations of Section 5.3.3."""
    return model.tuned and model.equally_spaced()


def _central_rotation(alpha: float) -> np.ndarray:
    """Q(α): central coordinates (18) expressed in a basis turned by α about E3."""
    c, s = cos(alpha), sin(alpha)
    turn = np.array([[c, s], [-s, c]])
    block = np.eye(6)
    block[0:2, 0:2] = turn
    block[3:5, 3:5] = turn
    return np.kron(np.eye(3), block)


def reduced_blocks(model: PlanetaryModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """K_central (18×18, sums over p planets), K_{h,1} (18×6) and K_1 (6×6)."""
    p = model.planet_count
    springs = planetary_springs(
        replace(
            model,
            planet_angles_rad=np.zeros(1),
            bodies=model.bodies[:4],
            sun_meshes=model.sun_meshes[:1],
            ring_meshes=model.ring_meshes[:1],
        )
    )
    grounded = np.array([e.split("-bearing")[0] in BODY_NAMES_CENTRAL for e in springs.element])
    rows, k = springs.rows, springs.stiffness
    ground = (rows[grounded].T @ (k[grounded, None] * rows[grounded]))[:18, :18]
    single = rows[~grounded].T @ (k[~grounded, None] * rows[~grounded])
    contribution = single[:18, :18]
    rotated = sum(q.T @ contribution @ q for q in (_central_rotation(k * pi / 2) for k in range(4)))
    return ground + (p / 4) * rotated, single[:18, 18:], single[18:, 18:]


def _solve(a: np.ndarray, m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    scale = 1.0 / np.sqrt(m)
    lam, vec = sl.eigh(a * scale[:, None] * scale[None, :])
    return lam, vec * scale[:, None]


def reduced_eigenvalues(model: PlanetaryModel) -> dict[str, np.ndarray]:
    """λ of Eqs. (5.76), (5.97) (pairs kept) and (5.105), rad²/s², ascending."""
    return {name: lam for name, (lam, _) in _reduced_problems(model).items()}


def _reduced_problems(model: PlanetaryModel) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    p = model.planet_count
    central, coupling, planet = reduced_blocks(model)
    mass = body_mass_diagonal(model)
    m_c, m_1 = mass[:18], mass[18:24]
    ra = np.block(
        [
            [central[np.ix_(RA_DOFS, RA_DOFS)], sqrt(p) * coupling[RA_DOFS]],
            [sqrt(p) * coupling[RA_DOFS].T, planet],
        ]
    )
    r_bar = np.kron(np.eye(3), ROTATION_R[np.ix_([0, 1, 3, 4], [0, 1, 3, 4])])
    k_bar = coupling[TT_DOFS]
    lam_bar = r_bar.T @ k_bar
    h = sqrt(p / 2)
    zero = np.zeros((6, 6))
    tt = np.block(
        [
            [central[np.ix_(TT_DOFS, TT_DOFS)], h * k_bar, h * lam_bar],
            [h * k_bar.T, planet, zero],
            [h * lam_bar.T, zero, planet],
        ]
    )
    return {
        "rotational-axial": _solve(ra, np.concatenate([m_c[RA_DOFS], m_1])),
        "translational-tilting": _solve(tt, np.concatenate([m_c[TT_DOFS], m_1, m_1])),
        "planet": _solve(planet, m_1),
    }


def planet_mode_weights(angles: np.ndarray) -> np.ndarray:
    """Orthonormal solutions w (columns, p × (p−3)) of Eq. (5.102)."""
    constraints = np.vstack([np.ones_like(angles), np.cos(angles), np.sin(angles)])
    return sl.null_space(constraints)


def reduced_modes(model: PlanetaryModel) -> tuple[ModalSolution, ClassifiedModes]:
    """All 6(p+3) modes from the three reduced problems, full shapes rebuilt by Eq. (5.57)."""
    if not reduced_applicable(model):
        raise ValueError(
            "reduced eigenproblems need a tuned set with p >= 3 equally spaced planets"
        )
    p, n = model.planet_count, model.dof_count
    angles = model.planet_angles_rad
    cos_a, sin_a = np.cos(angles), np.sin(angles)
    problems = _reduced_problems(model)
    eigen: list[float] = []
    kinds: list[ModeType] = []
    columns: list[np.ndarray] = []

    lam, vec = problems["rotational-axial"]
    for k in range(lam.size):
        q = np.zeros(n)
        q[RA_DOFS] = vec[:6, k]
        q[18:] = np.tile(vec[6:, k] / sqrt(p), p)
        eigen.append(lam[k])
        kinds.append("rotational-axial")
        columns.append(q)

    lam, vec = problems["translational-tilting"]
    r_bar = np.kron(np.eye(3), ROTATION_R[np.ix_([0, 1, 3, 4], [0, 1, 3, 4])])
    for k in range(0, lam.size, 2):
        central = vec[:12, k]
        v1, w1 = vec[12:18, k] / sqrt(p / 2), vec[18:24, k] / sqrt(p / 2)
        for c_part, a, b in ((central, v1, w1), (r_bar @ central, w1, -v1)):
            q = np.zeros(n)
            q[TT_DOFS] = c_part
            q[18:] = (np.outer(cos_a, a) + np.outer(sin_a, b)).ravel()
            eigen.append(lam[k])
            kinds.append("translational-tilting")
            columns.append(q)

    lam, vec = problems["planet"]
    weights = planet_mode_weights(angles)
    for k in range(lam.size):
        for j in range(weights.shape[1]):
            q = np.zeros(n)
            q[18:] = np.outer(weights[:, j], vec[:, k]).ravel()
            eigen.append(lam[k])
            kinds.append("planet")
            columns.append(q)

    order = np.argsort(eigen, kind="stable")
    eigenvalues = np.asarray(eigen)[order]
    shapes = np.column_stack(columns)[:, order]
    rigid = rigid_mask(eigenvalues)
    types: tuple[ModeType, ...] = tuple(
        "rigid-body" if rigid[j] else kinds[i] for j, i in enumerate(order)
    )
    group = np.cumsum(np.r_[1, np.diff(eigenvalues) != 0]) - 1
    multiplicity = np.bincount(group)[group]
    solution = ModalSolution(eigenvalues=eigenvalues, shapes=shapes, rigid=rigid)
    classified = ClassifiedModes(types=types, multiplicity=multiplicity, group=group, shapes=shapes)
    return solution, classified
