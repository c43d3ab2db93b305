<?xml version="1.0" encoding="UTF-8"?>
<!-- Each signal runs the kit's two-phase plan: North-South green (left turns permissive, lower-case g),
     then East-West green. At every signal, link indices 0-3 come from its north arm, 4-7 from the
     east, 8-11 from the south, 12-15 from the west; each arm's four are right, through, through, left.
     G11: N1G11, G12G11, G21G11, W1G11.   G12: N2G12, E1G12, G22G12, G11G12.
     G21: G11G21, G22G21, S1G21, W2G21.   G22: G12G22, E2G22, S2G22, G21G22.
     The environment drives the signals itself; this static program (42 s green, 2 s yellow, offsets 0)
     is what plain SUMO runs when nobody controls them. -->
<tlLogics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tllogic_file.xsd">
    <tlLogic id="G11" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G12" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G21" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="G22" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
</tlLogics>
