<?xml version="1.0" encoding="UTF-8"?>
<!-- Each signal runs the kit's two-phase plan: North-South green (left turns permissive, lower-case g),
     then East-West green. At signal Ak, link indices 0-3 come from NkAk (its north arm), 4-7 from the
     east (A2A1, A3A2, EA3), 8-11 from SkAk, 12-15 from the west (WA1, A1A2, A2A3); each arm's four
     are right, through, through, left. The environment drives the signals itself; this static
     program (42 s green, 2 s yellow, offsets 0: the kit computes green-wave offsets) is what plain
     SUMO runs when nobody controls them. -->
<tlLogics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tllogic_file.xsd">
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
</tlLogics>
