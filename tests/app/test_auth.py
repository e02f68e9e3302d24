"""Access: API keys (hashed), loopback-only without keys, CORS closed by default, no path escapes,
no evaluation of user input."""

import ast
import socket
from collections.abc import Iterator
from functools import partial
from pathlib import Path

import httpx
import pytest
from support import REPO, Service, gearvib, load_example, service_env, wait_for_job

TIMEOUT_S = 60.0
"""httpx's default 5 s was not enough for a cold /openapi.json with three suites on two cores."""
get, options, request = (
    partial(call, timeout=TIMEOUT_S) for call in (httpx.get, httpx.options, httpx.request)
)
ORIGIN = "http://dashboard.example:8080"
PROTECTED = [
    ("GET", "/api/v1/designs"),
    ("POST", "/api/v1/designs"),
    ("GET", "/api/v1/designs/some-id"),
    ("PUT", "/api/v1/designs/some-id"),
    ("DELETE", "/api/v1/designs/some-id"),
    ("GET", "/api/v1/jobs"),
    ("POST", "/api/v1/jobs"),
    ("GET", "/api/v1/jobs/some-id"),
    ("GET", "/api/v1/jobs/some-id/spec"),
    ("GET", "/api/v1/jobs/some-id/result"),
    ("POST", "/api/v1/jobs/some-id/cancel"),
]
OPEN = [
    "/health",
    "/api/v1/health",
    "/api/v1/analyses",
    "/api/v1/examples",
    "/openapi.json",
    "/docs",
    "/",
    "/js/api.js",
    "/vendor/plotly.min.js",
]


@pytest.fixture(scope="module")
def key() -> tuple[str, str]:
    """A key from ``gearvib keys new`` and its GEARVIB_API_KEYS entry."""
    made = gearvib("keys", "new")
    assert made.returncode == 0, made.stderr
    key_line, entry_line = made.stdout.splitlines()
    return key_line.removeprefix("key: "), entry_line.removeprefix("GEARVIB_API_KEYS=")


@pytest.fixture(scope="module")
def keyed(tmp_path_factory: pytest.TempPathFactory, key: tuple[str, str]) -> Iterator[Service]:
    """A service with the hashed key, a plain second key and one CORS origin."""
    data = tmp_path_factory.mktemp("keyed")
    env = service_env(
        data, GEARVIB_API_KEYS=f"{key[1]}, second-plain-key", GEARVIB_CORS_ORIGINS=ORIGIN
    )
    running = Service(env, data / "serve.log").start()
    yield running
    running.stop()


def assert_unauthorized(response: httpx.Response) -> None:
    assert response.status_code == 401, (response.request.url, response.text)
    assert response.headers["www-authenticate"].startswith("Bearer")
    [entry] = response.json()["detail"]
    assert entry["type"] == "unauthorized" and entry["loc"] == ["header", "authorization"]


def test_keys_new_prints_a_key_and_its_hash(key: tuple[str, str]) -> None:
    plain, entry = key
    assert len(plain) >= 40 and entry.startswith("sha256:") and len(entry) == 7 + 64
    assert gearvib("keys", "hash", plain).stdout.strip() == entry
    assert gearvib("keys", "hash", stdin=plain + "\n").stdout.strip() == entry
    assert gearvib("keys", "new").stdout != gearvib("keys", "new").stdout


@pytest.mark.parametrize(("method", "path"), PROTECTED)
def test_protected_routes_need_a_key(keyed: Service, method: str, path: str) -> None:
    body = {} if method in ("POST", "PUT") else None
    assert_unauthorized(request(method, keyed.url + path, json=body))
    assert_unauthorized(
        request(method, keyed.url + path, json=body, headers={"X-API-Key": "wrong"})
    )
    assert_unauthorized(
        request(method, keyed.url + path, json=body, headers={"Authorization": "Bearer wrong"})
    )


def test_open_routes_stay_open(keyed: Service) -> None:
    for path in OPEN:
        assert get(keyed.url + path).status_code == 200, path


def test_a_job_runs_with_either_header_and_its_result_needs_the_key(
    keyed: Service, key: tuple[str, str]
) -> None:
    spec = load_example("geometry--table2.1-modified-helical")
    bearer = {"Authorization": f"Bearer {key[0]}"}
    with httpx.Client(base_url=keyed.url, headers=bearer, timeout=30) as http:
        posted = http.post("/api/v1/jobs", json=spec)
        assert posted.status_code in (200, 202), posted.text
        job = wait_for_job(http, posted.json()["id"])
        assert job["status"] == "succeeded", job
        result = http.get(f"/api/v1/jobs/{job['id']}/result")
        assert result.status_code == 200
    for path in (f"/api/v1/jobs/{job['id']}/result", f"/api/v1/jobs/{job['id']}/spec"):
        assert_unauthorized(get(keyed.url + path))
        assert get(keyed.url + path, headers={"X-API-Key": key[0]}).status_code == 200
        assert get(keyed.url + path, headers={"X-API-Key": "second-plain-key"}).status_code == 200
    assert (
        get(
            f"{keyed.url}/api/v1/jobs/{job['id']}/result", headers={"X-API-Key": key[1]}
        ).status_code
        == 401
    )


def test_openapi_documents_the_keys_when_they_are_on(keyed: Service, client: httpx.Client) -> None:
    keyed_doc = get(keyed.url + "/openapi.json").json()
    operation = keyed_doc["paths"]["/api/v1/jobs/{job_id}/result"]["get"]
    assert operation["security"] and "401" in operation["responses"]
    assert {"HTTPBearer", "APIKeyHeader"} <= set(keyed_doc["components"]["securitySchemes"])
    assert "security" not in keyed_doc["paths"]["/api/v1/health"]["get"]
    open_doc = client.get("/openapi.json").json()
    assert "security" not in open_doc["paths"]["/api/v1/jobs/{job_id}/result"]["get"]


def test_cors_is_closed_by_default(client: httpx.Client) -> None:
    preflight = client.options(
        "/api/v1/jobs", headers={"Origin": ORIGIN, "Access-Control-Request-Method": "POST"}
    )
    assert "access-control-allow-origin" not in preflight.headers
    assert (
        "access-control-allow-origin"
        not in client.get("/api/v1/analyses", headers={"Origin": ORIGIN}).headers
    )


def test_cors_opens_exactly_the_configured_origin(keyed: Service) -> None:
    preflight = options(
        keyed.url + "/api/v1/jobs",
        headers={
            "Origin": ORIGIN,
            "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "authorization,content-type",
        },
    )
    assert preflight.status_code == 200
    assert preflight.headers["access-control-allow-origin"] == ORIGIN
    refused = get(keyed.url + "/api/v1/jobs", headers={"Origin": "http://evil.example"})
    assert "access-control-allow-origin" not in refused.headers
    unauthorized = get(keyed.url + "/api/v1/jobs", headers={"Origin": ORIGIN})
    assert (
        unauthorized.status_code == 401
        and unauthorized.headers["access-control-allow-origin"] == ORIGIN
    )


@pytest.mark.parametrize("host", ["0.0.0.0", "::", "192.0.2.10", "gears.example.com"])
def test_serve_off_loopback_without_keys_exits_2(tmp_path: Path, host: str) -> None:
    finished = gearvib("serve", "--host", host, "--port", "1", env=service_env(tmp_path))
    assert finished.returncode == 2
    [line] = finished.stderr.splitlines()
    assert "GEARVIB_API_KEYS" in line and host in line


def test_serve_refuses_a_malformed_hashed_key(tmp_path: Path) -> None:
    finished = gearvib(
        "serve", "--port", "1", env=service_env(tmp_path, GEARVIB_API_KEYS="sha256:abc")
    )
    assert finished.returncode == 2
    [line] = finished.stderr.splitlines()
    assert "GEARVIB_API_KEYS entry 1" in line


def raw_get(url: str, target: str) -> tuple[int, bytes]:
    """Send ``GET target`` byte for byte (no client-side path normalisation)."""
    host, port = url.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=10) as sock:
        sock.sendall(f"GET {target} HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n\r\n".encode())
        answer = b""
        while chunk := sock.recv(65536):
            answer += chunk
    return int(answer.split(b" ", 2)[1]), answer


@pytest.mark.parametrize(
    "target",
    [
        "/..%2f..%2f..%2f..%2fetc/passwd",
        "/../../../../etc/passwd",
        "/%2e%2e/%2e%2e/pyproject.toml",
        "/vendor/..%2f..%2f..%2fpyproject.toml",
        "/vendor/../../pyproject.toml",
        "/js/..%2f..%2fpyproject.toml",
        "/css/%2e%2e%2f%2e%2e%2fapp%2fmain.py",
        "/..\\..\\pyproject.toml",
        "//etc/passwd",
        "/%00/etc/passwd",
    ],
)
def test_static_files_do_not_escape_the_dashboard(service: Service, target: str) -> None:
    status, answer = raw_get(service.url, target)
    assert status in (400, 404), (target, status)
    assert b"root:" not in answer and b"[project]" not in answer and b"create_app" not in answer


def test_no_code_evaluates_user_input() -> None:
    banned_calls = {"eval", "exec", "compile", "__import__"}
    banned_modules = {"pickle", "marshal", "shelve", "yaml", "dill", "cloudpickle"}
    found = []
    for folder in ("gearvib", "app", "worker"):
        for path in (REPO / folder).rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text())):
                if (
                    isinstance(node, ast.Call)
                    and isinstance(node.func, ast.Name)
                    and node.func.id in banned_calls
                ):
                    found.append(f"{path}:{node.lineno} {node.func.id}()")
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
                if isinstance(node, ast.ImportFrom) and node.module:
                    names = [node.module]
                found += [
                    f"{path}:{node.lineno} import {n}"
                    for n in names
                    if n.split(".")[0] in banned_modules
                ]
    assert not found, found
