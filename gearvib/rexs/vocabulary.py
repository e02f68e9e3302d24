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
        "root_form_diameter",
        "addendum_modification_coefficient",
        "addendum_coefficient_reference_profile",
        "dedendum_coefficient_reference_profile",
        "tip_radius_factor",
        "center_distance",
        "u_coordinate_on_shaft",
        "u_coordinate_on_shaft_inner_side",
        "u_coordinate_on_shaft_outer_side",
        "radial_stiffness",
        "axial_stiffness",
        "bending_stiffness",
        "torsional_stiffness",
        "density",
        "elastic_modulus",
        "inner_diameter",
        "torque_around_u_axis",
        "rotating_angle_around_neg_u_axis",
    }
)
"""Standard attributes whose value type and unit must be right: a wrong one is an error."""

CUSTOM_ATTRIBUTES: dict[str, tuple[str, str]] = {
    "custom_gearvib_mass": ("kg", "floating_point"),
    "custom_gearvib_tilting_inertia": ("kg m^2", "floating_point"),
    "custom_gearvib_rotational_inertia": ("kg m^2", "floating_point"),
    "custom_gearvib_center_of_mass": ("mm", "floating_point"),
    "custom_gearvib_tilting_stiffness": ("N mm / rad", "floating_point"),
    "custom_gearvib_rotational_stiffness": ("N mm / rad", "floating_point"),
    "custom_gearvib_mesh_stiffness": ("N / m", "floating_point"),
    "custom_gearvib_mesh_tilting_stiffness": ("N mm / rad", "floating_point"),
    "custom_gearvib_center_of_stiffness": ("mm", "floating_point"),
    "custom_gearvib_json": ("none", "string"),
}
"""gearvib's custom attributes: id -> (unit, value type)."""
