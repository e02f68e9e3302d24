"""Assembly condition, spacing patterns and neighbour clearance (Section 6.3)."""

import numpy as np
import pytest

from gearvib.solver.planetary.assembly import (
    assembly_condition,
    diametrically_opposed_angles,
    equal_angles,
    equal_spacing_assemblable,
    opposed_min_gap_rad,
    spacing_pattern,
)
from gearvib.solver.planetary.geometry import neighbours_clear


def test_table_5_1_equal_spacing_assembly() -> None:
    """Z_s + Z_r = 100: N = 4 and 5 assemble, N = 3 does not (100/3 ∉ ℤ)."""
    for planets in (4, 5):
        assert assembly_condition(30, 70, equal_angles(planets)).assemblable
    three = assembly_condition(30, 70, equal_angles(3))
    assert not three.assemblable and three.angle_step_deg == pytest.approx(3.6)
    nearest = [p.nearest_angle_deg for p in three.planets]
    assert nearest == pytest.approx([0.0, 118.8, 241.2])  # 33 and 67 steps of 3.6°
    assert all(abs(p.deviation_deg) <= 1.8 + 1e-12 for p in three.planets)
    assert assembly_condition(30, 70, np.radians(nearest)).assemblable


def test_vectorised_equal_rule_matches_the_angle_check() -> None:
    sun, ring = np.meshgrid(np.arange(12, 40), np.arange(40, 90), indexing="ij")
    sun, ring = sun.ravel(), ring.ravel()
    for planets in range(2, 9):
        fast = equal_spacing_assemblable(sun, ring, planets)
        slow = [
            assembly_condition(int(s), int(r), equal_angles(planets)).assemblable
            for s, r in zip(sun, ring)
        ]
        assert fast.tolist() == slow


def test_diametrically_opposed_positions() -> None:
    angles = diametrically_opposed_angles(4, 31, 71)  # 102 teeth: not divisible by 4, even
    assert spacing_pattern(angles) == "diametrically-opposed"
    assert assembly_condition(31, 71, angles).assemblable
    assert np.degrees(angles[1]) == pytest.approx(26 * 360 / 102)  # nearest step to 90°
    odd_sum = diametrically_opposed_angles(4, 31, 72)
    assert not assembly_condition(31, 72, odd_sum).assemblable
    assert spacing_pattern(diametrically_opposed_angles(4, 30, 70)) == "equal"
    assert spacing_pattern(np.radians([0, 80, 190, 300])) == "general"


def test_opposed_min_gap_matches_explicit_positions() -> None:
    sun = np.array([31, 17, 45, 23])
    ring = np.array([71, 77, 101, 85])
    for planets in (4, 6, 8):
        gaps = opposed_min_gap_rad(sun, ring, planets)
        for s, r, gap in zip(sun, ring, gaps):
            a = np.sort(np.mod(diametrically_opposed_angles(planets, int(s), int(r)), 2 * np.pi))
            explicit = np.diff(np.concatenate([a, a[:1] + 2 * np.pi])).min()
            assert gap == pytest.approx(explicit, abs=1e-12)


def test_neighbour_clearance_against_geometry() -> None:
    """Tip circles (Z_p + 2)m against the chord 2a sin(π/N), a = (Z_s + Z_p)m/2."""
    for sun, planet, planets in [(30, 20, 4), (30, 20, 6), (12, 30, 5), (60, 20, 8), (20, 40, 3)]:
        chord = (sun + planet) * np.sin(np.pi / planets)
        gap = np.array([2 * np.pi / planets])
        assert neighbours_clear(np.array([sun]), np.array([planet]), gap)[0] == (chord > planet + 2)
    assert neighbours_clear(np.array([30]), np.array([20]), np.array([np.pi / 2]))[0]
    assert not neighbours_clear(np.array([12]), np.array([30]), np.array([2 * np.pi / 5]))[0]
