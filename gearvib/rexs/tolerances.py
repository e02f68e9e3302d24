"""Centre-distance allowance of a DIN 3964 tolerance field.

DIN 3964 (1980) gives the centre-distance allowances as the symmetric ISO 286 fields js5 to js11:
A_a = ±IT/2. The ISO 286-1 standard tolerance is IT = k i with the tolerance unit
i = 0.45 D^(1/3) + 0.001 D (µm, D in mm the geometric mean of the nominal size step) and
k = 7, 10, 16, 25, 40, 64, 100 for grades 5 to 11 (e.g. IT7 = 30 µm for 50 < a ≤ 80 mm).
"""

from bisect import bisect_left
from math import sqrt

from gearvib.rexs.errors import RexsError

_STEPS_MM = (3, 6, 10, 18, 30, 50, 80, 120, 180, 250, 315, 400, 500, 630, 800, 1000, 1250)
_GRADE_FACTORS = {5: 7, 6: 10, 7: 16, 8: 25, 9: 40, 10: 64, 11: 100}


def iso286_tolerance_um(grade: int, size_mm: float) -> float:
    """ISO 286-1 standard tolerance IT``grade`` for a nominal size, µm (unrounded)."""
    index = bisect_left(_STEPS_MM, size_mm)
    if size_mm <= 0 or index == 0 or index >= len(_STEPS_MM):
        raise ValueError(f"size {size_mm} mm is outside 3 to 1250 mm")
    step_mean = sqrt(_STEPS_MM[index - 1] * _STEPS_MM[index])
    unit = 0.45 * step_mean ** (1 / 3) + 0.001 * step_mean
    return _GRADE_FACTORS[grade] * unit


def din3964_allowance_mm(field: int, center_distance_mm: float, element: str) -> float:
    """Half width A_a of DIN 3964 tolerance field ``field`` at ``center_distance_mm``, mm."""
    if field not in _GRADE_FACTORS:
        raise RexsError(element, f"DIN 3964 tolerance field {field} is not one of 5 to 11")
    try:
        return iso286_tolerance_um(field, center_distance_mm) / 2 * 1e-3
    except ValueError as error:
        raise RexsError(element, f"DIN 3964 allowance: {error}") from None
