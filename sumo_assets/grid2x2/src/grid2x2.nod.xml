<?xml version="1.0" encoding="UTF-8"?>
<!-- A 2x2 grid of signalised four-arm intersections, each like the kit's single intersection, 300 m
     apart. Gij is row i (1 north, 2 south), column j (1 west, 2 east); each signal's id is its node's.
     Every outer approach is a 200 m arm: N1/N2 north of columns 1/2, S1/S2 south of them, W1/W2 west
     of rows 1/2, E1/E2 east of them (8 entry arms in all). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="G11" x="0.0" y="0.0" type="traffic_light" tl="G11"/>
    <node id="G12" x="300.0" y="0.0" type="traffic_light" tl="G12"/>
    <node id="G21" x="0.0" y="-300.0" type="traffic_light" tl="G21"/>
    <node id="G22" x="300.0" y="-300.0" type="traffic_light" tl="G22"/>
    <node id="N1" x="0.0" y="200.0" type="priority"/>
    <node id="N2" x="300.0" y="200.0" type="priority"/>
    <node id="S1" x="0.0" y="-500.0" type="priority"/>
    <node id="S2" x="300.0" y="-500.0" type="priority"/>
    <node id="W1" x="-200.0" y="0.0" type="priority"/>
    <node id="W2" x="-200.0" y="-300.0" type="priority"/>
    <node id="E1" x="500.0" y="0.0" type="priority"/>
    <node id="E2" x="500.0" y="-300.0" type="priority"/>
</nodes>
