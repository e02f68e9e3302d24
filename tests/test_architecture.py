"""The import architecture: the contracts of ``[tool.importlinter]`` in pyproject.toml hold, and
no module of ``gearvib`` imports ``gearvib`` code inside a function (which hides cycles) except
where the allowlist below says why."""

import ast
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
PACKAGE = REPO / "gearvib"

LAZY_IMPORTS_ALLOWED = {
    "gearvib/cli/": "start-up speed: each subcommand imports the job store, the service or the "
    "solver only when it runs, so `gearvib analyses` or `gearvib keys` start in well under 1 s",
    "gearvib/client/operations.py": "the HTTP client imports the analysis registry (and with it "
    "the numba solver) only when a caller asks for a typed result without naming its model",
}


def test_import_contracts_hold() -> None:
    lint_imports = Path(sys.executable).with_name("lint-imports")
    completed = subprocess.run(
        [str(lint_imports), "--no-cache"],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert completed.returncode == 0, completed.stdout + completed.stderr


def _gearvib_imports_inside_functions(tree: ast.Module) -> list[tuple[int, str]]:
    found: list[tuple[int, str]] = []
    for function in ast.walk(tree):
        if not isinstance(function, ast.FunctionDef | ast.AsyncFunctionDef):
            continue
        for node in ast.walk(function):
            if isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module or ""]
            elif isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            else:
                continue
            found += [(node.lineno, name) for name in names if name.split(".")[0] == "gearvib"]
    return found


def function_level_imports(package: Path) -> list[str]:
    """``path:line imports module`` for every function-level import of gearvib code not allowed."""
    offenders = []
    for path in sorted(package.rglob("*.py")):
        relative = path.relative_to(package.parent).as_posix()
        if any(relative.startswith(allowed) for allowed in LAZY_IMPORTS_ALLOWED):
            continue
        for line, module in _gearvib_imports_inside_functions(ast.parse(path.read_text())):
            offenders.append(f"{relative}:{line} imports {module}")
    return offenders


def test_no_function_level_imports_of_gearvib_code() -> None:
    assert function_level_imports(PACKAGE) == []


def test_listing_analyses_imports_no_numerics_and_no_service() -> None:
    """``gearvib analyses`` reads the catalogue: no solver, numba, scipy, FastAPI or Celery (the
    start-up time this keeps under 1 s is measured by bench/, not here)."""
    script = (
        "import sys\n"
        "from gearvib.cli import main\n"
        "main(['analyses'])\n"
        "heavy = ('gearvib.solver', 'gearvib.analyses', 'numba', 'scipy', 'fastapi', 'celery')\n"
        "print(sorted(m for m in sys.modules\n"
        "             if any(m == h or m.startswith(h + '.') for h in heavy)))\n"
    )
    completed = subprocess.run(
        [sys.executable, "-c", script],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert completed.returncode == 0, completed.stderr
    assert "geometry" in completed.stdout
    assert completed.stdout.strip().splitlines()[-1] == "[]"


def test_a_function_level_import_is_found(tmp_path: Path) -> None:
    module = tmp_path / "gearvib" / "solver" / "late.py"
    module.parent.mkdir(parents=True)
    module.write_text(
        "import gearvib.schemas\n\n\ndef late() -> None:\n    from gearvib.jobs import spec\n"
    )
    assert function_level_imports(tmp_path / "gearvib") == [
        "gearvib/solver/late.py:5 imports gearvib.jobs"
    ]
