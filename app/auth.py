"""API keys: ``GEARVIB_API_KEYS`` lists accepted keys,
hashed (``sha256:<hex>``, recommended) or plain.

When the list is not empty, every route of the protected routers (designs and jobs: every write
and every read of a stored design, spec or result) needs ``Authorization: Bearer <key>`` or
``X-API-Key: <key>``; health, the analyses and examples lists, the OpenAPI document and the
dashboard's files stay open. Only SHA-256 digests are kept in memory, compared with
:func:`hmac.compare_digest`.
"""

import hashlib
import hmac
import ipaddress
import secrets
from typing import Annotated

from fastapi import Depends, Security, params
from fastapi.security import APIKeyHeader, HTTPAuthorizationCredentials, HTTPBearer
from starlette.exceptions import HTTPException

HASH_PREFIX = "sha256:"
KEY_BYTES = 32

_bearer = HTTPBearer(auto_error=False, description="Authorization: Bearer <API key>")
_header = APIKeyHeader(name="X-API-Key", auto_error=False, description="X-API-Key: <API key>")


def _digest(key: str) -> bytes:
    return hashlib.sha256(key.encode()).digest()


def hash_key(key: str) -> str:
    """The ``sha256:<hex>`` entry of ``key`` for ``GEARVIB_API_KEYS``."""
    return HASH_PREFIX + _digest(key).hex()


def new_key() -> str:
    """A fresh random key: URL-safe base64 of 256 random bits, never starting with ``-``.

    A key starting with ``-`` (one in 64) is drawn again, so that no command line reads a key
    as an option. The keys kept are uniform over the other 63/64 of the 256-bit values:
    256 + log2(63/64) = 255.98 bits of entropy.
    """
    key = secrets.token_urlsafe(KEY_BYTES)
    while key.startswith("-"):
        key = secrets.token_urlsafe(KEY_BYTES)
    return key


def key_digests(setting: str) -> tuple[bytes, ...]:
    """SHA-256 digests of the comma-separated ``GEARVIB_API_KEYS`` entries.

    Raises ValueError naming a malformed ``sha256:`` entry (not 64 hex digits).
    """
    digests = []
    for position, entry in enumerate((part.strip() for part in setting.split(",")), start=1):
        if not entry:
            continue
        if entry.startswith(HASH_PREFIX):
            hex_digest = entry.removeprefix(HASH_PREFIX)
            if len(hex_digest) != 64 or any(c not in "0123456789abcdefABCDEF" for c in hex_digest):
                raise ValueError(
                    f"GEARVIB_API_KEYS entry {position}: sha256: must be followed by 64 hex digits"
                )
            digests.append(bytes.fromhex(hex_digest))
        else:
            digests.append(_digest(entry))
    return tuple(digests)


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback addresses (127.0.0.0/8, ::1)."""
    if host.strip("[]").lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def cors_origins(setting: str) -> list[str]:
    """The comma-separated ``GEARVIB_CORS_ORIGINS`` as a list (empty: CORS closed)."""
    return [origin.strip().rstrip("/") for origin in setting.split(",") if origin.strip()]


def unauthorized(msg: str) -> HTTPException:
    """A 401 with the challenge header."""
    return HTTPException(401, detail=msg, headers={"WWW-Authenticate": 'Bearer realm="gearvib"'})


def key_dependency(digests: tuple[bytes, ...]) -> params.Depends:
    """A router dependency accepting exactly the keys whose digests are ``digests``."""

    async def require_key(  # a coroutine: no thread hop for a hash and a compare
        bearer: Annotated[HTTPAuthorizationCredentials | None, Security(_bearer)],
        header: Annotated[str | None, Security(_header)],
    ) -> None:
        presented = bearer.credentials if bearer is not None else header
        if not presented:
            raise unauthorized(
                "an API key is required: Authorization: Bearer <key> or X-API-Key: <key>"
            )
        digest = _digest(presented)
        matched = False
        for accepted in digests:
            matched |= hmac.compare_digest(digest, accepted)
        if not matched:
            raise unauthorized("the API key is not accepted")

    return Depends(require_key)
