"""numba set-up shared by every kernel module.

OpenMP is preferred as threading layer: measured on the 2-core target machine it scales to
1.8x on two threads where TBB reached 1.5x. ``FASTMATH`` allows re-association and FMA
contraction in the force loops; the health check is compiled without it, because LLVM folded
``isfinite`` away under re-association (seen here, caught by ``tests/dem/test_simulation.py``).
"""

import numba

from tiresnow import _kernel_cache  # noqa: F401  (the kernels' cache, before any is decorated)

numba.config.THREADING_LAYER_PRIORITY = ["omp", "tbb", "workqueue"]

FASTMATH = {"reassoc", "contract", "arcp", "nsz"}
"""LLVM fast-math flags for the force loops (never for code that tests for NaN/inf)."""

njit = numba.njit
prange = numba.prange


def kernel(**kwargs):
    """``@njit(cache=True, fastmath=FASTMATH, ...)`` — the decorator of every hot kernel."""
    opts = {"cache": True, "fastmath": FASTMATH}
    opts.update(kwargs)
    return numba.njit(**opts)
