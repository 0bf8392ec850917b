"""Argument checks shared by the models: each raises ``ValueError`` naming the argument and its range."""

from __future__ import annotations

import math

import numpy as np


def _finite(name: str, value) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number; got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite; got {value!r}")
    return x


def positive(name: str, value) -> float:
    """Return ``value`` as float if ``value > 0``."""
    x = _finite(name, value)
    if not x > 0.0:
        raise ValueError(f"{name} must be > 0; got {x!r}")
    return x


def non_negative(name: str, value) -> float:
    """Return ``value`` as float if ``value >= 0``."""
    x = _finite(name, value)
    if x < 0.0:
        raise ValueError(f"{name} must be >= 0; got {x!r}")
    return x


def closed_interval(name: str, value, lo: float, hi: float) -> float:
    """Return ``value`` as float if ``lo <= value <= hi``."""
    x = _finite(name, value)
    if not lo <= x <= hi:
        raise ValueError(f"{name} must lie in [{lo:g}, {hi:g}]; got {x!r}")
    return x


def rebound_ratio(name: str, value) -> float:
    """λ = h1/h0 must lie in [0, 1]."""
    return closed_interval(name, value, 0.0, 1.0)


def sinkage(name: str, value, radius: float) -> float:
    """A wheel sinkage must satisfy 0 < z < R (the contact angle stays below 90°)."""
    x = _finite(name, value)
    if not 0.0 < x < radius:
        raise ValueError(f"{name} must satisfy 0 < {name} < radius ({radius:g} m); got {x!r} m")
    return x


def exponent(name: str, value) -> float:
    """The Bekker sinkage exponent n must be > 0."""
    return positive(name, value)


def positive_array(name: str, value) -> np.ndarray:
    """Return ``value`` as a float array if every element is finite and > 0."""
    a = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a <= 0.0):
        raise ValueError(f"{name} must be finite and > 0 everywhere; got {value!r}")
    return a


def non_negative_array(name: str, value) -> np.ndarray:
    """Return ``value`` as a float array if every element is finite and >= 0."""
    a = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a < 0.0):
        raise ValueError(f"{name} must be finite and >= 0 everywhere; got {value!r}")
    return a
