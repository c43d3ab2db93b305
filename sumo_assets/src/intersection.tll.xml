<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-phase plan: North-South green (left turns permissive, lower-case g), then East-West green.
     Link indices 0-3 come from N2C, 4-7 from E2C, 8-11 from S2C, 12-15 from W2C (right, through, through, left).
     The environment drives the signal itself; this static program (42 s green, 2 s yellow) is what
     plain SUMO runs when nobody controls it. -->
<tlLogics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tllogic_file.xsd">
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
</tlLogics>
