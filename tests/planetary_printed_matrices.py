"""Test oracle: K of a tuned set assembled from the printed sub-matrices, Eqs. (5.28)-(5.50).

Transcribed with the readings of docs/readings.md#r5-7: Θ_s^(2,2) = k r_s² sin²ψ (5.33),
Υ_s^(5,6) = −k sinψ cosψ added (5.32), Υ_r^(3,2) for the printed "Υ_r^(2,3) = Υ_r^(3,1)" (5.38),
mesh terms of Ψ_h and the planet-bearing terms of Ψ_c^(3,3), Ψ_c^(6,6) summed over planets (5.35,
5.41, 5.47), e_c in D_11, D_15. Bearing distances are written through positions a:
−L^A − e = a_A − e, L^B − e = a_B − e. Indices below are the printed 1-based (row, column) pairs
over (φ, θ, β, x, y, z).
"""

from math import cos, sin, tan

import numpy as np

from gearvib.solver.planetary.mode_classification import ROTATION_R as R
from gearvib.solver.planetary.model import PlanetaryModel


def _fill(entries: dict[tuple[int, int], float], symmetric: bool) -> np.ndarray:
    m = np.zeros((6, 6))
    for (i, j), value in entries.items():
        m[i - 1, j - 1] = value
        if symmetric:
            m[j - 1, i - 1] = value
    return m


def _bearing_sums(bearings: tuple, e: float) -> dict[str, float]:
    out = {"k": 0.0, "kz": 0.0, "kt": 0.0, "kr": 0.0, "kD": 0.0, "kD2": 0.0}
    for b in bearings:
        d = b.position_m - e
        out["k"] += b.k_radial
        out["kz"] += b.k_axial
        out["kt"] += b.kappa_tilt
        out["kr"] += b.kappa_rotation
        out["kD"] += b.k_radial * d
        out["kD2"] += b.k_radial * d * d
    return out


def _ground_psi(bearings: tuple, e: float) -> np.ndarray:
    s = _bearing_sums(bearings, e)
    return _fill(
        {
            (1, 1): s["kD2"] + s["kt"],
            (2, 2): s["kD2"] + s["kt"],
            (1, 5): -s["kD"],
            (2, 4): s["kD"],
            (3, 3): s["kr"],
            (4, 4): s["k"],
            (5, 5): s["k"],
            (6, 6): s["kz"],
        },
        True,
    )


def _sun(m: PlanetaryModel) -> dict[str, np.ndarray]:
    mesh = m.sun_meshes[0]
    k, kap, c = mesh.k, mesh.kappa, mesh.center_m
    sp, cp, t = sin(mesh.helix_rad), cos(mesh.helix_rad), tan(mesh.pressure_rad)
    rs, rp = m.sun_base_radius_m, m.planet_base_radius_m
    es, ep = m.bodies[0].center_of_mass_m, m.bodies[3].center_of_mass_m
    d1 = (es - c) * cp - rs * sp * t
    d2 = (ep - c) * cp + rp * sp * t
    return {
        "U": _fill(
            {
                (1, 3): k * rs * d1 * cp,
                (2, 3): k * rs**2 * sp * cp,
                (3, 5): k * rs * cp**2,
                (1, 6): -k * d1 * sp,
                (2, 6): -k * rs * sp**2,
                (5, 6): -k * sp * cp,
            },
            True,
        ),
        "T": _fill(
            {
                (1, 1): kap + k * d1**2,
                (1, 2): k * d1 * rs * sp,
                (2, 2): k * rs**2 * sp**2,
                (5, 5): k * cp**2,
                (1, 5): k * d1 * cp,
                (2, 5): k * rs * sp * cp,
            },
            True,
        ),
        "X": _fill(
            {
                (1, 1): 2 * k * d1 * rs * sp,
                (1, 2): k * (rs**2 * sp**2 - d1**2) - kap,
                (1, 4): k * cp * d1,
                (1, 5): k * rs * cp * sp,
                (2, 2): -2 * k * d1 * rs * sp,
                (2, 4): k * rs * cp * sp,
                (2, 5): -k * cp * d1,
                (4, 5): k * cp**2,
            },
            True,
        ),
        "P": _fill({(3, 3): k * rs**2 * cp**2, (3, 6): -k * rs * cp * sp, (6, 6): k * sp**2}, True),
        "L": _fill(
            {
                (1, 1): k * d1 * rp * sp,
                (1, 2): k * d1 * d2 + kap,
                (1, 3): k * d1 * rp * cp,
                (1, 4): -k * d1 * cp,
                (1, 6): k * d1 * sp,
                (2, 1): k * rs * rp * sp**2,
                (2, 2): k * rs * sp * d2,
                (2, 3): k * rs * rp * sp * cp,
                (2, 4): -k * rs * sp * cp,
                (2, 6): k * rs * sp**2,
                (5, 1): k * rp * cp * sp,
                (5, 2): k * cp * d2,
                (5, 3): k * rp * cp**2,
                (5, 4): -k * cp**2,
                (5, 6): k * sp * cp,
            },
            False,
        ),
        "G": _fill(
            {
                (3, 1): k * rs * rp * cp * sp,
                (3, 2): k * rs * cp * d2,
                (3, 3): k * rp * rs * cp**2,
                (3, 4): -k * rs * cp**2,
                (3, 6): k * rs * cp * sp,
                (6, 1): -k * rp * sp**2,
                (6, 2): -k * sp * d2,
                (6, 3): -k * rp * sp * cp,
                (6, 4): k * sp * cp,
                (6, 6): -k * sp**2,
            },
            False,
        ),
    }


def _ring_d(m: PlanetaryModel) -> dict[str, float]:
    mesh = m.ring_meshes[0]
    sp, cp, t = sin(mesh.helix_rad), cos(mesh.helix_rad), tan(mesh.pressure_rad)
    big = m.sun_meshes[0].pressure_rad + mesh.pressure_rad
    sS, cS = sin(big), cos(big)
    rr, rp, c = m.ring_base_radius_m, m.planet_base_radius_m, mesh.center_m
    er, ep = m.bodies[1].center_of_mass_m, m.bodies[3].center_of_mass_m
    return {
        "D3": cS * ((er - c) * cp - rr * sp * t) + rr * sp * sS,
        "D4": sS * ((er - c) * cp - rr * sp * t) - rr * sp * cS,
        "D5": -cp * sS,
        "D6": cp * cS,
        "D7": sS * ((c - ep) * cp + rp * t * sp) + rp * sp * cS,
        "D8": cS * ((ep - c) * cp - rp * t * sp) + rp * sp * sS,
        "D9": -cS,
        "D10": -sS,
    }


def _ring(m: PlanetaryModel) -> dict[str, np.ndarray]:
    mesh = m.ring_meshes[0]
    k, kap = mesh.k, mesh.kappa
    sp, cp = sin(mesh.helix_rad), cos(mesh.helix_rad)
    rr, rp = m.ring_base_radius_m, m.planet_base_radius_m
    d = _ring_d(m)
    d3, d4, d5, d6, d7, d8, d9, d10 = (d[f"D{n}"] for n in range(3, 11))
    return {
        "U": _fill(
            {
                (1, 3): k * rr * d3 * cp,
                (1, 6): k * d3 * sp,
                (2, 3): k * rr * d4 * cp,
                (2, 6): k * d4 * sp,
                (3, 4): k * rr * d5 * cp,
                (3, 5): k * rr * d6 * cp,
                (4, 6): k * d5 * sp,
                (5, 6): k * d6 * sp,
            },
            True,
        ),
        "T": _fill(
            {
                (1, 1): kap * d9**2 + k * d3**2,
                (1, 2): kap * d9 * d10 + k * d3 * d4,
                (1, 4): k * d3 * d5,
                (1, 5): k * d3 * d6,
                (2, 2): kap * d10**2 + k * d4**2,
                (2, 4): k * d4 * d5,
                (2, 5): k * d4 * d6,
                (4, 4): k * d5**2,
                (4, 5): k * d5 * d6,
                (5, 5): k * d6**2,
            },
            True,
        ),
        "X": _fill(
            {
                (1, 1): 2 * kap * d9 * d10 + 2 * k * d3 * d4,
                (1, 2): k * (d4**2 - d3**2) + kap * (d10**2 - d9**2),
                (1, 4): k * (d3 * d6 + d4 * d5),
                (1, 5): k * (d4 * d6 - d3 * d5),
                (2, 2): -2 * kap * d9 * d10 - 2 * k * d3 * d4,
                (2, 4): k * (d4 * d6 - d3 * d5),
                (4, 4): 2 * k * d5 * d6,
                (2, 5): -k * (d3 * d6 + d4 * d5),
                (4, 5): k * (d6**2 - d5**2),
                (5, 5): -2 * k * d5 * d6,
            },
            True,
        ),
        "P": _fill({(3, 3): k * rr**2 * cp**2, (3, 6): k * rr * cp * sp, (6, 6): k * sp**2}, True),
        "L": _fill(
            {
                (1, 1): k * d3 * d7 - kap * d9 * d10,
                (1, 2): k * d3 * d8 + kap * d9**2,
                (1, 4): -k * d3 * d6,
                (1, 5): k * d3 * d5,
                (1, 6): -k * d3 * sp,
                (1, 3): -k * rp * d3 * cp,
                (2, 3): -k * rp * d4 * cp,
                (2, 1): k * d4 * d7 - kap * d10**2,
                (2, 2): k * d4 * d8 + kap * d9 * d10,
                (2, 4): -k * d4 * d6,
                (2, 5): k * d4 * d5,
                (2, 6): -k * sp * d4,
                (4, 1): k * d5 * d7,
                (4, 2): k * d5 * d8,
                (4, 3): -k * d5 * rp * cp,
                (4, 4): -k * d5 * d6,
                (4, 5): k * d5**2,
                (4, 6): -k * d5 * sp,
                (5, 1): k * d6 * d7,
                (5, 2): k * d6 * d8,
                (5, 3): -k * rp * d6 * cp,
                (5, 4): -k * d6**2,
                (5, 5): k * d5 * d6,
                (5, 6): -k * sp * d6,
            },
            False,
        ),
        "G": _fill(
            {
                (3, 1): k * rr * cp * d7,
                (3, 2): k * rr * cp * d8,
                (3, 3): -k * rr * rp * cp**2,
                (3, 4): -k * rr * d6 * cp,
                (3, 5): k * rr * d5 * cp,
                (3, 6): -k * rr * sp * cp,
                (6, 1): k * sp * d7,
                (6, 2): k * sp * d8,
                (6, 3): -k * rp * sp * cp,
                (6, 4): -k * sp * d6,
                (6, 5): k * sp * d5,
                (6, 6): -k * sp**2,
            },
            False,
        ),
    }


def _planet_bearing_d(m: PlanetaryModel) -> dict[str, float]:
    planet, carrier = m.bodies[3], m.bodies[2]
    a = [b.position_m for b in planet.bearings]
    ka = [b.k_radial for b in planet.bearings]
    return {
        "kA": ka[0],
        "kB": ka[1] if len(ka) > 1 else 0.0,
        "D11": a[0] - carrier.center_of_mass_m,
        "D15": (a[1] if len(a) > 1 else 0.0) - carrier.center_of_mass_m,
        "D14": a[0] - planet.center_of_mass_m,
        "D16": (a[1] if len(a) > 1 else 0.0) - planet.center_of_mass_m,
        "D12": -tan(m.sun_pressure_rad) * m.planet_offset_m,
        "D13": m.planet_offset_m,
        "kz": sum(b.k_axial for b in planet.bearings),
        "kt": sum(b.kappa_tilt for b in planet.bearings),
        "kr": sum(b.kappa_rotation for b in planet.bearings),
    }


def _carrier(m: PlanetaryModel) -> dict[str, np.ndarray]:
    d = _planet_bearing_d(m)
    ka, kb, kz, kt, kr = d["kA"], d["kB"], d["kz"], d["kt"], d["kr"]
    d11, d12, d13, d14, d15, d16 = (d[f"D{n}"] for n in range(11, 17))
    return {
        "U": _fill(
            {
                (1, 3): -d13 * (ka * d11 + kb * d15),
                (1, 6): -d12 * kz,
                (2, 3): d12 * (ka * d11 + kb * d15),
                (2, 6): -d13 * kz,
                (3, 4): d12 * (ka + kb),
                (3, 5): d13 * (ka + kb),
            },
            True,
        ),
        "T": _fill(
            {
                (1, 1): ka * d11**2 + kb * d15**2 + d12**2 * kz + kt,
                (1, 2): d12 * d13 * kz,
                (1, 5): -ka * d11 - kb * d15,
                (2, 2): ka * d11**2 + kb * d15**2 + d13**2 * kz + kt,
                (2, 4): ka * d11 + kb * d15,
                (4, 4): ka + kb,
                (5, 5): ka + kb,
            },
            True,
        ),
        "X": _fill(
            {
                (1, 1): 2 * d12 * d13 * kz,
                (2, 2): -2 * d12 * d13 * kz,
                (1, 2): (d13**2 - d12**2) * kz,
            },
            True,
        ),
        "P": _fill({(3, 3): kr + (d13**2 + d12**2) * (ka + kb), (6, 6): kz}, True),
        "L": _fill(
            {
                (1, 2): ka * d11 * d14 + kb * d15 * d16 + kt,
                (2, 1): -ka * d11 * d14 - kb * d15 * d16 - kt,
                (4, 1): -ka * d14 - kb * d16,
                (4, 5): ka + kb,
                (5, 2): -ka * d14 - kb * d16,
                (5, 4): -ka - kb,
                (1, 4): ka * d11 + kb * d15,
                (2, 5): ka * d11 + kb * d15,
                (1, 6): d12 * kz,
                (2, 6): d13 * kz,
            },
            False,
        ),
        "G": _fill(
            {
                (3, 1): -d12 * (ka * d14 + kb * d16),
                (3, 2): -d13 * (ka * d14 + kb * d16),
                (3, 3): -kr,
                (3, 4): -d13 * (ka + kb),
                (3, 5): d12 * (ka + kb),
                (6, 6): -kz,
            },
            False,
        ),
    }


def _planet_block(m: PlanetaryModel) -> np.ndarray:
    """K_i of Eq. (5.50)."""
    s, r = m.sun_meshes[0], m.ring_meshes[0]
    k1, kap1, k2, kap2 = s.k, s.kappa, r.k, r.kappa
    s1, c1 = sin(s.helix_rad), cos(s.helix_rad)
    s2 = sin(r.helix_rad)
    rp = m.planet_base_radius_m
    d2 = (m.bodies[3].center_of_mass_m - s.center_m) * c1 + rp * s1 * tan(s.pressure_rad)
    d = _ring_d(m)
    d5, d6, d7, d8, d9, d10 = (d[f"D{n}"] for n in range(5, 11))
    c2 = cos(r.helix_rad)
    b = _planet_bearing_d(m)
    ka, kb, d14, d16 = b["kA"], b["kB"], b["D14"], b["D16"]
    kb2 = ka * d14**2 + kb * d16**2 + b["kt"]
    kbd = ka * d14 + kb * d16
    return _fill(
        {
            (1, 1): k1 * rp**2 * s1**2 + k2 * d7**2 + kap2 * d10**2 + kb2,
            (1, 2): k1 * d2 * rp * s1 + k2 * d7 * d8 - kap2 * d9 * d10,
            (1, 3): k1 * rp * s1 * rp * c1 - k2 * d7 * rp * c2,
            (1, 5): k2 * d7 * d5 - kbd,
            (1, 4): -k1 * rp * s1 * c1 - k2 * d7 * d6,
            (1, 6): k1 * rp * s1**2 - k2 * d7 * s2,
            (2, 2): k1 * d2**2 + k2 * d8**2 + kap1 + kap2 * d9**2 + kb2,
            (2, 3): k1 * d2 * rp * c1 - k2 * d8 * rp * c2,
            (2, 4): -k1 * d2 * c1 - k2 * d8 * d6 + kbd,
            (2, 5): k2 * d5 * d8,
            (2, 6): k1 * d2 * s1 - k2 * d8 * s2,
            (3, 3): (k1 * c1**2 + k2 * c2**2) * rp**2 + b["kr"],
            (3, 4): k2 * d6 * rp * c2 - k1 * c1 * rp * c1,
            (3, 5): -k2 * d5 * rp * c2,
            (3, 6): (k1 * s1 * c1 + k2 * s2 * c2) * rp,
            (4, 4): k1 * c1**2 + k2 * d6**2 + ka + kb,
            (4, 5): -k2 * d5 * d6,
            (4, 6): -(k1 * c1 * s1 - k2 * d6 * s2),
            (5, 5): k2 * d5**2 + ka + kb,
            (5, 6): -k2 * d5 * s2,
            (6, 6): k1 * s1**2 + k2 * s2**2 + b["kz"],
        },
        True,
    )


def printed_stiffness(m: PlanetaryModel) -> np.ndarray:
    """K of Eq. (5.18) from Eqs. (5.28), (5.31) and the printed sub-matrices (tuned sets)."""
    n = m.dof_count
    k = np.zeros((n, n))
    parts = (_sun(m), _ring(m), _carrier(m))
    for h, part in enumerate(parts):
        block = _ground_psi(m.bodies[h].bearings, m.bodies[h].center_of_mass_m)
        for i, a in enumerate(m.planet_angles_rad):
            sa, ca = sin(a), cos(a)
            block = block + (
                part["U"] * sa
                + R @ part["U"] @ R.T * ca
                + part["T"] * sa**2
                + R @ part["T"] @ R.T * ca**2
                + part["X"] * sa * ca
                + part["P"]
            )
            coupling = part["L"] * sa + R @ part["L"] * ca + part["G"]
            k[6 * h : 6 * h + 6, 18 + 6 * i : 24 + 6 * i] = coupling
            k[18 + 6 * i : 24 + 6 * i, 6 * h : 6 * h + 6] = coupling.T
        k[6 * h : 6 * h + 6, 6 * h : 6 * h + 6] = block
    planet = _planet_block(m)
    for i in range(m.planet_count):
        k[18 + 6 * i : 24 + 6 * i, 18 + 6 * i : 24 + 6 * i] = planet
    return k
