"""Reading a REXS file (XML, JSON or zipped) into a checked REXS 1.6 model."""

from gearvib.rexs.containers import MAX_MODEL_BYTES, RexsFormat, sniff_format, unzip_model
from gearvib.rexs.errors import RexsError
from gearvib.rexs.json_format import parse_json
from gearvib.rexs.model import RexsModel
from gearvib.rexs.validation import checked_model
from gearvib.rexs.xml_format import parse_xml


def parse_model(data: bytes, container: RexsFormat | None = None) -> RexsModel:
    """The model in ``data`` as written (ids, units and values not yet checked)."""
    if len(data) > MAX_MODEL_BYTES:
        raise RexsError("file", f"is {len(data)} bytes (at most {MAX_MODEL_BYTES})")
    container = container or sniff_format(data)
    if container == "zip":
        inner = unzip_model(data)
        if sniff_format(inner) == "zip":
            raise RexsError("zip archive", "its model member is itself a zip archive")
        return parse_model(inner)
    return parse_xml(data) if container == "xml" else parse_json(data)


def read_rexs(data: bytes, container: RexsFormat | None = None) -> tuple[RexsModel, list[str]]:
    """The checked REXS 1.6 model in ``data`` and the warnings; RexsError naming the element
    and the rule when the file is malformed, unsafe, of an unknown version or breaks the schema.
    """
    return checked_model(parse_model(data, container))
