"""The result type shared by the wheel models."""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class WheelForces:
    """Steady forces on a wheel in snow (SI).

    vertical_force: Fz [N], total vertical support (normal plus shear part);
    motion_resistance: Rx = R B ∫ sigma sin θ dθ [N], the compaction (normal-stress) resistance;
    thrust: H = R B ∫ tau cos θ dθ [N], gross tractive force from shear (0 without shear);
    torque: T = R^2 B ∫ tau dθ [N m], driving torque (0 without shear);
    vertical_force_shear: R B ∫ tau sin θ dθ [N], the part of Fz carried by shear.
    """

    vertical_force: float
    motion_resistance: float
    thrust: float = 0.0
    torque: float = 0.0
    vertical_force_shear: float = 0.0

    @property
    def drawbar_pull(self) -> float:
        """DP = H - Rx [N]."""
        return self.thrust - self.motion_resistance

    def to_dict(self) -> dict:
        d = asdict(self)
        d["drawbar_pull"] = self.drawbar_pull
        return d
