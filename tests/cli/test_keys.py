"""``gearvib keys``: generated keys never start with ``-``, and ``keys hash`` reads a key of any
first character from the command line and from standard input.

The reference digest is computed here with :mod:`hashlib` (independent of ``app.auth``), and
the printed entry must be one the service accepts: :func:`app.auth.key_digests` of the entry
equals that of the plain key.
"""

import hashlib
import io
import string
import subprocess
import sys

import pytest

from app.auth import key_digests, new_key
from gearvib.cli import main

FIRST_CHARACTERS = string.ascii_letters + string.digits + "_"
"""What ``keys new`` may start a key with: the URL-safe base64 alphabet without ``-``."""

DRAWS = 4000
"""Keys drawn to see every first character: a character of 63 is missed with probability
63·(62/63)^4000 ≈ 1e-26, and the generator before the fix (one key in 64 starting with ``-``)
would pass with probability (63/64)^4000 ≈ 4e-28."""


def _entry(key: str) -> str:
    return "sha256:" + hashlib.sha256(key.encode()).hexdigest()


def _hash(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, argv: list[str], stdin: str
) -> str:
    monkeypatch.setattr(sys, "stdin", io.StringIO(stdin))
    main(["keys", "hash", *argv])
    return capsys.readouterr().out.strip()


def test_generated_keys_start_with_every_character_but_a_dash() -> None:
    keys = [new_key() for _ in range(DRAWS)]
    assert {key[0] for key in keys} == set(FIRST_CHARACTERS)
    assert all(len(key) == 43 for key in keys)  # 256 bits in URL-safe base64


@pytest.mark.parametrize("first", FIRST_CHARACTERS)
def test_hash_reads_every_first_character_as_argument_and_from_stdin(
    first: str, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    key = first + new_key()[1:]
    expected = _entry(key)
    assert _hash(capsys, monkeypatch, [key], stdin="") == expected
    assert _hash(capsys, monkeypatch, [], stdin=key + "\n") == expected
    assert _hash(capsys, monkeypatch, ["-"], stdin=key + "\n") == expected
    assert key_digests(expected) == key_digests(key)


def test_a_key_starting_with_a_dash_hashes_from_stdin_and_after_double_dash(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    key = "-" + new_key()[1:]
    assert _hash(capsys, monkeypatch, ["-"], stdin=key + "\n") == _entry(key)
    assert _hash(capsys, monkeypatch, ["--", key], stdin="") == _entry(key)


def test_empty_stdin_is_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    with pytest.raises(SystemExit) as exited:
        _hash(capsys, monkeypatch, [], stdin="\n")
    assert exited.value.code == 2
    assert capsys.readouterr().err == "gearvib: keys hash: the key is empty\n"


def test_console_script_hashes_a_new_key_both_ways() -> None:
    """The command end to end: ``keys new``, then ``keys hash KEY`` and ``keys hash -``."""

    def gearvib(*args: str, stdin: str = "") -> str:
        done = subprocess.run(
            [sys.executable, "-m", "gearvib", *args],
            input=stdin,
            capture_output=True,
            text=True,
            timeout=60,
            check=True,
        )
        return done.stdout

    key_line, entry_line = gearvib("keys", "new").splitlines()
    key = key_line.removeprefix("key: ")
    entry = entry_line.removeprefix("GEARVIB_API_KEYS=")
    assert entry == _entry(key) and not key.startswith("-")
    assert gearvib("keys", "hash", key).strip() == entry
    assert gearvib("keys", "hash", "-", stdin=key + "\n").strip() == entry
