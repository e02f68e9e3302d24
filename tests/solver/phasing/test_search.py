"""The vectorised phasing search against a plain loop over candidates using the rules module."""

import numpy as np
import pytest

from gearvib.solver.phasing.rules import phasing_rules
from gearvib.solver.phasing.search import (
    Block,
    Criteria,
    Requirement,
    gear_ratio,
    rank_order,
    search_block,
    vanishing_groups,
)
from gearvib.solver.planetary.assembly import (
    assembly_condition,
    diametrically_opposed_angles,
    equal_angles,
    spacing_pattern,
)


def criteria(harmonics: tuple[int, ...] = (1, 2, 3), **changes: object) -> Criteria:
    base = {
        "requirements": (Requirement(("torque", "axial_thrust"), harmonics),),
        "score_harmonics": 6,
        "ratio_kind": "sun-to-carrier",
        "target_ratio": 4.0,
        "ratio_tolerance": 0.05,
        "check_neighbours": False,
        "rank_by": "suppression",
        "max_results": 10_000,
    }
    return Criteria(**(base | changes))


SPACING_CASES = [("equal", 3), ("equal", 4), ("equal", 6)] + [
    ("diametrically-opposed", planets) for planets in (4, 6)
]
"""Diametrically opposed spacing needs an even planet count: (diametrically-opposed, 3) is no
layout, so it is not a case."""


@pytest.mark.parametrize(("spacing", "planets"), SPACING_CASES)
def test_vanishing_groups_match_rules(spacing: str, planets: int) -> None:
    sun = np.arange(12, 40)
    in_plane, axial = vanishing_groups(sun, planets, spacing, 8)
    compared = 0
    for row, z_s in enumerate(sun):
        angles = equal_angles(planets)
        if spacing != "equal":
            angles = diametrically_opposed_angles(
                planets, int(z_s), int(z_s) + 60 + 2 * (planets == 4)
            )
            if spacing_pattern(angles) != "diametrically-opposed":
                continue
        rules = phasing_rules(int(z_s), int(z_s) + 60, angles, 8)
        assert in_plane[row].tolist() == [
            h.vanishing["carrier"].radial_force for h in rules.harmonics
        ]
        assert axial[row].tolist() == [h.vanishing["carrier"].torque for h in rules.harmonics]
        compared += 1
    assert compared >= len(sun) // 2, f"only {compared} sun tooth counts were compared"


def brute_force(block: Block, crit: Criteria) -> set[tuple[int, int]]:
    found = set()
    for z_s in range(block.sun_teeth[0], block.sun_teeth[1] + 1):
        for z_p in range(block.planet_teeth[0], block.planet_teeth[1] + 1):
            z_r = z_s + 2 * z_p
            if not block.ring_teeth[0] <= z_r <= block.ring_teeth[1]:
                continue
            if block.spacing == "equal":
                angles = equal_angles(block.planet_count)
            else:
                angles = diametrically_opposed_angles(block.planet_count, z_s, z_r)
                if spacing_pattern(angles) != "diametrically-opposed":
                    continue
            if not assembly_condition(z_s, z_r, angles).assemblable:
                continue
            if abs(1 + z_r / z_s - crit.target_ratio) > crit.ratio_tolerance * crit.target_ratio:
                continue
            rules = phasing_rules(z_s, z_r, angles, max(crit.requirements[0].harmonics))
            if all(
                h.vanishing[m].torque for h in rules.harmonics for m in ("sun", "ring", "carrier")
            ):
                found.add((z_s, z_r))
    return found


@pytest.mark.parametrize(
    "spacing,planets,harmonics",
    [("equal", 3, (1, 2)), ("equal", 5, (1, 2, 3)), ("diametrically-opposed", 4, (1,))],
)
def test_search_block_matches_brute_force(spacing: str, planets: int, harmonics: tuple) -> None:
    block = Block(planets, spacing, (12, 40), (40, 160), (6, 80))
    crit = criteria(harmonics)
    result = search_block(block, crit)
    assert set(zip(result.sun_teeth.tolist(), result.ring_teeth.tolist())) == brute_force(
        block, crit
    )
    assert result.matches == len(result.sun_teeth) > 0
    assert np.all(np.diff(-result.score) >= 0)


def test_impossible_targets_find_nothing() -> None:
    """N = 3: p = 3 is always in-phase (3Z_s mod 3 = 0); opposed planets: p = 2 always in-phase."""
    assert (
        search_block(
            Block(3, "equal", (12, 60), (40, 200), (6, 90)), criteria((3,), target_ratio=None)
        ).matches
        == 0
    )
    opposed = Block(6, "diametrically-opposed", (12, 60), (40, 200), (6, 90))
    assert search_block(opposed, criteria((2,), target_ratio=None)).matches == 0
    assert search_block(opposed, criteria((1,), target_ratio=None)).matches > 0


def test_neighbour_check_removes_crowded_sets() -> None:
    block = Block(8, "equal", (12, 30), (40, 200), (6, 90))
    free = search_block(block, criteria(requirements=(), target_ratio=None))
    checked = search_block(
        block, criteria(requirements=(), target_ratio=None, check_neighbours=True)
    )
    assert checked.matches < free.matches
    gap = np.sin(np.pi / 8)
    assert np.all((checked.sun_teeth + checked.planet_teeth) * gap > checked.planet_teeth + 2)


def test_gear_ratios() -> None:
    sun, ring = np.array([30]), np.array([70])
    assert gear_ratio(sun, ring, "sun-to-carrier")[0] == pytest.approx(1 + 70 / 30)
    assert gear_ratio(sun, ring, "ring-to-carrier")[0] == pytest.approx(1 + 30 / 70)
    assert gear_ratio(sun, ring, "sun-to-ring")[0] == pytest.approx(70 / 30)


def test_rank_order() -> None:
    score = np.array([0.5, 0.9, 0.9, 0.1])
    error = np.array([0.0, 0.02, 0.01, 0.0])
    sun = np.array([20, 21, 22, 23])
    assert rank_order(score, error, sun, sun + 40, "suppression").tolist() == [2, 1, 0, 3]
    assert rank_order(score, error, sun, sun + 40, "ratio-error").tolist() == [0, 3, 2, 1]
