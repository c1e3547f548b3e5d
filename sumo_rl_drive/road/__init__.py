"""Road geometry: lanes, offsets, headings, curvature, markings."""
