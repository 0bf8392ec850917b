"""The user docs point at files that exist: every repository path a README or a page of docs/ names
in backticks (history in docs/notes/ may name what is gone)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", ROOT / "ARCHITECTURE.md", ROOT / "config" / "snow" / "README.md",
         *sorted((ROOT / "docs").glob("*.md"))]
PATH = re.compile(r"`((?:config|docs|tiresnow|benchmarks|tests|workflow|tools|profiles|\.ci)/[^`\s:]*)")


def named_paths(text: str) -> list[str]:
    """The repository paths named in backticks, placeholders (``<name>``, ``{run}``) and globs left out."""
    found = (m.group(1).rstrip(".,;)") for m in PATH.finditer(text))
    return [p for p in found if not set("<>{}*|") & set(p)]


def test_the_reader_finds_paths_and_leaves_placeholders_out():
    text = "see `docs/models.md`, `config/snow/<name>.yaml`, `results/x` and `tiresnow/rigs/tire.py:40`."
    assert named_paths(text) == ["docs/models.md", "tiresnow/rigs/tire.py"]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_named_path_exists(page):
    missing = [p for p in named_paths(page.read_text()) if not (ROOT / p).exists()]
    assert not missing, f"{page.relative_to(ROOT)} names files that do not exist: {missing}"
