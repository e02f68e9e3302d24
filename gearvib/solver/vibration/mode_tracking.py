"""Following modes across the points of a parameter sweep by shape correlation, not by index.

Each frequency group (a mode, a degenerate pair, a planet-mode set) is represented by a signature
subspace: the orthonormal span of its mass-weighted shapes restricted to coordinates that every
sweep point shares (sun, ring, carrier and the first planet), so sweeps over the planet count can
be tracked too. The correlation of two groups is the largest squared cosine of the principal
angles between their signature subspaces (the MAC for single modes). Consecutive points are
matched by a maximum-correlation assignment; a group with correlation below ``min_correlation``
to every group of the previous point starts a new track.
"""

from itertools import pairwise

import numpy as np
from scipy.optimize import linear_sum_assignment

SIGNATURE_DOFS = 24


def signature(weighted_shapes: np.ndarray, tolerance: float = 1e-8) -> np.ndarray:
    """Orthonormal basis (columns) of a group's shared-coordinate span (mass-weighted shapes)."""
    part = weighted_shapes[:SIGNATURE_DOFS]
    u, sigma, _ = np.linalg.svd(part, full_matrices=False)
    return u[:, sigma > tolerance * max(float(sigma.max(initial=0.0)), 1e-300)]


def correlation(a: np.ndarray, b: np.ndarray) -> float:
    """Largest squared cosine between the subspaces spanned by orthonormal columns a and b."""
    if a.shape[1] == 0 or b.shape[1] == 0:
        return 0.0
    return float(np.linalg.svd(a.T @ b, compute_uv=False)[0] ** 2)


def track_groups(points: list[list[np.ndarray]], min_correlation: float = 0.5) -> list[list[int]]:
    """Track id of every group at every point, ``points[k][g]`` being a signature basis."""
    if not points:
        return []
    ids = [list(range(len(points[0])))]
    next_id = len(points[0])
    for previous, current in pairwise(points):
        score = np.array([[correlation(a, b) for b in current] for a in previous])
        assigned = [-1] * len(current)
        if score.size:
            rows, cols = linear_sum_assignment(-score)
            for r, c in zip(rows, cols):
                if score[r, c] >= min_correlation:
                    assigned[c] = ids[-1][r]
        for c, track in enumerate(assigned):
            if track < 0:
                assigned[c] = next_id
                next_id += 1
        ids.append(assigned)
    return ids
