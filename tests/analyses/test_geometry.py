"""The ``geometry`` analysis end to end in-process."""

import pytest
from support import load_example

from gearvib.analyses.base import InputRuleError
from gearvib.jobs.inline import run_job_inline


def test_geometry_contract_names() -> None:
    result = run_job_inline(load_example("geometry--table2.1-modified-helical"))
    assert result["contact_ratio_transverse"] == pytest.approx(1.424, abs=5e-4)
    assert result["contact_ratio_overlap"] == pytest.approx(1.303, abs=5e-4)
    spur = run_job_inline(load_example("geometry--table2.1-unmodified-spur"))
    assert spur["contact_ratio_overlap"] == 0


def test_non_meshing_pair_is_rejected_with_its_field() -> None:
    document = load_example("geometry--table2.1-unmodified-spur")
    document["design"]["gear"]["tip_diameter_mm"] = 130.0
    with pytest.raises(InputRuleError) as raised:
        run_job_inline(document)
    assert raised.value.loc == ("design", "gear", "tip_diameter_mm")
