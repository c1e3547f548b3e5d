<!-- highway_eight: figure-eight highway with an overpass at the centre. Written by networks/tools/generate_sources.py. -->
<nodes>
    <node id="E0" x="274.83" y="274.83" z="0.00" type="priority"/>
    <node id="E1" x="409.85" y="323.97" z="0.00" type="priority"/>
    <node id="E2" x="656.32" y="55.00" z="0.00" type="priority"/>
    <node id="E3" x="656.32" y="-55.00" z="0.00" type="priority"/>
    <node id="E4" x="409.85" y="-323.97" z="0.00" type="priority"/>
    <node id="E5" x="274.83" y="-274.83" z="0.00" type="priority"/>
    <node id="W0" x="-182.63" y="182.63" z="0.00" type="priority"/>
    <node id="W1" x="-345.27" y="250.00" z="0.00" type="priority"/>
    <node id="W2" x="-495.27" y="100.00" z="0.00" type="priority"/>
    <node id="W3" x="-495.27" y="-100.00" z="0.00" type="priority"/>
    <node id="W4" x="-345.27" y="-250.00" z="0.00" type="priority"/>
    <node id="W5" x="-182.63" y="-182.63" z="0.00" type="priority"/>
</nodes>
