"""The measured snow a calibration fits: plate pressure-sinkage points, a bulk density, a depth.

From ``calibration.target`` (config): either measured points (plate radius, load or mean pressure,
sinkage), or Bekker's k_c, k_phi, n with the plate radii and loads they were measured over, turned
into points by Bekker's law for a disk of radius b (docs/paper.md section 1):

    z = ( F / (pi b^2 (k_c / b + k_phi)) )^(1/n)

SI throughout: k_c [N/m^(n+1)], k_phi [N/m^(n+2)], n [-].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["PlateTarget", "bekker_sinkage", "target_from_config"]


def bekker_sinkage(k_c, k_phi, n, radius_m, load_N):
    """Sinkage [m] of a disk of radius ``radius_m`` under ``load_N`` on a Bekker soil."""
    r = np.asarray(radius_m, float)
    f = np.asarray(load_N, float)
    return (f / (math.pi * r**2 * (k_c / r + k_phi))) ** (1.0 / n)


@dataclass(frozen=True)
class PlateTarget:
    """Measured pressure-sinkage points (arrays of equal length, SI) and the measured snow."""

    radius_m: np.ndarray
    load_N: np.ndarray
    sinkage_m: np.ndarray
    bulk_density_kg_m3: float
    depth_m: float
    source: str = "points"
    bekker: dict | None = None

    @property
    def pressure_Pa(self):
        return self.load_N / (math.pi * self.radius_m**2)

    @property
    def radii(self):
        return sorted({float(r) for r in self.radius_m})

    @property
    def loads(self):
        return sorted({float(f) for f in self.load_N})

    def __len__(self):
        return len(self.radius_m)

    def to_dict(self) -> dict:
        return {"radius_m": self.radius_m.tolist(), "load_N": self.load_N.tolist(),
                "pressure_Pa": self.pressure_Pa.tolist(), "sinkage_m": self.sinkage_m.tolist(),
                "bulk_density_kg_m3": self.bulk_density_kg_m3, "depth_m": self.depth_m,
                "source": self.source, "bekker": self.bekker}


def target_from_config(cal) -> PlateTarget:
    """The :class:`PlateTarget` of a validated ``calibration`` section."""
    t = cal["target"]
    if t["source"] == "bekker":
        b = t["bekker"]
        r, f = np.meshgrid(np.asarray(b["radii_m"], float), np.asarray(b["loads_N"], float), indexing="ij")
        r, f = r.ravel(), f.ravel()
        z = bekker_sinkage(b["k_c_N_m_n1"], b["k_phi_N_m_n2"], b["n"], r, f)
        return PlateTarget(r, f, z, float(t["bulk_density_kg_m3"]), float(t["depth_m"]), "bekker",
                           {"k_c": b["k_c_N_m_n1"], "k_phi": b["k_phi_N_m_n2"], "n": b["n"]})
    pts = t["points"]
    r = np.array([p["radius_m"] for p in pts], float)
    f = np.array([p["load_N"] if "load_N" in p else p["pressure_Pa"] * math.pi * p["radius_m"] ** 2 for p in pts],
                 float)
    z = np.array([p["sinkage_m"] for p in pts], float)
    return PlateTarget(r, f, z, float(t["bulk_density_kg_m3"]), float(t["depth_m"]), "points")
