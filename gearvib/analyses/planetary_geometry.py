"""The planetary branch of the ``geometry`` analysis: radii, assembly and mesh phases."""

from gearvib.schemas.geometry_analysis import PlanetaryGeometryResult
from gearvib.schemas.planet_layout import AssemblyResult, PlacementResult, PlanetPhaseResult
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.phasing.rules import PhasingRules, phasing_rules
from gearvib.solver.planetary.assembly import Assembly, assembly_condition, spacing_pattern
from gearvib.solver.planetary.geometry import planetary_geometry

MM_PER_M = 1e3


def assembly_result(assembly: Assembly) -> AssemblyResult:
    """The result form of an assembly check."""
    return AssemblyResult(
        assemblable=assembly.assemblable,
        tooth_sum=assembly.tooth_sum,
        angle_step_deg=assembly.angle_step_deg,
        condition="(Z_s + Z_r)(α_i − α_1)/360° is an integer for every planet",
        planets=[PlacementResult(**vars(p)) for p in assembly.planets],
    )


def planet_phase_results(rules: PhasingRules) -> list[PlanetPhaseResult]:
    """Planet positions and fundamental mesh phases, result form."""
    return [PlanetPhaseResult(**vars(p)) for p in rules.planets]


def planetary_geometry_result(design: PlanetaryDesign) -> PlanetaryGeometryResult:
    """Radii, assembly condition and fundamental mesh phases of ``design`` (mm, deg)."""
    g = planetary_geometry(design)
    angles = g.planet_angles_rad
    rules = phasing_rules(design.sun_teeth, design.ring_teeth, angles, 1)
    return PlanetaryGeometryResult(
        ratio_ring_fixed=1 + design.ring_teeth / design.sun_teeth,
        module_mm=g.module_m * MM_PER_M,
        sun_pitch_radius_mm=g.sun_pitch_radius_m * MM_PER_M,
        planet_pitch_radius_mm=g.planet_pitch_radius_m * MM_PER_M,
        ring_pitch_radius_mm=g.ring_pitch_radius_m * MM_PER_M,
        carrier_radius_mm=g.carrier_radius_m * MM_PER_M,
        ring_side_center_distance_mm=g.ring_side_centre_distance_m * MM_PER_M,
        planet_tip_diameter_mm=2 * g.planet_tip_radius_m * MM_PER_M,
        min_planet_tip_clearance_mm=g.min_planet_tip_clearance_m() * MM_PER_M,
        spacing_pattern=spacing_pattern(angles),
        assembly=assembly_result(assembly_condition(design.sun_teeth, design.ring_teeth, angles)),
        planets=planet_phase_results(rules),
    )
