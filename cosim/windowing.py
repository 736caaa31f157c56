"""The last 50 steps of every (ego, sensed agent) pair, kept in a ring, so cutting windows is a gather.

A fleet cuts each ego's 5 s window once a second, so every recorded step belongs to 50
windows. Rebuilding each window from the raw per-step rows would sort the same rows again
and again; instead the rows are written once into the ring row of their pair (in batches
of steps, as numpy likes), and a window is a gather of its ego's pair rows with the
columns in time order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.scene import TOTAL_STEPS

_TRACK_BITS = 32  # a pair's key is slot << 32 | track


@dataclass(frozen=True, eq=False)
class EgoCut:
    """One ego's window from the ring: row 0 is the ego, the rest by track id."""

    slot: int
    tracks: np.ndarray  # [N] int64 track ids
    xy: np.ndarray  # [N, 50, 2] float64, zeros where unseen
    heading: np.ndarray  # [N, 50] float64 math angle (rad), NaN where unseen or unknown
    observed: np.ndarray  # [N, 50] bool


class PairRing:
    """Ring buffers of positions and headings per (ego slot, track) pair, with the pairs'
    keys kept sorted."""

    def __init__(self, capacity: int = 1024) -> None:
        self._keys = np.zeros(0, dtype=np.int64)  # sorted keys of the live pairs
        self._rows = np.zeros(0, dtype=np.int64)  # their rows in the rings
        self._free = np.arange(capacity, dtype=np.int64)[::-1].copy()
        self._xy = np.zeros((capacity, TOTAL_STEPS, 2))
        self._heading = np.zeros((capacity, TOTAL_STEPS))
        self._seen = np.zeros((capacity, TOTAL_STEPS), dtype=bool)
        self._first: int | None = None  # first step of the current unbroken run of puts
        self._last: int | None = None

    def put(
        self, steps: range, step: np.ndarray, slot: np.ndarray, track: np.ndarray, xy: np.ndarray, heading: np.ndarray
    ) -> None:
        """Write the rows (one per step, ego slot and sensed track) of consecutive ``steps``
        (at most 50), some of which may have no rows."""
        if len(steps) == 0:
            return
        if len(steps) > TOTAL_STEPS:
            raise ValueError(f"put: {len(steps)} steps at once; at most {TOTAL_STEPS}")
        if self._last is None or steps[0] != self._last + 1:
            self._seen[:] = False  # a gap: nothing before it may join a window after it
            self._first = steps[0]
        self._last = steps[-1]
        self._seen[:, np.arange(steps[0], steps[-1] + 1) % TOTAL_STEPS] = False
        self._prune()
        if slot.size == 0:
            return
        key = (slot.astype(np.int64) << _TRACK_BITS) | track
        pos = np.searchsorted(self._keys, key)
        found = pos < self._keys.size
        found[found] = self._keys[pos[found]] == key[found]
        if not found.all():
            self._add(np.unique(key[~found]))
            pos = np.searchsorted(self._keys, key)
        row, col = self._rows[pos], step % TOTAL_STEPS
        self._xy[row, col] = xy
        self._heading[row, col] = heading
        self._seen[row, col] = True

    def cut(self, step: int, egos: list[tuple[int, int]]) -> list[EgoCut]:
        """The windows ending at ``step`` of the given ``(slot, own track)`` egos whose own
        track was seen at every step of it; all egos in one gather."""
        start = step - TOTAL_STEPS + 1
        if self._last != step or self._first is None or self._first > start or not egos or self._keys.size == 0:
            return []
        slots = np.array([s for s, _ in egos], dtype=np.int64)
        own_key = (slots << _TRACK_BITS) | np.array([t for _, t in egos], dtype=np.int64)
        own = np.minimum(np.searchsorted(self._keys, own_key), self._keys.size - 1)
        ok = self._keys[own] == own_key
        ok[ok] = self._seen[self._rows[own[ok]]].all(axis=1)
        if not ok.any():
            return []
        slots, own = slots[ok], own[ok]
        lo = np.searchsorted(self._keys, slots << _TRACK_BITS)
        count = np.searchsorted(self._keys, (slots + 1) << _TRACK_BITS) - lo
        # per ego its pair positions with its own first: o, lo .. o-1, o+1 .. hi-1
        ego = np.repeat(np.arange(slots.size), count)
        rank = np.arange(ego.size) - np.repeat(np.cumsum(count) - count, count)
        lo_r, own_r = lo[ego], own[ego]
        pos = np.where(rank == 0, own_r, lo_r + rank - (lo_r + rank <= own_r))
        rows = self._rows[pos]
        seen = _in_time_order(self._seen[rows], start)
        live = seen.any(axis=1)  # not the pairs whose agent left the range over 5 s ago
        rows, seen, pos, ego = rows[live], seen[live], pos[live], ego[live]
        xy = _in_time_order(self._xy[rows], start)
        xy[~seen] = 0.0
        heading = _in_time_order(self._heading[rows], start)
        heading[~seen] = np.nan
        tracks = self._keys[pos] & ((1 << _TRACK_BITS) - 1)
        ends = np.cumsum(np.bincount(ego, minlength=slots.size)).tolist()
        return [
            EgoCut(slot, tracks[a:b], xy[a:b], heading[a:b], seen[a:b])
            for slot, a, b in zip(slots.tolist(), [0] + ends[:-1], ends)
        ]

    def _add(self, keys: np.ndarray) -> None:
        if keys.size > self._free.size:
            self._grow(keys.size - self._free.size)
        rows, self._free = self._free[-keys.size:][::-1], self._free[: self._free.size - keys.size]
        all_keys = np.concatenate([self._keys, keys])
        order = np.argsort(all_keys, kind="stable")
        self._keys = all_keys[order]
        self._rows = np.concatenate([self._rows, rows])[order]

    def _grow(self, need: int) -> None:
        old = self._xy.shape[0]
        new = max(2 * old, old + need)
        self._xy = np.concatenate([self._xy, np.zeros((new - old, TOTAL_STEPS, 2))])
        self._heading = np.concatenate([self._heading, np.zeros((new - old, TOTAL_STEPS))])
        self._seen = np.concatenate([self._seen, np.zeros((new - old, TOTAL_STEPS), dtype=bool)])
        self._free = np.concatenate([np.arange(new - 1, old - 1, -1, dtype=np.int64), self._free])

    def _prune(self) -> None:
        """Free the rows of pairs not seen for a whole window (their flags are all clear)."""
        if self._keys.size == 0:
            return
        live = self._seen[self._rows].any(axis=1)
        if live.all():
            return
        self._free = np.concatenate([self._rows[~live], self._free])
        self._keys, self._rows = self._keys[live], self._rows[live]


def _in_time_order(ring: np.ndarray, start: int) -> np.ndarray:
    """Rows of a ring [N, 50, ...] with the columns from step ``start`` on (whole-row copies,
    which numpy does far faster than a 2-D fancy gather)."""
    shift = start % TOTAL_STEPS
    return ring if shift == 0 else np.concatenate([ring[:, shift:], ring[:, :shift]], axis=1)
