"""The kernels' numba cache (tiresnow._kernel_cache): keyed by the kernel source's content, not by
where the checkout lies, and invalidated by an edit of any kernel file (inlined helpers too)."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from tiresnow import _kernel_cache
from tiresnow._kernel_cache import KernelCacheLocator, cache_root, kernel_source_hash

PKG = Path(_kernel_cache.__file__).resolve().parent


def test_the_hash_covers_every_kernel_file_and_nothing_else(tmp_path):
    copy = tmp_path / "tiresnow"
    shutil.copytree(PKG, copy, ignore=shutil.ignore_patterns("__pycache__"))
    base = kernel_source_hash(copy)
    assert base == kernel_source_hash(PKG)  # where the checkout lies does not matter
    (copy / "cli.py").write_text("# not a kernel file\n")
    assert kernel_source_hash(copy) == base
    contact = copy / "dem" / "contact.py"  # inlined into forces.py's kernels, not decorated itself
    contact.write_text(contact.read_text() + "\n# an edit\n")
    edited = kernel_source_hash(copy)
    assert edited != base
    contact.write_text(contact.read_text().replace("\n# an edit\n", ""))
    assert kernel_source_hash(copy) == base
    fast = copy / "terramechanics" / "fast.py"
    fast.write_text(fast.read_text() + "\n")
    assert kernel_source_hash(copy) not in (base, edited)


def test_the_locator_takes_kernel_files_only():
    def f():
        pass

    loc = KernelCacheLocator.from_function(f, str(PKG / "dem" / "forces.py"))
    assert loc is not None
    assert Path(loc.get_cache_path()) == cache_root() / kernel_source_hash()[:16] / "dem"
    assert loc.get_source_stamp() == kernel_source_hash()
    assert KernelCacheLocator.from_function(f, str(PKG / "cli.py")) is None
    assert KernelCacheLocator.from_function(f, __file__) is None


RUN = ("import tiresnow.terramechanics.fast as f; f.improved_forces_fast(0.02, 0.3, 1e5, 1e6, 1.0, 0.3, 0.2)")


def _run(pkg_parent, cache):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "NUMBA_DEBUG_CACHE": "1",
           "PYTHONPATH": str(pkg_parent)}
    out = subprocess.run([sys.executable, "-c", RUN], env=env, capture_output=True, text=True, timeout=600,
                         cwd=pkg_parent)
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout + out.stderr


def test_a_second_checkout_elsewhere_loads_what_the_first_compiled(tmp_path):
    """Two copies of the package in two folders (a clone and a fresh clone) share one cache
    folder: the second loads the kernels the first saved; an edited kernel file compiles anew."""
    cache = tmp_path / "cache"
    one, two = tmp_path / "one", tmp_path / "two"
    for d in (one, two):
        shutil.copytree(PKG, d / "tiresnow", ignore=shutil.ignore_patterns("__pycache__"))
    first = _run(one, cache)
    assert "data saved" in first and "data loaded" not in first
    stamp = kernel_source_hash(one / "tiresnow")[:16]
    assert list((cache / stamp / "terramechanics").glob("fast.*.nbi"))
    second = _run(two, cache)
    assert "data loaded" in second and "data saved" not in second
    fast = two / "tiresnow" / "terramechanics" / "fast.py"
    fast.write_text(fast.read_text() + "\n# an edit\n")
    third = _run(two, cache)
    assert "data saved" in third and "data loaded" not in third
    assert not list((one / "tiresnow").rglob("*.nbi")), "a kernel cache was written beside the sources"
