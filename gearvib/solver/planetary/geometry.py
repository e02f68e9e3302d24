"""Geometry of a planetary set (SI units): radii, module, tips, carrier and planet clearances.

The one place where the planetary set's geometry is derived from a design; every module that
needs a radius, a tip or a clearance calls it. A planetary design holds base radii r_s, r_p, r_r
and operating transverse pressure angles Φ_sp, Φ_rp. From them:

- operating pitch radii r_b / cos Φ of each member's mesh (the planet's from the sun mesh);
- the module m = 2 r_s / (Z_s cos Φ_sp) of the sun; the ring's own 2 r_r / (Z_r cos Φ_rp) gives
  its addendum (equal to m when the set is consistent);
- tip radii with an addendum of one module (sun, planet; the ring's tips point inwards) unless
  the planet's tip diameter is given;
- the carrier radius (centre distance) a = (r_s + r_p) / cos Φ_sp and the ring-side centre
  distance (r_r − r_p) / cos Φ_rp, which a consistent set makes equal (Section 5.2);
- the path of contact of each mesh on its line of action, measured from the pitch point, from
  the same tip-circle crossings as a gear pair (:func:`gearvib.solver.mesh.involute.tip_reach_m`);
- the tip clearance between neighbouring planets, 2 a sin(gap / 2) − d_a,planet.
"""

from dataclasses import dataclass
from math import cos, inf, pi, radians, sin, tan

import numpy as np
from numpy.typing import NDArray

from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.mesh.involute import tip_reach_m
from gearvib.solver.planetary.assembly import design_planet_angles

MM = 1e-3


def external_centre_distance_m(
    sun_base_radius_m: float, planet_base_radius_m: float, pressure_rad: float
) -> float:
    """Centre distance of the sun-planet (external) mesh, (r_s + r_p) / cos Φ_sp, m."""
    return (sun_base_radius_m + planet_base_radius_m) / cos(pressure_rad)


@dataclass(frozen=True)
class PlanetaryGeometry:
    """Derived geometry of a planetary set, SI (m, rad); see the module docstring."""

    sun_teeth: int
    planet_teeth: int
    ring_teeth: int
    sun_base_radius_m: float
    planet_base_radius_m: float
    ring_base_radius_m: float
    sun_planet_pressure_rad: float
    ring_planet_pressure_rad: float
    given_planet_tip_radius_m: float | None
    planet_angles_rad: NDArray[np.float64]

    @property
    def sun_pitch_radius_m(self) -> float:
        """Operating pitch radius of the sun, r_s / cos Φ_sp."""
        return self.sun_base_radius_m / cos(self.sun_planet_pressure_rad)

    @property
    def planet_pitch_radius_m(self) -> float:
        """Operating pitch radius of the planet in the sun mesh, r_p / cos Φ_sp."""
        return self.planet_base_radius_m / cos(self.sun_planet_pressure_rad)

    @property
    def ring_pitch_radius_m(self) -> float:
        """Operating pitch radius of the ring, r_r / cos Φ_rp."""
        return self.ring_base_radius_m / cos(self.ring_planet_pressure_rad)

    @property
    def module_m(self) -> float:
        """Module of the set from the sun, 2 r_s / (Z_s cos Φ_sp)."""
        return 2 * self.sun_pitch_radius_m / self.sun_teeth

    @property
    def sun_tip_radius_m(self) -> float:
        """Sun tip radius: pitch radius plus one module."""
        return self.sun_pitch_radius_m + self.module_m

    @property
    def planet_tip_radius_m(self) -> float:
        """Planet tip radius: the given one, else pitch radius plus one module."""
        if self.given_planet_tip_radius_m is not None:
            return self.given_planet_tip_radius_m
        return self.planet_pitch_radius_m + self.module_m

    @property
    def ring_tip_radius_m(self) -> float:
        """Ring tip radius (internal teeth): pitch radius less the ring's module."""
        return self.ring_pitch_radius_m - 2 * self.ring_pitch_radius_m / self.ring_teeth

    @property
    def carrier_radius_m(self) -> float:
        """Planet-centre radius a = (r_s + r_p) / cos Φ_sp."""
        return external_centre_distance_m(
            self.sun_base_radius_m, self.planet_base_radius_m, self.sun_planet_pressure_rad
        )

    @property
    def ring_side_centre_distance_m(self) -> float:
        """Centre distance from the ring mesh, (r_r − r_p) / cos Φ_rp."""
        return (self.ring_base_radius_m - self.planet_base_radius_m) / cos(
            self.ring_planet_pressure_rad
        )

    def sun_planet_path_of_contact_m(self) -> tuple[float, float]:
        """Start and end of contact on the sun-planet line of action, from the pitch point.

        The line is tangent to both base circles (external pair); contact lies between the tip
        circles' crossings and the two tangency points at −r_p tan Φ and r_s tan Φ.
        """
        phi = self.sun_planet_pressure_rad
        r_s, r_p = self.sun_base_radius_m, self.planet_base_radius_m
        start = max(r_s * tan(phi) - tip_reach_m(self.sun_tip_radius_m, r_s), -r_p * tan(phi))
        end = min(-r_p * tan(phi) + tip_reach_m(self.planet_tip_radius_m, r_p), r_s * tan(phi))
        return start, end

    def ring_planet_path_of_contact_m(self) -> tuple[float, float]:
        """Start and end of contact on the ring-planet line of action, from the pitch point.

        Internal pair: both base tangency points lie on one side of the pitch point; contact
        starts no earlier than the planet's tangency point at −r_p tan Φ.
        """
        phi = self.ring_planet_pressure_rad
        r_r, r_p = self.ring_base_radius_m, self.planet_base_radius_m
        start = max(-r_r * tan(phi) + tip_reach_m(self.ring_tip_radius_m, r_r), -r_p * tan(phi))
        end = -r_p * tan(phi) + tip_reach_m(self.planet_tip_radius_m, r_p)
        return start, end

    def min_planet_tip_clearance_m(self) -> float:
        """Smallest gap between neighbouring planets' tip circles, 2 a sin(gap/2) − d_a (inf for
        one planet); negative when they overlap."""
        if len(self.planet_angles_rad) < 2:
            return inf
        ordered = np.sort(np.mod(self.planet_angles_rad, 2 * pi))
        gaps = np.diff(np.r_[ordered, ordered[0] + 2 * pi])
        return float(2 * self.carrier_radius_m * sin(gaps.min() / 2) - 2 * self.planet_tip_radius_m)


def planetary_geometry(design: PlanetaryDesign) -> PlanetaryGeometry:
    """The geometry of ``design`` (mm, deg in; SI out), planets at their absolute angles."""
    tip = design.planet_tip_diameter_mm
    return PlanetaryGeometry(
        sun_teeth=design.sun_teeth,
        planet_teeth=design.planet_teeth,
        ring_teeth=design.ring_teeth,
        sun_base_radius_m=design.sun.base_radius_mm * MM,
        planet_base_radius_m=design.planet.base_radius_mm * MM,
        ring_base_radius_m=design.ring.base_radius_mm * MM,
        sun_planet_pressure_rad=radians(design.sun_planet_mesh.operating_pressure_angle_deg),
        ring_planet_pressure_rad=radians(design.ring_planet_mesh.operating_pressure_angle_deg),
        given_planet_tip_radius_m=tip * MM / 2 if tip is not None else None,
        planet_angles_rad=design_planet_angles(design),
    )


def carrier_radius_m(design: PlanetaryDesign) -> float:
    """Planet-centre radius of ``design``, (r_s + r_p) / cos Φ_sp, m."""
    return planetary_geometry(design).carrier_radius_m


def neighbours_clear(
    sun_teeth: NDArray[np.int64], planet_teeth: NDArray[np.int64], gap_rad: NDArray[np.float64]
) -> NDArray[np.bool_]:
    """Neighbouring planets' tip circles do not touch, standard proportions (addendum 1 module),
    elementwise over tooth-count candidates.

    Centre distance (Z_s + Z_p)m/2 and tip diameter (Z_p + 2)m make the clearance
    2 a sin(gap/2) − d_a positive when (Z_s + Z_p) sin(gap/2) > Z_p + 2.
    """
    return np.asarray((sun_teeth + planet_teeth) * np.sin(gap_rad / 2) > planet_teeth + 2)
