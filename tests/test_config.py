"""Settings refused at start: an out-of-range ``GEARVIB_WORKER_NICE`` stops ``serve`` and
``worker`` with exit 2 and one line naming it."""

from pathlib import Path

import pytest
from support import refusal, service_env

from gearvib.config import MAX_NICE, Settings, check_settings


@pytest.mark.parametrize("nice", [-1, MAX_NICE + 1])
def test_a_niceness_out_of_range_is_refused_naming_the_setting(nice: int) -> None:
    with pytest.raises(ValueError) as refused:
        check_settings(Settings(worker_nice=nice))
    message = str(refused.value)
    assert message.startswith(f"GEARVIB_WORKER_NICE ({nice}) must be 0..19") and "\n" not in message


@pytest.mark.parametrize("nice", [0, MAX_NICE])
def test_the_ends_of_the_niceness_range_are_accepted(nice: int) -> None:
    check_settings(Settings(worker_nice=nice))


@pytest.mark.parametrize("command", ["worker", "serve"])
def test_processes_refuse_to_start_with_a_niceness_out_of_range(
    tmp_path: Path, command: str
) -> None:
    env = service_env(
        tmp_path, GEARVIB_BROKER_URL="redis://127.0.0.1:1/0", GEARVIB_WORKER_NICE="20"
    )
    assert refusal(command, env) == [
        (
            "gearvib: GEARVIB_WORKER_NICE (20) must be 0..19: a niceness added to the "
            "computing processes"
        )
    ]
