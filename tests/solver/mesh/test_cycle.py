"""Mesh cycle (Sections 2.3.3–2.3.4): symmetry of spur pairs, helical asymmetry, twist moments,
discretization convergence, contact pattern."""

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.cycle import run_mesh_cycle


def _design(name: str, **changes: object) -> GearPairDesign:
    document = load_example(f"mesh--{name}")["design"]
    document.update(changes)
    return GearPairDesign.model_validate(document)


def test_aligned_unmodified_spur_is_centred_and_twist_free() -> None:
    """Section 2.3.4: aligned spur gears generate no
    twist moments (Ā_p = Ā_g = 0), c̄ at mid face."""
    cycle = run_mesh_cycle(_design("table2.1-unmodified-spur"), positions=32)
    assert cycle.converged.all()
    assert np.abs(cycle.values["c_bar_m"]).max() < 1e-12
    moments = (
        np.abs(cycle.values["pinion_twist_moment_Nm"]).max()
        + np.abs(cycle.values["gear_twist_moment_Nm"]).max()
    )
    assert moments < 1e-9 * 200.0


def test_spur_twist_stiffness_symmetric_helical_asymmetric() -> None:
    """Section 2.3.3: k_pt symmetric about γ = 0 for spur, asymmetric for helical (b̄ sin ψ)."""
    means = {}
    for name in ("table2.1-unmodified-spur", "table2.1-unmodified-helical"):
        for sign in (1, -1):
            cycle = run_mesh_cycle(
                _design(name, relative_twist_deg=sign * 0.02), positions=16, pattern_cells=None
            )
            assert cycle.converged.all()
            means[name, sign] = (
                cycle.mean("k_t_Nm_per_rad"),
                cycle.mean("k_pt"),
                cycle.mean("k_gt"),
            )
    spur_plus, spur_minus = (
        means["table2.1-unmodified-spur", 1],
        means["table2.1-unmodified-spur", -1],
    )
    np.testing.assert_allclose(spur_plus, spur_minus, rtol=1e-9)
    helical_plus, helical_minus = (
        means["table2.1-unmodified-helical", 1],
        means["table2.1-unmodified-helical", -1],
    )
    assert abs(helical_plus[1] - helical_minus[1]) > 0.01 * helical_plus[1]
    # Spur pairs twisted either way give equal and opposite moments (k_t γ only).
    twisted = run_mesh_cycle(
        _design("table2.1-unmodified-spur", relative_twist_deg=0.04),
        positions=8,
        pattern_cells=None,
    )
    np.testing.assert_allclose(
        twisted.values["pinion_twist_moment_Nm"], -twisted.values["gear_twist_moment_Nm"], rtol=1e-9
    )
    assert twisted.mean("pinion_twist_moment_Nm") != 0.0


def test_aligned_modified_helical_twist_moments_quarter_of_torque() -> None:
    """Section 2.3.4: fluctuating twist moments with a mean near 25 % of the transmitted torque."""
    cycle = run_mesh_cycle(_design("table2.1-modified-helical"), positions=64)
    assert cycle.converged.all() and cycle.residual.max() < 1e-9
    ratio_p = cycle.mean("pinion_twist_moment_Nm") / 200.0
    ratio_g = cycle.mean("gear_twist_moment_Nm") / 200.0
    assert 0.15 < ratio_p < 0.35 and 0.15 < ratio_g < 0.35
    assert ratio_p != pytest.approx(
        ratio_g, rel=0.02
    )  # "moments on the pinion and gear are different"
    assert cycle.rms_fluctuation("pinion_twist_moment_Nm") > 0.005 * 200.0
    assert cycle.rms_fluctuation("k_pt") > 0 and cycle.rms_fluctuation("k_ct") > 0


@pytest.mark.parametrize("name", ["table2.1-modified-helical", "table2.1-unmodified-helical"])
def test_discretization_converges_when_segments_double(name: str) -> None:
    design = _design(name)
    coarse = run_mesh_cycle(design, positions=32, segments_per_line=40, pattern_cells=None)
    fine = run_mesh_cycle(design, positions=32, segments_per_line=80, pattern_cells=None)
    for quantity in (
        "k_m_N_per_m",
        "k_t_Nm_per_rad",
        "approach_m",
        "pinion_twist_moment_Nm",
        "k_pt",
        "k_gt",
    ):
        assert coarse.mean(quantity) == pytest.approx(fine.mean(quantity), rel=0.01), quantity


def test_contact_pattern_grid() -> None:
    cycle = run_mesh_cycle(
        _design("table2.1-modified-helical"), positions=32, pattern_cells=(24, 16)
    )
    pattern = cycle.pattern
    assert pattern is not None
    assert pattern.mean_load_N_per_mm.shape == (24, 16)
    # Crowned gear: the load peaks away from the face edges and the relieved tip/root.
    face_profile = pattern.mean_load_N_per_mm.max(axis=0)
    assert (
        face_profile[len(face_profile) // 2] > face_profile[0]
        and face_profile[len(face_profile) // 2] > face_profile[-1]
    )
    state = cycle.states[0]
    peak = (state.force_N[state.length_m > 0] / state.length_m[state.length_m > 0]).max() * 1e-3
    assert pattern.instantaneous_load_N_per_mm.max() <= peak + 1e-9
    assert pattern.line_roll_angle_pinion_deg.shape[1] == 2
    assert np.all(np.diff(pattern.roll_angle_gear_deg) < 0)


def test_pattern_frames_follow_the_contact_lines() -> None:
    cycle = run_mesh_cycle(
        _design("table2.1-modified-helical"),
        positions=12,
        pattern_cells=(24, 16),
        pattern_position_index=5,
    )
    pattern = cycle.pattern
    assert pattern is not None
    assert [frame.position for frame in pattern.frames] == pytest.approx(cycle.positions.tolist())
    instant = pattern.frames[5]
    assert np.array_equal(instant.line_roll_angle_pinion_deg, pattern.line_roll_angle_pinion_deg)
    for frame, state in zip(pattern.frames, cycle.states):
        assert frame.load_N_per_mm.size > 0 and np.all(frame.load_N_per_mm > 0)
        # Segment loads times lengths give back the mesh force of the position (Eq. 2.5).
        loaded = (state.length_m > 0) & (state.force_N > 0)
        assert np.sum(frame.load_N_per_mm * 1e3 * state.length_m[loaded]) == pytest.approx(
            state.F_N, rel=1e-12
        )
        # Every segment centre lies on one of the nominal contact lines (roll angle × face plane).
        ends = np.stack([frame.line_roll_angle_pinion_deg, frame.line_face_position_mm], axis=-1)
        points = np.stack([frame.roll_angle_pinion_deg, frame.face_position_mm], axis=-1)
        start, direction = ends[:, 0], ends[:, 1] - ends[:, 0]
        relative = points[:, None, :] - start[None, :, :]
        cross = relative[..., 0] * direction[None, :, 1] - relative[..., 1] * direction[None, :, 0]
        distance = np.abs(cross) / np.linalg.norm(direction, axis=1)[None, :]
        assert np.all(distance.min(axis=1) < 1e-9 * np.abs(ends).max())
