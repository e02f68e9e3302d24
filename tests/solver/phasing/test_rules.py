"""Tables 6.1 and 6.2 against a brute-force sum of phased, rotated load vectors.

Reference: dissertation Chapter 6. The brute force takes random complex 3-D force and moment
amplitudes, gives planet i the mesh phase pZ_sα_i (and −pZ_rα_i on the ring) in full, without
reducing it to k, turns the vectors by α_i (Eq. 6.5), adds them (Eq. 6.6) and looks which
components vanish (tolerance 1e-9 of the full addition).
"""

import numpy as np
import pytest

from gearvib.solver.phasing.rules import phasing_rules
from gearvib.solver.planetary.assembly import diametrically_opposed_angles, equal_angles

RNG = np.random.default_rng(6)


def brute_force(angles: np.ndarray, teeth: int, harmonic: int) -> tuple[bool, bool]:
    """(in-plane vanishes, axial vanishes) from a random load pair summed over the planets."""
    f = RNG.normal(size=3) + 1j * RNG.normal(size=3)
    m = RNG.normal(size=3) + 1j * RNG.normal(size=3)
    net_f, net_m = np.zeros(3, complex), np.zeros(3, complex)
    for alpha in angles - angles[0]:
        q = np.array(
            [[np.cos(alpha), -np.sin(alpha), 0], [np.sin(alpha), np.cos(alpha), 0], [0, 0, 1]]
        )
        phase = np.exp(1j * harmonic * teeth * alpha)
        net_f += q @ (f * phase)
        net_m += q @ (m * phase)
    scale = len(angles) * (np.linalg.norm(f) + np.linalg.norm(m))
    in_plane = max(abs(net_f[0]), abs(net_f[1]), abs(net_m[0]), abs(net_m[1])) < 1e-9 * scale
    axial = max(abs(net_f[2]), abs(net_m[2])) < 1e-9 * scale
    return in_plane, axial


TABLE_6_1 = {  # category → (radial/tilting vanish, thrust/torque vanish, planet relation)
    "in-phase": (True, False, "identical"),
    "sequential-phase": (False, True, "rotated"),
    "counter-phase": (True, True, "multiples"),
}


@pytest.mark.parametrize("planets", range(3, 9))
def test_table_6_1_equal_spacing(planets: int) -> None:
    angles = equal_angles(planets)
    seen = set()
    for sun in range(12, 12 + 2 * planets):
        ring = next(sun + 2 * zp for zp in range(20, 40) if (2 * sun + 2 * zp) % planets == 0)
        rules = phasing_rules(sun, ring, angles, 2 * planets)
        for h in rules.harmonics:
            k = h.harmonic * sun % planets
            assert h.k == k
            expected = (
                "in-phase"
                if k == 0
                else "sequential-phase"
                if k in (1, planets - 1)
                else "counter-phase"
            )
            assert h.category == expected == h.ring_category
            in_plane, axial, relation = TABLE_6_1[expected]
            for member in ("sun", "ring", "carrier"):
                loads = h.vanishing[member]
                assert (loads.radial_force, loads.tilting_moment) == (in_plane, in_plane)
                assert (loads.axial_thrust, loads.torque) == (axial, axial)
            assert h.planet_relation == relation
            assert brute_force(angles, sun, h.harmonic) == (in_plane, axial)
            assert brute_force(angles, -ring, h.harmonic) == (in_plane, axial)
            w = np.mod(k * np.arange(planets) / planets, 1.0) * 360  # Eq. (6.26)
            assert np.allclose(
                np.exp(1j * np.radians(h.planet_multipliers_deg)), np.exp(1j * np.radians(w))
            )
            seen.add(expected)
    assert seen == ({"in-phase", "sequential-phase"} if planets == 3 else set(TABLE_6_1))


@pytest.mark.parametrize("planets", [2, 4, 6, 8])
def test_table_6_2_diametrically_opposed(planets: int) -> None:
    for trial in range(6):
        sun = 13 + trial
        if planets == 2:
            angles = np.array([0.0, np.pi])
        else:
            half = np.sort(RNG.uniform(0.05, np.pi - 0.05, planets // 2 - 1))
            angles = np.concatenate([[0.0], half, [np.pi], half + np.pi])
        ring = sun + 2 * 30
        rules = phasing_rules(sun, ring, angles, 8)
        assert rules.spacing == ("equal" if planets == 2 else "diametrically-opposed")
        for h in rules.harmonics:
            k_even = h.harmonic * sun % 2 == 0
            if planets > 2:
                assert h.k == h.harmonic * sun
                assert h.category == ("in-phase" if k_even else "out-of-phase")
            in_plane, axial = brute_force(angles, sun, h.harmonic)
            assert (in_plane, axial) == (k_even, not k_even)  # Table 6.2
            loads = h.vanishing["sun"]
            assert (loads.radial_force, loads.axial_thrust) == (in_plane, axial)


def test_default_opposed_positions_follow_table_6_2() -> None:
    angles = diametrically_opposed_angles(6, 31, 73)
    rules = phasing_rules(31, 73, angles, 6)
    assert rules.spacing == "diametrically-opposed"
    for h in rules.harmonics:
        odd = h.harmonic % 2 == 1
        assert h.vanishing["carrier"].torque == odd and h.vanishing["carrier"].radial_force == (
            not odd
        )
        assert h.mode_types == (("translational-tilting",) if odd else ("rotational-axial",))


def test_general_spacing_matches_brute_force() -> None:
    angles = np.radians([0.0, 100.0, 215.0, 290.0, 333.0])
    rules = phasing_rules(29, 87, angles, 12)
    assert rules.spacing == "general"
    for h in rules.harmonics:
        loads = h.vanishing["sun"]
        assert (loads.radial_force, loads.axial_thrust) == brute_force(angles, 29, h.harmonic)
        assert h.category == "out-of-phase"


def test_offset_equal_custom_angles_use_table_6_1() -> None:
    shifted = phasing_rules(30, 70, np.radians([17.0, 107.0, 197.0, 287.0]), 4)
    plain = phasing_rules(30, 70, equal_angles(4), 4)
    assert shifted.spacing == "equal"
    assert [h.category for h in shifted.harmonics] == [h.category for h in plain.harmonics]


def test_mode_types_by_category() -> None:
    """In-phase → rotational-axial, sequential → translational-tilting, counter → planet."""
    expected = {
        "in-phase": ("rotational-axial",),
        "sequential-phase": ("translational-tilting",),
        "counter-phase": ("planet",),
    }
    rules = phasing_rules(31, 71, equal_angles(6), 12)
    assert {h.category for h in rules.harmonics} == set(expected)
    for h in rules.harmonics:
        assert h.mode_types == expected[h.category]


def test_sun_and_ring_phases_agree_only_when_assemblable() -> None:
    good = phasing_rules(30, 70, equal_angles(4), 1).planets
    assert [p.sun_planet_phase_cycles for p in good] == pytest.approx([0, 0.5, 0, 0.5])
    assert [p.ring_planet_phase_cycles for p in good] == pytest.approx([0, 0.5, 0, 0.5])
    bad = phasing_rules(30, 71, equal_angles(4), 3)
    assert [p.ring_planet_phase_cycles for p in bad.planets] != pytest.approx(
        [p.sun_planet_phase_cycles for p in bad.planets]
    )
    assert [h.k_ring for h in bad.harmonics] == [-71 % 4, -142 % 4, -213 % 4]
