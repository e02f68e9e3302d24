"""``gearvib worker``'s supervisor (gearvib.cli.supervisor) with real child processes: a node
that exits on its own is started again after growing delays, a settings refusal (code 2) is not,
and SIGTERM reaches the node and ends the supervision."""

import signal
import subprocess
import sys
import time
from pathlib import Path

from support import wait_for

from gearvib.cli.supervisor import FIRST_DELAY_S, Supervisor

NODE = """
import signal, sys, time
from pathlib import Path
signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
runs = Path(sys.argv[1])
runs.write_text(runs.read_text() + "x" if runs.exists() else "x")
if sys.argv[2] == "crash":
    sys.exit(1 if len(runs.read_text()) < 3 else 2)
while True:
    time.sleep(0.1)
"""
"""A stand-in node: counts its runs in a file (written once its SIGTERM handler is set), then
crashes (code 1, code 2 on the third run) or serves until SIGTERM (code 0)."""


def node(tmp_path: Path, mode: str) -> list[str]:
    script = tmp_path / "node.py"
    script.write_text(NODE)
    return [sys.executable, str(script), str(tmp_path / "runs"), mode]


def test_a_node_exiting_on_its_own_is_started_again_until_its_settings_refuse(
    tmp_path: Path,
) -> None:
    start = time.monotonic()
    assert Supervisor(node(tmp_path, "crash")).run() == 2
    elapsed = time.monotonic() - start
    assert (tmp_path / "runs").read_text() == "xxx", "two restarts, none after code 2"
    assert elapsed >= 3 * FIRST_DELAY_S, "waited 1 s, then 2 s"


def test_sigterm_reaches_the_node_and_ends_the_supervision(tmp_path: Path) -> None:
    code = (
        "import sys; from gearvib.cli.supervisor import Supervisor; "
        f"sys.exit(Supervisor({node(tmp_path, 'serve')!r}).run())"
    )
    supervisor = subprocess.Popen([sys.executable, "-c", code])
    try:
        wait_for(lambda: (tmp_path / "runs").exists(), 30)
        supervisor.send_signal(signal.SIGTERM)
        assert supervisor.wait(timeout=20) == 0, "the node's own exit code"
        assert (tmp_path / "runs").read_text() == "x", "not started again"
    finally:
        supervisor.kill()
