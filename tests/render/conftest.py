"""Road maps and renderers shared by the rendering tests (no simulation needed)."""

from __future__ import annotations

import pytest

from sumo_rl_drive.render import TopDownRenderer
from sumo_rl_drive.road import SumoRoadMap


@pytest.fixture(scope="session")
def highway() -> SumoRoadMap:
    return SumoRoadMap.from_network("highway_eight")


@pytest.fixture(scope="session")
def straights() -> SumoRoadMap:
    return SumoRoadMap.from_network("long_straights")


@pytest.fixture(scope="session")
def rural() -> SumoRoadMap:
    return SumoRoadMap.from_network("rural_junctions")


@pytest.fixture(scope="session")
def highway_renderer(highway: SumoRoadMap) -> TopDownRenderer:
    return TopDownRenderer(highway)


@pytest.fixture(scope="session")
def straights_renderer(straights: SumoRoadMap) -> TopDownRenderer:
    return TopDownRenderer(straights)
