"""Every example runs through the API on the embedded pool (chunks fan out, results assemble)."""

import httpx
import pytest
from support import EXAMPLES, load_example, wait_for_job

QUICK = sorted(
    path.stem for path in EXAMPLES.glob("*.json") if not path.stem.startswith("pair-response")
)


@pytest.mark.parametrize("name", QUICK)
def test_example_succeeds_through_the_api(client: httpx.Client, name: str) -> None:
    job = client.post("/api/v1/jobs", json=load_example(name)).json()
    final = wait_for_job(client, job["id"], timeout_s=300)
    assert final["status"] == "succeeded", final
    response = client.get(f"/api/v1/jobs/{job['id']}/result")
    assert response.status_code == 200 and response.headers["content-type"] == "application/json"
    assert isinstance(response.json(), dict)
