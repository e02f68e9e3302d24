"""The wheel is the product: built the Dockerfile's way, installed into a fresh virtualenv, it
serves the dashboard and the examples and runs a job from a directory outside the repository.

The source is what the Dockerfile's first stage copies (tracked files only, as in a clean
clone). ``python -m build`` makes the sdist and then the wheel from the unpacked sdist, so the
wheel also shows that the sdist is complete. The fresh virtualenv gets the wheel alone
(``--no-deps``, offline); its dependencies come from this interpreter's site-packages through a
``.pth`` line, which adds the directory but not the editable install's own ``.pth`` finder, so
``gearvib`` can only be imported from the wheel.
"""

import json
import re
import sqlite3
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from support import REPO, free_port, service_env, wait_for, wait_for_job

# One worker builds, installs and serves once for the whole module (pytest -n: --dist loadgroup).
pytestmark = [pytest.mark.browser, pytest.mark.xdist_group("packaging")]

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--headless=new", "--disable-gpu", "--no-first-run"]
DATA_FOLDERS = {"frontend/": "gearvib/frontend/", "examples/": "gearvib/example_files/"}
"""Repository folder → where its files are in the wheel."""
MIGRATIONS = "gearvib/jobs/migrations/"
JOB_EXAMPLE = "geometry--table2.1-unmodified-spur"


def tracked(*paths: str) -> list[str]:
    """The files under ``paths`` that git does not ignore (in a clean clone: what it tracks)."""
    listed = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard", "--", *paths],
        cwd=REPO,
        capture_output=True,
        text=True,
        check=True,
    )
    return sorted({name for name in listed.stdout.split() if (REPO / name).is_file()})


def example_names() -> set[str]:
    return {
        Path(p).stem for p in tracked("examples") if re.fullmatch(r"examples/[^/]+--.+\.json", p)
    }


def dockerfile_sources() -> list[str]:
    """The sources the Dockerfile's first stage (the wheel's build) copies."""
    stages = re.split(r"^FROM .*$", (REPO / "Dockerfile").read_text(), flags=re.MULTILINE)
    copies = [line.split()[1:-1] for line in stages[1].splitlines() if line.startswith("COPY ")]
    return [source for sources in copies for source in sources]


@pytest.fixture(scope="module")
def dist(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The sdist and the wheel, built from the Dockerfile's sources."""
    source = tmp_path_factory.mktemp("source")
    for name in tracked(*dockerfile_sources()):
        (source / name).parent.mkdir(parents=True, exist_ok=True)
        (source / name).write_bytes((REPO / name).read_bytes())
    out = tmp_path_factory.mktemp("dist")
    subprocess.run(
        [sys.executable, "-m", "build", "--no-isolation", "--outdir", str(out), str(source)],
        capture_output=True,
        check=True,
        timeout=600,
    )
    return out


def test_sdist_holds_the_dashboard_examples_and_migrations(dist: Path) -> None:
    [sdist] = dist.glob("gearvib-*.tar.gz")
    with tarfile.open(sdist) as archive:
        names = {name.split("/", 1)[1] for name in archive.getnames() if "/" in name}
    expected = tracked("frontend", "examples", MIGRATIONS)
    assert any(name.startswith("frontend/js/") for name in expected)
    assert not [name for name in expected if name not in names]


def test_wheel_holds_every_file_read_at_run_time(dist: Path) -> None:
    [wheel] = dist.glob("gearvib-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    expected = [
        path.replace(folder, installed, 1)
        for folder, installed in DATA_FOLDERS.items()
        for path in tracked(folder)
    ]
    expected += [p for p in tracked("gearvib") if p.startswith(MIGRATIONS) or p.endswith(".json")]
    assert f"{MIGRATIONS}versions/v0001_released_schema.py" in expected
    assert not [name for name in expected if name not in names]
    assert not [name for name in names if "__pycache__" in name or name.startswith("frontend/")]


@pytest.fixture(scope="module")
def venv(dist: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh virtualenv with the wheel; dependencies through a .pth line to this one's."""
    [wheel] = dist.glob("gearvib-*.whl")
    root = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(root)], check=True)
    python = root / "bin" / "python"
    subprocess.run(
        [sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet", "--no-deps"]
        + ["--no-index", str(wheel)],
        check=True,
        timeout=300,
    )
    purelib = subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    (Path(purelib) / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return root


def _clean_env(data: Path) -> dict[str, str]:
    env = service_env(data)
    env.pop("PYTHONPATH", None)
    return env


def test_every_package_is_imported_from_the_wheel(
    venv: Path, tmp_path_factory: pytest.TempPathFactory
) -> None:
    elsewhere = tmp_path_factory.mktemp("elsewhere")
    probe = (
        "import json, app, gearvib, worker, gearvib.frontend, gearvib.example_files;"
        "print(json.dumps([m.__file__ for m in (app, gearvib, worker, gearvib.frontend,"
        " gearvib.example_files)]))"
    )
    done = subprocess.run(
        [str(venv / "bin" / "python"), "-c", probe],
        cwd=elsewhere,
        env=_clean_env(elsewhere),
        capture_output=True,
        text=True,
        check=True,
    )
    files = json.loads(done.stdout)
    assert all(Path(f).is_relative_to(venv) for f in files), files


@pytest.fixture(scope="module")
def served(venv: Path, tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, Path]]:
    """``gearvib serve`` of the virtualenv, started in an empty directory; (URL, data dir)."""
    elsewhere = tmp_path_factory.mktemp("elsewhere")
    data = tmp_path_factory.mktemp("data")
    port = free_port()
    log = elsewhere / "serve.log"
    with log.open("ab") as handle:
        process = subprocess.Popen(
            [str(venv / "bin" / "gearvib"), "serve", "--port", str(port)],
            cwd=elsewhere,
            env=_clean_env(data),
            stdout=handle,
            stderr=subprocess.STDOUT,
        )
    url = f"http://127.0.0.1:{port}"
    try:
        wait_for(lambda: httpx.get(f"{url}/health", timeout=1).status_code == 200, 90, log)
        yield url, data
    finally:
        process.terminate()
        process.wait(timeout=30)


def test_the_wheel_serves_the_examples_and_runs_a_job(served: tuple[str, Path]) -> None:
    url, data = served
    with httpx.Client(base_url=url, timeout=30) as http:
        listed = http.get("/api/v1/examples").json()
        assert {example["name"] for example in listed} == example_names()
        spec = next(e["spec"] for e in listed if e["name"] == JOB_EXAMPLE)
        created = http.post("/api/v1/jobs", json={**spec, "force": True})
        assert created.status_code in (200, 201, 202), created.text
        job = wait_for_job(http, created.json()["id"])
        assert job["status"] == "succeeded", job
        assert http.get(f"/api/v1/jobs/{job['id']}/result").json()
    with sqlite3.connect(data / "gearvib.sqlite3") as store:
        [(revision,)] = store.execute("SELECT version_num FROM alembic_version").fetchall()
    newest = max(p for p in tracked(f"{MIGRATIONS}versions") if Path(p).stem.startswith("v"))
    assert Path(newest).stem.startswith(f"v{revision}_")


def test_the_wheel_serves_the_dashboard(served: tuple[str, Path]) -> None:
    from playwright.sync_api import sync_playwright

    url, _ = served
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True
        )
        page = browser.new_page()
        errors: list[str] = []
        page.on("pageerror", lambda error: errors.append(str(error)))
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.goto(url + "/")
        buttons = "#examples-list button[data-example]"
        page.wait_for_selector(buttons, timeout=60_000)
        shown = page.eval_on_selector_all(buttons, "bs => bs.map(b => b.dataset.example)")
        assert set(shown) == example_names()
        assert page.evaluate("typeof Plotly") == "object"  # /vendor/plotly.min.js
        assert page.evaluate("document.styleSheets[0].cssRules.length") > 0  # css/app.css
        browser.close()
    assert not errors, errors


def test_editable_install_reads_the_same_folders() -> None:
    """An editable install (``make serve``, ``make test``) reads the repository's folders."""
    from importlib import resources

    assert Path(str(resources.files("gearvib.frontend"))).resolve() == REPO / "frontend"
    assert Path(str(resources.files("gearvib.example_files"))).resolve() == REPO / "examples"
