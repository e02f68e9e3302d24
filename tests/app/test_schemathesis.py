"""Property-based tests of every operation of the OpenAPI document (schemathesis) against a live
``gearvib serve``: no 5xx, every answer documented and conforming, every 4xx in the shared error
shape ``{"detail": [{"loc": [...], "msg": str, "type": str}]}``.

Requests go to a real subprocess (not the ASGI app in-process) so the body-size middleware,
uvicorn's parsing and the job runner are the ones deployed; jobs that generated specs happen to
make valid run on one local worker under a 3 s / 5 s time limit, so they cannot load the machine.
The cases are generated from the document ``create_app`` builds for the same settings (loaded at
collection, before the service starts); a test checks it is the document the service serves.
"""

from collections import Counter
from collections.abc import Iterator
from typing import Any

import httpx
import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis import checks
from support import Service, service_env

from app.main import create_app
from gearvib.config import Settings

EXAMPLES_PER_OPERATION = 100
JOB_EXAMPLES = 1000
KEYED_EXAMPLES_PER_OPERATION = 20
API_KEY = "schemathesis-test-key"
CHECKS = [
    checks.not_a_server_error,
    checks.status_code_conformance,
    checks.content_type_conformance,
    checks.response_headers_conformance,
    checks.response_schema_conformance,
    checks.negative_data_rejection,
    checks.missing_required_header,
    checks.unsupported_method,
    checks.allow_header_conformance,
]
SETTINGS = settings(
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[
        HealthCheck.too_slow,
        HealthCheck.filter_too_much,
        HealthCheck.data_too_large,
    ],
)

CASES: Counter[str] = Counter()
"""Generated cases per run."""
RESPONSES: Counter[str] = Counter()
"""Responses checked per method and path, including the checks' own probes (other methods)."""
STATUSES: Counter[int] = Counter()


def error_shape(ctx: Any, response: Any, case: Any) -> bool | None:
    """A 4xx body is exactly ``{"detail": [{"loc":
    [str|int...], "msg": str, "type": str}, ...]}``."""
    RESPONSES[f"{case.method} {case.path}"] += 1
    STATUSES[response.status_code] += 1
    if not 400 <= response.status_code < 500:
        return None
    body = response.json()
    assert isinstance(body, dict) and set(body) == {"detail"}, body
    assert isinstance(body["detail"], list) and body["detail"], body
    for entry in body["detail"]:
        assert isinstance(entry, dict) and set(entry) == {"loc", "msg", "type"}, entry
        assert isinstance(entry["loc"], list) and all(
            isinstance(p, str | int) for p in entry["loc"]
        ), entry
        assert isinstance(entry["msg"], str) and isinstance(entry["type"], str), entry
    return True


def live_service(tmp_path_factory: pytest.TempPathFactory, name: str, **extra: str) -> Service:
    data = tmp_path_factory.mktemp(name)
    env = service_env(
        data,
        GEARVIB_LOCAL_WORKERS="1",
        GEARVIB_TASK_SOFT_TIME_LIMIT_S="3",
        GEARVIB_TASK_HARD_TIME_LIMIT_S="5",
        **extra,
    )
    return Service(env, data / "serve.log").start()


@pytest.fixture(scope="module")
def open_service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Service]:
    running = live_service(tmp_path_factory, "schemathesis")
    yield running
    running.stop()
    print(
        f"\nschemathesis cases: {dict(CASES)}; responses checked: {sum(RESPONSES.values())} over "
        f"{len(RESPONSES)} method-path pairs: {dict(sorted(RESPONSES.items()))}; statuses: "
        f"{dict(sorted(STATUSES.items()))}"
    )


@pytest.fixture(scope="module")
def keyed_service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Service]:
    running = live_service(tmp_path_factory, "schemathesis-keyed", GEARVIB_API_KEYS=API_KEY)
    yield running
    running.stop()


def document(**settings: str) -> dict[str, Any]:
    return create_app(Settings(**settings)).openapi()  # type: ignore[arg-type]


OPEN_DOCUMENT = document()
KEYED_DOCUMENT = document(api_keys=API_KEY)
JOB_SUBMISSION = {"method": "POST", "path": "/api/v1/jobs"}


def loaded(source: dict[str, Any], coverage: bool = True) -> Any:
    """The document as a schemathesis schema."""
    schema = schemathesis.openapi.from_dict(source)
    schema.config.phases.coverage.enabled = coverage
    return schema


open_api = loaded(OPEN_DOCUMENT).exclude(**JOB_SUBMISSION)
job_api = loaded(OPEN_DOCUMENT, coverage=False).include(
    **JOB_SUBMISSION
)  # coverage: ~18 000 cases, 150 s
keyed_api = loaded(
    KEYED_DOCUMENT, coverage=False
)  # the open run covers the bodies; this one the keys


def test_stored_timestamps_carry_an_offset(open_service: Service) -> None:
    design = httpx.post(
        f"{open_service.url}/api/v1/designs",
        json={"kind": "hertz-contact", "excitation_amplitude": 0.1, "mu": 0.05},
    )
    served = httpx.get(f"{open_service.url}/api/v1/designs/{design.json()['id']}").json()
    assert served["created_at"].endswith(("Z", "+00:00")), served["created_at"]


def test_the_cases_come_from_the_served_documents(
    open_service: Service, keyed_service: Service
) -> None:
    assert httpx.get(f"{open_service.url}/openapi.json").json() == OPEN_DOCUMENT
    assert httpx.get(f"{keyed_service.url}/openapi.json").json() == KEYED_DOCUMENT


def test_a_job_listing_limit_beyond_64_bits_is_refused(open_service: Service) -> None:
    response = httpx.get(f"{open_service.url}/api/v1/jobs", params={"limit": 2**63})
    assert response.status_code == 422


@open_api.parametrize()
@settings(SETTINGS, max_examples=EXAMPLES_PER_OPERATION)
def test_every_operation(case: Any, open_service: Service) -> None:
    CASES["open"] += 1
    case.call_and_validate(
        base_url=open_service.url, checks=CHECKS, additional_checks=[error_shape], timeout=30
    )


@job_api.parametrize()
@settings(SETTINGS, max_examples=JOB_EXAMPLES)
def test_job_submission(case: Any, open_service: Service) -> None:
    CASES["open"] += 1
    case.call_and_validate(
        base_url=open_service.url, checks=CHECKS, additional_checks=[error_shape], timeout=30
    )


@keyed_api.parametrize()
@settings(SETTINGS, max_examples=KEYED_EXAMPLES_PER_OPERATION)
def test_every_operation_with_keys(case: Any, keyed_service: Service) -> None:
    CASES["keyed"] += 1
    case.call_and_validate(
        base_url=keyed_service.url,
        headers={"Authorization": f"Bearer {API_KEY}"},
        checks=[*CHECKS, checks.ignored_auth],
        additional_checks=[error_shape],
        timeout=30,
    )
