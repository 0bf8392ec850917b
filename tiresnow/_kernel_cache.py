"""Where numba keeps the compiled kernels: one cache per version of the kernels' source, outside the
source tree, found again by any checkout of that source.

numba's own locators key a cache by the file it was compiled from: beside it in ``__pycache__``
(so a fresh clone starts cold and recompiles for ~2-4 min), or under ``NUMBA_CACHE_DIR`` in a
folder named after the source file's absolute path (so a clone in another folder starts cold too);
and each kernel's stamp is its own file's hash, so editing a helper that another file's kernel
inlines leaves that kernel's stale machine code in place.

:class:`KernelCacheLocator` (first in numba's list of locators, for files of the packages in
:data:`KERNEL_PACKAGES` only) keys the cache by the SHA-256 of every source file of those packages
together: ``<root>/<hash[:16]>/<package>/``, ``<root>`` being ``NUMBA_CACHE_DIR`` when set (a
node-local directory on a cluster), else ``$XDG_CACHE_HOME/tiresnow-numba`` (``~/.cache``). Any
checkout of the same kernel source, wherever it lies, loads what another compiled; any edit of a
kernel file starts a new cache for all of them, inlined helpers included. numba still checks its
own index (numba version, signature, CPU) in that folder. A folder that cannot be written falls
back to numba's own locators. Old versions' folders stay until removed (a few MB each).

A leaf: imported before any kernel is decorated (``tiresnow.dem._numba``,
``tiresnow.terramechanics.fast``).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

from numba.core import caching, config

PACKAGE_ROOT = Path(__file__).resolve().parent
KERNEL_PACKAGES = ("dem", "terramechanics")
"""The sub-packages whose modules hold numba kernels (or helpers a kernel inlines)."""


def kernel_source_hash(root: Path = PACKAGE_ROOT) -> str:
    """SHA-256 over the name and bytes of every ``.py`` file of :data:`KERNEL_PACKAGES` under
    ``root`` (the ``tiresnow`` package folder)."""
    h = hashlib.sha256()
    for package in KERNEL_PACKAGES:
        for path in sorted((Path(root) / package).glob("*.py")):
            h.update(f"{package}/{path.name}\0".encode())
            h.update(path.read_bytes())
            h.update(b"\0")
    return h.hexdigest()


def cache_root() -> Path:
    """``NUMBA_CACHE_DIR`` when set, else ``$XDG_CACHE_HOME/tiresnow-numba``."""
    if config.CACHE_DIR:
        return Path(config.CACHE_DIR)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "tiresnow-numba"


_STAMP = None


def cache_dir() -> Path:
    """The folder this checkout's kernels are cached in: ``<root>/<hash[:16]>``."""
    return cache_root() / _stamp()[:16]


def _stamp():
    global _STAMP
    if _STAMP is None:
        _STAMP = kernel_source_hash()
    return _STAMP


class KernelCacheLocator(caching._CacheLocator):
    """numba cache locator for the kernels of :data:`KERNEL_PACKAGES` (see the module's doc)."""

    def __init__(self, py_func, py_file, package):
        self._lineno = py_func.__code__.co_firstlineno
        self._cache_path = str(cache_dir() / package)

    def get_cache_path(self):
        return self._cache_path

    def get_source_stamp(self):
        return _stamp()

    def get_disambiguator(self):
        return str(self._lineno)

    @classmethod
    def from_function(cls, py_func, py_file):
        try:
            rel = Path(py_file).resolve().relative_to(PACKAGE_ROOT)
        except ValueError:
            return None
        if len(rel.parts) != 2 or rel.parts[0] not in KERNEL_PACKAGES:
            return None
        self = cls(py_func, py_file, rel.parts[0])
        try:
            self.ensure_cache_path()
        except OSError:  # not writable: numba's own locators
            return None
        return self


def install():
    """Put :class:`KernelCacheLocator` first in numba's locators (once)."""
    impl = caching.CacheImpl
    if KernelCacheLocator not in impl._locator_classes:
        impl._locator_classes = [KernelCacheLocator, *impl._locator_classes]


install()
