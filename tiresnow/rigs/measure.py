"""Measurements from particles and time series: rut height behind a tire, steady state, grain
overlaps under a load."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def rut_height(positions, radii, x_center, radius, track_half_width, bin_width):
    """Height [m] of the snow surface behind a tire: the median, over square columns
    ``bin_width`` wide, of the highest grain top in each column, in the window
    x in [x_c - R, x_c - 0.4 R] and |y| < ``track_half_width`` (y = 0 is the tire's mid-plane).
    Behind 0.4 R the tire's own surface is more than 0.083 R above its lowest point, so the
    window sees the free (compacted or rebounded) rut surface; the median over columns keeps a
    single grain thrown up on the rut (or the rut's raised edges) from setting it. NaN if empty."""
    x, y = positions[:, 0], positions[:, 1]
    sel = (x > x_center - radius) & (x < x_center - 0.4 * radius) & (np.abs(y) < track_half_width)
    if not sel.any():
        return float("nan")
    top = positions[sel, 2] + radii[sel]
    i = np.floor((x[sel] - (x_center - radius)) / bin_width).astype(np.int64)
    j = np.floor((y[sel] + track_half_width) / bin_width).astype(np.int64)
    key = i * (int(j.max()) + 1) + j
    highest = np.full(int(key.max()) + 1, -np.inf)
    np.maximum.at(highest, key, top)
    return float(np.median(highest[np.isfinite(highest)]))


def detect_steady(time, signal, reference, *, start, min_window, drift_tolerance, mean_signal=None,
                  mean_tolerance=0.03):
    """Earliest time t_s >= ``start`` from which the run is steady until its end, or None.

    Steady on [t_s, t_end] (at least ``min_window`` long) means: the least-squares drift of
    ``signal`` over the window, |slope| * (t_end - t_s), is below ``drift_tolerance`` (units of
    the signal), and, if ``mean_signal`` is given, its window mean is within ``mean_tolerance``
    (relative) of ``reference`` (e.g. the vertical force of a dead load).
    """
    time = np.asarray(time, float)
    signal = np.asarray(signal, float)
    t_end = time[-1]
    for k in np.flatnonzero(time >= start):
        t_s = time[k]
        if t_end - t_s < min_window:
            return None
        tt, ss = time[k:], signal[k:]
        slope = np.polyfit(tt - tt.mean(), ss, 1)[0]
        if abs(slope) * (t_end - t_s) >= drift_tolerance:
            continue
        if mean_signal is not None and abs(np.mean(mean_signal[k:]) - reference) > mean_tolerance * abs(reference):
            continue
        return float(t_s)
    return None


def overlap_ratios(positions, radii, mask):
    """delta / R* [-] of every touching grain pair with at least one grain in ``mask``:
    delta = r_i + r_j - |x_j - x_i|, R* = r_i r_j / (r_i + r_j). Hertz (and the SJKR cohesion
    check, 0.05) assume delta << R*; this says how far a loaded bed is from that."""
    if not np.any(mask):
        return np.zeros(0)
    pairs = cKDTree(positions).query_pairs(2.0 * float(radii.max()), output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    keep = mask[i] | mask[j]
    i, j = i[keep], j[keep]
    delta = radii[i] + radii[j] - np.linalg.norm(positions[j] - positions[i], axis=1)
    touching = delta > 0
    return (delta * (radii[i] + radii[j]) / (radii[i] * radii[j]))[touching]


def overlap_summary(positions, radii, mask):
    """``{"overlap_ratio_p90": ..., "overlap_ratio_max": ...}`` of :func:`overlap_ratios` (NaN
    when no grain pair under ``mask`` touches)."""
    r = overlap_ratios(positions, radii, mask)
    if len(r) == 0:
        return {"overlap_ratio_p90": float("nan"), "overlap_ratio_max": float("nan")}
    return {"overlap_ratio_p90": float(np.percentile(r, 90)), "overlap_ratio_max": float(r.max())}
