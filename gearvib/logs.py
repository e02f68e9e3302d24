"""Structured logs: one line per event, JSON (default) or text, at ``GEARVIB_LOG_LEVEL``.

The standard library's logging carries them, with a JSON formatter of its own, rather than
structlog: Celery, uvicorn, SQLAlchemy and billiard all log through the standard library, so
one formatter on the root logger puts every line of every process in the same format, with no
second logging pipeline to bridge. An event is a log record whose message is the event name
(``chunk.finished``) and whose ``fields`` (job id, chunk index, attempt, worker, duration)
become top-level JSON keys.
"""

import json
import logging
import sys
from datetime import UTC, datetime
from typing import Any

from gearvib.config import Settings, get_settings

FIELDS = "fields"
"""The attribute of a log record holding an event's fields."""


def log_event(logger: logging.Logger, event: str, level: int = logging.INFO, **fields: Any) -> None:
    """Log ``event`` with ``fields`` (e.g. ``job_id``, ``chunk``, ``attempt``, ``worker``,
    ``duration_s``)."""
    logger.log(level, event, extra={FIELDS: fields})


class JsonFormatter(logging.Formatter):
    """``{"time", "level", "logger", "event", ...fields}`` on one line; exceptions as text."""

    def format(self, record: logging.LogRecord) -> str:
        line: dict[str, Any] = {
            "time": datetime.fromtimestamp(record.created, UTC).isoformat(timespec="milliseconds"),
            "level": record.levelname.lower(),
            "logger": record.name,
            "event": record.getMessage(),
            **getattr(record, FIELDS, {}),
        }
        if record.exc_info:
            line["exception"] = self.formatException(record.exc_info)
        return json.dumps(line, default=str)


class TextFormatter(logging.Formatter):
    """``time level logger event key=value ...`` for a terminal."""

    def __init__(self) -> None:
        super().__init__("%(asctime)s %(levelname)s %(name)s %(message)s")

    def format(self, record: logging.LogRecord) -> str:
        fields = getattr(record, FIELDS, {})
        text = super().format(record)
        return " ".join([text, *(f"{key}={value}" for key, value in fields.items())])


def configure_logging(settings: Settings | None = None) -> None:
    """Send every log record of this process to stderr in the configured format and level."""
    settings = settings or get_settings()
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JsonFormatter() if settings.log_format == "json" else TextFormatter())
    root = logging.getLogger()
    root.handlers[:] = [handler]
    root.setLevel(settings.log_level)
