<?xml version="1.0" encoding="UTF-8"?>
<!-- A four-arm junction with protected left turns (four green phases), 250 m arms. -->
<nodes>
    <node id="J" x="0.0" y="0.0" type="traffic_light" tl="J"/>
    <node id="N" x="0.0" y="250.0" type="priority"/>
    <node id="S" x="0.0" y="-250.0" type="priority"/>
    <node id="E" x="250.0" y="0.0" type="priority"/>
    <node id="W" x="-250.0" y="0.0" type="priority"/>
</nodes>
