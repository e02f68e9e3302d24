"""Gear-pair input in ISO 21771 terms, and the derived-geometry table of its conversion.

Sign convention: tooth counts, diameters and the centre distance are entered as positive numbers;
an internal gear is marked ``internal: true`` (only the ``gear`` of a pair may be internal). The
profile shift coefficient x follows ISO 21771: x > 0 thickens the tooth at the reference circle,
for an internal gear too (its tip circle then moves towards the axis).

:class:`IsoPairGeometry` is the geometry alone (external or internal pairs, e.g. the sun–planet
and ring–planet meshes of a planetary stage); :class:`IsoGearPairDesign` (``kind:
"gear-pair-iso"``) adds what the dynamics needs and ISO 21771 does not hold, with the gear-pair
design's own sub-models, and converts into a :class:`~gearvib.schemas.gear_pair.GearPairDesign`
(``POST /api/v1/designs/iso/convert``, ``gearvib iso convert FILE``).
"""

from typing import Annotated, Any, Literal, Self

from pydantic import Discriminator, Field, Tag, model_validator

from gearvib.schemas.bearings import Bearings, Inertia
from gearvib.schemas.common import MAX_NAME_LENGTH, ResultSchema, Schema
from gearvib.schemas.gear_pair import GearPairDesign, Iso6336Stiffness, MeshStiffness
from gearvib.schemas.micro_geometry import MicroGeometry

MAX_DIAMETER_MM = 100_000.0
"""Largest diameter or centre distance, mm (100 m): beyond it a value is a unit slip."""


class BasicRack(Schema):
    """Basic rack tooth profile (ISO 53), in units of the normal module."""

    addendum_coefficient: float = Field(
        default=1.0, ge=0, le=2, description="Addendum h_aP* = h_aP / m_n."
    )
    dedendum_coefficient: float = Field(
        default=1.25, gt=0, le=3, description="Dedendum h_fP* = h_fP / m_n."
    )
    root_fillet_radius_coefficient: float = Field(
        default=0.38, ge=0, le=1, description="Root fillet radius ρ_fP* = ρ_fP / m_n."
    )


class IsoGear(Schema):
    """One gear in ISO 21771 terms.

    The tip circle is ``tip_diameter_mm`` or, when absent, d_a = d + 2 m_n (x + h_aP* + k) with the
    tip alteration coefficient k (default 0); for an internal gear |d_a| = |d| − 2 m_n (x + h_aP* +
    k). The root circle is ``root_diameter_mm`` or d_f = d + 2 m_n (x − h_fP*) (internal: |d_f| =
    |d| − 2 m_n (x − h_fP*)).
    """

    teeth: int = Field(ge=3, le=1000, description="Number of teeth |z|.")
    internal: bool = Field(default=False, description="True for an internal (ring) gear.")
    profile_shift: float = Field(
        default=0.0, ge=-3, le=3, description="Profile shift coefficient x (ISO 21771 sign)."
    )
    face_width_mm: float = Field(gt=0, le=2000, description="Face width b, mm.")
    face_offset_mm: float = Field(
        default=0.0,
        ge=-2000,
        le=2000,
        description="Axial offset of this gear's mid face from the mesh mid plane, mm.",
    )
    tip_diameter_mm: float | None = Field(
        default=None, gt=0, le=MAX_DIAMETER_MM, description="Tip diameter |d_a|, mm."
    )
    tip_alteration_coefficient: float | None = Field(
        default=None, ge=-2, le=2, description="Tip alteration coefficient k (k m_n added to r_a)."
    )
    root_diameter_mm: float | None = Field(
        default=None,
        gt=0,
        le=MAX_DIAMETER_MM,
        description="Root diameter |d_f|, mm (default from the basic rack).",
    )
    tooth_thickness_allowance_mm: float = Field(
        default=0.0,
        le=0,
        ge=-10,
        description="Normal tooth thickness allowance A_sn (≤ 0: thinner tooth, backlash), mm.",
    )
    basic_rack: BasicRack = Field(default_factory=BasicRack)
    micro_geometry: MicroGeometry = Field(default_factory=MicroGeometry)

    @model_validator(mode="after")
    def _one_tip(self) -> Self:
        if self.tip_diameter_mm is not None and self.tip_alteration_coefficient is not None:
            raise ValueError("give at most one of tip_diameter_mm and tip_alteration_coefficient")
        return self


class IsoPairGeometry(Schema):
    """The geometry of an external or internal involute pair in ISO 21771 terms."""

    normal_module_mm: float = Field(gt=0, le=100, description="Normal module m_n, mm.")
    normal_pressure_angle_deg: float = Field(
        default=20.0, gt=5, lt=45, description="Normal pressure angle α_n, deg."
    )
    helix_angle_deg: float = Field(
        default=0.0, ge=0, lt=60, description="Reference helix angle β (magnitude), deg."
    )
    hand: Literal["left", "right"] = Field(
        default="right",
        description="Helix hand of the pinion (the mate of an external pair has the other hand,"
        " of an internal pair the same); ignored for spur gears.",
    )
    pinion: IsoGear
    gear: IsoGear
    center_distance_mm: float | None = Field(
        default=None,
        gt=0,
        le=MAX_DIAMETER_MM,
        description="Operating centre distance |a|, mm (default: backlash-free from the shifts).",
    )
    center_distance_allowance_mm: float | None = Field(
        default=None,
        ge=0,
        le=1000,
        description="How far a may exceed the backlash-free centre distance, mm (default 0.1 m_n).",
    )
    min_tip_clearance_coefficient: float = Field(
        default=0.1, ge=0, le=1, description="Smallest tip clearance c / m_n."
    )
    min_tip_thickness_coefficient: float = Field(
        default=0.2,
        ge=0,
        le=1,
        description="Smallest normal tooth thickness at the tip s_an / m_n.",
    )

    @model_validator(mode="after")
    def _external_pinion(self) -> Self:
        if self.pinion.internal:
            raise ValueError(
                "pinion.internal: the pinion must be external (make the gear internal)"
            )
        return self


class IsoGearBody(IsoGear, Inertia):
    """One gear of an ISO gear-pair design: the ISO gear plus mass properties and bearings."""

    bearings: Bearings


class IsoGearPairDesign(IsoPairGeometry):
    """An external gear pair in ISO 21771 terms with the dynamics data of a gear-pair design."""

    kind: Literal["gear-pair-iso"] = "gear-pair-iso"
    name: str = Field(default="", max_length=MAX_NAME_LENGTH)
    pinion: IsoGearBody
    gear: IsoGearBody
    torque_Nm: float = Field(gt=0, description="Driving torque on the pinion, N·m.")
    relative_twist_deg: float = Field(
        default=0.0,
        ge=-1,
        le=1,
        description="Specified misalignment: relative twist γ = θp − θg, deg.",
    )
    mesh_stiffness: MeshStiffness = Field(default_factory=Iso6336Stiffness)


def _iso_input_kind(value: Any) -> str:
    if isinstance(value, dict):
        return "design" if "kind" in value else "geometry"
    return "design" if isinstance(value, IsoGearPairDesign) else "geometry"


IsoInput = Annotated[
    Annotated[IsoGearPairDesign, Tag("design")] | Annotated[IsoPairGeometry, Tag("geometry")],
    Discriminator(_iso_input_kind),
]
"""What the conversion takes: a design (it has ``kind``) or the geometry of a pair alone."""


class IsoGearGeometry(ResultSchema):
    """Derived geometry of one gear (diameters as magnitudes, mm)."""

    teeth: int
    internal: bool
    hand: Literal["left", "right", "spur"]
    profile_shift: float = Field(description="x.")
    reference_diameter_mm: float = Field(description="d = z m_n / cos β.")
    base_diameter_mm: float = Field(description="d_b = d cos α_t.")
    tip_diameter_mm: float = Field(description="d_a.")
    root_diameter_mm: float = Field(description="d_f.")
    operating_pitch_diameter_mm: float = Field(description="d_w = d_b / cos α_wt.")
    root_form_diameter_mm: float = Field(description="d_Ff: where the generated involute ends.")
    tip_form_diameter_mm: float = Field(description="d_Fa: the tip circle (no tip chamfer).")
    start_of_active_profile_mm: float = Field(description="SAP diameter d_Nf (mate's tip).")
    end_of_active_profile_mm: float = Field(description="EAP diameter d_Na (own tip).")
    min_profile_shift: float | None = Field(
        description="x_min against undercut by the basic rack (external gears; None if internal)."
    )
    normal_tooth_thickness_mm: float = Field(description="s_n at the reference circle.")
    transverse_tooth_thickness_mm: float = Field(description="s_t at the reference circle.")
    tip_normal_thickness_mm: float = Field(description="s_an at the tip circle.")
    tip_clearance_mm: float = Field(description="c: this gear's tip to the mate's root circle.")


class IsoDerivedGeometry(ResultSchema):
    """The derived-geometry table of an ISO 21771 pair."""

    internal: bool = Field(description="True for an internal pair.")
    transverse_module_mm: float = Field(description="m_t = m_n / cos β.")
    transverse_pressure_angle_deg: float = Field(description="tan α_t = tan α_n / cos β.")
    base_helix_angle_deg: float = Field(description="tan β_b = tan β cos α_t.")
    operating_pressure_angle_deg: float = Field(description="α_wt at the operating a.")
    backlash_free_pressure_angle_deg: float = Field(
        description="α_wt from inv α_wt = inv α_t + 2 tan α_n (x1 + x2) / (z1 + z2)."
    )
    reference_center_distance_mm: float = Field(description="a_d = m_t (z1 ± z2) / 2.")
    backlash_free_center_distance_mm: float = Field(
        description="a_w = a_d cos α_t / cos α_wt from the shifts (nominal x)."
    )
    center_distance_mm: float = Field(description="Operating centre distance a.")
    transverse_base_pitch_mm: float = Field(description="p_bt = π m_t cos α_t.")
    path_of_contact_mm: float = Field(description="g_α between the active tip circles.")
    contact_ratio_transverse: float = Field(description="ε_α = g_α / p_bt.")
    contact_ratio_overlap: float = Field(description="ε_β = b sin β / (π m_n).")
    contact_ratio_total: float = Field(description="ε_γ = ε_α + ε_β.")
    pinion: IsoGearGeometry
    gear: IsoGearGeometry


class IsoConversion(ResultSchema):
    """An ISO 21771 input converted: the derived table and, for a design, the gear-pair design."""

    design: GearPairDesign | None = Field(
        default=None, description="The solver's design (None for a geometry-only input)."
    )
    geometry: IsoDerivedGeometry
