"""Stiffness matrix K of the planetary set from the potential energy, Eq. (5.1).

Every spring deflection is a row vector r over the generalized coordinates q (Eq. 5.16), so the
spring's energy is ½ k (r·q)² and K = Σ k rᵀr. Deflections:

* bearings, Eqs. (5.5)–(5.10): relative displacement of the bearing point on the body and on
  ground (sun, ring, carrier) or on the carrier (planets, as Eqs. 5.7–5.8 say,
  docs/readings.md#r5-4; e_c for the carrier mass centre, docs/readings.md#r5-6). Bearings are
  given by their axial position a from the datum, which avoids the L^A sign ambiguity of
  Eqs. (5.5)–(5.6) (docs/readings.md#r5-2);
* sun-planet mesh, Eqs. (5.11) and (5.13);
* ring-planet mesh, Eqs. (5.12) and (5.14), with the corrections to Eq. (5.12) of
  docs/readings.md#r5-5: the outer cos ψ multiplies only the translation/offset brackets, the sign
  of the cos α_i offset bracket is reversed, and the term + r_r β_r cos ψ is added.
"""

from dataclasses import dataclass
from math import cos, sin, tan

import numpy as np

from gearvib.solver.planetary.model import (
    BODY_NAMES_CENTRAL,
    CARRIER,
    RING,
    SUN,
    BearingSI,
    PlanetaryModel,
    planet_center_in_frame,
)

PHI, THETA, BETA, X, Y, Z = range(6)


@dataclass(frozen=True)
class Springs:
    """All springs of the set: row ``m`` of ``rows`` is the deflection row vector of spring ``m``
    (m or rad per unit q), ``stiffness[m]`` its stiffness (N/m or N·m/rad) and ``element[m]`` the
    mesh or bearing it belongs to (e.g. ``sun-planet-2``, ``carrier-bearing-B``)."""

    rows: np.ndarray
    stiffness: np.ndarray
    element: tuple[str, ...]

    def matrix(self) -> np.ndarray:
        """K = Σ k rᵀ r, N/m, N/rad, N·m/rad blocks as the coordinates dictate."""
        return self.rows.T @ (self.stiffness[:, None] * self.rows)

    def deflections(self, q: np.ndarray) -> np.ndarray:
        """Deflection of every spring for coordinates q (columns of q are separate vectors)."""
        return self.rows @ q


def _frame(alpha: float) -> np.ndarray:
    """Components in {E^i} of a vector given in {E}: rows are E1^i, E2^i, E3^i."""
    c, s = cos(alpha), sin(alpha)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def _body_rows(n: int, body: int) -> tuple[np.ndarray, np.ndarray]:
    """Rows giving (φ, θ, β) and (x, y, z) of ``body`` in its own basis."""
    rot = np.zeros((3, n))
    trans = np.zeros((3, n))
    rot[:, 6 * body : 6 * body + 3] = np.eye(3)
    trans[:, 6 * body + 3 : 6 * body + 6] = np.eye(3)
    return rot, trans


def _point_rows(
    n: int, body: int, frame: np.ndarray, point: np.ndarray, reference: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Rotation and displacement of a body-fixed point, in the basis the point is given in.

    ``frame`` turns the body's coordinate components into that basis; ``reference`` is the body's
    coordinate origin (its mass centre) in the same basis. Displacement = t + ω × (point − ref).
    """
    rot, trans = _body_rows(n, body)
    rot = frame @ rot
    trans = frame @ trans
    arm = point - reference
    cross = np.array([[0.0, arm[2], -arm[1]], [-arm[2], 0.0, arm[0]], [arm[1], -arm[0], 0.0]])
    return rot, trans + cross @ rot


def _bearing_springs(
    bearing: BearingSI, rot: np.ndarray, trans: np.ndarray
) -> list[tuple[np.ndarray, float]]:
    k = (bearing.k_radial, bearing.k_radial, bearing.k_axial)
    kappa = (bearing.kappa_tilt, bearing.kappa_tilt, bearing.kappa_rotation)
    return [(trans[m], k[m]) for m in range(3)] + [(rot[m], kappa[m]) for m in range(3)]


def _central_bearings(model: PlanetaryModel) -> list[tuple[np.ndarray, float, str]]:
    """Eqs. (5.5), (5.6), (5.9): sun, ring and carrier bearings to ground."""
    n = model.dof_count
    out = []
    for h in (SUN, RING, CARRIER):
        body = model.bodies[h]
        reference = np.array([0.0, 0.0, body.center_of_mass_m])
        for label, bearing in zip("AB", body.bearings):
            point = np.array([0.0, 0.0, bearing.position_m])
            rot, trans = _point_rows(n, h, np.eye(3), point, reference)
            for row, k in _bearing_springs(bearing, rot, trans):
                out.append((row, k, f"{BODY_NAMES_CENTRAL[h]}-bearing-{label}"))
    return out


def _planet_bearings(model: PlanetaryModel, i: int) -> list[tuple[np.ndarray, float, str]]:
    """Eqs. (5.7), (5.8), (5.10): planet i to carrier, in {E^i}."""
    n = model.dof_count
    b = 3 + i
    planet = model.bodies[b]
    carrier = model.bodies[CARRIER]
    p1, p2 = planet_center_in_frame(model)
    frame = _frame(float(model.planet_angles_rad[i]))
    out = []
    for label, bearing in zip("AB", planet.bearings):
        point = np.array([p1, p2, bearing.position_m])
        rot_p, trans_p = _point_rows(
            n, b, np.eye(3), point, np.array([p1, p2, planet.center_of_mass_m])
        )
        rot_c, trans_c = _point_rows(
            n, CARRIER, frame, point, np.array([0.0, 0.0, carrier.center_of_mass_m])
        )
        for row, k in _bearing_springs(bearing, rot_p - rot_c, trans_p - trans_c):
            out.append((row, k, f"{planet.name}-bearing-{label}"))
    return out


def _sun_mesh(model: PlanetaryModel, i: int) -> tuple[np.ndarray, np.ndarray]:
    """δ_j of Eq. (5.11) and γ_j of Eq. (5.13) for the sun-planet mesh of planet i."""
    n = model.dof_count
    mesh = model.sun_meshes[i]
    a = float(model.planet_angles_rad[i])
    sa, ca = sin(a), cos(a)
    sp, cp, tp = sin(mesh.helix_rad), cos(mesh.helix_rad), tan(mesh.pressure_rad)
    rs, rp = model.sun_base_radius_m, model.planet_base_radius_m
    es = model.bodies[SUN].center_of_mass_m - mesh.center_m
    ep = model.bodies[3 + i].center_of_mass_m - mesh.center_m
    s, q = 6 * SUN, 6 * (3 + i)
    delta = np.zeros(n)
    delta[s + PHI] = sa * (cp * es - rs * sp * tp) + ca * rs * sp
    delta[s + THETA] = sa * rs * sp + ca * (-cp * es + rs * sp * tp)
    delta[s + BETA] = rs * cp
    delta[s + X] = ca * cp
    delta[s + Y] = sa * cp
    delta[s + Z] = -sp
    delta[q + PHI] = rp * sp
    delta[q + THETA] = cp * ep + rp * sp * tp
    delta[q + BETA] = rp * cp
    delta[q + X] = -cp
    delta[q + Z] = sp
    gamma = np.zeros(n)
    gamma[s + PHI] = sa
    gamma[s + THETA] = -ca
    gamma[q + THETA] = 1.0
    return delta, gamma


def _ring_mesh(model: PlanetaryModel, i: int) -> tuple[np.ndarray, np.ndarray]:
    """δ_j of Eq. (5.12) as read in docs/readings.md#r5-5 and γ_j of Eq. (5.14), ring-planet
    mesh i."""
    n = model.dof_count
    mesh = model.ring_meshes[i]
    a = float(model.planet_angles_rad[i])
    sa, ca = sin(a), cos(a)
    sp, cp, tr = sin(mesh.helix_rad), cos(mesh.helix_rad), tan(mesh.pressure_rad)
    big = model.sun_meshes[i].pressure_rad + mesh.pressure_rad
    sS, cS = sin(big), cos(big)
    rr, rp = model.ring_base_radius_m, model.planet_base_radius_m
    er = model.bodies[RING].center_of_mass_m - mesh.center_m
    ep = model.bodies[3 + i].center_of_mass_m - mesh.center_m
    r, q = 6 * RING, 6 * (3 + i)
    delta = np.zeros(n)
    # sin α group: r_r[(φ − θ tanΦ) sinS − (θ + φ tanΦ) cosS] sinψ + [(e−c)θ − x] sinS cosψ
    #              + [(e−c)φ + y] cosS cosψ
    # cos α group: −r_r[(θ + φ tanΦ) sinS + (φ − θ tanΦ) cosS] sinψ + [(e−c)φ + y] sinS cosψ
    #              + [(c−e)θ + x] cosS cosψ
    delta[r + PHI] = sa * (rr * sp * (sS - tr * cS) + cp * er * cS) + ca * (
        -rr * sp * (tr * sS + cS) + cp * er * sS
    )
    delta[r + THETA] = sa * (rr * sp * (-tr * sS - cS) + cp * er * sS) + ca * (
        -rr * sp * (sS - tr * cS) - cp * er * cS
    )
    delta[r + X] = -sa * cp * sS + ca * cp * cS
    delta[r + Y] = sa * cp * cS + ca * cp * sS
    delta[r + Z] = sp
    delta[r + BETA] = rr * cp
    delta[q + PHI] = rp * sp * (cS + tr * sS) - cp * ep * sS
    delta[q + THETA] = rp * sp * (-tr * cS + sS) + cp * ep * cS
    delta[q + BETA] = -rp * cp
    delta[q + X] = -cp * cS
    delta[q + Y] = -cp * sS
    delta[q + Z] = -sp
    gamma = np.zeros(n)
    gamma[r + PHI] = -sin(big + a)
    gamma[r + THETA] = cos(big + a)
    gamma[q + PHI] = sS
    gamma[q + THETA] = -cS
    return delta, gamma


def planetary_springs(model: PlanetaryModel) -> Springs:
    """Every spring of Eq. (5.1) as a deflection row vector."""
    entries = _central_bearings(model)
    for i in range(model.planet_count):
        for label, mesh, (delta, gamma) in (
            ("sun", model.sun_meshes[i], _sun_mesh(model, i)),
            ("ring", model.ring_meshes[i], _ring_mesh(model, i)),
        ):
            element = f"{label}-planet-{i + 1}"
            entries += [(delta, mesh.k, element), (gamma, mesh.kappa, element)]
        entries += _planet_bearings(model, i)
    rows = np.array([e[0] for e in entries])
    stiffness = np.array([e[1] for e in entries], dtype=float)
    return Springs(rows=rows, stiffness=stiffness, element=tuple(e[2] for e in entries))


def stiffness_matrix(model: PlanetaryModel) -> np.ndarray:
    """K of Eq. (5.18), assembled from the energy of Eq. (5.1)."""
    return planetary_springs(model).matrix()
