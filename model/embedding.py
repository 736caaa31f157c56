"""HiVT's input embeddings and the small graph and dropout operations its blocks share.

The embeddings keep HiVT's parameter layout (``embed.0.weight``, ``module_list.1.3.bias``,
``aggr_embed.2.weight`` ...), so official checkpoints load unchanged, but they run in fewer
kernels: :meth:`MultipleInputEmbedding.forward` accumulates the branch outputs in the matmuls
(``addmm``) instead of stacking and summing them.

The graph helpers work on flat edge lists: ``index`` is the target row of each edge (PyG's
``edge_index[1]``), and a softmax over each target's incoming edges is taken as PyG's
``softmax`` does (shift by the detached segment maximum, normalise with ``+ 1e-16``).

A layer's key/value embedding over its edges keeps its activations for the backward pass
while its per-edge [E, D] tensors are small (:data:`KEEP_EDGE_ELEMENTS`) and is recomputed
there, in chunks of edges, above that: recomputing costs about a fifth of a small model's
training step, keeping costs HiVT-64 on 32 Argoverse scenes most of its peak memory.

Dropout on the CPU draws its masks from random bytes (exact drop probability, replayable from
torch's seed) and keeps boolean masks for the backward pass; :func:`recompute` runs a block
whose activations are cheaper to redo than to keep.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor, nn
from torch.utils.checkpoint import checkpoint

from . import precision


def init_weights(m: nn.Module) -> None:
    """HiVT's initialisation: Xavier-uniform linear weights, zero biases, unit layer norms."""
    if isinstance(m, nn.Linear):
        nn.init.xavier_uniform_(m.weight)
        if m.bias is not None:
            nn.init.zeros_(m.bias)
    elif isinstance(m, nn.LayerNorm):
        nn.init.ones_(m.weight)
        nn.init.zeros_(m.bias)
    elif isinstance(m, nn.Embedding):
        nn.init.normal_(m.weight, mean=0.0, std=0.02)


def rotate(v: Tensor, cos: Tensor | None, sin: Tensor | None) -> Tensor:
    """``v @ R`` for HiVT's ``R = [[cos, -sin], [sin, cos]]``, elementwise: [..., 2] -> [..., 2].

    ``cos``/``sin`` broadcast against ``v[..., 0]``; ``None`` means no rotation.
    """
    if cos is None or sin is None:
        return v
    vx, vy = v[..., 0], v[..., 1]
    return torch.stack((vx * cos + vy * sin, vy * cos - vx * sin), dim=-1)


class _MaskedScale(torch.autograd.Function):
    """``x * mask * scale`` that keeps only the boolean mask for the backward pass."""

    @staticmethod
    def forward(ctx, x: Tensor, mask: Tensor, scale: float) -> Tensor:  # type: ignore[override]
        ctx.save_for_backward(mask)
        ctx.scale = scale
        return masked_scale(x, mask, scale)

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor, None, None]:  # type: ignore[override]
        (mask,) = ctx.saved_tensors
        return masked_scale(grad, mask, ctx.scale), None, None


def masked_scale(x: Tensor, mask: Tensor, scale: float) -> Tensor:
    """``x * mask * scale`` for a boolean ``mask`` (multiplying by its bytes is the fast path)."""
    return (x * mask.view(torch.uint8)).mul_(scale)


def keep_mask(x: Tensor, p: float) -> Tensor:
    """Bernoulli(1 - p) keep mask shaped like ``x`` (bool).

    On the CPU the draws are random bytes from a generator seeded by torch's generator (so
    ``torch.manual_seed`` and recomputation replay them): a byte below ``floor(256 p)``
    drops, above keeps, and the one boundary byte value drops with probability
    ``frac(256 p)``, so each element drops with probability exactly p. About three times
    faster than ``torch.rand`` and six times faster than ``bernoulli_``.
    """
    if x.device.type != "cpu":
        return torch.rand(x.shape, device=x.device) >= p
    seed = int(torch.randint(0, 2**62, (1,)))
    rng = np.random.Generator(np.random.SFC64(seed))
    draws = np.frombuffer(rng.bytes(x.numel()), dtype=np.uint8)
    level = p * 256.0
    boundary = int(level)
    keep = draws > boundary
    edge = np.flatnonzero(draws == boundary)
    keep[edge] = rng.random(edge.size) >= level - boundary
    return torch.from_numpy(keep).view(x.shape)


def dropout(x: Tensor, p: float, training: bool) -> Tensor:
    """``F.dropout`` with cheaper masks whose backward keeps a boolean mask rather than a float
    one (CPU); on other devices the native fused kernel."""
    if not training or p == 0.0:
        return x
    if x.device.type != "cpu":
        return F.dropout(x, p, True)
    return _MaskedScale.apply(x, keep_mask(x, p), 1.0 / (1.0 - p))


def relu_dropout(x: Tensor, p: float, training: bool) -> Tensor:
    """``dropout(relu(x))`` in one pass, keeping one boolean mask for the backward pass."""
    if not training or p == 0.0:
        return F.relu(x)
    if x.device.type != "cpu":
        return F.dropout(F.relu(x), p, True)
    return _MaskedScale.apply(x, (x > 0) & keep_mask(x, p), 1.0 / (1.0 - p))


class _FeedForward(torch.autograd.Function):
    """``x + dropout(lin2(relu_dropout(lin1(norm(x)))))`` keeping only ``x`` and two boolean
    masks for the backward pass, which recomputes ``norm`` and ``lin1`` (one matmul) rather
    than keep the normalised rows and the [R, 4D] hidden layer."""

    @staticmethod
    def forward(  # type: ignore[override]
        ctx, x: Tensor, norm_w: Tensor, norm_b: Tensor, w1: Tensor, b1: Tensor, w2: Tensor, b2: Tensor,
        eps: float, p1: float, p2: float,
    ) -> Tensor:
        z = F.linear(F.layer_norm(x, norm_w.shape, norm_w, norm_b, eps), w1, b1)
        mask1 = (z > 0) & keep_mask(z, p1) if p1 > 0.0 else z > 0
        y = F.linear(masked_scale(z, mask1, 1.0 / (1.0 - p1)), w2, b2)
        del z
        mask2 = keep_mask(y, p2) if p2 > 0.0 else None
        out = x + (masked_scale(y, mask2, 1.0 / (1.0 - p2)) if mask2 is not None else y)
        ctx.save_for_backward(x, norm_w, norm_b, w1, b1, w2, mask1, mask2)
        ctx.eps, ctx.p1, ctx.p2, ctx.autocast = eps, p1, p2, precision.capture()
        return out

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor | None, ...]:  # type: ignore[override]
        x, norm_w, norm_b, w1, b1, w2, mask1, mask2 = ctx.saved_tensors
        gy = masked_scale(grad, mask2, 1.0 / (1.0 - ctx.p2)) if mask2 is not None else grad
        with precision.restored(ctx.autocast):
            with torch.enable_grad():
                leaf = x.detach().requires_grad_()
                z = F.linear(F.layer_norm(leaf, norm_w.shape, norm_w, norm_b, ctx.eps), w1, b1)
            s1 = 1.0 / (1.0 - ctx.p1)
            hidden = masked_scale(z.detach(), mask1, s1)
            gy2, hidden2 = gy.reshape(-1, gy.shape[-1]), hidden.reshape(-1, hidden.shape[-1])
            grad_w2, grad_b2 = gy2.t() @ hidden2, gy2.sum(dim=0)
            del hidden, hidden2
            grad_z = masked_scale(gy @ w2, mask1, s1).to(z.dtype)
        gx, g_nw, g_nb, g_w1, g_b1 = torch.autograd.grad(z, (leaf, norm_w, norm_b, w1, b1), grad_z)
        return grad + gx, g_nw, g_nb, g_w1, g_b1, grad_w2, grad_b2, None, None, None


def feed_forward(
    x: Tensor, norm: nn.LayerNorm, lin1: nn.Linear, p1: float, lin2: nn.Linear, p2: float, training: bool
) -> Tensor:
    """HiVT's pre-norm feed-forward residual ``x + Dropout(Linear(Dropout(ReLU(Linear(norm(x))))))``,
    with fused ReLU-dropout and, under autograd, the memory-light backward of :class:`_FeedForward`."""
    p1, p2 = (p1, p2) if training else (0.0, 0.0)
    if not torch.is_grad_enabled():
        hidden = relu_dropout(lin1(norm(x)), p1, training)
        return x + dropout(lin2(hidden), p2, training)
    return _FeedForward.apply(
        x, norm.weight, norm.bias, lin1.weight, lin1.bias, lin2.weight, lin2.bias, norm.eps, p1, p2
    )


def segment_softmax(src: Tensor, index: Tensor, num_segments: int) -> Tensor:
    """Softmax of ``src`` [E, H] over the rows that share ``index`` [E] (one segment per target)."""
    src = precision.at_least_fp32(src)  # exp and sums over many edges: never in a half type
    if src.shape[0] == 0:
        return src
    idx = index.unsqueeze(-1).expand_as(src)
    seg_max = torch.full((num_segments, src.shape[1]), float("-inf"), dtype=src.dtype, device=src.device)
    seg_max.scatter_reduce_(0, idx, src.detach(), reduce="amax", include_self=True)
    out = (src - seg_max.index_select(0, index)).exp()
    seg_sum = torch.zeros((num_segments, src.shape[1]), dtype=src.dtype, device=src.device)
    seg_sum = seg_sum.index_add(0, index, out) + 1e-16
    return out / seg_sum.index_select(0, index)


def _attention_forward(
    query: Tensor, key: Tensor, value: Tensor, index: Tensor, num_heads: int, p_drop: float
) -> tuple[Tensor, Tensor, Tensor | None]:
    """Edge attention's forward: (output [R, D], attention weights [E, H], dropout keep mask
    [E, H] or None)."""
    e, d = key.shape
    head_dim = d // num_heads
    q = query.index_select(0, index)
    score = precision.at_least_fp32(q * key).view(e, num_heads, head_dim).sum(dim=-1) / math.sqrt(head_dim)  # [E, H]
    del q
    alpha = segment_softmax(score, index, query.shape[0])
    keep = keep_mask(alpha, p_drop) if p_drop > 0.0 else None
    weights = masked_scale(alpha, keep, 1.0 / (1.0 - p_drop)) if keep is not None else alpha
    msg = _scale_channels(value, _per_channel(weights, head_dim, value.dtype))
    out = torch.zeros(query.shape, dtype=precision.accumulation_dtype(query.dtype), device=query.device)
    return out.index_add_(0, index, msg.to(out.dtype)), alpha, keep


def _per_channel(per_head: Tensor, head_dim: int, dtype: torch.dtype) -> Tensor:
    """[E, H] per-head factors in ``dtype``, laid out for :func:`_scale_channels`: in fp32 as
    [E, H, 1], broadcast over each head's channels (twice as fast as repeating them); in half
    types as [E, H * head_dim], since in bf16 a same-shape product runs several times faster
    than a broadcast."""
    factors = per_head.to(dtype)
    if dtype == torch.float32:
        return factors.unsqueeze(-1)
    return factors.repeat_interleave(head_dim, dim=1)


def _scale_channels(x: Tensor, factors: Tensor) -> Tensor:
    """x [E, D] times :func:`_per_channel` factors -> [E, D]."""
    if factors.dim() == 3:
        e, h, _ = factors.shape
        return (factors * x.view(e, h, x.shape[1] // h)).view(x.shape)
    return x * factors


def _attention_backward(
    grad: Tensor, query: Tensor, key: Tensor, value: Tensor, index: Tensor, alpha: Tensor,
    keep: Tensor | None, num_heads: int, p_drop: float,
) -> tuple[Tensor, Tensor, Tensor]:
    """Edge attention's backward: gradients of (query, key, value) from the output's."""
    e, d = key.shape
    h = num_heads
    head_dim = d // h
    weights = masked_scale(alpha, keep, 1.0 / (1.0 - p_drop)) if keep is not None else alpha
    # per-edge products in the values' dtype (bf16 under autocast), sums over edges in fp32
    g = grad.to(value.dtype).index_select(0, index)
    grad_value = _scale_channels(g, _per_channel(weights, head_dim, value.dtype))
    grad_weights = precision.at_least_fp32(g * value).view(e, h, head_dim).sum(dim=-1)  # [E, H]
    del g
    if keep is not None:
        grad_weights = masked_scale(grad_weights, keep, 1.0 / (1.0 - p_drop))
    # softmax backward within each target's edges: alpha * (g - sum_edges(alpha * g))
    t = alpha * grad_weights
    seg = torch.zeros((query.shape[0], h), dtype=t.dtype, device=t.device).index_add_(0, index, t)
    grad_score = _per_channel((t - alpha * seg.index_select(0, index)).div_(math.sqrt(head_dim)), head_dim, key.dtype)
    grad_key = _scale_channels(query.index_select(0, index), grad_score)
    from_keys = _scale_channels(key, grad_score)
    del grad_score
    acc = precision.accumulation_dtype(query.dtype)
    grad_query = torch.zeros(query.shape, dtype=acc, device=query.device).index_add_(0, index, from_keys.to(acc))
    return grad_query.to(query.dtype), grad_key.to(key.dtype), grad_value.to(value.dtype)


KeyValueFn = Callable[..., tuple[Tensor, Tensor]]

#: the most elements (8 MB in fp32) a layer's per-edge [E, D] tensors may hold for its key/value
#: embedding to keep its activations for the backward pass; larger layers recompute them:
#: keeping them pays for the small model's few edges, and costs large batches more memory
#: than it saves time (the measurements: docs/performance.md)
KEEP_EDGE_ELEMENTS = 1 << 21


def keeps_edge_activations(num_edges: int, dim: int) -> bool:
    """Whether a layer with ``num_edges`` edges of width ``dim`` keeps its key/value embedding's
    activations (True) or recomputes them in the backward pass (False)."""
    return num_edges * dim <= KEEP_EDGE_ELEMENTS


class _EdgeAttention(torch.autograd.Function):
    """Edge attention over given keys and values with the hand-written backward pass of
    :func:`_attention_backward` (keeps the attention weights and the dropout mask)."""

    @staticmethod
    def forward(  # type: ignore[override]
        ctx, query: Tensor, key: Tensor, value: Tensor, index: Tensor, num_heads: int, p_drop: float
    ) -> Tensor:
        out, alpha, keep = _attention_forward(query, key, value, index, num_heads, p_drop)
        ctx.save_for_backward(query, key, value, index, alpha, keep)
        ctx.num_heads, ctx.p_drop = num_heads, p_drop
        return out

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor | None, ...]:  # type: ignore[override]
        query, key, value, index, alpha, keep = ctx.saved_tensors
        grads = _attention_backward(grad, query, key, value, index, alpha, keep, ctx.num_heads, ctx.p_drop)
        return (*grads, None, None, None)


class _EmbeddedEdgeAttention(torch.autograd.Function):
    """Edge attention over keys and values made per edge by ``embed``, which the backward pass
    runs again instead of keeping its activations (the per-edge tensors outnumber everything
    else). The attention weights and dropout mask ([E, H] each) are kept, so the backward
    pass redoes the embedding but not the attention; the embedding's parameters come in as
    inputs so that their gradients flow as any other."""

    @staticmethod
    def forward(  # type: ignore[override]
        ctx, embed: KeyValueFn, num_heads: int, p_drop: float, num_inputs: int, query: Tensor, index: Tensor,
        *inputs_and_params: Tensor,
    ) -> Tensor:
        inputs = inputs_and_params[:num_inputs]
        with torch.no_grad():
            key, value = embed(*inputs)
            out, alpha, keep = _attention_forward(query, key, value, index, num_heads, p_drop)
        del key, value
        ctx.save_for_backward(query, index, alpha, keep, *inputs)
        ctx.embed, ctx.num_heads, ctx.p_drop, ctx.autocast = embed, num_heads, p_drop, precision.capture()
        ctx.params = inputs_and_params[num_inputs:]
        return out

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor | None, ...]:  # type: ignore[override]
        query, index, alpha, keep, *inputs = ctx.saved_tensors
        leaves = [x.detach().requires_grad_(x.requires_grad) for x in inputs]
        with precision.restored(ctx.autocast):
            with torch.enable_grad():
                key, value = ctx.embed(*leaves)
            grad_query, grad_key, grad_value = _attention_backward(
                grad, query, key.detach(), value.detach(), index, alpha, keep, ctx.num_heads, ctx.p_drop
            )
        wrt = [x for x in (*leaves, *ctx.params) if x.requires_grad]
        found = iter(torch.autograd.grad((key, value), wrt, (grad_key, grad_value), allow_unused=True))
        rest = [next(found) if x.requires_grad else None for x in (*leaves, *ctx.params)]
        return (None, None, None, None, grad_query, None, *rest)


def embedded_edge_attention(
    embed: KeyValueFn,
    params: Sequence[Tensor],
    inputs: Sequence[Tensor],
    query: Tensor,
    index: Tensor,
    num_heads: int,
    p_drop: float,
    training: bool,
    keep: bool | None = None,
) -> Tensor:
    """HiVT's graph attention over edges whose keys and values are ``embed(*inputs)``: per-head
    dot products of each target's query with its edges' keys, a softmax over the target's
    edges, dropout on the weights, and the weighted sum of the edges' values.

    query [R, D] per target row, keys/values [E, D], index [E] target rows -> [R, D]; targets
    without edges get zeros. Under autograd the embedding keeps its activations if ``keep``
    (default: :func:`keeps_edge_activations` of these edges) and is otherwise recomputed in
    the backward pass; ``params`` are the parameters ``embed`` uses."""
    p = p_drop if training else 0.0
    if not torch.is_grad_enabled():
        key, value = embed(*inputs)
        return _attention_forward(query, key, value, index, num_heads, p)[0]
    if keep if keep is not None else keeps_edge_activations(index.numel(), query.shape[-1]):
        key, value = embed(*inputs)
        return _EdgeAttention.apply(query, key, value, index, num_heads, p)
    return _EmbeddedEdgeAttention.apply(embed, num_heads, p, len(inputs), query, index, *inputs, *params)


class GatedAttentionBlock(nn.Module):
    """What HiVT's three attention layers share after their own query/key/value projections:
    the self projection, the gated update of the aggregated message, the output projection
    and the feed-forward block, under the official parameter names and in the official
    registration order (so state dicts keep the official key order)."""

    def _add_update_layers(self, embed_dim: int, dropout_p: float) -> None:
        self.lin_self = nn.Linear(embed_dim, embed_dim)
        self.attn_drop = nn.Dropout(dropout_p)
        self.lin_ih = nn.Linear(embed_dim, embed_dim)
        self.lin_hh = nn.Linear(embed_dim, embed_dim)
        self.out_proj = nn.Linear(embed_dim, embed_dim)
        self.proj_drop = nn.Dropout(dropout_p)
        self.norm1 = nn.LayerNorm(embed_dim)
        self.norm2 = nn.LayerNorm(embed_dim)
        self.mlp = nn.Sequential(
            nn.Linear(embed_dim, embed_dim * 4),
            nn.ReLU(inplace=True),
            nn.Dropout(dropout_p),
            nn.Linear(embed_dim * 4, embed_dim),
            nn.Dropout(dropout_p),
        )

    def _update(self, x: Tensor, h: Tensor, aggr: Tensor) -> Tensor:
        """x [R, D] the block input, h = norm1(x), aggr [R, D] the attention output -> [R, D]."""
        gate = torch.sigmoid(self.lin_ih(aggr) + self.lin_hh(h))
        update = aggr + gate * (self.lin_self(h) - aggr)
        x = x + dropout(self.out_proj(update), self.proj_drop.p, self.training)
        lin1, _, drop1, lin2, drop2 = self.mlp
        return feed_forward(x, self.norm2, lin1, drop1.p, lin2, drop2.p, self.training)


def chunked_attention(
    counts: Sequence[int], limit: int, dim: int, attend: Callable[[int, int, int, int, bool], Tensor], empty: Tensor
) -> Tensor:
    """Attention over groups of edges of width ``dim``: all at once, keeping activations, when
    :func:`keeps_edge_activations` allows it, else in runs of about ``limit`` edges that
    recompute theirs. ``attend(first group, end group, first edge, end edge, keep)`` gives the
    rows of one run's groups; the runs' rows are concatenated (``empty`` when there are no
    groups)."""
    bounds = [0] + torch.tensor(list(counts), dtype=torch.int64).cumsum(0).tolist()
    if counts and torch.is_grad_enabled() and keeps_edge_activations(bounds[-1], dim):
        return attend(0, len(counts), 0, bounds[-1], True)
    parts = [attend(g0, g1, bounds[g0], bounds[g1], False) for g0, g1 in group_chunks(counts, limit)]
    return torch.cat(parts) if parts else empty


def group_chunks(counts: Sequence[int], limit: int) -> list[tuple[int, int]]:
    """Split consecutive groups (of ``counts[g]`` edges each) into runs of about ``limit``
    edges: [(first group, end group)], every group in exactly one run."""
    chunks, start, total = [], 0, 0
    for g, c in enumerate(counts):
        if total and total + c > limit:
            chunks.append((start, g))
            start, total = g, 0
        total += c
    if start < len(counts):
        chunks.append((start, len(counts)))
    return chunks


def recompute(fn: Callable[..., Tensor], *args: Tensor) -> Tensor:
    """``fn(*args)``, its intermediate tensors recomputed in the backward pass instead of
    kept (same random numbers, so dropout masks repeat)."""
    if torch.is_grad_enabled():
        return checkpoint(fn, *args, use_reentrant=False)
    return fn(*args)


#: inputs at most this many features wide go through :class:`_NarrowLinear` (HiVT's 2-D vectors)
NARROW_INPUT = 4


class _NarrowLinear(torch.autograd.Function):
    """``F.linear`` of an input only a few features wide, whose backward pass computes the
    weight gradient [D, C] as the transpose of ``x^T g``: on the CPU a product writing rows
    C = 2 wide runs about 5x slower than its transpose (HiVT's first embedding layers)."""

    @staticmethod
    def forward(ctx, x: Tensor, weight: Tensor, bias: Tensor) -> Tensor:  # type: ignore[override]
        ctx.save_for_backward(x, weight)
        return F.linear(x, weight, bias)

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor | None, ...]:  # type: ignore[override]
        x, weight = ctx.saved_tensors
        rows = grad.reshape(-1, grad.shape[-1])
        grad_x = grad @ weight if ctx.needs_input_grad[0] else None
        grad_w = (x.reshape(-1, x.shape[-1]).t() @ rows).t() if ctx.needs_input_grad[1] else None
        grad_b = rows.sum(dim=0) if ctx.needs_input_grad[2] else None
        return grad_x, grad_w, grad_b


def linear(x: Tensor, lin: nn.Linear) -> Tensor:
    """``lin(x)``; for a narrow input under autograd, through :class:`_NarrowLinear` (not under
    autocast, where torch's own linear casts the operands and their gradients)."""
    if (
        lin.in_features <= NARROW_INPUT and lin.bias is not None and torch.is_grad_enabled()
        and not torch.is_autocast_enabled(x.device.type)
    ):
        return _NarrowLinear.apply(x, lin.weight, lin.bias)
    return lin(x)


class SingleInputEmbedding(nn.Module):
    """HiVT's ``SingleInputEmbedding``: Linear-LN-ReLU-Linear-LN-ReLU-Linear-LN."""

    def __init__(self, in_channel: int, out_channel: int) -> None:
        super().__init__()
        self.embed = nn.Sequential(
            nn.Linear(in_channel, out_channel),
            nn.LayerNorm(out_channel),
            nn.ReLU(inplace=True),
            nn.Linear(out_channel, out_channel),
            nn.LayerNorm(out_channel),
            nn.ReLU(inplace=True),
            nn.Linear(out_channel, out_channel),
            nn.LayerNorm(out_channel),
        )
        self.apply(init_weights)

    def forward(self, x: Tensor) -> Tensor:
        first, *rest = self.embed
        x = linear(x, first)
        for layer in rest:
            x = layer(x)
        return x


class MultipleInputEmbedding(nn.Module):
    """HiVT's ``MultipleInputEmbedding``: one Linear-LN-ReLU-Linear branch per continuous input,
    the branch outputs (and any categorical embeddings) summed, then LN-ReLU-Linear-LN."""

    def __init__(self, in_channels: Sequence[int], out_channel: int) -> None:
        super().__init__()
        self.module_list = nn.ModuleList(
            [
                nn.Sequential(
                    nn.Linear(in_channel, out_channel),
                    nn.LayerNorm(out_channel),
                    nn.ReLU(inplace=True),
                    nn.Linear(out_channel, out_channel),
                )
                for in_channel in in_channels
            ]
        )
        self.aggr_embed = nn.Sequential(
            nn.LayerNorm(out_channel),
            nn.ReLU(inplace=True),
            nn.Linear(out_channel, out_channel),
            nn.LayerNorm(out_channel),
        )
        self.apply(init_weights)

    def forward(self, continuous_inputs: Sequence[Tensor], categorical: Tensor | None = None) -> Tensor:
        """continuous_inputs: one [..., C_i] per branch; categorical: [..., D] summed categorical
        embeddings (or None) -> [..., D]."""
        out: Tensor | None = categorical
        for branch, x in zip(self.module_list, continuous_inputs):
            lin0, norm, _, lin1 = branch
            hidden = F.relu(norm(linear(x, lin0)))
            # accumulate the branch sum in the matmul: out + hidden @ W^T (+ b), in hidden's dtype
            # (bf16 under autocast: a sum of mixed dtypes is slow and the matmul would cast it)
            if out is None:
                out = lin1(hidden)
            else:
                out = torch.addmm(out.to(hidden.dtype) + lin1.bias.to(hidden.dtype), hidden, lin1.weight.t())
        assert out is not None
        return self.aggr_embed(out)
