<?xml version="1.0" encoding="UTF-8"?>
<!-- A west-east corridor of three signalised four-arm intersections A1, A2, A3, 300 m apart, each
     like the kit's single intersection. 200 m end arms: W west of A1, E east of A3; 200 m side arms
     N1/S1 north and south of A1, N2/S2 of A2, N3/S3 of A3. Each signal's id is its node's id. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A1" x="0.0" y="0.0" type="traffic_light" tl="A1"/>
    <node id="A2" x="300.0" y="0.0" type="traffic_light" tl="A2"/>
    <node id="A3" x="600.0" y="0.0" type="traffic_light" tl="A3"/>
    <node id="W" x="-200.0" y="0.0" type="priority"/>
    <node id="E" x="800.0" y="0.0" type="priority"/>
    <node id="N1" x="0.0" y="200.0" type="priority"/>
    <node id="S1" x="0.0" y="-200.0" type="priority"/>
    <node id="N2" x="300.0" y="200.0" type="priority"/>
    <node id="S2" x="300.0" y="-200.0" type="priority"/>
    <node id="N3" x="600.0" y="200.0" type="priority"/>
    <node id="S3" x="600.0" y="-200.0" type="priority"/>
</nodes>
