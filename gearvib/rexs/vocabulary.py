"""The REXS attributes gearvib reads, and gearvib's own custom attributes.

REXS carries gear geometry but not what a dynamic model needs (masses and inertias of the gear
bodies, bearing stiffnesses in the gear plane, the mesh stiffness model, micro-geometry in the
solver's terms). An exported design carries those in ``custom_gearvib_*`` attributes (REXS
reserves the ``custom_`` prefix for such data) so that it imports back unchanged.
"""

READ_ATTRIBUTES = frozenset(
    {
        "number_of_teeth",
        "normal_module",
        "normal_pressure_angle",
        "helix_angle_reference_diameter",
        "face_width",
        "tip_diameter",
        "root_diameter",
        "inner_diameter",
        "addendum_modification_coefficient",
        "addendum_coefficient_reference_profile",
        "tip_radius_factor",
        "center_distance",
        "upper_center_distance_allowance",
        "radial_stiffness",
        "axial_stiffness",
        "bending_stiffness",
        "density",
        "elastic_modulus",
        "torque_around_u_axis",
    }
)
"""The numbers gearvib builds a design from: a value of the wrong type is an error. Other
attributes it reads (positions, orientations, flags, tolerance fields) with a wrong type are
dropped with a warning, and their estimates or defaults apply."""

CUSTOM_JSON = "custom_gearvib_json"
"""A JSON object of gearvib data on a component: ``inertia`` of a gear body; ``mesh`` of a
planetary mesh stage; ``carrier``, ``planet_spacing``, ``planet_angles_deg``, ``profile_shifted``
and ``planet_overrides`` of a planetary stage; ``mesh_stiffness``, ``relative_twist_deg``,
``transverse_operating_pressure_angle_deg`` and ``mesh_plane_mm`` of a gear-pair stage;
``modifications``, ``form_diameter_mm`` and ``transverse_tooth_thickness_mm`` of a pair's gear."""
CUSTOM_ROTATION = "custom_gearvib_rotational_stiffness"
"""Rotational stiffness κ^z of a bearing about the gear axis (REXS bearings hold none)."""
CUSTOM_ATTRIBUTES: dict[str, tuple[str, str]] = {
    CUSTOM_JSON: ("none", "string"),
    CUSTOM_ROTATION: ("N mm / rad", "floating_point"),
}
"""gearvib's custom attributes: id -> (unit, value type)."""
