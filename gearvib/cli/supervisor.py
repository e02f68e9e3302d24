"""``gearvib worker`` keeps its Celery node running: the node runs as a child process and is
started again whenever it exits on its own.

A Celery node can stop with "Unrecoverable error" when the broker drops its connection at an
unlucky moment (kombu's connection state is gone while it restores unacknowledged messages; seen
on a Redis restart of the 2 000-job chaos run, two nodes of three), and a node process can be
killed (the out-of-memory killer). Its running chunks come back through their leases either way,
but without a restart its machine's capacity would not. SIGTERM and SIGQUIT sent to this process
are passed to the node (warm and cold shutdown, :mod:`worker.node`) and end the supervision;
SIGINT (Ctrl-C) reaches the node from the terminal itself and ends the supervision too. A node
that exits with code 2 (bad settings) is not started again.
"""

import logging
import signal
import subprocess
import time
from types import FrameType

from gearvib.logs import log_event

log = logging.getLogger(__name__)

FIRST_DELAY_S = 1.0
"""Wait before the first restart; doubled after each early exit."""
MAX_DELAY_S = 30.0
"""Longest wait between restarts."""
STEADY_S = 60.0
"""A node that ran this long before exiting is restarted after :data:`FIRST_DELAY_S` again."""
SETTINGS_ERROR = 2
"""The exit code of a node refused by its settings (restarting cannot help)."""
FORWARDED = (signal.SIGTERM, signal.SIGQUIT)


class Supervisor:
    """Runs ``command`` (the Celery node) until told to stop; see the module doc."""

    def __init__(self, command: list[str]) -> None:
        self.command = command
        self.stopping = False
        self.child: subprocess.Popen[bytes] | None = None

    def _on_signal(self, signum: int, _frame: FrameType | None) -> None:
        self.stopping = True
        if signum in FORWARDED and self.child is not None and self.child.poll() is None:
            self.child.send_signal(signum)

    def run(self) -> int:
        """Supervise; returns the node's exit code once a stop was asked for (or code 2)."""
        for signum in (*FORWARDED, signal.SIGINT):
            signal.signal(signum, self._on_signal)
        delay = FIRST_DELAY_S
        while True:
            started = time.monotonic()
            self.child = subprocess.Popen(self.command)
            if self.stopping:  # the signal came while the node was being started
                self.child.send_signal(signal.SIGTERM)
            code = self.child.wait()
            if self.stopping or code == SETTINGS_ERROR:
                return code
            delay = FIRST_DELAY_S if time.monotonic() - started >= STEADY_S else delay
            log_event(log, "worker.restarting", logging.WARNING, exit_code=code, delay_s=delay)
            deadline = time.monotonic() + delay
            while not self.stopping and time.monotonic() < deadline:
                time.sleep(0.1)
            if self.stopping:
                return code
            delay = min(2 * delay, MAX_DELAY_S)
