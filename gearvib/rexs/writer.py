"""Writing a REXS model as XML (``.rexs``) or JSON (``.rexsj``)."""

from typing import Literal

from gearvib.rexs.json_format import write_json
from gearvib.rexs.model import RexsModel
from gearvib.rexs.xml_format import write_xml

WriteFormat = Literal["xml", "json"]


def write_rexs(model: RexsModel, form: WriteFormat = "xml") -> bytes:
    """``model`` as a REXS document of ``form``."""
    return write_xml(model) if form == "xml" else write_json(model)
