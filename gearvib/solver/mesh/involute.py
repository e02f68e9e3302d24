"""Transverse involute geometry of an external gear pair (SI units throughout).

The line of action runs from the pinion's base-circle tangency point T1 (b = 0) to the gear's
T2 (b = B, with B = (r_p + r_g) tan Φ, Section 2.2.1). Contact starts where the gear tip circle
crosses it and ends where the pinion tip circle does. Roll angles are the involute roll angles
ε = b / r_b (pinion) and (B − b) / r_g (gear).
"""

from dataclasses import dataclass
from math import acos, atan, cos, hypot, pi, sin, sqrt, tan

from gearvib.schemas.gear_pair import GearBody, GearPairDesign

MM = 1e-3
DEG = pi / 180


@dataclass(frozen=True)
class PairGeometry:
    """Derived geometry of a gear pair, SI (m, rad)."""

    teeth_pinion: int
    teeth_gear: int
    module_m: float
    center_distance_m: float
    base_radius_pinion_m: float
    base_radius_gear_m: float
    reference_radius_pinion_m: float
    reference_radius_gear_m: float
    tip_radius_pinion_m: float
    tip_radius_gear_m: float
    root_radius_pinion_m: float
    root_radius_gear_m: float
    form_radius_pinion_m: float
    form_radius_gear_m: float
    operating_pressure_angle_rad: float
    reference_pressure_angle_rad: float
    base_helix_angle_rad: float
    reference_helix_angle_rad: float
    face_width_m: float
    line_of_action_length_m: float
    contact_start_m: float
    contact_end_m: float
    base_pitch_m: float

    @property
    def path_of_contact_m(self) -> float:
        """Transverse length of the path of contact g_α, m."""
        return self.contact_end_m - self.contact_start_m

    @property
    def contact_ratio_transverse(self) -> float:
        """Transverse (profile) contact ratio ε_α = g_α / p_bt."""
        return self.path_of_contact_m / self.base_pitch_m

    @property
    def contact_ratio_overlap(self) -> float:
        """Overlap (face) contact ratio ε_β = b tan ψ_b / p_bt."""
        return self.face_width_m * tan(self.base_helix_angle_rad) / self.base_pitch_m

    @property
    def operating_helix_angle_rad(self) -> float:
        """Helix angle at the operating pitch circles, tan β_w = tan ψ_b / cos Φ."""
        return atan(tan(self.base_helix_angle_rad) / cos(self.operating_pressure_angle_rad))

    @property
    def normal_operating_pressure_angle_rad(self) -> float:
        """Normal operating pressure angle, tan α_wn = tan Φ cos β_w."""
        return atan(tan(self.operating_pressure_angle_rad) * cos(self.operating_helix_angle_rad))

    @property
    def gear_ratio(self) -> float:
        """z_g / z_p."""
        return self.teeth_gear / self.teeth_pinion

    def roll_angle_pinion(self, b_m: float) -> float:
        """Pinion roll angle at line-of-action position b, rad."""
        return b_m / self.base_radius_pinion_m

    def roll_angle_gear(self, b_m: float) -> float:
        """Gear roll angle at line-of-action position b, rad."""
        return (self.line_of_action_length_m - b_m) / self.base_radius_gear_m

    def start_of_active_profile_diameter_pinion_m(self) -> float:
        """Pinion diameter at the first point of contact, m."""
        return 2 * hypot(self.base_radius_pinion_m, self.contact_start_m)

    def start_of_active_profile_diameter_gear_m(self) -> float:
        """Gear diameter at the last point of contact, m."""
        return 2 * hypot(self.base_radius_gear_m, self.line_of_action_length_m - self.contact_end_m)


def _form_radius(gear: GearBody, base_radius_m: float) -> float:
    if gear.form_diameter_mm is not None:
        return gear.form_diameter_mm * MM / 2
    return max(gear.root_diameter_mm * MM / 2, base_radius_m)


def _base_radii(design: GearPairDesign) -> tuple[float, float, float, float]:
    """(r_bp, r_bg, operating Φ, reference α_t) from whichever pressure angle is given."""
    z_p, z_g = design.pinion.teeth, design.gear.teeth
    a = design.center_distance_mm * MM
    m = design.transverse_module_mm * MM
    if design.transverse_operating_pressure_angle_deg is not None:
        phi = design.transverse_operating_pressure_angle_deg * DEG
        r_bp = a * cos(phi) * z_p / (z_p + z_g)
        r_bg = a * cos(phi) * z_g / (z_p + z_g)
        ratio = r_bp / (m * z_p / 2)
        if ratio >= 1:
            raise ValueError(
                "base radius exceeds reference radius: module and centre distance disagree"
            )
        return r_bp, r_bg, phi, acos(ratio)
    alpha = (design.transverse_pressure_angle_deg or 0.0) * DEG
    r_bp = m * z_p * cos(alpha) / 2
    r_bg = m * z_g * cos(alpha) / 2
    if r_bp + r_bg >= a:
        raise ValueError("centre distance is smaller than the sum of the base radii")
    return r_bp, r_bg, acos((r_bp + r_bg) / a), alpha


def tip_reach_m(tip_radius_m: float, base_radius_m: float) -> float:
    """Distance from a gear's base tangency point to where its tip circle crosses the line of
    action, √(r_a² − r_b²) (zero for a tip inside the base circle), m."""
    return sqrt(max(tip_radius_m**2 - base_radius_m**2, 0.0))


def pair_geometry(design: GearPairDesign) -> PairGeometry:
    """Derive the transverse geometry of ``design``.

    Raises ValueError when the module, pressure angle and centre distance are inconsistent.
    The meshing rules (contact ratio, interference) are checked by :func:`meshing_violations`.
    """
    r_bp, r_bg, phi, alpha = _base_radii(design)
    r_ap = design.pinion.tip_diameter_mm * MM / 2
    r_ag = design.gear.tip_diameter_mm * MM / 2
    big_b = design.center_distance_mm * MM * sin(phi)
    m = design.transverse_module_mm * MM
    psi_b = design.base_helix_angle_deg * DEG
    return PairGeometry(
        teeth_pinion=design.pinion.teeth,
        teeth_gear=design.gear.teeth,
        module_m=m,
        center_distance_m=design.center_distance_mm * MM,
        base_radius_pinion_m=r_bp,
        base_radius_gear_m=r_bg,
        reference_radius_pinion_m=m * design.pinion.teeth / 2,
        reference_radius_gear_m=m * design.gear.teeth / 2,
        tip_radius_pinion_m=r_ap,
        tip_radius_gear_m=r_ag,
        root_radius_pinion_m=design.pinion.root_diameter_mm * MM / 2,
        root_radius_gear_m=design.gear.root_diameter_mm * MM / 2,
        form_radius_pinion_m=_form_radius(design.pinion, r_bp),
        form_radius_gear_m=_form_radius(design.gear, r_bg),
        operating_pressure_angle_rad=phi,
        reference_pressure_angle_rad=alpha,
        base_helix_angle_rad=psi_b,
        reference_helix_angle_rad=atan(tan(psi_b) / cos(alpha)),
        face_width_m=min(design.pinion.face_width_mm, design.gear.face_width_mm) * MM,
        line_of_action_length_m=big_b,
        contact_start_m=big_b - tip_reach_m(r_ag, r_bg),
        contact_end_m=tip_reach_m(r_ap, r_bp),
        base_pitch_m=2 * pi * r_bp / design.pinion.teeth,
    )


def meshing_violations(geometry: PairGeometry) -> list[tuple[tuple[str, ...], str]]:
    """Rules a meshing pair must meet, as (field location, message) pairs; empty when it meshes."""
    g = geometry
    problems: list[tuple[tuple[str, ...], str]] = []
    if g.tip_radius_pinion_m <= g.base_radius_pinion_m:
        problems.append(
            (("pinion", "tip_diameter_mm"), "tip circle must lie outside the base circle")
        )
    if g.tip_radius_gear_m <= g.base_radius_gear_m:
        problems.append(
            (("gear", "tip_diameter_mm"), "tip circle must lie outside the base circle")
        )
    if g.contact_start_m < 0:
        problems.append(
            (
                ("gear", "tip_diameter_mm"),
                (
                    "gear tip circle reaches beyond the pinion's base-circle "
                    "tangency point (interference)"
                ),
            )
        )
    if g.contact_end_m > g.line_of_action_length_m:
        problems.append(
            (
                ("pinion", "tip_diameter_mm"),
                (
                    "pinion tip circle reaches beyond the gear's base-circle "
                    "tangency point (interference)"
                ),
            )
        )
    if not problems:
        problems += _root_clearance_violations(g)
    if not problems:
        problems += _form_violations(g)
    if not problems and g.contact_ratio_transverse + g.contact_ratio_overlap < 1:
        problems.append(
            (
                ("pinion", "tip_diameter_mm"),
                (
                    "total contact ratio "
                    f"{g.contact_ratio_transverse + g.contact_ratio_overlap:.3f} is below 1: "
                    "the gears do not mesh continuously"
                ),
            )
        )
    return problems


def _root_clearance_violations(g: PairGeometry) -> list[tuple[tuple[str, ...], str]]:
    """Each tip circle must clear the mating root circle: r_a + r_f,mate ≤ a."""
    problems: list[tuple[tuple[str, ...], str]] = []
    for name, tip, mate_root in (
        ("pinion", g.tip_radius_pinion_m, g.root_radius_gear_m),
        ("gear", g.tip_radius_gear_m, g.root_radius_pinion_m),
    ):
        if tip + mate_root > g.center_distance_m:
            clearance_mm = (g.center_distance_m - tip - mate_root) / MM
            problems.append(
                (
                    (name, "tip_diameter_mm"),
                    (
                        "tip circle cuts the mating root circle (tip-to-root clearance "
                        f"{clearance_mm:.3f} mm < 0)"
                    ),
                )
            )
    return problems


def _form_violations(g: PairGeometry) -> list[tuple[tuple[str, ...], str]]:
    problems: list[tuple[tuple[str, ...], str]] = []
    tolerance = 1e-9
    if g.start_of_active_profile_diameter_pinion_m() / 2 < g.form_radius_pinion_m - tolerance:
        problems.append(
            (
                ("gear", "tip_diameter_mm"),
                "gear tip contacts the pinion below its form diameter (interference)",
            )
        )
    if g.start_of_active_profile_diameter_gear_m() / 2 < g.form_radius_gear_m - tolerance:
        problems.append(
            (
                ("pinion", "tip_diameter_mm"),
                "pinion tip contacts the gear below its form diameter (interference)",
            )
        )
    return problems
