<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way arms, two lanes each way, 50 km/h. An edge's id is its from-node's id then its to-node's:
     "W1G11" runs from the west arm of row 1 into G11, "G11G12" from G11 to G12 (eastbound),
     "G12G11" back (westbound), "G11G21" from G11 south to G21, "G11N1" out of G11 to the north. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- the inner links between signals, both ways -->
    <edge id="G11G12" from="G11" to="G12" numLanes="2" speed="13.89"/>
    <edge id="G12G11" from="G12" to="G11" numLanes="2" speed="13.89"/>
    <edge id="G21G22" from="G21" to="G22" numLanes="2" speed="13.89"/>
    <edge id="G22G21" from="G22" to="G21" numLanes="2" speed="13.89"/>
    <edge id="G11G21" from="G11" to="G21" numLanes="2" speed="13.89"/>
    <edge id="G21G11" from="G21" to="G11" numLanes="2" speed="13.89"/>
    <edge id="G12G22" from="G12" to="G22" numLanes="2" speed="13.89"/>
    <edge id="G22G12" from="G22" to="G12" numLanes="2" speed="13.89"/>
    <!-- the outer arms, in and out -->
    <edge id="N1G11" from="N1" to="G11" numLanes="2" speed="13.89"/>
    <edge id="G11N1" from="G11" to="N1" numLanes="2" speed="13.89"/>
    <edge id="N2G12" from="N2" to="G12" numLanes="2" speed="13.89"/>
    <edge id="G12N2" from="G12" to="N2" numLanes="2" speed="13.89"/>
    <edge id="E1G12" from="E1" to="G12" numLanes="2" speed="13.89"/>
    <edge id="G12E1" from="G12" to="E1" numLanes="2" speed="13.89"/>
    <edge id="E2G22" from="E2" to="G22" numLanes="2" speed="13.89"/>
    <edge id="G22E2" from="G22" to="E2" numLanes="2" speed="13.89"/>
    <edge id="S1G21" from="S1" to="G21" numLanes="2" speed="13.89"/>
    <edge id="G21S1" from="G21" to="S1" numLanes="2" speed="13.89"/>
    <edge id="S2G22" from="S2" to="G22" numLanes="2" speed="13.89"/>
    <edge id="G22S2" from="G22" to="S2" numLanes="2" speed="13.89"/>
    <edge id="W1G11" from="W1" to="G11" numLanes="2" speed="13.89"/>
    <edge id="G11W1" from="G11" to="W1" numLanes="2" speed="13.89"/>
    <edge id="W2G21" from="W2" to="G21" numLanes="2" speed="13.89"/>
    <edge id="G21W2" from="G21" to="W2" numLanes="2" speed="13.89"/>
</edges>
