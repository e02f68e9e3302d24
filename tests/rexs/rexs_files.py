"""REXS test documents: the FVA reference files and small hand-written models."""

import io
import zipfile
from pathlib import Path

import pytest
from support import SHARED_REFERENCE

REXS_REFERENCE = SHARED_REFERENCE / "rexs"
FVA_STEM = "FVA_Planetary_stage_-_Minus_gearing_1.1"


def fva_file(suffix: str) -> Path:
    """The FVA planetary stage example in the shared reference data (skip when absent)."""
    path = REXS_REFERENCE / f"{FVA_STEM}{suffix}"
    if not path.exists():
        pytest.skip(f"the shared REXS reference data is not here ({REXS_REFERENCE})")
    return path


def gear_xml(version: str = "1.6", teeth: str = "22", module_unit: str = "mm") -> bytes:
    """A one-gear REXS XML model."""
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<model applicationId="test" applicationVersion="1" date="2026-12-18" version="{version}">
  <relations/>
  <components>
    <component id="1" name="Gear [1]" type="cylindrical_gear">
      <attribute id="number_of_teeth" unit="none">{teeth}</attribute>
      <attribute id="normal_module" unit="{module_unit}">4.0</attribute>
      <attribute id="face_width" unit="mm">20.0</attribute>
    </component>
  </components>
</model>
""".encode()


def zipped(members: dict[str, bytes], method: int = zipfile.ZIP_DEFLATED) -> bytes:
    """A zip archive of ``members``."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=method) as archive:
        for name, content in members.items():
            archive.writestr(name, content)
    return buffer.getvalue()
