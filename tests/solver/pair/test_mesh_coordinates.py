"""The mesh force on z = (ρ, θp, θg): Wᵀ f(W q) is the 12-DOF grid kernel g(q), and Wᵀ ∂f/∂z W
is the mesh's own central-difference tangent ∂g/∂q (PairMesh.tangent_stiffness)."""

import numpy as np
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.bearings import bearing_matrix
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.grid_force import grid_force_kernel, grid_kernel_args, held_set_tangent
from gearvib.solver.pair.mesh_coordinates import (
    coordinate_force,
    coordinate_rows,
    difference_steps,
    difference_tangent,
    sampled_force_and_tangent,
)
from gearvib.solver.pair.model import solve_mesh_cycle

POSITIONS = 48


def _mesh() -> tuple[PairMesh, np.ndarray]:
    design = GearPairDesign.model_validate(
        load_example("pair-response--table2.1-modified-helical")["design"]
    )
    mesh = PairMesh.from_design(design)
    cycle = solve_mesh_cycle(mesh, bearing_matrix(design), design.torque_Nm, 6)
    return mesh, cycle.q_static


def test_force_on_three_coordinates_is_the_generalized_force() -> None:
    """12 random states around the static ones (partial contact loss included): 1e-10."""
    mesh, q_static = _mesh()
    grid = grid_kernel_args(mesh.kernel_args, POSITIONS)
    rows = coordinate_rows(mesh)
    rng = np.random.default_rng(5)
    for k in range(12):
        q = q_static[k % 6] * rng.uniform(0.2, 1.5)
        position = int(rng.integers(0, POSITIONS)) / POSITIONS
        f, _ = sampled_force_and_tangent(
            grid, (rows @ q)[None, :], np.array([position]), difference_steps(mesh)
        )
        full = grid_force_kernel(*grid, q, position)
        assert np.abs(rows.T @ f[0] - full).max() <= 1e-10 * np.abs(full).max()


def test_tangent_on_three_coordinates_is_the_mesh_tangent() -> None:
    """Same 1 µm steps in other directions: within 2 % of the largest entry."""
    mesh, q_static = _mesh()
    grid = grid_kernel_args(mesh.kernel_args, 6)
    rows = coordinate_rows(mesh)
    for k in range(6):
        position = k / 6
        _, t = sampled_force_and_tangent(
            grid, (rows @ q_static[k])[None, :], np.array([position]), difference_steps(mesh)
        )
        reference = mesh.tangent_stiffness(q_static[k], position)
        assert np.abs(rows.T @ t[0] @ rows - reference).max() <= 0.02 * np.abs(reference).max()


def test_held_set_tangent_is_the_central_difference_away_from_contact_changes() -> None:
    """400 random states (contact kept, partly and wholly lost) at 256 positions, 0.1 µm steps:
    where the contact set is held over the steps, the held-set tangent equals the central
    differences within 1e-12 of the largest entry (measured 5e-14); it is held at part of them
    only, and the others fall back to central differences."""
    mesh, q_static = _mesh()
    grid = grid_kernel_args(mesh.kernel_args, 256)
    rows = coordinate_rows(mesh)
    steps = difference_steps(mesh, 1e-7)
    rng = np.random.default_rng(11)
    force, held, difference = np.empty(3), np.empty((3, 3)), np.empty((3, 3))
    work = np.empty((2, 3))
    kept = 0
    for k in range(400):
        z = rows @ (q_static[k % 6] * rng.uniform(0.0, 2.0))
        position = int(rng.integers(0, 256)) / 256
        coordinate_force(grid, z[0], z[1], z[2], position, force)
        if not held_set_tangent(grid[0], grid[1], grid[2], grid[3], position, steps, held):
            continue
        kept += 1
        held[1:] *= -1.0
        difference_tangent(grid, z, position, steps, difference, work)
        assert np.abs(held - difference).max() <= 1e-12 * max(np.abs(difference).max(), 1.0)
    assert 0 < kept < 400
