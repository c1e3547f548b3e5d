"""The bundled maps: building them from plain XML with netconvert and drawing overviews."""

from sumo_rl_drive.maps.build import build_map, build_maps, normalized_net_xml

__all__ = ["build_map", "build_maps", "normalized_net_xml"]
