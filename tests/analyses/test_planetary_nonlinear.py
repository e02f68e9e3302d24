"""The nonlinear option of ``planetary-response``: which set it integrates, and a mistuned set's
per-harmonic checks through a whole job."""

from typing import Any

import numpy as np
import pytest
from planetary_nonlinear_cases import nonlinear_design

from gearvib.analyses.planetary_mesh_overrides import nonlinear_set, pattern_springs
from gearvib.jobs.inline import run_job_inline
from gearvib.schemas.gear_pair import GivenStiffness
from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.mesh.grid_force import grid_force_kernel
from gearvib.solver.phasing.nonlinear_rules import set_mesh_phases
from gearvib.solver.planetary.gear_design import gear_set
from gearvib.solver.planetary.nonlinear import (
    NonlinearSetup,
    mesh_force_vector,
    prepare_nonlinear,
    static_state,
)

K_C, K_B = 256.0, 4494.0
"""k_c (N/(mm·µm)) and k_b (N/µm) of tests/data/planetary_nonlinear_p4.json, both meshes."""


def _mistuned_document() -> dict[str, Any]:
    """The helical test set with planet 2's sun-planet mesh k 5 % above the derived one."""
    document = nonlinear_design(False)
    tuned = gear_set(PlanetaryGearsDesign.model_validate(document)).design.sun_planet_mesh
    stiffer = tuned.model_dump() | {"k_N_per_m": 1.05 * tuned.k_N_per_m}
    return document | {"planet_overrides": [{"planet": 2, "sun_planet_mesh": stiffer}]}


def _short_job(design: dict[str, Any], **nonlinear: Any) -> dict[str, Any]:
    """``design`` swept 800–1000 Hz, 2 nonlinear points each way of at most 6 cycles, 5 %
    damping, with the further ``nonlinear`` options."""
    return {
        "analysis": "planetary-response",
        "design": design,
        "options": {
            "mesh_frequency_start_Hz": 800.0,
            "mesh_frequency_stop_Hz": 1000.0,
            "mesh_frequency_points": 3,
            "harmonics": 1,
            "damping_ratio": 0.05,
            "nonlinear": {
                "mesh_frequency_start_Hz": 800.0,
                "mesh_frequency_stop_Hz": 1000.0,
                "mesh_frequency_points": 2,
                "max_cycles": 6,
                **nonlinear,
            },
        },
    }


def test_a_planet_override_mesh_mistunes_its_contact_line_mesh() -> None:
    """Planet 2's sun-planet mesh overridden with k 5 % above the derived one: that planet's
    contact-line mesh gets k_c, k_b 5 % above the design's (256 N/(mm·µm), 4494 N/µm), every
    other mesh keeps them, and the linear model's k of the mesh is the scaled mesh's tangent mean
    (above planet 1's, below 1.05 times it: less deflection at the same load, less contact)."""
    tuned = gear_set(PlanetaryGearsDesign.model_validate(nonlinear_design(False))).design
    gears = nonlinear_set(PlanetaryGearsDesign.model_validate(_mistuned_document()))
    for mesh in gears.meshes:
        factor = 1.05 if (mesh.mesh, mesh.planet) == ("sun-planet", 2) else 1.0
        spec = mesh.pair.mesh_stiffness
        assert isinstance(spec, GivenStiffness)
        assert spec.k_c_N_per_mm_per_um == pytest.approx(factor * K_C, rel=1e-12)
        assert spec.k_b_N_per_um == pytest.approx(factor * K_B, rel=1e-12)
    (override,) = gears.design.planet_overrides
    assert override.planet == 2 and override.sun_planet_mesh is not None
    k = tuned.sun_planet_mesh.k_N_per_m
    assert k < override.sun_planet_mesh.k_N_per_m < 1.05 * k


def test_a_mistuned_job_reports_its_harmonics_on_the_counterpart_modes() -> None:
    """The mistuned set through a whole job (2 points each way): every point's harmonics 1 … 4
    are measured on the tuned counterpart's modes, with Table 6.1's cancelled loads (Z_s = 30,
    N = 4: odd p everything, even p radial force and tilting moment) and finite leaks."""
    points = run_job_inline(_short_job(_mistuned_document()))["nonlinear_points"]
    assert [p["sweep"] for p in points] == ["linear"] * 2 + ["up"] * 2 + ["down"] * 2
    every = ["radial_force_N", "tilting_moment_Nm", "axial_thrust_N", "torque_Nm"]
    for point in points:
        assert point["mode_basis"] == "tuned equally spaced counterpart"
        for h in point["harmonics"]:
            cancelled = every if h["harmonic"] % 2 else every[:2]
            assert h["cancelled"] == {m: cancelled for m in ("sun", "ring", "carrier")}
            assert h["leak_amplitude_ratio"] > 1e-4 and h["cancellation_ratio"] > 1e-5


def test_carrier_input_details_and_per_point_loads_through_a_job() -> None:
    """The helical test set driven by the carrier, 2 points each way and a detail at 880 Hz
    (nearest point 800 Hz): every point gives the ring-fixed speeds (Z_r n_c = f_m), motions of
    the 3 + 4 bodies, 14 bearing loads, 8 mesh loads and 4-harmonic spectra; the detail comes once
    per direction with 256 samples of each mesh's DTE and force, the central members' six
    coordinates and 8 contact patterns of non-negative load; its force history's mean is the
    point's mean mesh force (1e-12)."""
    job = _short_job(nonlinear_design(False), input_member="carrier", detail_frequencies_Hz=[880.0])
    result = run_job_inline(job)
    points = result["nonlinear_points"]
    for point in points:
        assert 70 * point["carrier_speed_rpm"] / 60 == pytest.approx(point["mesh_frequency_Hz"])
        assert len(point["motions"]) == 7 and len(point["bearing_loads"]) == 14
        assert len(point["mesh_loads"]["mean_force_N"]) == 8
        assert np.array(point["spectrum"]["dte_um"]).shape == (8, 4)
    details = result["nonlinear_details"]
    assert [(d["sweep"], d["mesh_frequency_Hz"]) for d in details] == [
        ("up", 800.0),
        ("down", 800.0),
    ]
    for detail in details:
        assert detail["requested_frequency_Hz"] == 880.0
        assert (
            np.array(detail["dte_um"]).shape == np.array(detail["mesh_force_N"]).shape == (8, 256)
        )
        assert set(detail["members"]) == {"sun", "ring", "carrier"}
        assert len(detail["members"]["carrier"]["beta_urad"]) == 256
        assert len(detail["contact_patterns"]) == 8
        assert all(np.min(p["load_N_per_mm"]) >= 0 for p in detail["contact_patterns"])
        (point,) = [
            p for p in points if p["sweep"] == detail["sweep"] and p["mesh_frequency_Hz"] == 800.0
        ]
        assert np.mean(detail["mesh_force_N"], axis=1) == pytest.approx(
            point["mesh_loads"]["mean_force_N"], rel=1e-12
        )


def _mesh_tangent(setup: NonlinearSetup, mesh: int) -> np.ndarray:
    """Cycle-mean [[∂F/∂d, ∂F/∂t], [∂M/∂d, ∂M/∂t]] of mesh ``mesh`` at the static state (1000 Hz
    grid, 32 positions, central differences of 1 nm and 10 nrad along q moving only d or t)."""
    steps = setup.steps_per_cycle(1000.0)
    args = setup.grid_args(steps)
    q_static = static_state(setup, steps)
    delta, tilt = setup.couplings.dense_rows(setup.dof_count)
    directions = np.linalg.pinv(np.array([delta[mesh], tilt[mesh]]))
    tangent = np.zeros((2, 2))
    for position in np.arange(32) / 32:
        for column, step in enumerate((1e-9, 1e-8)):
            u = directions[:, column] * step
            plus = mesh_force_vector(setup, q_static + u, position, grid_force_kernel, args)[1]
            minus = mesh_force_vector(setup, q_static - u, position, grid_force_kernel, args)[1]
            tangent[:, column] += (plus[:, mesh] - minus[:, mesh]) / (2 * step) / 32
    return tangent


def test_an_override_keeps_its_kappa_and_centre_apart_from_the_scaled_stiffness() -> None:
    """Every segment in contact (ε_β = 1.01): planet 2's sun-planet mesh overridden with the
    derived k, 1.5 × κ and c 2 mm off. The linear model's spring of that mesh has exactly the
    override's κ and c. Its contact-line mesh, pattern moved to c and Δκ = κ − κ_own in parallel,
    has the cycle-mean tangent of planet 1's untouched sun-planet mesh (measured about that
    mesh's own c) plus Δκ in ∂M/∂t: every entry within 1e-6 of √(diagonal products) (measured
    8.7e-12). Without the correction (the scaled model's own κ and c, the pattern where the pair
    puts it) ∂F/∂t is off by k · 2 mm · cos ψ (1e-6, measured 5e-11): the rows measure d 2 mm
    from the pattern's centre."""
    document = nonlinear_design(True)
    tuned = gear_set(PlanetaryGearsDesign.model_validate(document)).design.sun_planet_mesh
    moved = tuned.model_dump() | {
        "kappa_Nm_per_rad": 1.5 * tuned.kappa_Nm_per_rad,
        "center_of_stiffness_mm": tuned.center_of_stiffness_mm + 2.0,
    }
    given = PlanetaryGearsDesign.model_validate(
        document | {"planet_overrides": [{"planet": 2, "sun_planet_mesh": moved}]}
    )
    gears = nonlinear_set(given)
    (override,) = gears.design.planet_overrides
    assert override.sun_planet_mesh is not None
    assert override.sun_planet_mesh.kappa_Nm_per_rad == moved["kappa_Nm_per_rad"]
    assert override.sun_planet_mesh.center_of_stiffness_mm == moved["center_of_stiffness_mm"]
    own = pattern_springs(given, gears)
    assert list(own) == ["sun-planet-2"]
    phases = set_mesh_phases(gears)
    corrected = prepare_nonlinear(gears, phases, 0.05, pattern_springs=own)
    k, kappa = corrected.couplings.stiffness[1]
    assert kappa == moved["kappa_Nm_per_rad"]
    extra = kappa - own["sun-planet-2"].kappa_Nm_per_rad
    assert corrected.couplings.tilt_correction.tolist() == [0, extra] + [0] * 6
    untouched, shifted = _mesh_tangent(corrected, 0), _mesh_tangent(corrected, 1)
    shifted[1, 1] -= extra
    scale = np.sqrt(np.outer(np.diag(untouched), np.diag(untouched)))
    assert np.abs((shifted - untouched) / scale).max() <= 1e-6
    plain = _mesh_tangent(prepare_nonlinear(gears, phases, 0.05), 1)
    cos_psi = corrected.couplings.cos_psi[1]
    assert abs(plain[0, 1] - untouched[0, 1]) == pytest.approx(k * 2e-3 * cos_psi, rel=1e-6)
