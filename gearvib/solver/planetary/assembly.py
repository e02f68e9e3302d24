"""Planet positions, their spacing pattern and the assembly condition of a planetary set.

Angles are planet-centre positions α_i about the central axis (rad), measured from planet 1,
which defines the carrier-fixed basis B¹ of Eq. (6.1). Identical planets can be placed at α_i,
with planet 1 at α_1, only if (Z_s + Z_r)(α_i − α_1)/2π is an integer: the sun and ring teeth
then present the same engagement to every planet. For equal spacing (Eq. 6.9) this is the
familiar rule that (Z_s + Z_r)/N is an integer; diametrically opposed pairs need Z_s + Z_r even.
"""

from dataclasses import dataclass
from math import pi
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from gearvib.schemas.planetary import PlanetaryDesign

TWO_PI = 2 * pi
ANGLE_TOLERANCE_RAD = 1e-9
SpacingPattern = Literal["equal", "diametrically-opposed", "general"]


def equal_angles(planet_count: int) -> NDArray[np.float64]:
    """Equally spaced planet positions α_i = 2π(i − 1)/N, Eq. (6.9), rad."""
    return TWO_PI * np.arange(planet_count) / planet_count


def diametrically_opposed_angles(
    planet_count: int, sun_teeth: int, ring_teeth: int
) -> NDArray[np.float64]:
    """Diametrically opposed positions as close to equal spacing as assembly allows, rad.

    The first N/2 planets sit at the assemblable angles nearest to 2π(i − 1)/N and planet
    i + N/2 at α_i + π. If Z_s + Z_r is odd the opposite planets cannot be assembled; the
    assembly check reports that.
    """
    tooth_sum = sun_teeth + ring_teeth
    half = np.rint(np.arange(planet_count // 2) * tooth_sum / planet_count) * TWO_PI / tooth_sum
    return np.concatenate([half, half + pi])


def design_planet_angles(design: PlanetaryDesign) -> NDArray[np.float64]:
    """Planet positions of a design (rad, absolute), by its ``planet_spacing``."""
    if design.planet_spacing == "custom":
        return np.radians(np.asarray(design.planet_angles_deg, dtype=float))
    if design.planet_spacing == "diametrically-opposed":
        return diametrically_opposed_angles(
            design.planet_count, design.sun_teeth, design.ring_teeth
        )
    return equal_angles(design.planet_count)


def relative_fractions(angles_rad: NDArray[np.float64]) -> NDArray[np.float64]:
    """Positions relative to planet 1 as fractions of a revolution, in [0, 1)."""
    return np.mod((angles_rad - angles_rad[0]) / TWO_PI, 1.0)


def _cyclic_distance(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance between revolution fractions on the unit circle, in revolutions."""
    d = np.mod(a - b, 1.0)
    return np.minimum(d, 1.0 - d)


def spacing_pattern(angles_rad: NDArray[np.float64]) -> SpacingPattern:
    """Which rule table applies: equal spacing (Table 6.1), diametrically opposed (Table 6.2)."""
    n = len(angles_rad)
    fractions = relative_fractions(angles_rad)
    tol = ANGLE_TOLERANCE_RAD / TWO_PI
    if np.all(_cyclic_distance(np.sort(fractions), np.arange(n) / n) < tol):
        return "equal"
    if n % 2 == 0:
        opposite = _cyclic_distance(fractions[:, None] + 0.5, fractions[None, :]) < tol
        if np.all(opposite.any(axis=1)):
            return "diametrically-opposed"
    return "general"


@dataclass(frozen=True)
class PlanetPlacement:
    """One planet: given position, whether it can be assembled there, and the nearest that can."""

    planet: int
    angle_deg: float
    assemblable: bool
    nearest_angle_deg: float
    deviation_deg: float


@dataclass(frozen=True)
class Assembly:
    """Assembly condition for a set of planet positions."""

    assemblable: bool
    tooth_sum: int
    angle_step_deg: float
    planets: tuple[PlanetPlacement, ...]


def assembly_condition(
    sun_teeth: int, ring_teeth: int, angles_rad: NDArray[np.float64]
) -> Assembly:
    """Check (Z_s + Z_r)(α_i − α_1)/2π ∈ ℤ for each planet; nearest assemblable angles if not.

    Planet 1 is the reference and always assemblable. The nearest angles are multiples of
    2π/(Z_s + Z_r) from planet 1 (Section 6.3 mesh phase pφ_i = pZ_sα_i then holds for the sun
    and ring meshes alike).
    """
    tooth_sum = sun_teeth + ring_teeth
    turns = (angles_rad - angles_rad[0]) * tooth_sum / TWO_PI
    nearest_turns = np.rint(turns)
    ok = np.abs(turns - nearest_turns) * TWO_PI / tooth_sum < ANGLE_TOLERANCE_RAD
    nearest = angles_rad[0] + nearest_turns * TWO_PI / tooth_sum
    placements = tuple(
        PlanetPlacement(
            planet=i + 1,
            angle_deg=float(np.degrees(angles_rad[i])),
            assemblable=bool(ok[i]),
            nearest_angle_deg=float(np.degrees(nearest[i])),
            deviation_deg=float(np.degrees(nearest[i] - angles_rad[i])),
        )
        for i in range(len(angles_rad))
    )
    return Assembly(
        assemblable=bool(ok.all()),
        tooth_sum=tooth_sum,
        angle_step_deg=360.0 / tooth_sum,
        planets=placements,
    )


def equal_spacing_assemblable(
    sun_teeth: NDArray[np.int64], ring_teeth: NDArray[np.int64], planet_count: int
) -> NDArray[np.bool_]:
    """(Z_s + Z_r)/N ∈ ℤ, elementwise."""
    return np.asarray((sun_teeth + ring_teeth) % planet_count == 0)


def opposed_min_gap_rad(
    sun_teeth: NDArray[np.int64], ring_teeth: NDArray[np.int64], planet_count: int
) -> NDArray[np.float64]:
    """Smallest angle between neighbouring planets of :func:`diametrically_opposed_angles`.

    Vectorised over tooth-count arrays; positions are counted in steps of 2π/(Z_s + Z_r).
    """
    tooth_sum = (sun_teeth + ring_teeth).astype(float)[:, None]
    half = np.rint(np.arange(planet_count // 2)[None, :] * tooth_sum / planet_count)
    steps = np.sort(np.concatenate([half, half + tooth_sum / 2], axis=1), axis=1)
    gaps = np.diff(np.concatenate([steps, steps[:, :1] + tooth_sum], axis=1), axis=1)
    return np.asarray(gaps.min(axis=1) * TWO_PI / tooth_sum[:, 0])
