"""Track sanity: steps no road user can make in 0.1 s are jumps, and a jump ends a track.

SUMO moves a vehicle discontinuously now and then: a lane change between lanes whose shapes
do not line up, a vehicle put back on the road after a collision, a pedestrian crossing
between walking areas. Recorded as one track, such a step enters the scenes as motion of
tens of metres per second. :func:`find_jumps` finds them, vectorised over one batch of
recorded rows, so the recorder can end the track there and start a new one, as it does for
teleports.
"""

from __future__ import annotations

from typing import Final

import numpy as np

from .schema import STEP_LENGTH

#: the fastest each SUMO vehicle class moves (m/s): a step beyond it is a jump. A generous
#: top speed of the class, not a legal limit: passenger cars 250 km/h, buses 145 km/h.
SPEED_BOUNDS: Final = {
    "pedestrian": 10.0,
    "bicycle": 20.0,
    "moped": 20.0,
    "scooter": 15.0,
    "motorcycle": 80.0,
    "bus": 40.0,
    "coach": 45.0,
    "truck": 40.0,
    "trailer": 40.0,
    "delivery": 55.0,
    "tram": 30.0,
    "rail_urban": 35.0,
    "rail": 100.0,
    "rail_electric": 100.0,
    "rail_fast": 100.0,
    "ship": 20.0,
}
#: every other class (passenger, taxi, emergency, ...)
DEFAULT_SPEED_BOUND: Final = 70.0
#: added to every bound (m): SUMO places vehicles on lane shapes with centimetre rounding
JUMP_TOLERANCE: Final = 0.2


def speed_bound(vclass: str) -> float:
    """The speed bound (m/s) of a SUMO vehicle class."""
    return SPEED_BOUNDS.get(vclass, DEFAULT_SPEED_BOUND)


def find_jumps(
    track: np.ndarray,
    step: np.ndarray,
    xy: np.ndarray,
    bound: np.ndarray,
    last_step: np.ndarray,
    last_xy: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """The jumps in a batch of rows: ``(track, step)`` of every observation that lies farther
    from the same track's previous observation than its speed bound allows over the steps
    between them. Updates ``last_step`` and ``last_xy`` to each track's last row, for the
    next batch.

    Parameters
    ----------
    track, step : [K] int64 rows in step order; the same (track, step) may repeat (one per
        ego that saw it) with the same position
    xy : [K, 2] true positions (m)
    bound : [T] speed bound (m/s) per track id
    last_step, last_xy : [T], [T, 2] each track's last observation before the batch
        (``last_step`` -1: none)
    Returns [J] track ids and [J] steps, ordered by step.
    """
    found_t: list[np.ndarray] = []
    found_s: list[np.ndarray] = []
    if step.size == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    # one step at a time: within a step a track's repeats agree, so no sort is needed
    cuts = np.flatnonzero(np.diff(step)) + 1
    for a, b in zip([0, *cuts.tolist()], [*cuts.tolist(), step.size]):
        t, p, s = track[a:b], xy[a:b], int(step[a])
        prev = last_step[t]
        d = p - last_xy[t]
        limit = bound[t] * ((s - prev) * STEP_LENGTH) + JUMP_TOLERANCE
        jump = (prev >= 0) & (d[:, 0] ** 2 + d[:, 1] ** 2 > limit * limit)
        if jump.any():
            jumped = np.unique(t[jump])
            found_t.append(jumped)
            found_s.append(np.full(jumped.size, s, np.int64))
        last_step[t] = s
        last_xy[t] = p
    if not found_t:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    return np.concatenate(found_t), np.concatenate(found_s)
