<?xml version="1.0" encoding="UTF-8"?>
<!-- At each signal, as at the kit's intersection: lane 0 (kerb side) offers right and through, lane 1
     offers through and left. Left turns are permissive: they yield to oncoming through traffic.
     No U-turns. Listed per signal in link-index order (right, through, through, left per arm). -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <!-- A1: links 0-3 from N1A1, 4-7 from A2A1, 8-11 from S1A1, 12-15 from WA1 -->
    <connection from="N1A1" to="A1W" fromLane="0" toLane="0"/>
    <connection from="N1A1" to="A1S1" fromLane="0" toLane="0"/>
    <connection from="N1A1" to="A1S1" fromLane="1" toLane="1"/>
    <connection from="N1A1" to="A1A2" fromLane="1" toLane="1"/>
    <connection from="A2A1" to="A1N1" fromLane="0" toLane="0"/>
    <connection from="A2A1" to="A1W" fromLane="0" toLane="0"/>
    <connection from="A2A1" to="A1W" fromLane="1" toLane="1"/>
    <connection from="A2A1" to="A1S1" fromLane="1" toLane="1"/>
    <connection from="S1A1" to="A1A2" fromLane="0" toLane="0"/>
    <connection from="S1A1" to="A1N1" fromLane="0" toLane="0"/>
    <connection from="S1A1" to="A1N1" fromLane="1" toLane="1"/>
    <connection from="S1A1" to="A1W" fromLane="1" toLane="1"/>
    <connection from="WA1" to="A1S1" fromLane="0" toLane="0"/>
    <connection from="WA1" to="A1A2" fromLane="0" toLane="0"/>
    <connection from="WA1" to="A1A2" fromLane="1" toLane="1"/>
    <connection from="WA1" to="A1N1" fromLane="1" toLane="1"/>

    <!-- A2: links 0-3 from N2A2, 4-7 from A3A2, 8-11 from S2A2, 12-15 from A1A2 -->
    <connection from="N2A2" to="A2A1" fromLane="0" toLane="0"/>
    <connection from="N2A2" to="A2S2" fromLane="0" toLane="0"/>
    <connection from="N2A2" to="A2S2" fromLane="1" toLane="1"/>
    <connection from="N2A2" to="A2A3" fromLane="1" toLane="1"/>
    <connection from="A3A2" to="A2N2" fromLane="0" toLane="0"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1"/>
    <connection from="A3A2" to="A2S2" fromLane="1" toLane="1"/>
    <connection from="S2A2" to="A2A3" fromLane="0" toLane="0"/>
    <connection from="S2A2" to="A2N2" fromLane="0" toLane="0"/>
    <connection from="S2A2" to="A2N2" fromLane="1" toLane="1"/>
    <connection from="S2A2" to="A2A1" fromLane="1" toLane="1"/>
    <connection from="A1A2" to="A2S2" fromLane="0" toLane="0"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1"/>
    <connection from="A1A2" to="A2N2" fromLane="1" toLane="1"/>

    <!-- A3: links 0-3 from N3A3, 4-7 from EA3, 8-11 from S3A3, 12-15 from A2A3 -->
    <connection from="N3A3" to="A3A2" fromLane="0" toLane="0"/>
    <connection from="N3A3" to="A3S3" fromLane="0" toLane="0"/>
    <connection from="N3A3" to="A3S3" fromLane="1" toLane="1"/>
    <connection from="N3A3" to="A3E" fromLane="1" toLane="1"/>
    <connection from="EA3" to="A3N3" fromLane="0" toLane="0"/>
    <connection from="EA3" to="A3A2" fromLane="0" toLane="0"/>
    <connection from="EA3" to="A3A2" fromLane="1" toLane="1"/>
    <connection from="EA3" to="A3S3" fromLane="1" toLane="1"/>
    <connection from="S3A3" to="A3E" fromLane="0" toLane="0"/>
    <connection from="S3A3" to="A3N3" fromLane="0" toLane="0"/>
    <connection from="S3A3" to="A3N3" fromLane="1" toLane="1"/>
    <connection from="S3A3" to="A3A2" fromLane="1" toLane="1"/>
    <connection from="A2A3" to="A3S3" fromLane="0" toLane="0"/>
    <connection from="A2A3" to="A3E" fromLane="0" toLane="0"/>
    <connection from="A2A3" to="A3E" fromLane="1" toLane="1"/>
    <connection from="A2A3" to="A3N3" fromLane="1" toLane="1"/>
</connections>
