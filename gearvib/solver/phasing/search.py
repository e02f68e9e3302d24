"""Search of tooth counts, planet numbers and spacings for a mesh-phasing target (Chapter 6).

Candidates are standard gear sets (Z_r = Z_s + 2Z_p) with equally spaced planets (Table 6.1)
or diametrically opposed ones (Table 6.2, positions of
:func:`~gearvib.solver.planetary.assembly.diametrically_opposed_angles`; only where equal spacing
cannot be assembled, since otherwise those positions are the equal ones). A candidate must be
assemblable, its neighbouring planets must clear one another (standard proportions), its gear
ratio must lie within the tolerance, and the net loads the target names must vanish at the
target's harmonics. Matches are ranked by a suppression score: the share of load groups
(in-plane: radial force and tilting moment; axial: thrust and torque) that vanish on the
central members over harmonics 1 … S, harmonic p weighted by 1/p. Everything is vectorised
over the tooth counts of one block (one planet number and spacing, a range of sun teeth).
"""

from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from gearvib.solver.planetary.assembly import equal_spacing_assemblable, opposed_min_gap_rad
from gearvib.solver.planetary.geometry import neighbours_clear

SearchSpacing = Literal["equal", "diametrically-opposed"]
RatioKind = Literal["sun-to-carrier", "ring-to-carrier", "sun-to-ring"]
RankBy = Literal["suppression", "ratio-error"]
IN_PLANE = ("radial_force", "tilting_moment")
AXIAL = ("axial_thrust", "torque")

SLICE_CANDIDATES = 20_000


@dataclass(frozen=True)
class Requirement:
    """Load groups that must vanish on every central member at each of ``harmonics``."""

    quantities: tuple[str, ...]
    harmonics: tuple[int, ...]


@dataclass(frozen=True)
class Criteria:
    """What a match must satisfy and how matches are ranked."""

    requirements: tuple[Requirement, ...]
    score_harmonics: int
    ratio_kind: RatioKind
    target_ratio: float | None
    ratio_tolerance: float
    check_neighbours: bool
    rank_by: RankBy
    max_results: int

    @property
    def harmonic_count(self) -> int:
        """Largest harmonic the criteria look at."""
        required = [p for r in self.requirements for p in r.harmonics]
        return max([self.score_harmonics, *required])


@dataclass(frozen=True)
class Block:
    """One chunk of the search: a planet number, a spacing and ranges of tooth counts."""

    planet_count: int
    spacing: SearchSpacing
    sun_teeth: tuple[int, int]
    ring_teeth: tuple[int, int]
    planet_teeth: tuple[int, int]

    def tooth_counts(self) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
        """Standard sets (Z_s, Z_r, Z_p) of the block's ranges (bounds inclusive)."""
        z_s = np.arange(self.sun_teeth[0], self.sun_teeth[1] + 1)
        z_p = np.arange(self.planet_teeth[0], self.planet_teeth[1] + 1)
        sun, planet = (a.ravel() for a in np.meshgrid(z_s, z_p, indexing="ij"))
        ring = sun + 2 * planet
        keep = (ring >= self.ring_teeth[0]) & (ring <= self.ring_teeth[1])
        return sun[keep], ring[keep], planet[keep]


@dataclass(frozen=True)
class BlockResult:
    """Counts of one block and its best matches (columns of equal length, best first)."""

    candidates: int
    assemblable: int
    matches: int
    sun_teeth: NDArray[np.int64]
    ring_teeth: NDArray[np.int64]
    planet_teeth: NDArray[np.int64]
    gear_ratio: NDArray[np.float64]
    ratio_error: NDArray[np.float64]
    score: NDArray[np.float64]


def gear_ratio(
    sun_teeth: NDArray[np.int64], ring_teeth: NDArray[np.int64], kind: RatioKind
) -> NDArray[np.float64]:
    """Speed ratio input/output: ring fixed 1 + Z_r/Z_s, sun fixed 1 + Z_s/Z_r, carrier fixed
    Z_r/Z_s (magnitude; the ring turns against the sun)."""
    z_s, z_r = sun_teeth.astype(float), ring_teeth.astype(float)
    if kind == "sun-to-carrier":
        return 1 + z_r / z_s
    if kind == "ring-to-carrier":
        return 1 + z_s / z_r
    return z_r / z_s


def vanishing_groups(
    sun_teeth: NDArray[np.int64], planet_count: int, spacing: SearchSpacing, harmonic_count: int
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """(in-plane vanishes, axial vanishes), each (n, P), by Table 6.1 or Table 6.2."""
    p = np.arange(1, harmonic_count + 1)
    k = sun_teeth[:, None] * p[None, :]
    if spacing == "equal":
        k = k % planet_count
        in_plane = ((k + 1) % planet_count != 0) & ((k - 1) % planet_count != 0)
        return in_plane, k != 0
    odd = k % 2 == 1
    return ~odd, odd


def _clear(block: Block, sun: NDArray, ring: NDArray, planet: NDArray) -> NDArray[np.bool_]:
    if block.spacing == "equal":
        gap = np.full(sun.shape, 2 * np.pi / block.planet_count)
    else:
        gap = opposed_min_gap_rad(sun, ring, block.planet_count)
    return neighbours_clear(sun, planet, gap)


def _assemblable(block: Block, sun: NDArray, ring: NDArray) -> NDArray[np.bool_]:
    equal = equal_spacing_assemblable(sun, ring, block.planet_count)
    if block.spacing == "equal":
        return equal
    return ((sun + ring) % 2 == 0) & ~equal


def suppression_score(
    in_plane: NDArray[np.bool_], axial: NDArray[np.bool_], score_harmonics: int
) -> NDArray[np.float64]:
    """Σ_p (1/p)·(vanishing groups)/2 over p ≤ S, normalised to [0, 1]."""
    weights = 1.0 / np.arange(1, score_harmonics + 1)
    share = (in_plane[:, :score_harmonics].astype(float) + axial[:, :score_harmonics]) / 2
    return np.asarray(share @ weights / weights.sum())


def search_block(block: Block, criteria: Criteria) -> BlockResult:
    """Evaluate every candidate of ``block`` and keep its ``max_results`` best matches.

    The block is evaluated in sun-tooth slices of about ``SLICE_CANDIDATES`` candidates: the
    arrays of a slice stay in cache, which makes one process faster and lets several
    processes scale instead of contending for memory bandwidth.
    """
    per_sun = max(1, block.planet_teeth[1] - block.planet_teeth[0] + 1)
    step = max(1, SLICE_CANDIDATES // per_sun)
    first, last = block.sun_teeth
    parts = [
        _search_slice(replace(block, sun_teeth=(low, min(low + step - 1, last))), criteria)
        for low in range(first, last + 1, step)
    ]
    return _merge(parts, criteria)


def _merge(parts: list[BlockResult], criteria: Criteria) -> BlockResult:
    columns = {
        name: np.concatenate([getattr(part, name) for part in parts])
        for name in (
            "sun_teeth",
            "ring_teeth",
            "planet_teeth",
            "gear_ratio",
            "ratio_error",
            "score",
        )
    }
    order = rank_order(
        columns["score"],
        columns["ratio_error"],
        columns["sun_teeth"],
        columns["ring_teeth"],
        criteria.rank_by,
    )[: criteria.max_results]
    return BlockResult(
        candidates=sum(part.candidates for part in parts),
        assemblable=sum(part.assemblable for part in parts),
        matches=sum(part.matches for part in parts),
        **{name: values[order] for name, values in columns.items()},
    )


def _search_slice(block: Block, criteria: Criteria) -> BlockResult:
    sun, ring, planet = block.tooth_counts()
    candidates = sun.size
    ok = _assemblable(block, sun, ring)
    assemblable = int(ok.sum())
    if criteria.check_neighbours:
        ok &= _clear(block, sun, ring, planet)
    ratio = gear_ratio(sun, ring, criteria.ratio_kind)
    error = np.zeros_like(ratio)
    if criteria.target_ratio is not None:
        error = np.abs(ratio - criteria.target_ratio) / criteria.target_ratio
        ok &= error <= criteria.ratio_tolerance
    in_plane, axial = vanishing_groups(
        sun, block.planet_count, block.spacing, criteria.harmonic_count
    )
    for requirement in criteria.requirements:
        columns = np.asarray(requirement.harmonics) - 1
        if any(q in IN_PLANE for q in requirement.quantities):
            ok &= in_plane[:, columns].all(axis=1)
        if any(q in AXIAL for q in requirement.quantities):
            ok &= axial[:, columns].all(axis=1)
    score = suppression_score(in_plane, axial, criteria.score_harmonics)
    index = np.flatnonzero(ok)
    order = index[rank_order(score[index], error[index], sun[index], ring[index], criteria.rank_by)]
    best = order[: criteria.max_results]
    return BlockResult(
        candidates=candidates,
        assemblable=assemblable,
        matches=int(index.size),
        sun_teeth=sun[best],
        ring_teeth=ring[best],
        planet_teeth=planet[best],
        gear_ratio=ratio[best],
        ratio_error=error[best],
        score=score[best],
    )


def rank_order(
    score: NDArray[np.float64],
    error: NDArray[np.float64],
    sun: NDArray[np.int64],
    ring: NDArray[np.int64],
    rank_by: RankBy,
    planet_count: NDArray[np.int64] | None = None,
) -> NDArray[np.int64]:
    """Indices best first: by score then ratio error, or the other way round; ties by fewer
    planets, then fewer sun and ring teeth."""
    count = np.zeros_like(sun) if planet_count is None else planet_count
    primary, secondary = (-score, error) if rank_by == "suppression" else (error, -score)
    return np.lexsort((ring, sun, count, secondary, primary))
