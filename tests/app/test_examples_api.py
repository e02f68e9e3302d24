"""Examples through the API: the list serves every ``examples/*--*.json`` file as it is, and
multi-chunk examples run on the embedded pool (chunks fan out, results assemble) to the result
of the same spec run in-process. What each example claims is checked once, in-process, by
tests/examples/test_examples.py."""

import json

import httpx
import pytest
from example_regression import first_difference
from support import EXAMPLES, load_example, wait_for_job

from gearvib.jobs.inline import run_job_inline
from gearvib.jobs.store import finite_json

THROUGH_THE_POOL = [
    "planetary-response--table5.1-p5",
    "mesh-sweep--table2.1-unmodified-helical-twist",
]
"""Examples of several chunks each (4 and 11), quick to run."""


def test_the_examples_list_serves_every_example_file(client: httpx.Client) -> None:
    listed = {e["name"]: e for e in client.get("/api/v1/examples").json()}
    assert sorted(listed) == sorted(path.stem for path in EXAMPLES.glob("*--*.json"))
    for name, entry in listed.items():
        assert entry["spec"] == load_example(name)
        assert f"{entry['analysis']}--{entry['case']}" == name


@pytest.mark.parametrize("name", THROUGH_THE_POOL)
def test_a_multi_chunk_example_through_the_api_is_the_inline_result(
    client: httpx.Client, name: str
) -> None:
    spec = load_example(name) | {"force": True}
    job = client.post("/api/v1/jobs", json=spec).json()
    assert job["chunk_count"] > 1
    final = wait_for_job(client, job["id"], timeout_s=300)
    assert final["status"] == "succeeded", final
    response = client.get(f"/api/v1/jobs/{job['id']}/result")
    assert response.status_code == 200 and response.headers["content-type"] == "application/json"
    served = finite_json(run_job_inline(load_example(name)))
    expected = json.loads(json.dumps(served, allow_nan=False))
    assert first_difference(expected, response.json(), 1e-12) is None
