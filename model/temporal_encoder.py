"""HiVT's temporal encoder: a causal transformer over each agent's observed steps, with a
learnt class token; the official ``TemporalEncoder``'s parameters and names.

Under autograd on the CPU each layer's attention half runs as one function,
:class:`_AttentionResidual`, whose backward pass recomputes the layer norm and the
attention output instead of keeping them (recomputing the attention weights too would save
35 MB more at 2% of the speed); its feed-forward half is :func:`~.embedding.feed_forward`.
Inference on the CPU uses the same attention without autograd; other devices use torch's
fused scaled-dot-product attention. The last layer computes only the class token, the one
row the encoder returns.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from . import precision
from .embedding import dropout, feed_forward, init_weights, keep_mask, masked_scale


def _heads(x: Tensor, num_heads: int) -> Tensor:
    """[B, L, D] -> [B, H, L, D / H] (a view)."""
    b, length, d = x.shape
    return x.view(b, length, num_heads, d // num_heads).transpose(1, 2)


def _merge(x: Tensor) -> Tensor:
    """[B, H, L, d] -> [B, L, H * d]."""
    b, h, length, d = x.shape
    return x.transpose(1, 2).reshape(b, length, h * d)


def _split_heads(x: Tensor, num_heads: int) -> Tensor:
    """[B, L, D] -> [B * H, L, D / H], contiguous, so that batched products need no copies."""
    b, length, d = x.shape
    return _heads(x, num_heads).contiguous().view(b * num_heads, length, d // num_heads)


def _join_heads(x: Tensor, num_heads: int) -> Tensor:
    """[B * H, L, d] -> [B, L, H * d]."""
    bh, length, d = x.shape
    return _merge(x.view(bh // num_heads, num_heads, length, d))


def _project_qkv(h: Tensor, w_in: Tensor, b_in: Tensor, last_only: bool) -> tuple[Tensor, Tensor, Tensor]:
    """The packed q/k/v projection of h [B, L, D]; with ``last_only`` the query of the last row only."""
    d = h.shape[-1]
    if last_only:
        k, v = F.linear(h, w_in[d:], b_in[d:]).split(d, dim=-1)
        return F.linear(h[:, -1:], w_in[:d], b_in[:d]), k, v
    q, k, v = F.linear(h, w_in, b_in).split(d, dim=-1)
    return q, k, v


def _future_mask(length: int, dtype: torch.dtype = torch.float32, device: torch.device | None = None) -> Tensor:
    """[L, L]: 0 on and below the diagonal, -inf above (step i sees steps <= i)."""
    return torch.full((length, length), float("-inf"), dtype=dtype, device=device).triu_(1)


def _causal_softmax(scores: Tensor, causal: bool) -> Tensor:
    """softmax over the last dim of ``scores`` [..., Lq, L] (in place), causal: row i sees columns <= i."""
    if causal:
        scores.add_(_future_mask(scores.shape[-1], scores.dtype, scores.device))
    return torch.softmax(scores, dim=-1)


def _scaled_heads(q: Tensor, k: Tensor, v: Tensor, num_heads: int) -> tuple[Tensor, Tensor, Tensor]:
    """q, k, v [B, L, D] as [B * H, L, d] heads, q scaled by 1/sqrt(d)."""
    qh, kh, vh = (_split_heads(t, num_heads) for t in (q, k, v))
    return qh.mul_(qh.shape[-1] ** -0.5), kh, vh


def _bmm(a: Tensor, b: Tensor) -> Tensor:
    """Batched ``a @ b`` ([B, M, K] x [B, K, N]) in the form the CPU runs fastest for HiVT's
    heads: a product over K = 1 as a broadcast (4x faster than ``bmm``), and in fp32 one whose
    output rows are narrower than its columns (N = d = 8 < M = L = 21) as the transpose of
    ``b^T a^T`` (MKL's batched products are 1.7-2x faster writing 21-wide rows than 8-wide
    ones). The result may be a transposed view."""
    if a.shape[-1] == 1:
        return a * b
    if a.dtype == torch.float32 and b.shape[-1] < a.shape[-2]:
        return torch.bmm(b.transpose(1, 2), a.transpose(1, 2)).transpose(1, 2)
    return torch.bmm(a, b)


def _attention(qh: Tensor, kh: Tensor, vh: Tensor, causal: bool, p_drop: float) -> tuple[Tensor, Tensor, Tensor | None]:
    """softmax(q k^T) v over [B * H, L, d] heads (q already scaled), dropout ``p_drop`` on the
    weights: (output [B * H, Lq, d], weights [B * H, Lq, L], keep mask or None)."""
    weights = _causal_softmax(torch.bmm(qh, kh.transpose(1, 2)), causal)
    keep = keep_mask(weights, p_drop) if p_drop > 0.0 else None
    z = _bmm(weights * keep.view(torch.uint8) if keep is not None else weights, vh)
    if keep is not None:
        z.mul_(1.0 / (1.0 - p_drop))
    return z, weights, keep


class _AttentionResidual(torch.autograd.Function):
    """``x + dropout(out_proj(attention(norm(x))))`` keeping ``x``, the q/k/v projections, the
    attention weights and the two dropout masks for the backward pass, which recomputes the
    layer norm and the attention output. With ``last_only`` only the last row is computed (it
    attends to every row, as causal attention lets it).

    Between the projections the attention runs in the projections' dtype, outside autocast,
    with heads laid out [B * H, L, d] so that no batched product copies its operands: under
    bf16 its [B * H, L, L] tensors (the layer's largest) stay bf16 and are never cast (the
    softmax and the products accumulate in fp32 inside their kernels), and the softmax
    backward's row sums come from the attention output (dO·O) in fp32. The 1/sqrt(d) and
    dropout scales are applied to [B * H, L, d] tensors, never to the [B * H, L, L] ones, so
    the backward pass makes three elementwise passes over the weights."""

    @staticmethod
    def forward(  # type: ignore[override]
        ctx, x: Tensor, norm_w: Tensor, norm_b: Tensor, w_in: Tensor, b_in: Tensor, w_out: Tensor, b_out: Tensor,
        eps: float, num_heads: int, p_attn: float, p_out: float, last_only: bool,
    ) -> Tensor:
        q, k, v = _project_qkv(F.layer_norm(x, x.shape[-1:], norm_w, norm_b, eps), w_in, b_in, last_only)
        qh, kh, vh = _scaled_heads(q, k, v, num_heads)
        with precision.suspended():
            z, weights, keep = _attention(qh, kh, vh, not last_only, p_attn)
        o = F.linear(_join_heads(z, num_heads), w_out, b_out)
        del z
        mask = keep_mask(o, p_out) if p_out > 0.0 else None
        if mask is not None:
            o = masked_scale(o, mask, 1.0 / (1.0 - p_out))
        ctx.save_for_backward(x, norm_w, norm_b, w_in, w_out, qh, kh, vh, keep, mask, weights)
        ctx.eps, ctx.num_heads, ctx.p_attn, ctx.p_out, ctx.last_only = eps, num_heads, p_attn, p_out, last_only
        ctx.autocast = precision.capture()
        return (x[:, -1:] if last_only else x) + o

    @staticmethod
    def backward(ctx, grad: Tensor) -> tuple[Tensor | None, ...]:  # type: ignore[override]
        with precision.restored(ctx.autocast):
            return _AttentionResidual._backward(ctx, grad)

    @staticmethod
    def _backward(ctx, grad: Tensor) -> tuple[Tensor | None, ...]:
        x, norm_w, norm_b, w_in, w_out, qh, kh, vh, keep, mask, weights = ctx.saved_tensors
        d, nh, last_only = x.shape[-1], ctx.num_heads, ctx.last_only
        s_attn = 1.0 / (1.0 - ctx.p_attn)
        g_o = masked_scale(grad, mask, 1.0 / (1.0 - ctx.p_out)) if mask is not None else grad
        g_rows = g_o.reshape(-1, d)
        grad_b_out = g_rows.sum(dim=0)
        g_z = _split_heads(g_o @ w_out, nh)
        with precision.suspended():
            dropped = weights * keep.view(torch.uint8) if keep is not None else weights
            z = _bmm(dropped, vh)  # the attention output over s_attn
            grad_v = _bmm(dropped.transpose(1, 2), g_z)
            g_d = torch.bmm(g_z, vh.transpose(1, 2))  # d loss / d dropped, over s_attn
            # softmax backward: w * (g - sum(g * w)), g = g_d * keep * s_attn; sum(g * w) = g_z . z * s_attn
            row_dots = (precision.at_least_fp32(g_z) * precision.at_least_fp32(z)).sum(dim=-1, keepdim=True)
            grad_s = g_d.mul_(dropped).addcmul_(weights, row_dots.to(weights.dtype), value=-1.0)  # over s_attn
            del dropped, g_d, weights
            grad_q = _bmm(grad_s, kh).mul_(s_attn * qh.shape[-1] ** -0.5)
            grad_k = _bmm(grad_s.transpose(1, 2), qh).mul_(s_attn)
            del grad_s
        if keep is not None:
            z.mul_(s_attn)
            grad_v.mul_(s_attn)
        grad_w_out = g_rows.t() @ _join_heads(z, nh).reshape(-1, d)
        grad_q, grad_k, grad_v = (_join_heads(t, nh) for t in (grad_q, grad_k, grad_v))
        with torch.enable_grad():
            leaf = x.detach().requires_grad_()
            h = F.layer_norm(leaf, (d,), norm_w, norm_b, ctx.eps)
        hd = h.detach()
        if last_only:
            grad_kv = torch.cat((grad_k, grad_v), dim=-1)
            kv_rows, q_rows = grad_kv.reshape(-1, 2 * d), grad_q.reshape(-1, d)
            grad_w_in = torch.cat((q_rows.t() @ hd[:, -1:].reshape(-1, d), kv_rows.t() @ hd.reshape(-1, d)))
            grad_b_in = torch.cat((q_rows.sum(dim=0), kv_rows.sum(dim=0)))
            grad_h = grad_kv @ w_in[d:]
            grad_h[:, -1:] += grad_q @ w_in[:d]
        else:
            grad_qkv = torch.cat((grad_q, grad_k, grad_v), dim=-1)
            rows = grad_qkv.reshape(-1, 3 * d)
            grad_w_in, grad_b_in = rows.t() @ hd.reshape(-1, d), rows.sum(dim=0)
            grad_h = grad_qkv @ w_in
        gx, g_nw, g_nb = torch.autograd.grad(h, (leaf, norm_w, norm_b), grad_h.to(h.dtype))
        if last_only:
            gx[:, -1:] += grad
        else:
            gx += grad
        return gx, g_nw, g_nb, grad_w_in, grad_b_in, grad_w_out, grad_b_out, None, None, None, None, None


class _SelfAttention(nn.Module):
    """The parameters of ``nn.MultiheadAttention`` (packed q/k/v projection, output
    projection). On the CPU the attention is :func:`_attention` (for HiVT's 21 steps and
    8-wide heads about twice as fast as torch's fused scaled-dot-product attention, which
    other devices use)."""

    def __init__(self, embed_dim: int, num_heads: int, dropout: float) -> None:
        super().__init__()
        self.embed_dim = embed_dim
        self.num_heads = num_heads
        self.dropout = dropout
        self.in_proj_weight = nn.Parameter(torch.empty(3 * embed_dim, embed_dim))
        self.in_proj_bias = nn.Parameter(torch.empty(3 * embed_dim))
        self.out_proj = nn.Linear(embed_dim, embed_dim)
        bound = (6.0 / (2 * embed_dim)) ** 0.5
        nn.init.uniform_(self.in_proj_weight, -bound, bound)
        nn.init.zeros_(self.in_proj_bias)
        nn.init.xavier_uniform_(self.out_proj.weight)
        nn.init.zeros_(self.out_proj.bias)

    def forward(self, x: Tensor, last_only: bool = False) -> Tensor:
        """x [B, L, D] -> [B, L, D] with causal attention, or [B, 1, D] for the last row only
        (which attends to every row, as causal attention lets it)."""
        p, h = (self.dropout if self.training else 0.0), self.num_heads
        q, k, v = _project_qkv(x, self.in_proj_weight, self.in_proj_bias, last_only)
        if x.device.type != "cpu":
            out = F.scaled_dot_product_attention(
                _heads(q, h), _heads(k, h), _heads(v, h), dropout_p=p, is_causal=not last_only
            )
            return self.out_proj(_merge(out))
        with precision.suspended():
            z = _attention(*_scaled_heads(q, k, v, h), not last_only, p)[0]
        return self.out_proj(_join_heads(z, h))


class TemporalEncoderLayer(nn.Module):
    """A pre-norm transformer layer (HiVT's ``TemporalEncoderLayer``)."""

    def __init__(self, embed_dim: int, num_heads: int = 8, dropout: float = 0.1) -> None:
        super().__init__()
        self.self_attn = _SelfAttention(embed_dim, num_heads, dropout)
        self.linear1 = nn.Linear(embed_dim, embed_dim * 4)
        self.dropout = nn.Dropout(dropout)
        self.linear2 = nn.Linear(embed_dim * 4, embed_dim)
        self.norm1 = nn.LayerNorm(embed_dim)
        self.norm2 = nn.LayerNorm(embed_dim)
        self.dropout1 = nn.Dropout(dropout)
        self.dropout2 = nn.Dropout(dropout)

    def forward(self, x: Tensor, last_only: bool = False) -> Tensor:
        """x [B, L, D] -> [B, L, D], or [B, 1, D] (the last row) when ``last_only``."""
        train = self.training
        if torch.is_grad_enabled() and x.device.type == "cpu":
            attn = self.self_attn
            x = _AttentionResidual.apply(
                x, self.norm1.weight, self.norm1.bias, attn.in_proj_weight, attn.in_proj_bias,
                attn.out_proj.weight, attn.out_proj.bias, self.norm1.eps, attn.num_heads,
                attn.dropout if train else 0.0, self.dropout1.p if train else 0.0, last_only,
            )
        else:
            out = dropout(self.self_attn(self.norm1(x), last_only=last_only), self.dropout1.p, train)
            x = (x[:, -1:] if last_only else x) + out
        return feed_forward(x, self.norm2, self.linear1, self.dropout.p, self.linear2, self.dropout2.p, train)


class _TransformerStack(nn.Module):
    """``layers`` then a final ``norm``: the layout of ``nn.TransformerEncoder``."""

    def __init__(self, embed_dim: int, num_heads: int, dropout: float, num_layers: int) -> None:
        super().__init__()
        self.layers = nn.ModuleList(
            [TemporalEncoderLayer(embed_dim, num_heads, dropout) for _ in range(num_layers)]
        )
        self.norm = nn.LayerNorm(embed_dim)

    def forward(self, x: Tensor) -> Tensor:
        """x [B, L, D] -> [B, D], the last row's output."""
        for i, layer in enumerate(self.layers):
            x = layer(x, last_only=i == len(self.layers) - 1)
        return self.norm(x[:, -1])


class TemporalEncoder(nn.Module):
    """HiVT's ``TemporalEncoder``: padded steps replaced by learnt tokens, a class token
    appended, positional embeddings added, causal attention; returns the class token."""

    def __init__(
        self, historical_steps: int, embed_dim: int, num_heads: int = 8, num_layers: int = 4, dropout: float = 0.1
    ) -> None:
        super().__init__()
        self.transformer_encoder = _TransformerStack(embed_dim, num_heads, dropout, num_layers)
        self.padding_token = nn.Parameter(torch.empty(historical_steps, 1, embed_dim))
        self.cls_token = nn.Parameter(torch.empty(1, 1, embed_dim))
        self.pos_embed = nn.Parameter(torch.empty(historical_steps + 1, 1, embed_dim))
        # kept for checkpoint compatibility; the attention is causal by construction
        self.register_buffer("attn_mask", self.generate_square_subsequent_mask(historical_steps + 1))
        nn.init.normal_(self.padding_token, mean=0.0, std=0.02)
        nn.init.normal_(self.cls_token, mean=0.0, std=0.02)
        nn.init.normal_(self.pos_embed, mean=0.0, std=0.02)
        self.apply(init_weights)

    def forward(self, x: Tensor, padding_mask: Tensor) -> Tensor:
        """x [T, N, D], padding_mask [N, T] -> [N, D]."""
        x = torch.where(padding_mask.t().unsqueeze(-1), self.padding_token, x)
        x = torch.cat((x, self.cls_token.expand(-1, x.shape[1], -1)), dim=0) + self.pos_embed
        return self.transformer_encoder(x.transpose(0, 1))

    @staticmethod
    def generate_square_subsequent_mask(seq_len: int) -> Tensor:
        """[L, L] 0 on and below the diagonal, -inf above."""
        return _future_mask(seq_len)
