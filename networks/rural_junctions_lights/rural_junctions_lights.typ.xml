<!-- rural_junctions_lights: the rural town with traffic lights at its four X junctions. Written by networks/tools/generate_sources.py. -->
<types>
    <type id="rural" priority="2" numLanes="1" speed="13.89" width="3.00" spreadType="right" sidewalkWidth="0"/>
    <type id="main" priority="4" numLanes="2" speed="13.89" width="3.20" spreadType="right" sidewalkWidth="0"/>
</types>
