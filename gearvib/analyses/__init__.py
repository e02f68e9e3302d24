"""Registry of analyses: every module of this package that defines ``ANALYSES`` contributes."""

import importlib
import pkgutil

from gearvib.analyses.base import Analysis


def _discover() -> dict[str, Analysis]:
    found: dict[str, Analysis] = {}
    for module_info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{__name__}.{module_info.name}")
        for analysis in getattr(module, "ANALYSES", ()):
            if analysis.name in found:
                raise RuntimeError(f"analysis {analysis.name!r} registered twice")
            found[analysis.name] = analysis
    return found


REGISTRY: dict[str, Analysis] = _discover()
