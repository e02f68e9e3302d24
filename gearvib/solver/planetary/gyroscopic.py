"""Speed-dependent modes with carrier speed Ω_c ≠ 0: the quadratic eigenproblem of Eq. (5.15).

M ÿ + Ω_c G ẏ + (K − Ω_c² C) y = 0 with G of Eqs. (5.19)–(5.20) and C of Eqs. (5.21)–(5.22), both
using the speed ratios R_b = Ω_b/Ω_c of the absolute body speeds. With the ring fixed
Ω_s = Ω_c (1 + r_r/r_s) and Ω_p = Ω_c (1 − r_r/r_p); with the sun fixed Ω_r = Ω_c (1 + r_s/r_r)
and Ω_p = Ω_c (1 + r_s/r_p) (base-radius ratios equal tooth-count ratios). This goes beyond the
dissertation, which sets Ω_c = 0 (Section 5.3.1).

Solved in first-order form; modes are the eigenvalues s with Im s > 0, frequency Im s / 2π, shape
the complex displacement part scaled to q^H M q = 1 with its largest component real. Types are
the properties of :mod:`gearvib.solver.planetary.mode_classification` tested on each complex shape:
the rotational-axial, planet and first-harmonic translational-tilting conditions stay linear, while
the degenerate translational-tilting pairs split into forward and backward whirl.
"""

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.linalg as sl

from gearvib.solver.planetary.mass import body_mass_diagonal
from gearvib.solver.planetary.mode_classification import (
    CLASSIFICATION_TOLERANCE,
    DEGENERACY_TOLERANCE,
    ModeType,
    frequency_groups,
    property_operators,
)
from gearvib.solver.planetary.model import PlanetaryModel
from gearvib.solver.planetary.stiffness import stiffness_matrix

FixedMember = Literal["ring", "sun"]


@dataclass(frozen=True)
class GyroscopicModes:
    """Frequencies (Hz, ascending), complex mass-normalised shapes (columns), types,
    multiplicities, the largest Re s (1/s) and whether the set is stable (no Re s above 1e-7
    |s|)."""

    frequencies_Hz: np.ndarray
    shapes: np.ndarray
    types: tuple[ModeType, ...]
    multiplicity: np.ndarray
    group: np.ndarray
    max_growth_rate_per_s: float
    stable: bool


def speed_ratios(model: PlanetaryModel, fixed: FixedMember) -> np.ndarray:
    """R_b = Ω_b / Ω_c for every body (sun, ring, carrier, planets)."""
    rs, rr, rp = model.sun_base_radius_m, model.ring_base_radius_m, model.planet_base_radius_m
    if fixed == "ring":
        sun, ring, planet = 1 + rr / rs, 0.0, 1 - rr / rp
    else:
        sun, ring, planet = 0.0, 1 + rs / rr, 1 + rs / rp
    return np.array([sun, ring, 1.0] + [planet] * model.planet_count)


def gyroscopic_matrices(model: PlanetaryModel, fixed: FixedMember) -> tuple[np.ndarray, np.ndarray]:
    """G (Eqs. 5.19–5.20) and C (Eqs. 5.21–5.22)."""
    n = model.dof_count
    g = np.zeros((n, n))
    c = np.zeros(n)
    for b, (body, ratio) in enumerate(zip(model.bodies, speed_ratios(model, fixed))):
        o = 6 * b
        spin = ratio * (2 * body.j_tilt - body.j_polar)
        g[o, o + 1], g[o + 1, o] = -spin, spin
        g[o + 3, o + 4], g[o + 4, o + 3] = -2 * body.mass, 2 * body.mass
        c[o : o + 6] = [body.j_tilt * ratio**2, body.j_tilt * ratio**2, 0, body.mass, body.mass, 0]
    return g, np.diag(c)


def _type_of(operators: dict[str, np.ndarray], weighted: np.ndarray, tolerance: float) -> ModeType:
    norm = np.linalg.norm(weighted)
    for name in ("rotational-axial", "translational-tilting", "planet"):
        if np.linalg.norm(operators[name] @ weighted) <= tolerance * norm:
            return name  # type: ignore[return-value]
    return "unclassified"


def gyroscopic_modes(
    model: PlanetaryModel,
    carrier_speed_rad_s: float,
    fixed: FixedMember = "ring",
    tolerance: float = CLASSIFICATION_TOLERANCE,
    degeneracy_tolerance: float = DEGENERACY_TOLERANCE,
) -> GyroscopicModes:
    """Modes of Eq. (5.15) at carrier speed Ω_c (rad/s)."""
    n = model.dof_count
    mass = body_mass_diagonal(model)
    g, c = gyroscopic_matrices(model, fixed)
    stiff = stiffness_matrix(model) - carrier_speed_rad_s**2 * c
    state = np.block(
        [
            [np.zeros((n, n)), np.eye(n)],
            [-stiff / mass[:, None], -carrier_speed_rad_s * g / mass[:, None]],
        ]
    )
    s, vectors = sl.eig(state)
    scale = np.abs(s).max(initial=1.0)
    upper = np.flatnonzero(s.imag > 1e-9 * scale)
    order = upper[np.argsort(s[upper].imag)][:n]
    shapes = vectors[:n, order]
    peak = shapes[np.argmax(np.abs(shapes) * np.sqrt(mass)[:, None], axis=0), np.arange(order.size)]
    shapes = shapes * (np.abs(peak) / peak)[None, :]
    shapes /= np.sqrt(np.einsum("ij,i,ij->j", shapes.conj(), mass, shapes).real)[None, :]
    frequencies = s[order].imag / (2 * np.pi)
    operators = property_operators(model)
    weighted = shapes * np.sqrt(mass)[:, None]
    types = tuple(_type_of(operators, weighted[:, k], tolerance) for k in range(order.size))
    group = np.zeros(order.size, dtype=int)
    for index, members in enumerate(frequency_groups(frequencies, degeneracy_tolerance)):
        group[members] = index
    return GyroscopicModes(
        frequencies_Hz=frequencies,
        shapes=shapes,
        types=types,
        multiplicity=np.bincount(group)[group],
        group=group,
        max_growth_rate_per_s=float(s.real.max()),
        stable=bool(s.real.max() <= 1e-7 * scale),
    )
