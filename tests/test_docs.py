"""The repository documents itself: citations point into docs/, and every docs link resolves.

Independent of the package: reads the tracked files of the git checkout (skipped outside one).
"""

import gzip
import re
import subprocess
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SELF = Path(__file__).resolve().relative_to(ROOT).as_posix()
OUTSIDE_NOTES = "ERR" + "ATA"  # the notes outside the repository the code once cited
DOC_REFERENCE = re.compile(r"docs/([\w-]+\.md)(?:#([\w-]+))?")
MARKDOWN_LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
EXPLICIT_ANCHOR = re.compile(r"<a id=\"([\w-]+)\"")
FENCED_BLOCK = re.compile(r"^```.*?^```", re.MULTILINE | re.DOTALL)


@cache
def tracked_files() -> tuple[str, ...]:
    try:
        listing = subprocess.run(
            ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True
        )
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return tuple(line for line in listing.stdout.splitlines() if (ROOT / line).is_file())


@cache
def text_of(path: str) -> str | None:
    """The file as UTF-8 text (gzip files decompressed), or None for a binary file."""
    data = (ROOT / path).read_bytes()
    if path.endswith(".gz"):
        data = gzip.decompress(data)
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def text_files() -> list[tuple[str, str]]:
    return [(path, text) for path in tracked_files() if (text := text_of(path)) is not None]


def heading_slug(heading: str) -> str:
    """GitHub's anchor for a Markdown heading."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


@cache
def anchors(path: str) -> frozenset[str]:
    text = FENCED_BLOCK.sub("", (ROOT / path).read_text(encoding="utf-8"))
    headings = re.findall(r"^#{1,6} (.+)$", text, re.MULTILINE)
    return frozenset(EXPLICIT_ANCHOR.findall(text)) | {heading_slug(h) for h in headings}


def markdown_pages() -> list[str]:
    return [p for p in tracked_files() if p == "README.md" or re.fullmatch(r"docs/[^/]+\.md", p)]


def test_no_tracked_file_cites_notes_outside_the_repository() -> None:
    offenders = [path for path, text in text_files() if OUTSIDE_NOTES in text]
    assert offenders == [], f"cite docs/readings.md#<entry> instead of the {OUTSIDE_NOTES} notes"


def test_docs_references_name_tracked_pages_and_existing_anchors() -> None:
    tracked = set(tracked_files())
    problems = []
    for path, text in text_files():
        if path == SELF:
            continue
        for match in DOC_REFERENCE.finditer(text):
            page, anchor = f"docs/{match[1]}", match[2]
            if page not in tracked:
                problems.append(f"{path}: {match[0]} is not a tracked page")
            elif anchor and anchor not in anchors(page):
                problems.append(f"{path}: {match[0]} names no anchor of {page}")
            elif page == "docs/readings.md" and not anchor and not path.endswith(".md"):
                problems.append(f"{path}: {match[0]} names no reading (add #r<chapter>-<n>)")
    assert problems == []


def test_relative_links_in_the_docs_resolve_to_tracked_files() -> None:
    tracked = set(tracked_files())
    problems = []
    for page in markdown_pages():
        text = FENCED_BLOCK.sub("", (ROOT / page).read_text(encoding="utf-8"))
        for target in MARKDOWN_LINK.findall(text):
            if re.match(r"[a-z]+:", target):
                continue
            link, _, anchor = target.partition("#")
            resolved = (ROOT / page).parent / link if link else ROOT / page
            relative = resolved.resolve().relative_to(ROOT).as_posix()
            directory = any(path.startswith(relative + "/") for path in tracked)
            if relative not in tracked and not directory:
                problems.append(f"{page}: {target} is not a tracked file")
            elif anchor and relative.endswith(".md") and anchor not in anchors(relative):
                problems.append(f"{page}: {target} names no anchor of {relative}")
    assert problems == []


def test_every_reading_has_its_anchor() -> None:
    """Each entry of docs/readings.md carries the explicit id that code cites (R2.3 → r2-3)."""
    text = (ROOT / "docs" / "readings.md").read_text(encoding="utf-8")
    entries = re.split(r"^<a id=", text, flags=re.MULTILINE)[1:]
    assert len(entries) >= 20
    for entry in entries:
        ident = re.match(r"\"(r\d-\d+)\"></a>\n### R(\d)\.(\d+) — ", entry)
        assert ident, entry[:60]
        assert ident[1] == f"r{ident[2]}-{ident[3]}"


def test_tests_named_in_the_docs_exist() -> None:
    """A reference `tests/x.py::name` in a docs page names a test function of that file."""
    problems = []
    for page in markdown_pages():
        for module, name in re.findall(r"(tests/[\w/]+\.py)::(\w+)", (ROOT / page).read_text()):
            source = ROOT / module
            if not source.is_file() or f"def {name}(" not in source.read_text(encoding="utf-8"):
                problems.append(f"{page}: {module}::{name}")
    assert problems == []


def test_every_reading_is_cited_outside_the_docs() -> None:
    """A reading nothing relies on does not belong in docs/readings.md."""
    ids = set(EXPLICIT_ANCHOR.findall((ROOT / "docs" / "readings.md").read_text(encoding="utf-8")))
    cited = {
        match[2]
        for path, text in text_files()
        if not path.startswith("docs/") and path != SELF
        for match in DOC_REFERENCE.finditer(text)
        if match[1] == "readings.md"
    }
    assert sorted(ids - cited) == []
