"""The planetary set of Section 5.2 in SI units: bodies, meshes, bearings and planet geometry.

Bodies are numbered sun 0, ring 1, carrier 2, planets 3 … p+2; each has the six coordinates
(φ, θ, β, x, y, z) of Eq. (5.16), so coordinate ``6 b + k`` is DOF ``k`` of body ``b``.
Central members use the basis {E}; planet i uses {E^i}, which is {E} turned by the planet angle
α_i about E3 so that E1^i lies along the line of action of the i-th sun-planet mesh.

Carrier radius. The sun-planet line of action is tangent to both base circles, so in {E^i} the
planet centre sits at (R tan Φ_sp, −R, e_p) with R = r_s + r_p (base radii; the D_12, D_13 of
Eqs. 5.7–5.8), and the centre distance (carrier radius) is a = (r_s + r_p) / cos Φ_sp. The ring
side gives a = (r_r − r_p) / cos Φ_rp; the two must agree (checked by the analysis).
"""

from dataclasses import dataclass, field
from math import cos, pi, radians, sin, tan

import numpy as np

from gearvib.schemas.planetary import PlanetaryBody, PlanetaryDesign, PlanetaryMesh
from gearvib.solver.planetary.assembly import design_planet_angles
from gearvib.solver.planetary.geometry import external_centre_distance_m

BODY_NAMES_CENTRAL = ("sun", "ring", "carrier")
DOF_NAMES = ("phi", "theta", "beta", "x", "y", "z")
SUN, RING, CARRIER = 0, 1, 2
MM = 1e-3


@dataclass(frozen=True)
class BearingSI:
    """One bearing: axial position a (m) and its stiffnesses (N/m, N·m/rad)."""

    position_m: float
    k_radial: float
    k_axial: float
    kappa_tilt: float
    kappa_rotation: float


@dataclass(frozen=True)
class BodySI:
    """Mass m (kg), inertias J^x = J^y and J^z (kg·m²), mass-centre position e (m), bearings."""

    name: str
    mass: float
    j_tilt: float
    j_polar: float
    center_of_mass_m: float
    bearings: tuple[BearingSI, ...]


@dataclass(frozen=True)
class MeshSI:
    """One mesh: stiffness k (N/m), tilting stiffness κ (N·m/rad), centre of stiffness c (m),
    base helix angle ψ and transverse operating pressure angle Φ (rad)."""

    k: float
    kappa: float
    center_m: float
    helix_rad: float
    pressure_rad: float


@dataclass(frozen=True)
class PlanetaryModel:
    """Everything the matrices of Eqs. (5.15)–(5.24) need, in SI units.

    ``planet_angles_rad`` are the α_i of the text (first planet at 0); ``sun_meshes`` and
    ``ring_meshes`` hold one mesh per planet so that mistuned sets are expressible.
    """

    sun_base_radius_m: float
    ring_base_radius_m: float
    planet_base_radius_m: float
    sun_pressure_rad: float
    planet_angles_rad: np.ndarray
    bodies: tuple[BodySI, ...]
    sun_meshes: tuple[MeshSI, ...]
    ring_meshes: tuple[MeshSI, ...]
    tuned: bool = field(default=True)

    @property
    def planet_count(self) -> int:
        return len(self.planet_angles_rad)

    @property
    def dof_count(self) -> int:
        return 6 * len(self.bodies)

    @property
    def planet_offset_m(self) -> float:
        """R = r_s + r_p: the planet centre is at (R tan Φ_sp, −R) in {E^i}."""
        return self.sun_base_radius_m + self.planet_base_radius_m

    @property
    def carrier_radius_m(self) -> float:
        """Centre distance a = (r_s + r_p) / cos Φ_sp, m."""
        return external_centre_distance_m(
            self.sun_base_radius_m, self.planet_base_radius_m, self.sun_pressure_rad
        )

    @property
    def planet_center_angle_offset_rad(self) -> float:
        """Angle of the planet centre in {E^i}: atan2(−R, R tan Φ_sp) = Φ_sp − π/2."""
        return self.sun_pressure_rad - pi / 2

    def equally_spaced(self, tolerance_rad: float = 1e-9) -> bool:
        p = self.planet_count
        expected = 2 * pi * np.arange(p) / p
        return p >= 3 and bool(np.all(np.abs(self.planet_angles_rad - expected) < tolerance_rad))


def _bearing(body: PlanetaryBody) -> tuple[BearingSI, ...]:
    return tuple(
        BearingSI(
            position_m=b.position_mm * MM,
            k_radial=b.k_radial_N_per_m,
            k_axial=b.k_axial_N_per_m,
            kappa_tilt=b.kappa_tilt_Nm_per_rad,
            kappa_rotation=b.kappa_rotation_Nm_per_rad,
        )
        for b in body.bearings
    )


def _body(name: str, body: PlanetaryBody, **override: float | None) -> BodySI:
    def pick(key: str) -> float:
        value = override.get(key)
        return float(value if value is not None else getattr(body, key))

    return BodySI(
        name=name,
        mass=pick("mass_kg"),
        j_tilt=pick("tilting_inertia_kg_m2"),
        j_polar=pick("rotational_inertia_kg_m2"),
        center_of_mass_m=body.center_of_mass_mm * MM,
        bearings=_bearing(body),
    )


def _mesh(mesh: PlanetaryMesh) -> MeshSI:
    return MeshSI(
        k=mesh.k_N_per_m,
        kappa=mesh.kappa_Nm_per_rad,
        center_m=mesh.center_of_stiffness_mm * MM,
        helix_rad=radians(mesh.base_helix_angle_deg),
        pressure_rad=radians(mesh.operating_pressure_angle_deg),
    )


def planet_angles_rad(design: PlanetaryDesign) -> np.ndarray:
    """The α_i (rad, first planet at 0) for the design's spacing (see ``design_planet_angles``)."""
    angles = design_planet_angles(design)
    return angles - angles[0]


def planetary_model(design: PlanetaryDesign) -> PlanetaryModel:
    """Convert a :class:`PlanetaryDesign` (mm, deg) to the SI model, applying planet overrides."""
    p = design.planet_count
    overrides = {o.planet: o for o in design.planet_overrides}
    planets = []
    sun_meshes = []
    ring_meshes = []
    for i in range(1, p + 1):
        o = overrides.get(i)
        planets.append(
            _body(
                f"planet-{i}",
                design.planet,
                mass_kg=o.mass_kg if o else None,
                tilting_inertia_kg_m2=o.tilting_inertia_kg_m2 if o else None,
                rotational_inertia_kg_m2=o.rotational_inertia_kg_m2 if o else None,
            )
        )
        sun_meshes.append(
            _mesh(o.sun_planet_mesh if o and o.sun_planet_mesh else design.sun_planet_mesh)
        )
        ring_meshes.append(
            _mesh(o.ring_planet_mesh if o and o.ring_planet_mesh else design.ring_planet_mesh)
        )
    central = (
        _body("sun", design.sun),
        _body("ring", design.ring),
        _body("carrier", design.carrier),
    )
    tuned = (
        len(set(sun_meshes)) <= 1
        and len(set(ring_meshes)) <= 1
        and len(set(_inertias(planets))) <= 1
    )
    return PlanetaryModel(
        sun_base_radius_m=design.sun.base_radius_mm * MM,
        ring_base_radius_m=design.ring.base_radius_mm * MM,
        planet_base_radius_m=design.planet.base_radius_mm * MM,
        sun_pressure_rad=radians(design.sun_planet_mesh.operating_pressure_angle_deg),
        planet_angles_rad=planet_angles_rad(design),
        bodies=central + tuple(planets),
        sun_meshes=tuple(sun_meshes),
        ring_meshes=tuple(ring_meshes),
        tuned=tuned,
    )


def _inertias(planets: list[BodySI]) -> list[tuple[float, float, float]]:
    return [(b.mass, b.j_tilt, b.j_polar) for b in planets]


def planet_center_in_frame(model: PlanetaryModel) -> tuple[float, float]:
    """Planet centre (P1, P2) in {E^i}, m."""
    r = model.planet_offset_m
    return r * tan(model.sun_pressure_rad), -r


def fixed_basis_motions(model: PlanetaryModel, shape: np.ndarray) -> np.ndarray:
    """Body motions (bodies × 6) of a mode shape in {E}: planet components turned back from
    {E^i} by their planet angles α_i."""
    out = shape.reshape(-1, 6).copy()
    for i, alpha in enumerate(model.planet_angles_rad):
        c, s = cos(alpha), sin(alpha)
        turn = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        out[3 + i, :3] = turn @ out[3 + i, :3]
        out[3 + i, 3:] = turn @ out[3 + i, 3:]
    return out
