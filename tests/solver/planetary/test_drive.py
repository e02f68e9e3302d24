"""Sun or carrier input with the ring fixed: torques, static equilibrium and member speeds.

Independent references: the static equilibrium of the whole set (the applied torques and the
ground bearings' rotation moments sum to zero about the axis), the planet-bearing path of the
carrier torque −(1 + Z_r/Z_s) T_s written from the tooth counts, and the Willis relation with
the ring fixed, n_s = n_c (1 + Z_r/Z_s), f_m = Z_r n_c.
"""

import numpy as np
import pytest
from planetary_nonlinear_cases import nonlinear_design

from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.mesh.grid_force import grid_force_kernel
from gearvib.solver.phasing.nonlinear_rules import set_mesh_phases
from gearvib.solver.planetary.drive import InputMember, member_speeds_rpm
from gearvib.solver.planetary.gear_design import gear_set
from gearvib.solver.planetary.model import CARRIER, RING, SUN
from gearvib.solver.planetary.nonlinear import (
    NonlinearSetup,
    mesh_force_vector,
    prepare_nonlinear,
    static_state,
)
from gearvib.solver.planetary.nonlinear_motions import bearing_force_histories

Z_S, Z_R = 30, 70
"""Tooth counts of tests/data/planetary_nonlinear_p4.json."""
BETA = 2
MESH_FREQUENCY_HZ = 1000.0


def _setup(input_member: InputMember) -> NonlinearSetup:
    gears = gear_set(PlanetaryGearsDesign.model_validate(nonlinear_design(False)))
    return prepare_nonlinear(gears, set_mesh_phases(gears), 0.05, input_member=input_member)


@pytest.fixture(scope="module")
def statics() -> dict[str, tuple[NonlinearSetup, np.ndarray]]:
    out: dict[str, tuple[NonlinearSetup, np.ndarray]] = {}
    members: tuple[InputMember, ...] = ("sun", "carrier")
    for member in members:
        setup = _setup(member)
        out[member] = setup, static_state(setup, setup.steps_per_cycle(MESH_FREQUENCY_HZ))
    return out


def _mean_mesh_forces(setup: NonlinearSetup, q: np.ndarray) -> np.ndarray:
    args = setup.grid_args(setup.steps_per_cycle(MESH_FREQUENCY_HZ))
    positions = np.arange(64) / 64
    return np.mean(
        [mesh_force_vector(setup, q, float(t), grid_force_kernel, args)[1][0] for t in positions],
        axis=0,
    )


def _ground_torques(setup: NonlinearSetup, q: np.ndarray) -> dict[str, float]:
    """Rotation moment of each central member's ground bearings on it (−k β), N·m."""
    forces = bearing_force_histories(setup, q[None])
    return {
        member: -sum(float(f[0, 5]) for name, f in forces.items() if name.startswith(member))
        for member in ("sun-bearing", "ring-bearing", "carrier-bearing")
    }


def test_carrier_input_applies_the_planet_bearing_torque_ratio(
    statics: dict[str, tuple[NonlinearSetup, np.ndarray]],
) -> None:
    """Carrier input: the carrier gets −(1 + Z_r/Z_s) T_s = −(1 + 70/30) T_s and the sun the
    output load T_s (1e-12); sun input: only the sun's β gets T_s."""
    sun, carrier = statics["sun"][0].torque, statics["carrier"][0].torque
    t_s = sun[6 * SUN + BETA]
    assert np.count_nonzero(sun) == 1 and t_s > 0
    assert carrier[6 * SUN + BETA] == t_s
    assert carrier[6 * CARRIER + BETA] == pytest.approx(-(1 + Z_R / Z_S) * t_s, rel=1e-12)
    assert np.count_nonzero(carrier) == 2


@pytest.mark.parametrize("member", ["sun", "carrier"])
def test_static_torques_balance(
    statics: dict[str, tuple[NonlinearSetup, np.ndarray]], member: str
) -> None:
    """Static state: applied torques + rotation moments of the sun, ring and carrier ground
    bearings sum to zero about the axis within 1e-9 of the sun torque (measured 5e-15)."""
    setup, q = statics[member]
    applied = setup.torque[6 * SUN + BETA] + setup.torque[6 * CARRIER + BETA]
    reactions = _ground_torques(setup, q)
    assert applied + sum(reactions.values()) == pytest.approx(
        0.0, abs=1e-9 * setup.torque[6 * SUN + BETA]
    )


def test_sun_and_carrier_input_transmit_the_same_mesh_loads(
    statics: dict[str, tuple[NonlinearSetup, np.ndarray]],
) -> None:
    """The same sun torque T_s either way: the cycle-mean mesh force of every mesh agrees within
    1e-12 (measured 1.8e-15); with the carrier driving, its ground bearings carry no mean torque
    (1e-9 T_s, measured 3.5e-15) and the ring reacts +(Z_r/Z_s) T_s (1e-9: T_s + T_c + T_r = 0),
    as the tooth-count statics say; with the sun driving the carrier's bearings react
    (1 + Z_r/Z_s) T_s."""
    (sun_setup, q_sun), (carrier_setup, q_carrier) = statics["sun"], statics["carrier"]
    sun_loads = _mean_mesh_forces(sun_setup, q_sun)
    assert sun_loads.min() > 0
    assert _mean_mesh_forces(carrier_setup, q_carrier) == pytest.approx(sun_loads, rel=1e-12)
    t_s = carrier_setup.torque[6 * SUN + BETA]
    reactions = _ground_torques(carrier_setup, q_carrier)
    assert abs(reactions["carrier-bearing"]) <= 1e-9 * t_s
    assert reactions["ring-bearing"] == pytest.approx(Z_R / Z_S * t_s, rel=1e-9)
    sun_reactions = _ground_torques(sun_setup, q_sun)
    assert sun_reactions["carrier-bearing"] == pytest.approx(-(1 + Z_R / Z_S) * t_s, rel=1e-9)
    assert q_carrier[6 * RING + BETA] == pytest.approx(q_sun[6 * RING + BETA], rel=1e-6)


def test_mesh_frequency_and_member_speeds() -> None:
    """Ring fixed: f_m = Z_r n_c = Z_s (n_s − n_c): at 1000 Hz n_c = 1000/70 rev/s, n_s =
    1000/70 + 1000/30 rev/s (1e-12)."""
    speeds = member_speeds_rpm(MESH_FREQUENCY_HZ, Z_S, Z_R)
    n_c, n_s = speeds["carrier_speed_rpm"] / 60, speeds["sun_speed_rpm"] / 60
    assert Z_R * n_c == pytest.approx(MESH_FREQUENCY_HZ, rel=1e-12)
    assert Z_S * (n_s - n_c) == pytest.approx(MESH_FREQUENCY_HZ, rel=1e-12)
