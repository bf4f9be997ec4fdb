"""The README stays short (issue 29: at most 1,200 words; the design material lives in
docs/), and every relative link in the README and in docs/ points at a file that exists."""

from __future__ import annotations

import re
from pathlib import Path

README_WORDS_MAX = 1200
#: [text](target): the target up to a closing parenthesis, without a title
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def _pages(root: Path) -> list[Path]:
    return [root / "README.md", *sorted((root / "docs").glob("*.md"))]


def relative_links(page: Path) -> list[str]:
    """The link targets of ``page`` that are files of the repository (no URL, no anchor
    alone), without their ``#fragment``."""
    out = []
    for target in LINK.findall(page.read_text(encoding="utf-8")):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
            continue  # https:, mailto:, ... and links within the page
        out.append(target.split("#", 1)[0])
    return out


def test_the_readme_has_at_most_1200_words(root: Path) -> None:
    words = len((root / "README.md").read_text(encoding="utf-8").split())
    assert words <= README_WORDS_MAX, f"README.md has {words} words (at most {README_WORDS_MAX})"


def test_every_relative_link_resolves(root: Path) -> None:
    broken = [
        f"{page.relative_to(root)} -> {target}"
        for page in _pages(root)
        for target in relative_links(page)
        if not (page.parent / target).exists()
    ]
    assert broken == [], broken


def test_the_readme_links_into_docs(root: Path) -> None:
    """The pages the design material moved to are reachable from the README."""
    linked = {Path(t).name for t in relative_links(root / "README.md")}
    for page in ("running.md", "networks.md", "api.md", "driving.md", "limits.md"):
        assert (root / "docs" / page).is_file() and page in linked, page


def test_a_broken_link_is_found(tmp_path: Path) -> None:
    page = tmp_path / "p.md"
    page.write_text("[a](docs/x.md#y) [b](https://e.org) [c](#here) [d](ok.md)\n")
    (tmp_path / "ok.md").write_text("")
    assert relative_links(page) == ["docs/x.md", "ok.md"]
    assert not (tmp_path / "docs/x.md").exists() and (tmp_path / "ok.md").exists()
