"""Strategies by name, so a TOML config can pick one: ``strategy = "alfltp"``."""

from __future__ import annotations

import inspect
from collections.abc import Mapping
from typing import Any, TypeVar

from fltp.model import did_you_mean

from .base import Strategy

_REGISTRY: dict[str, type[Strategy]] = {}
_ALIASES: dict[str, tuple[str, dict[str, Any]]] = {}

S = TypeVar("S", bound=type[Strategy])


def register(cls: S) -> S:
    """Class decorator: make ``cls`` buildable by its ``name``."""
    if not cls.name:
        raise ValueError(f"{cls.__name__} needs a non-empty 'name' to be registered")
    if cls.name in _REGISTRY and _REGISTRY[cls.name] is not cls:
        raise ValueError(f"strategy name {cls.name!r} is already taken by {_REGISTRY[cls.name].__name__}")
    _REGISTRY[cls.name] = cls
    return cls


def register_alias(alias: str, name: str, **params: Any) -> None:
    """``alias`` builds strategy ``name`` with ``params`` preset (e.g. "alfltp-au")."""
    _ALIASES[alias] = (name, params)


def strategy_names() -> list[str]:
    return sorted([*_REGISTRY, *_ALIASES])


def strategy_class(name: str) -> type[Strategy]:
    key = _ALIASES[name][0] if name in _ALIASES else name
    if key not in _REGISTRY:
        hint = did_you_mean(name, strategy_names())
        raise ValueError(f"unknown strategy {name!r}{hint} (known: {', '.join(strategy_names())})")
    return _REGISTRY[key]


def strategy_parameters(name: str) -> list[str]:
    """The parameter names strategy ``name`` accepts."""
    cls = strategy_class(name)
    return [p for p in inspect.signature(cls.__init__).parameters if p != "self"]


def build_strategy(name: str, params: Mapping[str, Any] | None = None) -> Strategy:
    """The strategy ``name`` built with ``params``; unknown parameters raise with the nearest
    valid one."""
    cls = strategy_class(name)
    merged: dict[str, Any] = dict(_ALIASES[name][1]) if name in _ALIASES else {}
    merged.update(params or {})
    accepted = strategy_parameters(name)
    for key in merged:
        if key not in accepted:
            hint = did_you_mean(key, accepted)
            raise ValueError(
                f"strategy {name!r} has no parameter {key!r}{hint} (it takes: {', '.join(accepted)})"
            )
    return cls(**merged)
