import pytest

from tiresnow.terramechanics import BekkerParams

R_TIRE = 0.31595  # 205/55R16 unloaded radius [m]
B_TIRE = 0.205  # width [m]


@pytest.fixture
def snow():
    """Illustrative SI snow: n = 1.2, k = k_c/B + k_phi ~ 2e7 N/m^3.2 (~25 mm sinkage at 4 kN)."""
    return BekkerParams(k_c=1.0e6, k_phi=1.56e7, n=1.2)
