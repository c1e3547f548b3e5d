<!-- long_straights: two 2.6 km four-lane straights joined by loops. Written by networks/tools/generate_sources.py. -->
<nodes>
    <node id="SW" x="0.00" y="0.00" z="0.00" type="priority"/>
    <node id="SE" x="2600.00" y="0.00" z="0.00" type="priority"/>
    <node id="NE" x="2600.00" y="320.00" z="0.00" type="priority"/>
    <node id="NW" x="0.00" y="320.00" z="0.00" type="priority"/>
</nodes>
