"""The Table 2.1/2.2 pair at 200 N·m, ζ = 0.02 (the time-sweep examples) prepared once for the
periodic-orbit tests."""

from functools import lru_cache

from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.pair.model import build_pair_system
from gearvib.solver.pair.orbit_system import OrbitSystem, orbit_system
from gearvib.solver.pair.response import ResponseSetup, prepare_response


@lru_cache(maxsize=1)
def table_2_1_orbits() -> OrbitSystem:
    """The scaled, reduced Eq. (3.6) of the modified helical pair (secant K_m, ζ = 0.02)."""
    design = GearPairDesign.model_validate(
        load_example("pair-response--table2.1-modified-helical")["design"]
    )
    setup: ResponseSetup = prepare_response(build_pair_system(design), damping_ratio=0.02)
    return orbit_system(setup)
