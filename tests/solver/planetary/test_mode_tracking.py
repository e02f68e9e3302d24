"""Mode tracking across sweep points by shape correlation (mode_tracking)."""

import numpy as np

from gearvib.solver.vibration.mode_tracking import correlation, signature, track_groups


def test_crossing_modes_keep_their_tracks() -> None:
    rng = np.random.default_rng(1)
    a, b, c = (signature(rng.normal(size=(24, 1))) for _ in range(3))
    pair = signature(rng.normal(size=(24, 2)))
    # The order of the groups changes between points (frequencies cross), the shapes do not.
    points = [[a, b, pair], [b, a, pair], [pair, b, a], [c]]
    ids = track_groups(points)
    assert ids[0] == [0, 1, 2]
    assert ids[1] == [1, 0, 2]
    assert ids[2] == [2, 1, 0]
    assert ids[3] == [3]  # an unrelated shape starts a new track


def test_correlation_is_basis_independent() -> None:
    rng = np.random.default_rng(2)
    pair = rng.normal(size=(24, 2))
    rotated = pair @ np.array([[0.6, -0.8], [0.8, 0.6]])
    assert abs(correlation(signature(pair), signature(rotated)) - 1.0) < 1e-12
    assert correlation(signature(pair), signature(rng.normal(size=(24, 1)))) < 0.9
