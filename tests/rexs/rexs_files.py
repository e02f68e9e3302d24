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


def pair_xml(torque: str = "150.0") -> bytes:
    """A hand-written REXS 1.6 spur pair (z 20/40, m_n 3 mm, a = 90 mm) with a torque on the
    pinion shaft and no masses, bearings or profile shifts."""
    flank = '<attribute id="normal_pressure_angle" unit="deg">20.0</attribute>'
    gears = "".join(
        f"""<component id="{gear_id}" name="{name}" type="cylindrical_gear">
      <attribute id="number_of_teeth" unit="none">{teeth}</attribute>
      <attribute id="normal_module" unit="mm">3.0</attribute>
      <attribute id="face_width" unit="mm">30.0</attribute>
    </component>
    <component id="{gear_id + 10}" name="" type="cylindrical_gear_flank">{flank}</component>
    <component id="{gear_id + 20}" name="" type="cylindrical_gear_flank">{flank}</component>
    <component id="{gear_id + 30}" name="shaft" type="shaft"/>"""
        for gear_id, name, teeth in ((2, "Pinion [2]", 20), (3, "Wheel [3]", 40))
    )
    relations = "".join(
        f"""<relation id="{gear_id}" type="flank"><ref id="{gear_id}" role="gear" hint=""/>
      <ref id="{gear_id + 10}" role="left" hint=""/><ref id="{gear_id + 20}" role="right" hint=""/>
    </relation>
    <relation id="{gear_id + 10}" type="assembly"><ref id="{gear_id + 30}" role="assembly" hint=""/>
      <ref id="{gear_id}" role="part" hint=""/></relation>"""
        for gear_id in (2, 3)
    )
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<model applicationId="hand" applicationVersion="1" date="2026-12-18" version="1.6">
  <relations>
    <relation id="1" type="stage"><ref id="2" role="gear_1" hint=""/>
      <ref id="1" role="stage" hint=""/><ref id="3" role="gear_2" hint=""/></relation>
    {relations}
    <relation id="40" type="assembly"><ref id="32" role="assembly" hint=""/>
      <ref id="50" role="part" hint=""/></relation>
  </relations>
  <components>
    <component id="1" name="Stage [1]" type="cylindrical_stage">
      <attribute id="center_distance" unit="mm">90.0</attribute>
    </component>
    {gears}
    <component id="50" name="load" type="external_load">
      <attribute id="torque_around_u_axis" unit="N m">{torque}</attribute>
    </component>
  </components>
</model>
""".encode()
