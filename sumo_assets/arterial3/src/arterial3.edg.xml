<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way arms, two lanes each way, 50 km/h. An edge's id is its from-node's id then its to-node's:
     "WA1" runs from the west end into A1, "A1A2" from A1 to A2 (eastbound), "A2A1" back (westbound),
     "N1A1" from the north arm into A1, "A1N1" out of A1 to the north. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- the corridor, eastbound then westbound -->
    <edge id="WA1" from="W" to="A1" numLanes="2" speed="13.89"/>
    <edge id="A1A2" from="A1" to="A2" numLanes="2" speed="13.89"/>
    <edge id="A2A3" from="A2" to="A3" numLanes="2" speed="13.89"/>
    <edge id="A3E" from="A3" to="E" numLanes="2" speed="13.89"/>
    <edge id="EA3" from="E" to="A3" numLanes="2" speed="13.89"/>
    <edge id="A3A2" from="A3" to="A2" numLanes="2" speed="13.89"/>
    <edge id="A2A1" from="A2" to="A1" numLanes="2" speed="13.89"/>
    <edge id="A1W" from="A1" to="W" numLanes="2" speed="13.89"/>
    <!-- the side arms, in and out -->
    <edge id="N1A1" from="N1" to="A1" numLanes="2" speed="13.89"/>
    <edge id="A1N1" from="A1" to="N1" numLanes="2" speed="13.89"/>
    <edge id="S1A1" from="S1" to="A1" numLanes="2" speed="13.89"/>
    <edge id="A1S1" from="A1" to="S1" numLanes="2" speed="13.89"/>
    <edge id="N2A2" from="N2" to="A2" numLanes="2" speed="13.89"/>
    <edge id="A2N2" from="A2" to="N2" numLanes="2" speed="13.89"/>
    <edge id="S2A2" from="S2" to="A2" numLanes="2" speed="13.89"/>
    <edge id="A2S2" from="A2" to="S2" numLanes="2" speed="13.89"/>
    <edge id="N3A3" from="N3" to="A3" numLanes="2" speed="13.89"/>
    <edge id="A3N3" from="A3" to="N3" numLanes="2" speed="13.89"/>
    <edge id="S3A3" from="S3" to="A3" numLanes="2" speed="13.89"/>
    <edge id="A3S3" from="A3" to="S3" numLanes="2" speed="13.89"/>
</edges>
