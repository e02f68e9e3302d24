"""Net loads and mode-type shares of a nonlinear steady state, harmonic by harmonic (7.2.4).

Loads on the central members as in :func:`gearvib.solver.planetary.response.member_loads`, from the
recorded time histories: planet i's load on the sun (ring) is −(F_j δ_j + M_j s_j γ_j) of its
sun-planet (ring-planet) mesh on the member's six coordinates, on the carrier −Σ k_s (r_s q) r_s
over planet i's bearings, and the ground-bearing load −Σ k_s (r_s q) r_s over the member's own
bearings. The harmonics of the steady window (an even number of mesh cycles, harmonic p at FFT
bin cycles·p) feed ``relative_levels``/``cancellation_ratio`` of the linear analysis, so the
cancelled components are measured as there (Chapter 6 rules, ``phasing_rules``).

Mode-type shares: η = Φᵀ M (q − q̄) over the classified modes of the linear model; the share of
a type is Σ|η_r|² over its modes over the total (time-averaged over the window). Per harmonic p
of the mesh frequency the same with the window's harmonic Q_p: η_p = Φᵀ M Q_p over a
:class:`ModeBasis`, the set's own classified modes or, where those are unclassified (mistuned or
unequally spaced sets), the modes of its tuned, equally spaced counterpart. Φ is M-orthonormal
and complete, so the shares of a basis add up to 1 whatever the set.
"""

from dataclasses import dataclass

import numpy as np

from gearvib.solver.mesh.grid_force import grid_force_kernel
from gearvib.solver.planetary.model import BODY_NAMES_CENTRAL
from gearvib.solver.planetary.nonlinear import NonlinearSetup, mesh_force_vector
from gearvib.solver.planetary.response import MemberLoads, ResponseSystem


@dataclass(frozen=True)
class ModeBasis:
    """Mode shapes (n, modes), M-orthonormal for ``mass_diagonal`` (kg, kg·m²), their Chapter 5
    types and where they come from (``own`` or ``tuned equally spaced counterpart``)."""

    shapes: np.ndarray
    types: tuple[str, ...]
    mass_diagonal: np.ndarray
    source: str


def mode_basis(system: ResponseSystem, source: str = "own") -> ModeBasis:
    """The classified modes of ``system`` as a :class:`ModeBasis`."""
    classified = system.classified
    return ModeBasis(
        shapes=classified.shapes,
        types=tuple(classified.types),
        mass_diagonal=system.mass_diagonal,
        source=source,
    )


def is_classified(basis: ModeBasis) -> bool:
    """Every mode of ``basis`` has a Chapter 5 type."""
    return "unclassified" not in basis.types


def _spring_load(setup: NonlinearSetup, q: np.ndarray, prefix: str, member: int) -> np.ndarray:
    """−Σ k_s (r_s q) r_s on ``member``'s coordinates over springs named ``prefix…``, (T, 6)."""
    springs = setup.system.springs
    chosen = [s for s, e in enumerate(springs.element) if e.startswith(prefix)]
    rows = springs.rows[chosen]
    tension = (q @ rows.T) * springs.stiffness[chosen]
    return np.asarray(-(tension @ rows[:, 6 * member : 6 * member + 6]))


def mesh_load_histories(setup: NonlinearSetup, q: np.ndarray, steps: int) -> np.ndarray:
    """(T, 2, 2p) F_j (N) and M_j (N·m) at the samples q (positions k / samples_per_cycle)."""
    args = setup.grid_args(steps)
    samples = setup.settings.samples_per_cycle
    return np.array(
        [
            mesh_force_vector(setup, qi, (k % samples) / samples, grid_force_kernel, args)[1]
            for k, qi in enumerate(q)
        ]
    )


def planet_load_histories(
    setup: NonlinearSetup, q: np.ndarray, loads: np.ndarray, member: int
) -> np.ndarray:
    """(p, T, 6): each planet's load on central ``member`` (sun 0, ring 1, carrier 2)."""
    p = setup.model.planet_count
    if member == 2:
        return np.stack([_spring_load(setup, q, f"planet-{i + 1}-bearing-", 2) for i in range(p)])
    delta, tilt = setup.couplings.dense_rows(setup.dof_count)
    block = slice(6 * member, 6 * member + 6)
    meshes = range(member * p, member * p + p)
    return np.stack(
        [
            -(np.outer(loads[:, 0, j], delta[j, block]) + np.outer(loads[:, 1, j], tilt[j, block]))
            for j in meshes
        ]
    )


def mesh_harmonics(history: np.ndarray, cycles: int, count: int) -> np.ndarray:
    """Complex amplitudes of harmonics 1 … count of the mesh frequency along axis −2."""
    spectrum = np.fft.fft(history, axis=-2) * 2 / history.shape[-2]
    return np.take(spectrum, cycles * np.arange(1, count + 1), axis=-2)


def steady_member_loads(
    setup: NonlinearSetup, q: np.ndarray, steps: int, cycles: int, harmonics: int
) -> list[MemberLoads]:
    """Sun, ring, carrier loads per harmonic in the form of ``response.member_loads`` (one
    frequency): ``bearing``/``planet`` (1, P, 6), ``planet_scale`` (1, P, 2)."""
    loads = mesh_load_histories(setup, q, steps)
    out = []
    for member, name in enumerate(BODY_NAMES_CENTRAL):
        each = mesh_harmonics(planet_load_histories(setup, q, loads, member), cycles, harmonics)
        bearing = mesh_harmonics(
            _spring_load(setup, q, f"{name}-bearing-", member), cycles, harmonics
        )
        scale = np.stack(
            [
                np.linalg.norm(each[..., 3:], axis=-1).sum(axis=0),
                np.linalg.norm(each[..., :3], axis=-1).sum(axis=0),
            ],
            axis=-1,
        )
        out.append(
            MemberLoads(
                bearing=bearing[None], planet=each.sum(axis=0)[None], planet_scale=scale[None]
            )
        )
    return out


def mode_type_shares(setup: NonlinearSetup, q: np.ndarray) -> dict[str, float]:
    """Share of Σ|η|² per mode type over the window (module docstring)."""
    classified = setup.system.classified
    eta = (q - q.mean(axis=0)) @ (classified.shapes * setup.system.mass_diagonal[:, None])
    energy = (eta**2).mean(axis=0)
    types = np.array(classified.types)
    total = float(energy.sum())
    return {
        str(t): float(energy[types == t].sum() / total) if total > 0 else 0.0
        for t in dict.fromkeys(classified.types)
    }


def harmonic_type_shares(
    basis: ModeBasis, q: np.ndarray, cycles: int, harmonics: int
) -> list[dict[str, float]]:
    """Per harmonic p = 1 … ``harmonics`` of the window ``q`` (``cycles`` mesh cycles): the share
    of Σ_r |η_p,r|² of each mode type of ``basis``, η_p = Φᵀ M Q_p (module docstring)."""
    response = mesh_harmonics(q, cycles, harmonics)
    energy = np.abs(response @ (basis.shapes * basis.mass_diagonal[:, None])) ** 2
    types = np.array(basis.types)
    total = energy.sum(axis=1)
    return [
        {
            str(t): float(row[types == t].sum() / whole) if whole > 0 else 0.0
            for t in dict.fromkeys(basis.types)
        }
        for row, whole in zip(energy, total)
    ]
