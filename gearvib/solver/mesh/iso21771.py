"""ISO 21771 geometry of an external or internal cylindrical involute gear pair.

Lengths in mm, angles in rad inside, the table in mm and deg. Diameters, tooth counts and the
centre distance are magnitudes; σ = −1 marks the internal gear where ISO 21771 writes z < 0
(d, d_a, d_f, a < 0). The formula chain (ISO 21771:2007, Clauses 4–5; the same as DIN 3960):

- m_t = m_n / cos β, tan α_t = tan α_n / cos β, tan β_b = tan β cos α_t, d = z m_t, d_b = d cos α_t
- inv α_wt = inv α_t + 2 tan α_n (x₁ + σx₂) / (z₁ + σz₂), a_w = a_d cos α_t / cos α_wt with
  a_d = m_t (z₂ + σz₁)/2 … written with magnitudes as |z₂ ± z₁| (external +, internal −)
- d_a = d + 2σ m_n (x + h_aP* + k), d_f = d − 2σ m_n (h_fP* − x)
- s_n = m_n (π/2 + 2 x tan α_n) + A_sn, s_t = s_n / cos β; at the tip
  s_at = d_a (s_t/d + σ(inv α_t − inv α_at)), s_an = s_at cos β_a, tan β_a = tan β_b d_a / d_b
- undercut (rack generation): x_min = h_FfP* − z sin²α_t / (2 cos β), h_FfP* = h_fP* − ρ_fP*
  (1 − sin α_n); root form d_Ff = √(d_b² + (d sin α_t − 2 m_n (h_FfP* − x_E) / sin α_t)²) with
  the generating shift x_E = x + A_sn / (2 m_n tan α_n). An internal gear is cut by a pinion-type
  cutter whose data ISO 21771 input lacks: its involute is taken to run to the fillet of the basic
  rack's root radius, |d_Ff| = |d_f| − 2 m_n ρ_fP* (1 − sin α_n)
- path of contact from T1 (pinion tangency), T1T2 = a sin α_wt: the pinion's tip at
  u_e = √(r_a1² − r_b1²); the gear's tip at u_s = T1T2 − √(r_a2² − r_b2²) (internal:
  √(r_a2² − r_b2²) − T1T2); g_α = u_e − u_s, ε_α = g_α / p_bt, ε_β = b sin β / (π m_n)
- tip clearance c₁ = a − r_a1 − r_f2 (internal r_f2 − a − r_a1), c₂ = a − r_a2 − r_f1 (internal
  r_a2 − a − r_f1).
"""

from dataclasses import dataclass
from math import acos, atan, cos, degrees, pi, radians, sin, sqrt, tan

from scipy.optimize import brentq

from gearvib.schemas.iso21771 import IsoDerivedGeometry, IsoGear, IsoGearGeometry, IsoPairGeometry

Violation = tuple[tuple[str, ...], str]

CENTER_DISTANCE_UNDERSHOOT = 1e-3
"""How far (× m_n) a given centre distance may sit on the tight side of the backlash-free one:
rounding of published shift coefficients (4 decimals move a by ~1e-4 m_n)."""
DEFAULT_BACKLASH_ALLOWANCE = 0.1
"""Default (× m_n) for how far a may sit on the loose side of the backlash-free centre distance."""


def involute(alpha: float) -> float:
    """inv α = tan α − α."""
    return tan(alpha) - alpha


def inverse_involute(value: float) -> float:
    """α (rad) with inv α = ``value`` (0 ≤ α < 80°)."""
    return float(brentq(lambda a: involute(a) - value, 0.0, radians(80.0), xtol=1e-15))


@dataclass(frozen=True)
class _Transverse:
    """Transverse quantities of the pair (mm, rad)."""

    m_n: float
    m_t: float
    alpha_n: float
    alpha_t: float
    beta: float
    beta_b: float
    sigma: int


def _transverse(pair: IsoPairGeometry) -> _Transverse:
    beta = radians(pair.helix_angle_deg)
    alpha_n = radians(pair.normal_pressure_angle_deg)
    alpha_t = atan(tan(alpha_n) / cos(beta))
    return _Transverse(
        m_n=pair.normal_module_mm,
        m_t=pair.normal_module_mm / cos(beta),
        alpha_n=alpha_n,
        alpha_t=alpha_t,
        beta=beta,
        beta_b=atan(tan(beta) * cos(alpha_t)),
        sigma=-1 if pair.gear.internal else 1,
    )


def generating_shift(gear: IsoGear, t: _Transverse) -> float:
    """x_E = x + A_sn / (2 m_n tan α_n): the shift that cuts the thinned tooth."""
    return gear.profile_shift + gear.tooth_thickness_allowance_mm / (2 * t.m_n * tan(t.alpha_n))


class UnmeshableGeometry(ValueError):
    """Input for which the formula chain has no solution; ``field`` names the input to change."""

    def __init__(self, field: tuple[str, ...], msg: str) -> None:
        super().__init__(msg)
        self.field = field
        self.msg = msg


def _pressure_angle_from_shifts(
    pair: IsoPairGeometry, t: _Transverse, x1: float, x2: float
) -> float:
    """α_wt of the backlash-free mesh: inv α_wt = inv α_t + 2 tan α_n Σx / Σz (signed).

    Raises :class:`UnmeshableGeometry` when inv α_wt falls outside (0, inv 80°).
    """
    z_sum = pair.pinion.teeth + t.sigma * pair.gear.teeth
    value = involute(t.alpha_t) + 2 * tan(t.alpha_n) * (x1 + x2) / z_sum
    if not 0 < value < involute(radians(80.0)):
        raise UnmeshableGeometry(
            ("pinion", "profile_shift"),
            f"the profile shifts x₁ + x₂ = {x1 + x2:.4f} give inv α_wt = {value:.5f}: no "
            "backlash-free operating pressure angle between 0° and 80°",
        )
    return inverse_involute(value)


def _reference_center_distance(pair: IsoPairGeometry, t: _Transverse) -> float:
    return t.m_t * abs(pair.gear.teeth + t.sigma * pair.pinion.teeth) / 2


def backlash_free_center_distance_mm(pair: IsoPairGeometry, generating: bool = True) -> float:
    """a_w from the shifts: generating x_E (default, the thinned teeth) or nominal x."""
    t = _transverse(pair)
    if generating:
        x1, x2 = generating_shift(pair.pinion, t), generating_shift(pair.gear, t)
    else:
        x1, x2 = pair.pinion.profile_shift, pair.gear.profile_shift
    alpha_w = _pressure_angle_from_shifts(pair, t, x1, x2)
    return _reference_center_distance(pair, t) * cos(t.alpha_t) / cos(alpha_w)


def center_distance_mm(pair: IsoPairGeometry) -> float:
    """The operating centre distance: as given, else backlash-free from the generating shifts."""
    if pair.center_distance_mm is not None:
        return pair.center_distance_mm
    return backlash_free_center_distance_mm(pair)


@dataclass(frozen=True)
class _Circles:
    """Reference, base, tip and root diameters of one gear (mm) and its σ."""

    d: float
    d_b: float
    d_a: float
    d_f: float
    sigma: int


def _circles(gear: IsoGear, t: _Transverse) -> _Circles:
    sigma = -1 if gear.internal else 1
    d = gear.teeth * t.m_t
    rack = gear.basic_rack
    k = gear.tip_alteration_coefficient or 0.0
    d_a = gear.tip_diameter_mm or d + 2 * sigma * t.m_n * (
        gear.profile_shift + rack.addendum_coefficient + k
    )
    d_f = gear.root_diameter_mm or d - 2 * sigma * t.m_n * (
        rack.dedendum_coefficient - gear.profile_shift
    )
    return _Circles(d=d, d_b=d * cos(t.alpha_t), d_a=d_a, d_f=d_f, sigma=sigma)


def _tip_normal_thickness(gear: IsoGear, c: _Circles, t: _Transverse) -> tuple[float, float, float]:
    """(s_n, s_t at the reference circle, s_an at the tip), mm."""
    s_n = (
        t.m_n * (pi / 2 + 2 * gear.profile_shift * tan(t.alpha_n))
        + gear.tooth_thickness_allowance_mm
    )
    s_t = s_n / cos(t.beta)
    alpha_at = acos(min(c.d_b / c.d_a, 1.0))
    s_at = c.d_a * (s_t / c.d + c.sigma * (involute(t.alpha_t) - involute(alpha_at)))
    beta_a = atan(tan(t.beta_b) * c.d_a / c.d_b)
    return s_n, s_t, s_at * cos(beta_a)


def _root_form(gear: IsoGear, c: _Circles, t: _Transverse) -> tuple[float, float | None]:
    """(d_Ff, x_min): root form diameter and undercut limit (external gears only)."""
    rack = gear.basic_rack
    fillet = rack.root_fillet_radius_coefficient * (1 - sin(t.alpha_n))
    if gear.internal:
        return c.d_f - 2 * t.m_n * fillet, None
    h_ffp = rack.dedendum_coefficient - fillet
    x_e = generating_shift(gear, t)
    q = c.d * sin(t.alpha_t) - 2 * t.m_n * (h_ffp - x_e) / sin(t.alpha_t)
    d_ff = sqrt(c.d_b**2 + max(q, 0.0) ** 2)
    return d_ff, h_ffp - gear.teeth * sin(t.alpha_t) ** 2 / (2 * cos(t.beta))


@dataclass(frozen=True)
class _Path:
    """Line-of-action coordinates from T1 (mm): T1T2, first and last contact points."""

    t1t2: float
    start: float
    end: float

    def gear_roll_length(self, u: float, sigma: int) -> float:
        """Distance of the point u from T2 along the line of action."""
        return self.t1t2 - u if sigma > 0 else u + self.t1t2


def _path(pinion: _Circles, gear: _Circles, a: float, alpha_w: float) -> _Path:
    t1t2 = a * sin(alpha_w)
    end = sqrt(max(pinion.d_a**2 - pinion.d_b**2, 0.0)) / 2
    gear_tip = sqrt(max(gear.d_a**2 - gear.d_b**2, 0.0)) / 2
    start = t1t2 - gear_tip if gear.sigma > 0 else gear_tip - t1t2
    return _Path(t1t2=t1t2, start=start, end=end)


def _require_positive_circles(pair: IsoPairGeometry, pinion: _Circles, gear: _Circles) -> None:
    """Derived tip and root circles must be real circles (d > 0), and a ring needs more teeth
    than its pinion; raises :class:`UnmeshableGeometry` otherwise."""
    if pair.gear.internal and pair.gear.teeth <= pair.pinion.teeth:
        raise UnmeshableGeometry(
            ("gear", "teeth"), "an internal gear needs more teeth than the pinion it meshes with"
        )
    for name, body, circles in (("pinion", pair.pinion, pinion), ("gear", pair.gear, gear)):
        if circles.d_a <= 0:
            raise UnmeshableGeometry(
                (name, _tip_field(body)), "the tip circle from the shift and basic rack is not > 0"
            )
        if circles.d_f <= 0:
            raise UnmeshableGeometry(
                (name, "root_diameter_mm"),
                "the root circle from the shift and basic rack is not > 0",
            )


def _tip_clearances(pinion: _Circles, gear: _Circles, a: float) -> tuple[float, float]:
    """(c₁, c₂): each tip circle's radial gap to the mate's root circle, mm."""
    if gear.sigma > 0:
        return a - (pinion.d_a + gear.d_f) / 2, a - (gear.d_a + pinion.d_f) / 2
    return (gear.d_f - pinion.d_a) / 2 - a, (gear.d_a - pinion.d_f) / 2 - a


def _hand(pair: IsoPairGeometry, gear: IsoGear) -> str:
    if pair.helix_angle_deg == 0:
        return "spur"
    if gear is pair.pinion or gear.internal:
        return pair.hand
    return "left" if pair.hand == "right" else "right"


def face_overlap_mm(pair: IsoPairGeometry) -> float:
    """Common face width b of the pair (faces placed by their offsets), mm."""
    lo = max(g.face_offset_mm - g.face_width_mm / 2 for g in (pair.pinion, pair.gear))
    hi = min(g.face_offset_mm + g.face_width_mm / 2 for g in (pair.pinion, pair.gear))
    return max(hi - lo, 0.0)


def derive_geometry(pair: IsoPairGeometry) -> IsoDerivedGeometry:
    """The derived-geometry table of ``pair``; :func:`geometry_violations` checks its rules."""
    t = _transverse(pair)
    pinion, gear = _circles(pair.pinion, t), _circles(pair.gear, t)
    _require_positive_circles(pair, pinion, gear)
    a = center_distance_mm(pair)
    a_d = _reference_center_distance(pair, t)
    alpha_w = acos(min(a_d * cos(t.alpha_t) / a, 1.0))
    path = _path(pinion, gear, a, alpha_w)
    p_bt = pi * t.m_t * cos(t.alpha_t)
    sap_pinion = 2 * sqrt((pinion.d_b / 2) ** 2 + path.start**2)
    sap_gear = 2 * sqrt((gear.d_b / 2) ** 2 + path.gear_roll_length(path.end, gear.sigma) ** 2)
    clearance_pinion, clearance_gear = _tip_clearances(pinion, gear, a)
    overlap = face_overlap_mm(pair) * sin(t.beta) / (pi * t.m_n)
    eps_alpha = (path.end - path.start) / p_bt
    rows = []
    for body, circles, sap, clearance in (
        (pair.pinion, pinion, sap_pinion, clearance_pinion),
        (pair.gear, gear, sap_gear, clearance_gear),
    ):
        s_n, s_t, s_an = _tip_normal_thickness(body, circles, t)
        d_ff, x_min = _root_form(body, circles, t)
        rows.append(
            IsoGearGeometry(
                teeth=body.teeth,
                internal=body.internal,
                hand=_hand(pair, body),  # type: ignore[arg-type]
                profile_shift=body.profile_shift,
                reference_diameter_mm=circles.d,
                base_diameter_mm=circles.d_b,
                tip_diameter_mm=circles.d_a,
                root_diameter_mm=circles.d_f,
                operating_pitch_diameter_mm=circles.d_b / cos(alpha_w),
                root_form_diameter_mm=d_ff,
                tip_form_diameter_mm=circles.d_a,
                start_of_active_profile_mm=sap,
                end_of_active_profile_mm=circles.d_a,
                min_profile_shift=x_min,
                normal_tooth_thickness_mm=s_n,
                transverse_tooth_thickness_mm=s_t,
                tip_normal_thickness_mm=s_an,
                tip_clearance_mm=clearance,
            )
        )
    alpha_free = _pressure_angle_from_shifts(
        pair, t, pair.pinion.profile_shift, pair.gear.profile_shift
    )
    return IsoDerivedGeometry(
        internal=pair.gear.internal,
        transverse_module_mm=t.m_t,
        transverse_pressure_angle_deg=degrees(t.alpha_t),
        base_helix_angle_deg=degrees(t.beta_b),
        operating_pressure_angle_deg=degrees(alpha_w),
        backlash_free_pressure_angle_deg=degrees(alpha_free),
        reference_center_distance_mm=a_d,
        backlash_free_center_distance_mm=a_d * cos(t.alpha_t) / cos(alpha_free),
        center_distance_mm=a,
        transverse_base_pitch_mm=p_bt,
        path_of_contact_mm=path.end - path.start,
        contact_ratio_transverse=eps_alpha,
        contact_ratio_overlap=overlap,
        contact_ratio_total=eps_alpha + overlap,
        pinion=rows[0],
        gear=rows[1],
    )


def _tip_field(gear: IsoGear) -> str:
    return (
        "tip_alteration_coefficient"
        if gear.tip_alteration_coefficient is not None
        else ("tip_diameter_mm")
    )


def _circle_violations(pair: IsoPairGeometry, table: IsoDerivedGeometry) -> list[Violation]:
    problems: list[Violation] = []
    for name, body, row in (("pinion", pair.pinion, table.pinion), ("gear", pair.gear, table.gear)):
        root_inside = (
            row.root_diameter_mm > row.tip_diameter_mm
            if body.internal
            else (row.root_diameter_mm < row.tip_diameter_mm)
        )
        if not root_inside:
            side = "outside" if body.internal else "inside"
            problems.append(
                ((name, "root_diameter_mm"), f"the root circle must lie {side} the tip circle")
            )
        if row.tip_diameter_mm <= row.base_diameter_mm:
            problems.append(
                (
                    (name, _tip_field(body)),
                    (
                        f"tip circle d_a = {row.tip_diameter_mm:.4f} mm must lie outside the base "
                        f"circle d_b = {row.base_diameter_mm:.4f} mm"
                    ),
                )
            )
    return problems


def _tooth_violations(pair: IsoPairGeometry, table: IsoDerivedGeometry) -> list[Violation]:
    """Undercut by the basic rack and pointed tips."""
    t = _transverse(pair)
    problems: list[Violation] = []
    s_min = pair.min_tip_thickness_coefficient * t.m_n
    for name, body, row in (("pinion", pair.pinion, table.pinion), ("gear", pair.gear, table.gear)):
        x_e = generating_shift(body, t)
        if row.min_profile_shift is not None and x_e < row.min_profile_shift - 1e-9:
            problems.append(
                (
                    (name, "profile_shift"),
                    (
                        f"generating profile shift x_E = {x_e:.4f} is below x_min = "
                        f"{row.min_profile_shift:.4f} for z = {body.teeth}: the basic rack "
                        "undercuts the root (undercut)"
                    ),
                )
            )
        if row.tip_normal_thickness_mm < s_min:
            problems.append(
                (
                    (name, _tip_field(body)),
                    (
                        "normal tooth thickness at the tip s_an = "
                        f"{row.tip_normal_thickness_mm:.4f} mm is below "
                        f"{pair.min_tip_thickness_coefficient:g} m_n = {s_min:.4f} mm (pointed tip)"
                    ),
                )
            )
    return problems


def _center_distance_violations(
    pair: IsoPairGeometry, table: IsoDerivedGeometry
) -> list[Violation]:
    """The given a against the backlash-free a_w of the generating shifts.

    Backlash grows with a for an external pair and shrinks with it for an internal one; a may sit
    on the tight side by at most :data:`CENTER_DISTANCE_UNDERSHOOT` m_n, on the loose side by the
    allowance (default :data:`DEFAULT_BACKLASH_ALLOWANCE` m_n).
    """
    if pair.center_distance_mm is None:
        return []
    m_n = pair.normal_module_mm
    a_w = backlash_free_center_distance_mm(pair)
    allowance = pair.center_distance_allowance_mm
    loose = DEFAULT_BACKLASH_ALLOWANCE * m_n if allowance is None else allowance
    sign = -1.0 if table.internal else 1.0
    excess = sign * (pair.center_distance_mm - a_w)
    if -CENTER_DISTANCE_UNDERSHOOT * m_n <= excess <= loose:
        return []
    reason = (
        "the teeth would jam (negative backlash)"
        if excess < 0
        else f"more backlash than the allowance of {loose:.4f} mm"
    )
    return [
        (
            ("center_distance_mm",),
            (
                f"centre distance {pair.center_distance_mm:.4f} mm is inconsistent with the "
                f"profile shifts: their backlash-free centre distance is {a_w:.4f} mm, so {reason}"
            ),
        )
    ]


def _mesh_violations(pair: IsoPairGeometry, table: IsoDerivedGeometry) -> list[Violation]:
    """Involute interference (SAP below the base circle or the root form) and tip clearance."""
    t1t2, start, end = _line_of_action(pair)
    gear_roll = t1t2 - end if not table.internal else end + t1t2
    pinion_tip = ("pinion", _tip_field(pair.pinion))
    gear_tip = ("gear", _tip_field(pair.gear))
    problems: list[Violation] = []
    for tip, mate, roll, row in (
        (gear_tip, "pinion", start, table.pinion),
        (pinion_tip, "gear", gear_roll, table.gear),
    ):
        beyond = row.start_of_active_profile_mm - row.root_form_diameter_mm
        if roll < 0:
            problems.append(
                (
                    tip,
                    (
                        f"this tip circle reaches beyond the {mate}'s base-circle tangency point: "
                        f"the {mate}'s SAP would lie below its base circle (involute interference)"
                    ),
                )
            )
        elif (beyond > 1e-9) if row.internal else (beyond < -1e-9):
            problems.append(
                (
                    tip,
                    (
                        f"this tip meets the {mate} at d_Nf = "
                        f"{row.start_of_active_profile_mm:.4f} mm, beyond its root form diameter "
                        f"d_Ff = {row.root_form_diameter_mm:.4f} mm (involute interference)"
                    ),
                )
            )
    c_min = pair.min_tip_clearance_coefficient * pair.normal_module_mm
    for tip, row, mate in ((pinion_tip, table.pinion, "gear"), (gear_tip, table.gear, "pinion")):
        if row.tip_clearance_mm < c_min:
            problems.append(
                (
                    tip,
                    (
                        f"tip clearance c = {row.tip_clearance_mm:.4f} mm to the "
                        f"{mate}'s root circle is below "
                        f"{pair.min_tip_clearance_coefficient:g} m_n = {c_min:.4f} mm"
                    ),
                )
            )
    if table.contact_ratio_total < 1:
        problems.append(
            (
                pinion_tip,
                (
                    f"total contact ratio ε_γ = {table.contact_ratio_total:.3f} is below 1: the "
                    "gears do not mesh continuously"
                ),
            )
        )
    return problems


def _line_of_action(pair: IsoPairGeometry) -> tuple[float, float, float]:
    t = _transverse(pair)
    a = center_distance_mm(pair)
    alpha_w = acos(min(_reference_center_distance(pair, t) * cos(t.alpha_t) / a, 1.0))
    path = _path(_circles(pair.pinion, t), _circles(pair.gear, t), a, alpha_w)
    return path.t1t2, path.start, path.end


def geometry_violations(pair: IsoPairGeometry, table: IsoDerivedGeometry) -> list[Violation]:
    """Rules of ISO 21771 geometry as (field location, message), empty when all hold.

    Circles first (a later rule is meaningless without them), then undercut and pointed tips, the
    centre distance against the shifts, involute interference, tip clearance and ε_γ ≥ 1.
    """
    problems = _circle_violations(pair, table)
    if problems:
        return problems
    return (
        _tooth_violations(pair, table)
        + _center_distance_violations(pair, table)
        + _mesh_violations(pair, table)
    )
