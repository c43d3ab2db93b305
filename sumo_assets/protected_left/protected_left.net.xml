<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T06:30:34.497080+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt9/sumo_assets/protected_left/src/protected_left.nod.xml"/>
        <edge-files value="/work/wt9/sumo_assets/protected_left/src/protected_left.edg.xml"/>
        <connection-files value="/work/wt9/sumo_assets/protected_left/src/protected_left.con.xml"/>
        <tllogic-files value="/work/wt9/sumo_assets/protected_left/src/protected_left.tll.xml"/>
    </input>

    <output>
        <output-file value="/work/wt9/sumo_assets/protected_left/protected_left.net.xml"/>
    </output>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="250.00,250.00" convBoundary="0.00,0.00,500.00,500.00" origBoundary="-250.00,-250.00,250.00,250.00" projParameter="!"/>

    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="3.65" length="4.67" shape="500.00,248.40 501.20,249.20 501.60,250.00 501.20,250.80 500.00,251.60"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="7.33" length="11.73" shape="242.00,263.60 241.65,259.75 240.60,257.00 238.85,255.35 236.40,254.80"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="13.89" length="27.43" shape="242.00,263.60 242.50,254.98 243.60,248.61 244.70,242.94 245.20,236.40"/>
        <lane id=":J_1_1" index="1" speed="13.89" length="27.43" shape="245.20,263.60 245.70,254.98 246.80,248.61 247.90,242.94 248.40,236.40"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" speed="10.36" length="24.51" shape="248.40,263.60 249.35,256.95 252.20,252.20 256.95,249.35 263.60,248.40"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" speed="7.33" length="11.73" shape="263.60,258.00 259.75,258.35 257.00,259.40 255.35,261.15 254.80,263.60"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" speed="13.89" length="27.43" shape="263.60,258.00 254.98,257.50 248.61,256.40 242.94,255.30 236.40,254.80"/>
        <lane id=":J_5_1" index="1" speed="13.89" length="27.43" shape="263.60,254.80 254.98,254.30 248.61,253.20 242.94,252.10 236.40,251.60"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" speed="10.36" length="24.51" shape="263.60,251.60 256.95,250.65 252.20,247.80 249.35,243.05 248.40,236.40"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" speed="7.33" length="11.73" shape="258.00,236.40 258.35,240.25 259.40,243.00 261.15,244.65 263.60,245.20"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" speed="13.89" length="27.43" shape="258.00,236.40 257.50,245.02 256.40,251.39 255.30,257.06 254.80,263.60"/>
        <lane id=":J_9_1" index="1" speed="13.89" length="27.43" shape="254.80,236.40 254.30,245.02 253.20,251.39 252.10,257.06 251.60,263.60"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" speed="10.36" length="24.51" shape="251.60,236.40 250.65,243.05 247.80,247.80 243.05,250.65 236.40,251.60"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" speed="7.33" length="11.73" shape="236.40,242.00 240.25,241.65 243.00,240.60 244.65,238.85 245.20,236.40"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" speed="13.89" length="27.43" shape="236.40,242.00 245.02,242.50 251.39,243.60 257.06,244.70 263.60,245.20"/>
        <lane id=":J_13_1" index="1" speed="13.89" length="27.43" shape="236.40,245.20 245.02,245.70 251.39,246.80 257.06,247.90 263.60,248.40"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" speed="10.36" length="24.51" shape="236.40,248.40 243.05,249.35 247.80,252.20 250.65,256.95 251.60,263.60"/>
    </edge>
    <edge id=":N_0" function="internal">
        <lane id=":N_0_0" index="0" speed="3.65" length="4.67" shape="251.60,500.00 250.80,501.20 250.00,501.60 249.20,501.20 248.40,500.00"/>
    </edge>
    <edge id=":S_0" function="internal">
        <lane id=":S_0_0" index="0" speed="3.65" length="4.67" shape="248.40,0.00 249.20,-1.20 250.00,-1.60 250.80,-1.20 251.60,0.00"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" speed="3.65" length="4.67" shape="0.00,251.60 -1.20,250.80 -1.60,250.00 -1.20,249.20 0.00,248.40"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="-1">
        <lane id="E2J_0" index="0" speed="13.89" length="236.40" shape="500.00,258.00 263.60,258.00"/>
        <lane id="E2J_1" index="1" speed="13.89" length="236.40" shape="500.00,254.80 263.60,254.80"/>
        <lane id="E2J_2" index="2" speed="13.89" length="236.40" shape="500.00,251.60 263.60,251.60"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="-1">
        <lane id="J2E_0" index="0" speed="13.89" length="236.40" shape="263.60,245.20 500.00,245.20"/>
        <lane id="J2E_1" index="1" speed="13.89" length="236.40" shape="263.60,248.40 500.00,248.40"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="-1">
        <lane id="J2N_0" index="0" speed="13.89" length="236.40" shape="254.80,263.60 254.80,500.00"/>
        <lane id="J2N_1" index="1" speed="13.89" length="236.40" shape="251.60,263.60 251.60,500.00"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="-1">
        <lane id="J2S_0" index="0" speed="13.89" length="236.40" shape="245.20,236.40 245.20,0.00"/>
        <lane id="J2S_1" index="1" speed="13.89" length="236.40" shape="248.40,236.40 248.40,0.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="-1">
        <lane id="J2W_0" index="0" speed="13.89" length="236.40" shape="236.40,254.80 0.00,254.80"/>
        <lane id="J2W_1" index="1" speed="13.89" length="236.40" shape="236.40,251.60 0.00,251.60"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="-1">
        <lane id="N2J_0" index="0" speed="13.89" length="236.40" shape="242.00,500.00 242.00,263.60"/>
        <lane id="N2J_1" index="1" speed="13.89" length="236.40" shape="245.20,500.00 245.20,263.60"/>
        <lane id="N2J_2" index="2" speed="13.89" length="236.40" shape="248.40,500.00 248.40,263.60"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="-1">
        <lane id="S2J_0" index="0" speed="13.89" length="236.40" shape="258.00,0.00 258.00,236.40"/>
        <lane id="S2J_1" index="1" speed="13.89" length="236.40" shape="254.80,0.00 254.80,236.40"/>
        <lane id="S2J_2" index="2" speed="13.89" length="236.40" shape="251.60,0.00 251.60,236.40"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="-1">
        <lane id="W2J_0" index="0" speed="13.89" length="236.40" shape="0.00,242.00 236.40,242.00"/>
        <lane id="W2J_1" index="1" speed="13.89" length="236.40" shape="0.00,245.20 236.40,245.20"/>
        <lane id="W2J_2" index="2" speed="13.89" length="236.40" shape="0.00,248.40 236.40,248.40"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGrrrrrGGGrrrrr"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrr"/>
        <phase duration="10" state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGrrrrrGGGr"/>
        <phase duration="3"  state="rrrryyyrrrrryyyr"/>
        <phase duration="10" state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="1"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E" type="priority" x="500.00" y="250.00" incLanes="J2E_0 J2E_1" intLanes=":E_0_0" shape="500.00,250.00 500.00,243.60 500.00,250.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="J" type="traffic_light" x="250.00" y="250.00" incLanes="N2J_0 N2J_1 N2J_2 E2J_0 E2J_1 E2J_2 S2J_0 S2J_1 S2J_2 W2J_0 W2J_1 W2J_2" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_3_0 :J_4_0 :J_5_0 :J_5_1 :J_7_0 :J_8_0 :J_9_0 :J_9_1 :J_11_0 :J_12_0 :J_13_0 :J_13_1 :J_15_0" shape="240.40,263.60 256.40,263.60 257.20,261.38 258.20,260.60 259.60,260.04 261.40,259.71 263.60,259.60 263.60,243.60 261.38,242.80 260.60,241.80 260.04,240.40 259.71,238.60 259.60,236.40 243.60,236.40 242.80,238.62 241.80,239.40 240.40,239.96 238.60,240.29 236.40,240.40 236.40,256.40 238.62,257.20 239.40,258.20 239.96,259.60 240.29,261.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="0"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="0"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="N" type="priority" x="250.00" y="500.00" incLanes="J2N_0 J2N_1" intLanes=":N_0_0" shape="250.00,500.00 256.40,500.00 250.00,500.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S" type="priority" x="250.00" y="0.00" incLanes="J2S_0 J2S_1" intLanes=":S_0_0" shape="250.00,0.00 243.60,0.00 250.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="0.00" y="250.00" incLanes="J2W_0 J2W_1" intLanes=":W_0_0" shape="0.00,250.00 0.00,256.40 0.00,250.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="E2J" to="J2N" fromLane="0" toLane="0" via=":J_4_0" tl="J" linkIndex="4" dir="r" state="o"/>
    <connection from="E2J" to="J2W" fromLane="0" toLane="0" via=":J_5_0" tl="J" linkIndex="5" dir="s" state="o"/>
    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_5_1" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="2" toLane="1" via=":J_7_0" tl="J" linkIndex="7" dir="l" state="o"/>
    <connection from="J2E" to="E2J" fromLane="1" toLane="2" via=":E_0_0" dir="t" state="M"/>
    <connection from="J2N" to="N2J" fromLane="1" toLane="2" via=":N_0_0" dir="t" state="M"/>
    <connection from="J2S" to="S2J" fromLane="1" toLane="2" via=":S_0_0" dir="t" state="M"/>
    <connection from="J2W" to="W2J" fromLane="1" toLane="2" via=":W_0_0" dir="t" state="M"/>
    <connection from="N2J" to="J2W" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="O"/>
    <connection from="N2J" to="J2S" fromLane="0" toLane="0" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="O"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_1_1" tl="J" linkIndex="2" dir="s" state="O"/>
    <connection from="N2J" to="J2E" fromLane="2" toLane="1" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="S2J" to="J2E" fromLane="0" toLane="0" via=":J_8_0" tl="J" linkIndex="8" dir="r" state="O"/>
    <connection from="S2J" to="J2N" fromLane="0" toLane="0" via=":J_9_0" tl="J" linkIndex="9" dir="s" state="O"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_9_1" tl="J" linkIndex="10" dir="s" state="O"/>
    <connection from="S2J" to="J2W" fromLane="2" toLane="1" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="0" toLane="0" via=":J_12_0" tl="J" linkIndex="12" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="0" toLane="0" via=":J_13_0" tl="J" linkIndex="13" dir="s" state="o"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_13_1" tl="J" linkIndex="14" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="2" toLane="1" via=":J_15_0" tl="J" linkIndex="15" dir="l" state="o"/>

    <connection from=":E_0" to="E2J" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":J_0" to="J2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_3" to="J2E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_4" to="J2N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_5" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_5" to="J2W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_7" to="J2S" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_8" to="J2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_9" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_9" to="J2N" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_11" to="J2W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_12" to="J2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_13" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_13" to="J2E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J_15" to="J2N" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":N_0" to="N2J" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":S_0" to="S2J" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":W_0" to="W2J" fromLane="0" toLane="2" dir="t" state="M"/>

</net>
