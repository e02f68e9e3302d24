"""Registry of analyses: every module of this package that defines ``ANALYSES`` contributes."""

import importlib
import pkgutil

from gearvib.analyses.registry import REGISTRY, register

__all__ = ["REGISTRY"]


def _discover() -> None:
    for module_info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{__name__}.{module_info.name}")
        for analysis in getattr(module, "ANALYSES", ()):
            register(analysis)


_discover()
