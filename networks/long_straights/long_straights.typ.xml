<!-- long_straights: two 2.6 km four-lane straights joined by loops. Written by networks/tools/generate_sources.py. -->
<types>
    <type id="boulevard" priority="10" numLanes="4" speed="27.78" width="3.50" spreadType="right" sidewalkWidth="0"/>
</types>
