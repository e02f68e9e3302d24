"""The repository holds the product, not one machine's traces: no tracked file names a path of a
particular machine, and the internal notes folder ``.notes/`` is neither tracked nor trackable.

A machine path is an absolute path into a workspace, a home directory or a temporary directory
(the top-level folders ``work``, ``root``, ``home/<user>``, ``Users/<user>``, ``tmp``, macOS's
``var/folders``, Windows' ``Users``). This file assembles every such path from its parts, so that
it names none itself. Paths that are the same on every machine of their kind stay
allowed: Debian's ``/usr/bin/chromium``, the image's ``/data``, ``/etc/postgresql``. A path is only
matched where one starts (not inside ``tip/root`` or a URL); tests make their temporary files with
``tmp_path``, which names no path in the source.
"""

import gzip
import re
import subprocess
from pathlib import Path

import pytest
from support import REPO

SLASH = "/"
MACHINE_PATH = re.compile(
    r"(?<![\w.~/-])("
    + "|".join(
        SLASH + part
        for part in (
            "work/",
            r"root\b",
            r"home/[\w.-]+",
            r"Users/[\w.-]+",
            r"tmp/[\w.-]",
            "var/folders/",
            "private/var/",
        )
    )
    + r")|\b[A-Za-z]:\\\\?Users\\"
)
ANCHORS = tuple(
    SLASH + part for part in ("work/", "root", "home/", "tmp/", "var/folders/", "private/var/")
) + ("Users",)
"""Literal parts of every machine path: files without any skip the (slower) expression."""
THIS_FILE = Path(__file__).resolve().relative_to(REPO).as_posix()


def tracked_files() -> list[str]:
    listed = subprocess.run(
        ["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True
    ).stdout
    return [name for name in listed.decode().split("\0") if name and (REPO / name).is_file()]


def text_of(name: str) -> str | None:
    """The file's text (gzip files decompressed); None for other binary files."""
    data = (REPO / name).read_bytes()
    if name.endswith(".gz"):
        data = gzip.decompress(data)
    if b"\0" in data:
        return None
    try:
        return data.decode()
    except UnicodeDecodeError:
        return None


@pytest.mark.parametrize(
    "line",
    [
        f'SHARED = Path("{SLASH}work/shared/reference")',
        f"log = open('{SLASH}tmp/gearvib-run.log')",
        f"cd {SLASH}root && make test",
        f"see {SLASH}home/alice/gearvib/README.md",
        f"{SLASH}Users/bob/src/gearvib",
        f"cache at {SLASH}var/folders/xy/T/gearvib",
        r"C:\Users\carol\gearvib",
    ],
)
def test_machine_paths_are_found(line: str) -> None:
    assert MACHINE_PATH.search(line) and any(anchor in line for anchor in ANCHORS)


@pytest.mark.parametrize(
    "line",
    [
        "relieved tip/root of the tooth",
        "executable_path=/usr/bin/chromium",
        "ENV GEARVIB_DATA_DIR=/data",
        'pg_ctlcluster "$(ls /etc/postgresql)" main start',
        "data = tmp_path / 'service'",
        "https://example.org/home/index.html",
    ],
)
def test_paths_every_machine_has_are_allowed(line: str) -> None:
    assert not MACHINE_PATH.search(line)


def test_no_tracked_file_names_a_machine_path() -> None:
    found = []
    for name in tracked_files():
        text = text_of(name) if name != THIS_FILE else None
        if text is None or not any(anchor in text for anchor in ANCHORS):
            continue
        for match in MACHINE_PATH.finditer(text):
            number = text.count("\n", 0, match.start()) + 1
            found.append(f"{name}:{number}: {text[match.start() : match.start() + 80]!r}")
    assert not found, "\n".join(found)


def test_notes_are_neither_tracked_nor_trackable() -> None:
    assert not [name for name in tracked_files() if name.startswith(".notes/")]
    # git check-ignore exits 1 when the path would not be ignored.
    subprocess.run(
        ["git", "check-ignore", "--quiet", "--no-index", ".notes/any-note.md"], cwd=REPO, check=True
    )
