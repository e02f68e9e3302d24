"""Every example (``examples/<analysis>--<name>.json``) run once in-process: its result meets
what its name claims (a table, figure, rule or verdict, checked by ``example_claims.CLAIMS``
against an independent source) and equals the result stored from main (``example_regression``).
A new example without a claim check fails here, naming the table to add it to."""

import json

import pytest
from example_claims import CLAIMS
from example_regression import assert_matches_stored
from support import EXAMPLES, load_example

from gearvib.jobs.inline import run_job_inline

NAMES = sorted(path.stem for path in EXAMPLES.glob("*--*.json"))


@pytest.mark.parametrize("name", NAMES)
def test_example_meets_its_claim_and_its_stored_result(name: str) -> None:
    assert name in CLAIMS, (
        f"examples/{name}.json has no claim check: add one to CLAIMS in tests/example_claims.py"
    )
    spec = load_example(name)
    result = json.loads(json.dumps(run_job_inline(spec)))
    CLAIMS[name](spec, result)
    assert_matches_stored(name, result)


def test_every_claim_names_an_example() -> None:
    assert sorted(set(CLAIMS) - set(NAMES)) == []
