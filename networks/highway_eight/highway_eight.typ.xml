<!-- highway_eight: figure-eight highway with an overpass at the centre. Written by networks/tools/generate_sources.py. -->
<types>
    <type id="highway" priority="10" numLanes="3" speed="25.00" width="4.00" spreadType="right" sidewalkWidth="0"/>
</types>
