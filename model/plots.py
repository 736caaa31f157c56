"""Scene pictures: lanes, observed history, ground truth and the predicted modes with their
Laplace uncertainty, in the scene's AV frame."""

from __future__ import annotations

import os
from typing import Any

import torch
from matplotlib.figure import Figure
from matplotlib.patches import Ellipse

from .outputs import Prediction
from .scene import SceneBatch


def figure(nrows: int = 1, ncols: int = 1, *, figsize: tuple[float, float], **subplots: Any) -> tuple[Figure, Any]:
    """A figure and its axes (``Figure.subplots``' keywords), drawn without pyplot: fltp
    writes its plots to files and leaves the user's matplotlib backend as it was."""
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(nrows, ncols, **subplots)


def plot_scene(
    batch: SceneBatch,
    scene: int = 0,
    pred: Prediction | None = None,
    path: str | os.PathLike[str] | None = None,
    uncertainty_every: int = 5,
    title: str | None = None,
    extent: float | None = 60.0,
) -> Figure:
    """Draw one scene of ``batch`` (and, given ``pred``, the target agent's modes).

    Ellipses every ``uncertainty_every`` future steps have the predicted Laplace scales as
    half-axes (in the target agent's frame, drawn in the AV frame); line widths follow the
    mode probabilities. ``extent`` (m) frames the view around the target agent; None shows
    the whole scene.
    """
    b = batch.to("cpu")
    a0, a1 = int(b.agent_ptr[scene]), int(b.agent_ptr[scene + 1])
    l0, l1 = int(b.lane_ptr[scene]), int(b.lane_ptr[scene + 1])
    target, ego = int(b.agent_index[scene]), int(b.av_index[scene])
    fig, ax = figure(figsize=(7, 7))
    starts, vecs = b.lane_positions[l0:l1], b.lane_vectors[l0:l1]
    for (x, y), (dx, dy), inter in zip(starts.tolist(), vecs.tolist(), b.is_intersections[l0:l1].tolist()):
        ax.plot([x, x + dx], [y, y + dy], color="#b0b0b0" if not inter else "#d9a441", lw=1, zorder=1)
    for i in range(a0, a1):
        seen = ~b.padding_mask[i, :b.historical_steps]
        hist = b.positions[i, :b.historical_steps][seen]
        color = "#d62728" if i == target else ("#2ca02c" if i == ego else "#1f77b4")
        if len(hist):
            ax.plot(hist[:, 0], hist[:, 1], color=color, lw=2 if i in (target, ego) else 1, zorder=3)
            ax.scatter(hist[-1:, 0], hist[-1:, 1], color=color, s=12, zorder=4)
    fut_seen = ~b.padding_mask[target, b.historical_steps:]
    fut = b.positions[target, b.historical_steps:][fut_seen]
    ax.plot(fut[:, 0], fut[:, 1], color="black", lw=2, ls="--", label="ground truth", zorder=5)
    if pred is not None:
        world = pred.in_av_frame(b).detach().cpu()[:, target]  # [F, 30, 2]
        probs = torch.softmax(pred.pi[target].detach().cpu(), dim=-1)
        scales = pred.scale.detach().cpu()[:, target]  # [F, 30, 2], agent frame
        heading = float(b.rotate_angles[target])
        for f in range(world.shape[0]):
            ax.plot(world[f, :, 0], world[f, :, 1], color="#9467bd", lw=0.8 + 3 * float(probs[f]), zorder=6,
                    label="predicted modes" if f == 0 else None)
            for t in range(uncertainty_every - 1, world.shape[1], uncertainty_every):
                ax.add_patch(Ellipse(
                    tuple(world[f, t].tolist()), 2 * float(scales[f, t, 0]), 2 * float(scales[f, t, 1]),
                    angle=float(torch.rad2deg(torch.tensor(heading))), color="#9467bd", alpha=0.12, zorder=2,
                ))
    if extent is not None:
        cx, cy = b.positions[target, b.historical_steps - 1].tolist()
        ax.set_xlim(cx - extent, cx + extent)
        ax.set_ylim(cy - extent, cy + extent)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, AV frame)")
    ax.set_ylabel("y (m, AV frame)")
    ax.set_title(title or f"{b.scene_ids[scene]} ({b.sources[scene]})")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
    return fig
