<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T08:32:48.948158+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-nets/sumo_assets/arterial3/src/arterial3.nod.xml"/>
        <edge-files value="/work/wt-nets/sumo_assets/arterial3/src/arterial3.edg.xml"/>
        <connection-files value="/work/wt-nets/sumo_assets/arterial3/src/arterial3.con.xml"/>
        <tllogic-files value="/work/wt-nets/sumo_assets/arterial3/src/arterial3.tll.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-nets/sumo_assets/arterial3/arterial3.net.xml"/>
    </output>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="200.00,200.00" convBoundary="0.00,0.00,1000.00,400.00" origBoundary="-200.00,-200.00,800.00,200.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="5.01" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="5.01" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.26" length="14.34" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="495.20,210.40 494.85,207.95 493.80,206.20 492.05,205.15 489.60,204.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" shape="495.20,210.40 495.20,189.60"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="20.80" shape="498.40,210.40 498.40,189.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.26" length="5.01" shape="498.40,210.40 499.11,205.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="9.26" length="14.34" shape="499.11,205.44 499.15,205.15 501.40,201.40 505.15,199.15 510.40,198.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="510.40,204.80 507.95,205.15 506.20,206.20 505.15,207.95 504.80,210.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="20.80" shape="510.40,204.80 489.60,204.80"/>
        <lane id=":A2_5_1" index="1" speed="13.89" length="20.80" shape="510.40,201.60 489.60,201.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="9.26" length="5.01" shape="510.40,201.60 505.44,200.89"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="9.26" length="14.34" shape="505.44,200.89 505.15,200.85 501.40,198.60 499.15,194.85 498.40,189.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" shape="504.80,189.60 505.15,192.05 506.20,193.80 507.95,194.85 510.40,195.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="20.80" shape="504.80,189.60 504.80,210.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="20.80" shape="501.60,189.60 501.60,210.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="5.01" shape="501.60,189.60 500.89,194.56"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="9.26" length="14.34" shape="500.89,194.56 500.85,194.85 498.60,198.60 494.85,200.85 489.60,201.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="6.51" length="9.03" shape="489.60,195.20 492.05,194.85 493.80,193.80 494.85,192.05 495.20,189.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="20.80" shape="489.60,195.20 510.40,195.20"/>
        <lane id=":A2_13_1" index="1" speed="13.89" length="20.80" shape="489.60,198.40 510.40,198.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="9.26" length="5.01" shape="489.60,198.40 494.56,199.11"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="9.26" length="14.34" shape="494.56,199.11 494.85,199.15 498.60,201.40 500.85,205.15 501.60,210.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="795.20,210.40 794.85,207.95 793.80,206.20 792.05,205.15 789.60,204.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="20.80" shape="795.20,210.40 795.20,189.60"/>
        <lane id=":A3_1_1" index="1" speed="13.89" length="20.80" shape="798.40,210.40 798.40,189.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="9.26" length="5.01" shape="798.40,210.40 799.11,205.44"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="9.26" length="14.34" shape="799.11,205.44 799.15,205.15 801.40,201.40 805.15,199.15 810.40,198.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="6.51" length="9.03" shape="810.40,204.80 807.95,205.15 806.20,206.20 805.15,207.95 804.80,210.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="13.89" length="20.80" shape="810.40,204.80 789.60,204.80"/>
        <lane id=":A3_5_1" index="1" speed="13.89" length="20.80" shape="810.40,201.60 789.60,201.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="9.26" length="5.01" shape="810.40,201.60 805.44,200.89"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" speed="9.26" length="14.34" shape="805.44,200.89 805.15,200.85 801.40,198.60 799.15,194.85 798.40,189.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="6.51" length="9.03" shape="804.80,189.60 805.15,192.05 806.20,193.80 807.95,194.85 810.40,195.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="13.89" length="20.80" shape="804.80,189.60 804.80,210.40"/>
        <lane id=":A3_9_1" index="1" speed="13.89" length="20.80" shape="801.60,189.60 801.60,210.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="9.26" length="5.01" shape="801.60,189.60 800.89,194.56"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" speed="9.26" length="14.34" shape="800.89,194.56 800.85,194.85 798.60,198.60 794.85,200.85 789.60,201.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="6.51" length="9.03" shape="789.60,195.20 792.05,194.85 793.80,193.80 794.85,192.05 795.20,189.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="13.89" length="20.80" shape="789.60,195.20 810.40,195.20"/>
        <lane id=":A3_13_1" index="1" speed="13.89" length="20.80" shape="789.60,198.40 810.40,198.40"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="9.26" length="5.01" shape="789.60,198.40 794.56,199.11"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" speed="9.26" length="14.34" shape="794.56,199.11 794.85,199.15 798.60,201.40 800.85,205.15 801.60,210.40"/>
    </edge>
    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" speed="3.65" length="4.67" shape="1000.00,198.40 1001.20,199.20 1001.60,200.00 1001.20,200.80 1000.00,201.60"/>
    </edge>
    <edge id=":N1_0" function="internal">
        <lane id=":N1_0_0" index="0" speed="3.65" length="4.67" shape="201.60,400.00 200.80,401.20 200.00,401.60 199.20,401.20 198.40,400.00"/>
    </edge>
    <edge id=":N2_0" function="internal">
        <lane id=":N2_0_0" index="0" speed="3.65" length="4.67" shape="501.60,400.00 500.80,401.20 500.00,401.60 499.20,401.20 498.40,400.00"/>
    </edge>
    <edge id=":N3_0" function="internal">
        <lane id=":N3_0_0" index="0" speed="3.65" length="4.67" shape="801.60,400.00 800.80,401.20 800.00,401.60 799.20,401.20 798.40,400.00"/>
    </edge>
    <edge id=":S1_0" function="internal">
        <lane id=":S1_0_0" index="0" speed="3.65" length="4.67" shape="198.40,0.00 199.20,-1.20 200.00,-1.60 200.80,-1.20 201.60,0.00"/>
    </edge>
    <edge id=":S2_0" function="internal">
        <lane id=":S2_0_0" index="0" speed="3.65" length="4.67" shape="498.40,0.00 499.20,-1.20 500.00,-1.60 500.80,-1.20 501.60,0.00"/>
    </edge>
    <edge id=":S3_0" function="internal">
        <lane id=":S3_0_0" index="0" speed="3.65" length="4.67" shape="798.40,0.00 799.20,-1.20 800.00,-1.60 800.80,-1.20 801.60,0.00"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" speed="3.65" length="4.67" shape="0.00,201.60 -1.20,200.80 -1.60,200.00 -1.20,199.20 0.00,198.40"/>
    </edge>

    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="279.20" shape="210.40,195.20 489.60,195.20"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="279.20" shape="210.40,198.40 489.60,198.40"/>
    </edge>
    <edge id="A1N1" from="A1" to="N1" priority="-1">
        <lane id="A1N1_0" index="0" speed="13.89" length="189.60" shape="204.80,210.40 204.80,400.00"/>
        <lane id="A1N1_1" index="1" speed="13.89" length="189.60" shape="201.60,210.40 201.60,400.00"/>
    </edge>
    <edge id="A1S1" from="A1" to="S1" priority="-1">
        <lane id="A1S1_0" index="0" speed="13.89" length="189.60" shape="195.20,189.60 195.20,0.00"/>
        <lane id="A1S1_1" index="1" speed="13.89" length="189.60" shape="198.40,189.60 198.40,0.00"/>
    </edge>
    <edge id="A1W" from="A1" to="W" priority="-1">
        <lane id="A1W_0" index="0" speed="13.89" length="189.60" shape="189.60,204.80 0.00,204.80"/>
        <lane id="A1W_1" index="1" speed="13.89" length="189.60" shape="189.60,201.60 0.00,201.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="279.20" shape="489.60,204.80 210.40,204.80"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="279.20" shape="489.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="279.20" shape="510.40,195.20 789.60,195.20"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="279.20" shape="510.40,198.40 789.60,198.40"/>
    </edge>
    <edge id="A2N2" from="A2" to="N2" priority="-1">
        <lane id="A2N2_0" index="0" speed="13.89" length="189.60" shape="504.80,210.40 504.80,400.00"/>
        <lane id="A2N2_1" index="1" speed="13.89" length="189.60" shape="501.60,210.40 501.60,400.00"/>
    </edge>
    <edge id="A2S2" from="A2" to="S2" priority="-1">
        <lane id="A2S2_0" index="0" speed="13.89" length="189.60" shape="495.20,189.60 495.20,0.00"/>
        <lane id="A2S2_1" index="1" speed="13.89" length="189.60" shape="498.40,189.60 498.40,0.00"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="279.20" shape="789.60,204.80 510.40,204.80"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="279.20" shape="789.60,201.60 510.40,201.60"/>
    </edge>
    <edge id="A3E" from="A3" to="E" priority="-1">
        <lane id="A3E_0" index="0" speed="13.89" length="189.60" shape="810.40,195.20 1000.00,195.20"/>
        <lane id="A3E_1" index="1" speed="13.89" length="189.60" shape="810.40,198.40 1000.00,198.40"/>
    </edge>
    <edge id="A3N3" from="A3" to="N3" priority="-1">
        <lane id="A3N3_0" index="0" speed="13.89" length="189.60" shape="804.80,210.40 804.80,400.00"/>
        <lane id="A3N3_1" index="1" speed="13.89" length="189.60" shape="801.60,210.40 801.60,400.00"/>
    </edge>
    <edge id="A3S3" from="A3" to="S3" priority="-1">
        <lane id="A3S3_0" index="0" speed="13.89" length="189.60" shape="795.20,189.60 795.20,0.00"/>
        <lane id="A3S3_1" index="1" speed="13.89" length="189.60" shape="798.40,189.60 798.40,0.00"/>
    </edge>
    <edge id="EA3" from="E" to="A3" priority="-1">
        <lane id="EA3_0" index="0" speed="13.89" length="189.60" shape="1000.00,204.80 810.40,204.80"/>
        <lane id="EA3_1" index="1" speed="13.89" length="189.60" shape="1000.00,201.60 810.40,201.60"/>
    </edge>
    <edge id="N1A1" from="N1" to="A1" priority="-1">
        <lane id="N1A1_0" index="0" speed="13.89" length="189.60" shape="195.20,400.00 195.20,210.40"/>
        <lane id="N1A1_1" index="1" speed="13.89" length="189.60" shape="198.40,400.00 198.40,210.40"/>
    </edge>
    <edge id="N2A2" from="N2" to="A2" priority="-1">
        <lane id="N2A2_0" index="0" speed="13.89" length="189.60" shape="495.20,400.00 495.20,210.40"/>
        <lane id="N2A2_1" index="1" speed="13.89" length="189.60" shape="498.40,400.00 498.40,210.40"/>
    </edge>
    <edge id="N3A3" from="N3" to="A3" priority="-1">
        <lane id="N3A3_0" index="0" speed="13.89" length="189.60" shape="795.20,400.00 795.20,210.40"/>
        <lane id="N3A3_1" index="1" speed="13.89" length="189.60" shape="798.40,400.00 798.40,210.40"/>
    </edge>
    <edge id="S1A1" from="S1" to="A1" priority="-1">
        <lane id="S1A1_0" index="0" speed="13.89" length="189.60" shape="204.80,0.00 204.80,189.60"/>
        <lane id="S1A1_1" index="1" speed="13.89" length="189.60" shape="201.60,0.00 201.60,189.60"/>
    </edge>
    <edge id="S2A2" from="S2" to="A2" priority="-1">
        <lane id="S2A2_0" index="0" speed="13.89" length="189.60" shape="504.80,0.00 504.80,189.60"/>
        <lane id="S2A2_1" index="1" speed="13.89" length="189.60" shape="501.60,0.00 501.60,189.60"/>
    </edge>
    <edge id="S3A3" from="S3" to="A3" priority="-1">
        <lane id="S3A3_0" index="0" speed="13.89" length="189.60" shape="804.80,0.00 804.80,189.60"/>
        <lane id="S3A3_1" index="1" speed="13.89" length="189.60" shape="801.60,0.00 801.60,189.60"/>
    </edge>
    <edge id="WA1" from="W" to="A1" priority="-1">
        <lane id="WA1_0" index="0" speed="13.89" length="189.60" shape="0.00,195.20 189.60,195.20"/>
        <lane id="WA1_1" index="1" speed="13.89" length="189.60" shape="0.00,198.40 189.60,198.40"/>
    </edge>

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

    <junction id="A1" type="traffic_light" x="200.00" y="200.00" incLanes="N1A1_0 N1A1_1 A2A1_0 A2A1_1 S1A1_0 S1A1_1 WA1_0 WA1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="500.00" y="200.00" incLanes="N2A2_0 N2A2_1 A3A2_0 A3A2_1 S2A2_0 S2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_17_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_18_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_19_0" shape="493.60,210.40 506.40,210.40 506.84,208.18 507.40,207.40 508.18,206.84 509.18,206.51 510.40,206.40 510.40,193.60 508.18,193.16 507.40,192.60 506.84,191.82 506.51,190.82 506.40,189.60 493.60,189.60 493.16,191.82 492.60,192.60 491.82,193.16 490.82,193.49 489.60,193.60 489.60,206.40 491.82,206.84 492.60,207.40 493.16,208.18 493.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A3" type="traffic_light" x="800.00" y="200.00" incLanes="N3A3_0 N3A3_1 EA3_0 EA3_1 S3A3_0 S3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_16_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_17_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_18_0 :A3_12_0 :A3_13_0 :A3_13_1 :A3_19_0" shape="793.60,210.40 806.40,210.40 806.84,208.18 807.40,207.40 808.18,206.84 809.18,206.51 810.40,206.40 810.40,193.60 808.18,193.16 807.40,192.60 806.84,191.82 806.51,190.82 806.40,189.60 793.60,189.60 793.16,191.82 792.60,192.60 791.82,193.16 790.82,193.49 789.60,193.60 789.60,206.40 791.82,206.84 792.60,207.40 793.16,208.18 793.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E" type="priority" x="1000.00" y="200.00" incLanes="A3E_0 A3E_1" intLanes=":E_0_0" shape="1000.00,200.00 1000.00,193.60 1000.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="N1" type="priority" x="200.00" y="400.00" incLanes="A1N1_0 A1N1_1" intLanes=":N1_0_0" shape="200.00,400.00 206.40,400.00 200.00,400.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="N2" type="priority" x="500.00" y="400.00" incLanes="A2N2_0 A2N2_1" intLanes=":N2_0_0" shape="500.00,400.00 506.40,400.00 500.00,400.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="N3" type="priority" x="800.00" y="400.00" incLanes="A3N3_0 A3N3_1" intLanes=":N3_0_0" shape="800.00,400.00 806.40,400.00 800.00,400.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S1" type="priority" x="200.00" y="0.00" incLanes="A1S1_0 A1S1_1" intLanes=":S1_0_0" shape="200.00,0.00 193.60,0.00 200.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S2" type="priority" x="500.00" y="0.00" incLanes="A2S2_0 A2S2_1" intLanes=":S2_0_0" shape="500.00,0.00 493.60,0.00 500.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S3" type="priority" x="800.00" y="0.00" incLanes="A3S3_0 A3S3_1" intLanes=":S3_0_0" shape="800.00,0.00 793.60,0.00 800.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="0.00" y="200.00" incLanes="A1W_0 A1W_1" intLanes=":W_0_0" shape="0.00,200.00 0.00,206.40 0.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":A1_16_0" type="internal" x="199.11" y="205.44" incLanes=":A1_3_0 S1A1_0 S1A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="205.44" y="200.89" incLanes=":A1_7_0 WA1_0 WA1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="200.89" y="194.56" incLanes=":A1_11_0 N1A1_0 N1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="194.56" y="199.11" incLanes=":A1_15_0 A2A1_0 A2A1_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":A2_16_0" type="internal" x="499.11" y="205.44" incLanes=":A2_3_0 S2A2_0 S2A2_1" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="505.44" y="200.89" incLanes=":A2_7_0 A1A2_0 A1A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1"/>
    <junction id=":A2_18_0" type="internal" x="500.89" y="194.56" incLanes=":A2_11_0 N2A2_0 N2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_19_0" type="internal" x="494.56" y="199.11" incLanes=":A2_15_0 A3A2_0 A3A2_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0"/>
    <junction id=":A3_16_0" type="internal" x="799.11" y="205.44" incLanes=":A3_3_0 S3A3_0 S3A3_1" intLanes=":A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_17_0" type="internal" x="805.44" y="200.89" incLanes=":A3_7_0 A2A3_0 A2A3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_9_0 :A3_9_1 :A3_11_0 :A3_12_0 :A3_13_0 :A3_13_1"/>
    <junction id=":A3_18_0" type="internal" x="800.89" y="194.56" incLanes=":A3_11_0 N3A3_0 N3A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_5_0 :A3_5_1 :A3_7_0 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_19_0" type="internal" x="794.56" y="199.11" incLanes=":A3_15_0 EA3_0 EA3_1" intLanes=":A3_1_0 :A3_1_1 :A3_3_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_9_0 :A3_9_1 :A3_11_0"/>

    <connection from="A1A2" to="A2S2" fromLane="0" toLane="0" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_13_1" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="A1A2" to="A2N2" fromLane="1" toLane="1" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="A1N1" to="N1A1" fromLane="1" toLane="1" via=":N1_0_0" dir="t" state="M"/>
    <connection from="A1S1" to="S1A1" fromLane="1" toLane="1" via=":S1_0_0" dir="t" state="M"/>
    <connection from="A1W" to="WA1" fromLane="1" toLane="1" via=":W_0_0" dir="t" state="M"/>
    <connection from="A2A1" to="A1N1" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="A2A1" to="A1W" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="A2A1" to="A1W" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="A2A1" to="A1S1" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="A2A3" to="A3S3" fromLane="0" toLane="0" via=":A3_12_0" tl="A3" linkIndex="12" dir="r" state="o"/>
    <connection from="A2A3" to="A3E" fromLane="0" toLane="0" via=":A3_13_0" tl="A3" linkIndex="13" dir="s" state="o"/>
    <connection from="A2A3" to="A3E" fromLane="1" toLane="1" via=":A3_13_1" tl="A3" linkIndex="14" dir="s" state="o"/>
    <connection from="A2A3" to="A3N3" fromLane="1" toLane="1" via=":A3_15_0" tl="A3" linkIndex="15" dir="l" state="o"/>
    <connection from="A2N2" to="N2A2" fromLane="1" toLane="1" via=":N2_0_0" dir="t" state="M"/>
    <connection from="A2S2" to="S2A2" fromLane="1" toLane="1" via=":S2_0_0" dir="t" state="M"/>
    <connection from="A3A2" to="A2N2" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="A3A2" to="A2S2" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="A3E" to="EA3" fromLane="1" toLane="1" via=":E_0_0" dir="t" state="M"/>
    <connection from="A3N3" to="N3A3" fromLane="1" toLane="1" via=":N3_0_0" dir="t" state="M"/>
    <connection from="A3S3" to="S3A3" fromLane="1" toLane="1" via=":S3_0_0" dir="t" state="M"/>
    <connection from="EA3" to="A3N3" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="EA3" to="A3A2" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="o"/>
    <connection from="EA3" to="A3A2" fromLane="1" toLane="1" via=":A3_5_1" tl="A3" linkIndex="6" dir="s" state="o"/>
    <connection from="EA3" to="A3S3" fromLane="1" toLane="1" via=":A3_7_0" tl="A3" linkIndex="7" dir="l" state="o"/>
    <connection from="N1A1" to="A1W" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="N1A1" to="A1S1" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="N1A1" to="A1S1" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="N1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="N2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="N2A2" to="A2S2" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="N2A2" to="A2S2" fromLane="1" toLane="1" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="O"/>
    <connection from="N2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="N3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="N3A3" to="A3S3" fromLane="0" toLane="0" via=":A3_1_0" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="N3A3" to="A3S3" fromLane="1" toLane="1" via=":A3_1_1" tl="A3" linkIndex="2" dir="s" state="O"/>
    <connection from="N3A3" to="A3E" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="S1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="S1A1" to="A1N1" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="S1A1" to="A1N1" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="S1A1" to="A1W" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="S2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="O"/>
    <connection from="S2A2" to="A2N2" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="O"/>
    <connection from="S2A2" to="A2N2" fromLane="1" toLane="1" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="O"/>
    <connection from="S2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="S3A3" to="A3E" fromLane="0" toLane="0" via=":A3_8_0" tl="A3" linkIndex="8" dir="r" state="O"/>
    <connection from="S3A3" to="A3N3" fromLane="0" toLane="0" via=":A3_9_0" tl="A3" linkIndex="9" dir="s" state="O"/>
    <connection from="S3A3" to="A3N3" fromLane="1" toLane="1" via=":A3_9_1" tl="A3" linkIndex="10" dir="s" state="O"/>
    <connection from="S3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_11_0" tl="A3" linkIndex="11" dir="l" state="o"/>
    <connection from="WA1" to="A1S1" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="WA1" to="A1A2" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="WA1" to="A1A2" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="WA1" to="A1N1" fromLane="1" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>

    <connection from=":A1_0" to="A1W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1S1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1W" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1S1" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1S1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1N1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1W" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1N1" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1N1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2S2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2S2" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_8" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2N2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="1" via=":A2_18_0" dir="l" state="m"/>
    <connection from=":A2_18" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_13" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2N2" fromLane="0" toLane="1" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3S3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3E" fromLane="0" toLane="1" via=":A3_16_0" dir="l" state="m"/>
    <connection from=":A3_16" to="A3E" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_4" to="A3N3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_7" to="A3S3" fromLane="0" toLane="1" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3S3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_8" to="A3E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_9" to="A3N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_9" to="A3N3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_11" to="A3A2" fromLane="0" toLane="1" via=":A3_18_0" dir="l" state="m"/>
    <connection from=":A3_18" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_12" to="A3S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_13" to="A3E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_13" to="A3E" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_15" to="A3N3" fromLane="0" toLane="1" via=":A3_19_0" dir="l" state="m"/>
    <connection from=":A3_19" to="A3N3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E_0" to="EA3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":N1_0" to="N1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":N2_0" to="N2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":N3_0" to="N3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":S1_0" to="S1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":S2_0" to="S2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":S3_0" to="S3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":W_0" to="WA1" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
