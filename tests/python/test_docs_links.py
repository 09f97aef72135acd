"""Every relative link of the documentation leads somewhere.

Checked: README.md, every docs/*.md and every README.md below the repository (the crates',
deploy/, prompts/, ...). A link's file or directory must exist, relative to the page that links
it; a `#anchor` on a Markdown page (or alone, on the page itself) must be the GitHub slug of one
of that page's headings. http(s), mailto and other URL schemes are not followed. Links inside
fenced code blocks and inline code are not links.
"""

import os
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# Directories that hold no documentation of ours: build output, caches, dependencies.
SKIPPED_DIRS = {".git", "target", "node_modules", ".venv", "__pycache__", ".pytest_cache"}

# The "](target)" half of an inline link or image; its text may start on an earlier line.
INLINE_LINK = re.compile(r"\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE_DEFINITION = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+\"[^\"]*\")?\s*$")
INLINE_CODE = re.compile(r"(`+)(?:(?!\1).)+?\1")
FENCE = re.compile(r"^\s{0,3}(```|~~~)")
HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
HTML_ANCHOR = re.compile(r"<a\s+(?:name|id)=\"([^\"]+)\"", re.IGNORECASE)
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def pages() -> list[Path]:
    found = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    readmes = []
    for directory, subdirectories, files in os.walk(ROOT):
        # Pruned, not filtered: a built target/ holds hundreds of thousands of files.
        subdirectories[:] = [name for name in subdirectories if name not in SKIPPED_DIRS]
        if "README.md" in files:
            readmes.append(Path(directory) / "README.md")
    found.extend(path for path in sorted(readmes) if path not in found)
    return found


def prose_lines(text: str) -> list[tuple[int, str]]:
    """The page's lines outside fenced code blocks, numbered from 1."""
    lines, fence = [], None
    for number, line in enumerate(text.splitlines(), start=1):
        opening = FENCE.match(line)
        if fence is None and opening:
            fence = opening.group(1)
        elif fence is not None and line.strip().startswith(fence):
            fence = None
        elif fence is None:
            lines.append((number, line))
    return lines


def slug(heading: str) -> str:
    """GitHub's anchor for a heading: the rendered text lower-cased, punctuation dropped,
    spaces as hyphens."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link's text stays
    text = re.sub(r"<[^>]+>", "", text).lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path: Path) -> set[str]:
    """Every anchor a page has: its headings' slugs (repeats numbered -1, -2, ... as GitHub
    numbers them) and explicit HTML anchors."""
    seen: dict[str, int] = {}
    found = set()
    for _, line in prose_lines(path.read_text(encoding="utf-8")):
        found.update(HTML_ANCHOR.findall(line))
        heading = HEADING.match(line)
        if heading:
            base = slug(heading.group(2))
            count = seen.get(base, 0)
            seen[base] = count + 1
            found.add(base if count == 0 else f"{base}-{count}")
    return found


def links(path: Path) -> list[tuple[int, str]]:
    found = []
    for number, line in prose_lines(path.read_text(encoding="utf-8")):
        line = INLINE_CODE.sub("", line)
        found.extend((number, target) for target in INLINE_LINK.findall(line))
        definition = REFERENCE_DEFINITION.match(line)
        if definition:
            found.append((number, definition.group(1)))
    return found


def broken_links(path: Path) -> list[str]:
    """One message per broken relative link of the page: file, line, link and why."""
    problems = []
    for number, target in links(path):
        if SCHEME.match(target):
            continue
        file_part, _, anchor = target.partition("#")
        linked = (path.parent / file_part).resolve() if file_part else path
        where = f"{path.relative_to(ROOT)}:{number}: ({target})"
        if not linked.is_relative_to(ROOT):
            problems.append(f"{where}: {file_part} leaves the repository")
            continue
        if not linked.exists():
            problems.append(f"{where}: {file_part} does not exist")
            continue
        if not anchor:
            continue
        if linked.is_dir():
            linked = linked / "README.md"  # GitHub shows a directory's README below it
            if not linked.exists():
                problems.append(f"{where}: #{anchor} on a directory without a README.md")
                continue
        if linked.suffix != ".md":
            continue  # anchors into code files are line numbers GitHub makes, not headings
        if anchor not in anchors(linked):
            page = linked.relative_to(ROOT)
            problems.append(f"{where}: no heading of {page} has the slug #{anchor}")
    return problems


@pytest.mark.parametrize("page", pages(), ids=lambda page: str(page.relative_to(ROOT)))
def test_every_relative_link_resolves(page: Path) -> None:
    problems = broken_links(page)
    assert not problems, "broken links:\n" + "\n".join(problems)


def test_the_pages_checked_include_the_readme_and_docs() -> None:
    checked = {page.relative_to(ROOT).as_posix() for page in pages()}
    assert {"README.md", "docs/configuring.md", "services/orchestrator/README.md"} <= checked
    # The README links every docs page, so a page nobody can find is a page left out.
    readme_targets = {target.partition("#")[0] for _, target in links(ROOT / "README.md")}
    unlinked = {
        page.relative_to(ROOT).as_posix()
        for page in (ROOT / "docs").glob("*.md")
        if page.relative_to(ROOT).as_posix() not in readme_targets
    }
    assert not unlinked, f"docs pages the README does not link: {sorted(unlinked)}"


def test_slugs_follow_github() -> None:
    assert slug("Floors: houses not at z = 0, and multi-storey houses") == (
        "floors-houses-not-at-z--0-and-multi-storey-houses"
    )
    assert slug("The `grapheqa` command") == "the-grapheqa-command"
    assert slug("OpenEQA's scorer and our judge") == "openeqas-scorer-and-our-judge"
    assert slug("A real model in the loop: SmolLM2-135M") == "a-real-model-in-the-loop-smollm2-135m"
    assert slug("See [the record](records.md) — here") == "see-the-record--here"


def test_a_broken_link_is_reported_with_its_file_and_line(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    (tmp_path / "other.md").write_text("# Other page\n\n## A section\n", encoding="utf-8")
    page = tmp_path / "page.md"
    page.write_text(
        "# Page\n\n"
        "[fine](other.md#a-section) and [fine too](#page), `[not a link](nowhere.md)`\n"
        "[gone](missing.md) and [web](https://example.com/missing.md)\n"
        "```\n[in code](missing-too.md)\n```\n"
        "[bad anchor](other.md#no-such-section) ![image](pic.png) [out](../../x.md)\n",
        encoding="utf-8",
    )
    assert broken_links(page) == [
        "page.md:4: (missing.md): missing.md does not exist",
        "page.md:8: (other.md#no-such-section): "
        "no heading of other.md has the slug #no-such-section",
        "page.md:8: (pic.png): pic.png does not exist",
        "page.md:8: (../../x.md): ../../x.md leaves the repository",
    ]
