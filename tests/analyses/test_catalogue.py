"""The analysis catalogue (what ``gearvib analyses`` lists without importing the solver) and the
registry agree."""

from gearvib.analyses import REGISTRY
from gearvib.analysis_catalogue import SUMMARIES


def test_the_catalogue_lists_every_registered_analysis_in_registry_order() -> None:
    assert list(SUMMARIES) == list(REGISTRY)


def test_every_analysis_takes_its_summary_from_the_catalogue() -> None:
    assert {name: analysis.summary for name, analysis in REGISTRY.items()} == SUMMARIES
