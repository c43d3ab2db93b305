<?xml version="1.0" encoding="UTF-8"?>
<!-- At each signal, as at the kit's intersection: lane 0 (kerb side) offers right and through, lane 1
     offers through and left. Left turns are permissive: they yield to oncoming through traffic.
     No U-turns. Listed per signal in link-index order (right, through, through, left per arm). -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <!-- G11: links 0-3 from N1G11, 4-7 from G12G11, 8-11 from G21G11, 12-15 from W1G11 -->
    <connection from="N1G11" to="G11W1" fromLane="0" toLane="0"/>
    <connection from="N1G11" to="G11G21" fromLane="0" toLane="0"/>
    <connection from="N1G11" to="G11G21" fromLane="1" toLane="1"/>
    <connection from="N1G11" to="G11G12" fromLane="1" toLane="1"/>
    <connection from="G12G11" to="G11N1" fromLane="0" toLane="0"/>
    <connection from="G12G11" to="G11W1" fromLane="0" toLane="0"/>
    <connection from="G12G11" to="G11W1" fromLane="1" toLane="1"/>
    <connection from="G12G11" to="G11G21" fromLane="1" toLane="1"/>
    <connection from="G21G11" to="G11G12" fromLane="0" toLane="0"/>
    <connection from="G21G11" to="G11N1" fromLane="0" toLane="0"/>
    <connection from="G21G11" to="G11N1" fromLane="1" toLane="1"/>
    <connection from="G21G11" to="G11W1" fromLane="1" toLane="1"/>
    <connection from="W1G11" to="G11G21" fromLane="0" toLane="0"/>
    <connection from="W1G11" to="G11G12" fromLane="0" toLane="0"/>
    <connection from="W1G11" to="G11G12" fromLane="1" toLane="1"/>
    <connection from="W1G11" to="G11N1" fromLane="1" toLane="1"/>

    <!-- G12: links 0-3 from N2G12, 4-7 from E1G12, 8-11 from G22G12, 12-15 from G11G12 -->
    <connection from="N2G12" to="G12G11" fromLane="0" toLane="0"/>
    <connection from="N2G12" to="G12G22" fromLane="0" toLane="0"/>
    <connection from="N2G12" to="G12G22" fromLane="1" toLane="1"/>
    <connection from="N2G12" to="G12E1" fromLane="1" toLane="1"/>
    <connection from="E1G12" to="G12N2" fromLane="0" toLane="0"/>
    <connection from="E1G12" to="G12G11" fromLane="0" toLane="0"/>
    <connection from="E1G12" to="G12G11" fromLane="1" toLane="1"/>
    <connection from="E1G12" to="G12G22" fromLane="1" toLane="1"/>
    <connection from="G22G12" to="G12E1" fromLane="0" toLane="0"/>
    <connection from="G22G12" to="G12N2" fromLane="0" toLane="0"/>
    <connection from="G22G12" to="G12N2" fromLane="1" toLane="1"/>
    <connection from="G22G12" to="G12G11" fromLane="1" toLane="1"/>
    <connection from="G11G12" to="G12G22" fromLane="0" toLane="0"/>
    <connection from="G11G12" to="G12E1" fromLane="0" toLane="0"/>
    <connection from="G11G12" to="G12E1" fromLane="1" toLane="1"/>
    <connection from="G11G12" to="G12N2" fromLane="1" toLane="1"/>

    <!-- G21: links 0-3 from G11G21, 4-7 from G22G21, 8-11 from S1G21, 12-15 from W2G21 -->
    <connection from="G11G21" to="G21W2" fromLane="0" toLane="0"/>
    <connection from="G11G21" to="G21S1" fromLane="0" toLane="0"/>
    <connection from="G11G21" to="G21S1" fromLane="1" toLane="1"/>
    <connection from="G11G21" to="G21G22" fromLane="1" toLane="1"/>
    <connection from="G22G21" to="G21G11" fromLane="0" toLane="0"/>
    <connection from="G22G21" to="G21W2" fromLane="0" toLane="0"/>
    <connection from="G22G21" to="G21W2" fromLane="1" toLane="1"/>
    <connection from="G22G21" to="G21S1" fromLane="1" toLane="1"/>
    <connection from="S1G21" to="G21G22" fromLane="0" toLane="0"/>
    <connection from="S1G21" to="G21G11" fromLane="0" toLane="0"/>
    <connection from="S1G21" to="G21G11" fromLane="1" toLane="1"/>
    <connection from="S1G21" to="G21W2" fromLane="1" toLane="1"/>
    <connection from="W2G21" to="G21S1" fromLane="0" toLane="0"/>
    <connection from="W2G21" to="G21G22" fromLane="0" toLane="0"/>
    <connection from="W2G21" to="G21G22" fromLane="1" toLane="1"/>
    <connection from="W2G21" to="G21G11" fromLane="1" toLane="1"/>

    <!-- G22: links 0-3 from G12G22, 4-7 from E2G22, 8-11 from S2G22, 12-15 from G21G22 -->
    <connection from="G12G22" to="G22G21" fromLane="0" toLane="0"/>
    <connection from="G12G22" to="G22S2" fromLane="0" toLane="0"/>
    <connection from="G12G22" to="G22S2" fromLane="1" toLane="1"/>
    <connection from="G12G22" to="G22E2" fromLane="1" toLane="1"/>
    <connection from="E2G22" to="G22G12" fromLane="0" toLane="0"/>
    <connection from="E2G22" to="G22G21" fromLane="0" toLane="0"/>
    <connection from="E2G22" to="G22G21" fromLane="1" toLane="1"/>
    <connection from="E2G22" to="G22S2" fromLane="1" toLane="1"/>
    <connection from="S2G22" to="G22E2" fromLane="0" toLane="0"/>
    <connection from="S2G22" to="G22G12" fromLane="0" toLane="0"/>
    <connection from="S2G22" to="G22G12" fromLane="1" toLane="1"/>
    <connection from="S2G22" to="G22G21" fromLane="1" toLane="1"/>
    <connection from="G21G22" to="G22S2" fromLane="0" toLane="0"/>
    <connection from="G21G22" to="G22E2" fromLane="0" toLane="0"/>
    <connection from="G21G22" to="G22E2" fromLane="1" toLane="1"/>
    <connection from="G21G22" to="G22G12" fromLane="1" toLane="1"/>
</connections>
