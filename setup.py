"""What the wheel and the sdist hold (the project's metadata is in pyproject.toml).

The code packages are found under gearvib/, app/ and worker/. The dashboard (``frontend/``) and
the examples (``examples/``) stay at the top of the repository and install as the data packages
``gearvib.frontend`` and ``gearvib.example_files``; the service reads them, the Alembic
migrations and gearvib's JSON tables through :mod:`importlib.resources`, from a wheel and from an
editable install alike.
"""

from setuptools import find_namespace_packages, setup

DATA_PACKAGES = {"gearvib.frontend": "frontend", "gearvib.example_files": "examples"}
DATA_FILES = ["*.html", "*.css", "*.js", "*.json", "*.yml"]
NO_CACHE = ["*__pycache__*"]


def data_packages() -> list[str]:
    """Each data package with its sub-folders (``gearvib.frontend.js.views``, ...)."""
    found = []
    for package, folder in DATA_PACKAGES.items():
        subfolders = find_namespace_packages(where=folder, exclude=NO_CACHE)
        found += [package, *(f"{package}.{sub}" for sub in subfolders)]
    return found


setup(
    packages=[
        *find_namespace_packages(include=["gearvib*", "app*", "worker*"], exclude=NO_CACHE),
        *data_packages(),
    ],
    package_dir=DATA_PACKAGES,
    package_data={"*": ["*.json"], **dict.fromkeys(data_packages(), DATA_FILES)},
)
