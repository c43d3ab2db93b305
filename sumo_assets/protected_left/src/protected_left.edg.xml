<?xml version="1.0" encoding="UTF-8"?>
<!-- Three lanes in (right + through, through, left only), two lanes out, 50 km/h. -->
<edges>
    <edge id="N2J" from="N" to="J" numLanes="3" speed="13.89"/>
    <edge id="S2J" from="S" to="J" numLanes="3" speed="13.89"/>
    <edge id="E2J" from="E" to="J" numLanes="3" speed="13.89"/>
    <edge id="W2J" from="W" to="J" numLanes="3" speed="13.89"/>
    <edge id="J2N" from="J" to="N" numLanes="2" speed="13.89"/>
    <edge id="J2S" from="J" to="S" numLanes="2" speed="13.89"/>
    <edge id="J2E" from="J" to="E" numLanes="2" speed="13.89"/>
    <edge id="J2W" from="J" to="W" numLanes="2" speed="13.89"/>
</edges>
