"""Slip, tire size codes and the contact geometry of a rigid wheel in snow (docs/paper.md §2–§3).

Angles θ are measured from the downward vertical through the wheel centre, positive forward.
"""

from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass

from . import _validate as v

INCH = 0.0254
"""One inch in metres."""


def slip(angular_speed, ground_speed, radius) -> float:
    """Longitudinal slip of a driven wheel, s = (omega R - v) / v [-].

    ``angular_speed`` omega [rad/s], ``ground_speed`` v > 0 [m/s], ``radius`` R > 0 [m]. s > 0 when
    driving (the tread moves backwards relative to the ground), s = 0 free rolling, s < 0 braking.
    This is the study's definition (Pacejka's kappa); Wong's i = (omega R - v)/(omega R) = s/(1+s).
    """
    w = v._finite("angular_speed", angular_speed)
    u = v.positive("ground_speed", ground_speed)
    r = v.positive("radius", radius)
    return (w * r - u) / u


def angular_speed_from_slip(slip_ratio, ground_speed, radius) -> float:
    """Inverse of :func:`slip`: omega = v (1 + s) / R [rad/s]."""
    s = v._finite("slip_ratio", slip_ratio)
    u = v.positive("ground_speed", ground_speed)
    r = v.positive("radius", radius)
    return u * (1.0 + s) / r


def wong_slip(slip_ratio) -> float:
    """Wong's slip i = (omega R - v)/(omega R) = s / (1 + s) from the study's s (s > -1)."""
    s = v._finite("slip_ratio", slip_ratio)
    if s <= -1.0:
        raise ValueError(f"slip_ratio must be > -1 (the wheel must turn forwards); got {s!r}")
    return s / (1.0 + s)


@dataclass(frozen=True)
class TireSize:
    """Dimensions of a tire from its ISO metric size code (SI).

    width: section width B [m]; aspect_ratio: section height / width [-]; rim_diameter [m];
    section_height = aspect_ratio * width [m]; unloaded_radius R = rim_diameter/2 + section_height [m].
    """

    code: str
    width: float
    aspect_ratio: float
    rim_diameter: float

    @property
    def section_height(self) -> float:
        return self.aspect_ratio * self.width

    @property
    def unloaded_radius(self) -> float:
        return 0.5 * self.rim_diameter + self.section_height

    def to_dict(self) -> dict:
        d = asdict(self)
        d.update(section_height=self.section_height, unloaded_radius=self.unloaded_radius)
        return d


_SIZE_RE = re.compile(
    r"^\s*(?:P|LT|T)?\s*(?P<width>\d{3})\s*/\s*(?P<aspect>\d{2,3})\s*(?:Z?R|D|B|-)\s*"
    r"(?P<rim>\d{2}(?:\.\d)?)(?:\s+\S.*?)?\s*$",
    re.IGNORECASE,
)


def parse_tire_size(size_code: str) -> TireSize:
    """Parse an ISO metric size code such as ``"205/55R16"`` (width mm / aspect % R rim inch).

    Accepts an optional P/LT prefix, ``ZR``/``D``/``B`` constructions, spaces and a trailing
    load/speed index (``"205/55 R16 91V"``). ``"205/55R16"`` gives B = 0.205 m, aspect 0.55,
    rim 0.4064 m and R = 0.2032 + 0.11275 = 0.31595 m.
    """
    if not isinstance(size_code, str):
        raise ValueError(f"size_code must be a string like '205/55R16'; got {size_code!r}")
    m = _SIZE_RE.match(size_code)
    if m is None:
        raise ValueError(
            f"size_code must look like 'WWW/AAR<rim>' (e.g. '205/55R16': width in mm, aspect in %, "
            f"rim in inches); got {size_code!r}"
        )
    width_mm, aspect, rim_in = int(m["width"]), int(m["aspect"]), float(m["rim"])
    if not 100 <= width_mm <= 500:
        raise ValueError(f"size_code width must be 100..500 mm; got {width_mm} in {size_code!r}")
    if not 20 <= aspect <= 100:
        raise ValueError(f"size_code aspect ratio must be 20..100 %; got {aspect} in {size_code!r}")
    if not 8 <= rim_in <= 30:
        raise ValueError(f"size_code rim must be 8..30 in; got {rim_in:g} in {size_code!r}")
    return TireSize(size_code.strip(), width_mm * 1e-3, aspect / 100.0, rim_in * INCH)


@dataclass(frozen=True)
class ContactGeometry:
    """Entry/exit geometry of a rigid wheel of radius R sunk h0 with rear height h1 = λ h0.

    theta_f = arccos((R - h0)/R) entry angle [rad]; theta_r = arccos((R - h1)/R) exit angle [rad]
    (the contact spans -theta_r <= θ <= theta_f); l_f = R sin theta_f, l_r = R sin theta_r [m].
    The paper calls these θ2/θ1 and b/a.
    """

    h0: float
    rebound_ratio: float
    radius: float
    theta_f: float
    theta_r: float
    l_f: float
    l_r: float

    @property
    def h1(self) -> float:
        return self.rebound_ratio * self.h0

    @property
    def contact_length(self) -> float:
        """Longitudinal contact length l_f + l_r [m]."""
        return self.l_f + self.l_r

    @property
    def regime(self) -> str:
        return contact_regime(self.rebound_ratio)


def contact_regime(rebound_ratio) -> str:
    """The paper's three cases: λ = 1 'symmetric' (snow piles behind), 0 < λ < 1
    'partial_rebound', λ = 0 'no_rear_contact' (the classical rigid wheel)."""
    lam = v.rebound_ratio("rebound_ratio", rebound_ratio)
    if lam == 0.0:
        return "no_rear_contact"
    if lam == 1.0:
        return "symmetric"
    return "partial_rebound"


def contact_geometry(h0, rebound_ratio, radius) -> ContactGeometry:
    """Contact angles and lengths for sinkage ``h0`` (0 < h0 < R) [m], λ in [0, 1], radius R [m]."""
    r = v.positive("radius", radius)
    h0 = v.sinkage("h0", h0, r)
    lam = v.rebound_ratio("rebound_ratio", rebound_ratio)
    tf = math.acos((r - h0) / r)
    tr = math.acos((r - lam * h0) / r)
    return ContactGeometry(h0, lam, r, tf, tr, r * math.sin(tf), r * math.sin(tr))
