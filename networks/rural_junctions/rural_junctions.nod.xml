<!-- rural_junctions: a small rural town with T and X junctions. Written by networks/tools/generate_sources.py. -->
<nodes>
    <node id="J00" x="0.00" y="0.00" z="0.00" type="priority"/>
    <node id="J01" x="0.00" y="125.00" z="0.00" type="priority"/>
    <node id="J02" x="-6.00" y="245.00" z="0.00" type="priority"/>
    <node id="J03" x="0.00" y="385.00" z="0.00" type="priority"/>
    <node id="J10" x="135.00" y="0.00" z="0.00" type="priority"/>
    <node id="J11" x="141.00" y="117.00" z="0.00" type="priority"/>
    <node id="J12" x="128.00" y="249.00" z="0.00" type="priority"/>
    <node id="J13" x="135.00" y="385.00" z="0.00" type="priority"/>
    <node id="J20" x="275.00" y="0.00" z="0.00" type="priority"/>
    <node id="J21" x="265.00" y="130.00" z="0.00" type="priority"/>
    <node id="J22" x="275.00" y="245.00" z="0.00" type="priority"/>
    <node id="J23" x="287.00" y="395.00" z="0.00" type="priority"/>
    <node id="J30" x="420.00" y="0.00" z="0.00" type="priority"/>
    <node id="J31" x="424.00" y="134.00" z="0.00" type="priority"/>
    <node id="J32" x="428.00" y="239.00" z="0.00" type="priority"/>
    <node id="J33" x="420.00" y="385.00" z="0.00" type="priority"/>
    <node id="J40" x="555.00" y="0.00" z="0.00" type="priority"/>
    <node id="J41" x="565.00" y="125.00" z="0.00" type="priority"/>
    <node id="J42" x="555.00" y="245.00" z="0.00" type="priority"/>
    <node id="J43" x="555.00" y="385.00" z="0.00" type="priority"/>
</nodes>
