"""Mode types of Section 5.3.2 by testing the properties of Eqs. (5.51)–(5.56).

Every property is a set of linear conditions L q = 0 on a mode shape, tested in mass-weighted
coordinates q̃ = M^{1/2} q (so angles and translations are comparable):

* rotational-axial, Eqs. (5.51)–(5.52): central members have no φ, θ, x, y; all planets equal;
* translational-tilting, Eqs. (5.53)–(5.54): central members have no β, z; the planet motions are a
  first harmonic of the planet angle, v_i = cos α_i a + sin α_i b (which is Eq. 5.54 with a = v_1,
  b = w_1 for α_1 = 0);
* planet, Eqs. (5.55)–(5.56): central members still; the planet motions are rank one, v_i = w_i v_1.

A property holds when the relative residual ‖L q̃‖/‖q̃‖ is at most ``tolerance`` (default 1e-5).
Modes whose frequencies agree within ``degeneracy_tolerance`` (relative, default 1e-6) form one
group of that multiplicity; inside a group the subspace satisfying each property is found from the
null space of L restricted to the group, so any basis the eigensolver returns is classified alike.
Translational-tilting pairs are re-based so that w_h = R v_h (Eq. 5.53) and Eq. (5.54) hold.
Modes that satisfy none (mistuned or unequally spaced sets) are ``unclassified``.
"""

from dataclasses import dataclass
from typing import Literal

import numpy as np

from gearvib.solver.planetary.mass import body_mass_diagonal
from gearvib.solver.planetary.model import PlanetaryModel
from gearvib.solver.planetary.modes import ModalSolution
from gearvib.solver.vibration.mode_tracking import signature

ModeType = Literal[
    "rotational-axial", "translational-tilting", "planet", "unclassified", "rigid-body"
]
CLASSIFICATION_TOLERANCE = 1e-5
DEGENERACY_TOLERANCE = 1e-6
_CENTRAL_IN_PLANE = (0, 1, 3, 4)
_CENTRAL_AXIAL = (2, 5)
# R of Eq. (5.29) acting on (φ, θ, β, x, y, z).
ROTATION_R = np.array(
    [
        [0, 1, 0, 0, 0, 0],
        [-1, 0, 0, 0, 0, 0],
        [0, 0, 1, 0, 0, 0],
        [0, 0, 0, 0, 1, 0],
        [0, 0, 0, -1, 0, 0],
        [0, 0, 0, 0, 0, 1],
    ],
    dtype=float,
)


@dataclass(frozen=True)
class ClassifiedModes:
    """Per mode (ascending frequency): type, multiplicity, group index; and the shapes, mass-
    normalised, with degenerate groups re-based as described in the module docstring."""

    types: tuple[ModeType, ...]
    multiplicity: np.ndarray
    group: np.ndarray
    shapes: np.ndarray


def _selector(n: int, indices: list[int]) -> np.ndarray:
    rows = np.zeros((len(indices), n))
    rows[np.arange(len(indices)), indices] = 1.0
    return rows


def _harmonic_basis(angles: np.ndarray) -> np.ndarray:
    return np.column_stack([np.cos(angles), np.sin(angles)])


def property_operators(model: PlanetaryModel) -> dict[str, np.ndarray]:
    """The L of each property, acting on mass-weighted coordinates (rows × 6(p+3))."""
    n, p = model.dof_count, model.planet_count
    planet_dofs = np.arange(18, n).reshape(p, 6)
    in_plane = [6 * h + k for h in range(3) for k in _CENTRAL_IN_PLANE]
    axial = [6 * h + k for h in range(3) for k in _CENTRAL_AXIAL]
    equal = np.zeros((6 * max(p - 1, 0), n))
    for i in range(1, p):
        for k in range(6):
            equal[6 * (i - 1) + k, planet_dofs[i, k]] = 1.0
            equal[6 * (i - 1) + k, planet_dofs[0, k]] = -1.0
    harmonic = _harmonic_basis(model.planet_angles_rad)
    off_harmonic = np.eye(p) - harmonic @ np.linalg.pinv(harmonic)
    not_first_harmonic = np.zeros((6 * p, n))
    for k in range(6):
        not_first_harmonic[k::6, planet_dofs[:, k]] = off_harmonic
    return {
        "rotational-axial": np.vstack([_selector(n, in_plane), equal]),
        "translational-tilting": np.vstack([_selector(n, axial), not_first_harmonic]),
        "planet": _selector(n, list(range(18))),
    }


def tt_partner(model: PlanetaryModel, weighted: np.ndarray) -> np.ndarray:
    """w of a translational-tilting v: w_h = R v_h (Eq. 5.53); planets by Eq. (5.54).

    The planets of v are fitted as cos α_i a + sin α_i b; the partner is −sin α_i a + cos α_i b.
    Works on mass-weighted vectors (R commutes with M_h^{1/2} because J^x = J^y).
    """
    p = model.planet_count
    out = np.empty_like(weighted)
    for h in range(3):
        out[6 * h : 6 * h + 6] = ROTATION_R @ weighted[6 * h : 6 * h + 6]
    harmonic = _harmonic_basis(model.planet_angles_rad)
    planets = weighted[18:].reshape(p, 6, *weighted.shape[1:])
    coeff = np.tensordot(np.linalg.pinv(harmonic), planets, axes=(1, 0))
    rotated = np.stack([coeff[1], -coeff[0]])
    out[18:] = np.tensordot(harmonic, rotated, axes=(1, 0)).reshape(6 * p, *weighted.shape[1:])
    return out


def _null_space(matrix: np.ndarray, tolerance: float) -> np.ndarray:
    """Orthonormal coefficient vectors c with ‖matrix c‖ ≤ tolerance (columns)."""
    if matrix.shape[1] == 0:
        return np.zeros((0, 0))
    _, sigma, vt = np.linalg.svd(matrix, full_matrices=True)
    sigma = np.concatenate([sigma, np.zeros(vt.shape[0] - sigma.size)])
    return vt[sigma <= tolerance].T


def _complement(basis: np.ndarray, taken: np.ndarray) -> np.ndarray:
    """Orthonormal basis of span(basis) minus span(taken) (both orthonormal columns)."""
    if taken.shape[1] == 0:
        return basis
    coeff = basis.T @ taken
    u = np.linalg.svd(coeff, full_matrices=True)[0]
    rest = u[:, taken.shape[1] :]
    return basis @ rest


def _planet_rank_one(model: PlanetaryModel, weighted: np.ndarray, tolerance: float) -> bool:
    sigma = np.linalg.svd(weighted[18:].reshape(model.planet_count, 6), compute_uv=False)
    return sigma.size < 2 or sigma[1] <= tolerance * max(sigma[0], 1e-300)


def _tt_pairs(
    model: PlanetaryModel, basis: np.ndarray, tolerance: float
) -> tuple[list[np.ndarray], np.ndarray]:
    """Split a translational-tilting subspace into (v, w = 𝒯 v) pairs; return leftover basis."""
    pairs = []
    while basis.shape[1] >= 2:
        v = basis[:, 0]
        w = tt_partner(model, v)
        w_in = basis @ (basis.T @ w)
        if np.linalg.norm(w - w_in) > tolerance * np.linalg.norm(v):
            break
        w = w_in - v * (v @ w_in)
        w /= np.linalg.norm(w)
        pairs += [v, w]
        basis = _complement(basis, np.column_stack([v, w]))
    return pairs, basis


def _classify_group(
    model: PlanetaryModel, operators: dict[str, np.ndarray], basis: np.ndarray, tolerance: float
) -> tuple[list[ModeType], list[np.ndarray]]:
    types: list[ModeType] = []
    vectors: list[np.ndarray] = []
    rest = basis
    for name in ("rotational-axial", "translational-tilting", "planet"):
        if rest.shape[1] == 0:
            break
        found = rest @ _null_space(operators[name] @ rest, tolerance)
        if name == "translational-tilting":
            pairs, _ = _tt_pairs(model, found, tolerance)
            found = np.column_stack(pairs) if pairs else np.zeros((basis.shape[0], 0))
        elif name == "planet":
            keep = [
                j for j in range(found.shape[1]) if _planet_rank_one(model, found[:, j], tolerance)
            ]
            found = found[:, keep]
        types += [name] * found.shape[1]  # type: ignore[list-item]
        vectors += list(found.T)
        rest = _complement(rest, found)
    types += ["unclassified"] * rest.shape[1]
    vectors += list(rest.T)
    return types, vectors


def frequency_groups(frequencies: np.ndarray, tolerance: float) -> list[np.ndarray]:
    """Index groups of (ascending) frequencies that agree within the relative ``tolerance``."""
    groups: list[list[int]] = []
    for k, f in enumerate(frequencies):
        if groups and abs(f - frequencies[groups[-1][-1]]) <= tolerance * max(f, 1e-300):
            groups[-1].append(k)
        else:
            groups.append([k])
    return [np.array(g) for g in groups]


def classify_modes(
    model: PlanetaryModel,
    solution: ModalSolution,
    tolerance: float = CLASSIFICATION_TOLERANCE,
    degeneracy_tolerance: float = DEGENERACY_TOLERANCE,
) -> ClassifiedModes:
    """Type, multiplicity and re-based shapes of every mode (see module docstring)."""
    weight = np.sqrt(body_mass_diagonal(model))
    weighted = solution.shapes * weight[:, None]
    operators = property_operators(model)
    n = weighted.shape[1]
    types: list[ModeType] = [None] * n  # type: ignore[list-item]
    multiplicity = np.zeros(n, dtype=int)
    group_of = np.zeros(n, dtype=int)
    shapes = np.empty_like(weighted)
    for g, idx in enumerate(frequency_groups(solution.frequencies_Hz, degeneracy_tolerance)):
        multiplicity[idx] = idx.size
        group_of[idx] = g
        if solution.rigid[idx[0]]:
            group_types: list[ModeType] = ["rigid-body"] * idx.size
            vectors = list(weighted[:, idx].T)
        else:
            group_types, vectors = _classify_group(model, operators, weighted[:, idx], tolerance)
        for k, t, v in zip(idx, group_types, vectors):
            types[k] = t
            shapes[:, k] = v / weight
    return ClassifiedModes(
        types=tuple(types), multiplicity=multiplicity, group=group_of, shapes=shapes
    )


def count_types(types: tuple[ModeType, ...] | list[ModeType]) -> dict[str, int]:
    """Number of modes of each type (all five types listed)."""
    names = ("rotational-axial", "translational-tilting", "planet", "unclassified", "rigid-body")
    return {name: sum(1 for t in types if t == name) for name in names}


def group_signatures(
    model: PlanetaryModel, frequencies: np.ndarray, shapes: np.ndarray, tolerance: float
) -> list[list[list[float]]]:
    """Tracking signature of every frequency group (see
    :mod:`gearvib.solver.vibration.mode_tracking`)."""
    weighted = shapes * np.sqrt(body_mass_diagonal(model))[:, None]
    out = []
    for members in frequency_groups(frequencies, tolerance):
        part = weighted[:, members]
        if np.iscomplexobj(part):
            part = np.hstack([part.real, part.imag])
        out.append(signature(part).tolist())
    return out
