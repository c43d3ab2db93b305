<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T08:32:49.020073+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-nets/sumo_assets/grid2x2/src/grid2x2.nod.xml"/>
        <edge-files value="/work/wt-nets/sumo_assets/grid2x2/src/grid2x2.edg.xml"/>
        <connection-files value="/work/wt-nets/sumo_assets/grid2x2/src/grid2x2.con.xml"/>
        <tllogic-files value="/work/wt-nets/sumo_assets/grid2x2/src/grid2x2.tll.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-nets/sumo_assets/grid2x2/grid2x2.net.xml"/>
    </output>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="200.00,500.00" convBoundary="0.00,0.00,700.00,700.00" origBoundary="-200.00,-500.00,500.00,200.00" projParameter="!"/>

    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="3.65" length="4.67" shape="700.00,498.40 701.20,499.20 701.60,500.00 701.20,500.80 700.00,501.60"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="3.65" length="4.67" shape="700.00,198.40 701.20,199.20 701.60,200.00 701.20,200.80 700.00,201.60"/>
    </edge>
    <edge id=":G11_0" function="internal">
        <lane id=":G11_0_0" index="0" speed="6.51" length="9.03" shape="195.20,510.40 194.85,507.95 193.80,506.20 192.05,505.15 189.60,504.80"/>
    </edge>
    <edge id=":G11_1" function="internal">
        <lane id=":G11_1_0" index="0" speed="13.89" length="20.80" shape="195.20,510.40 195.20,489.60"/>
        <lane id=":G11_1_1" index="1" speed="13.89" length="20.80" shape="198.40,510.40 198.40,489.60"/>
    </edge>
    <edge id=":G11_3" function="internal">
        <lane id=":G11_3_0" index="0" speed="9.26" length="5.01" shape="198.40,510.40 199.11,505.44"/>
    </edge>
    <edge id=":G11_16" function="internal">
        <lane id=":G11_16_0" index="0" speed="9.26" length="14.34" shape="199.11,505.44 199.15,505.15 201.40,501.40 205.15,499.15 210.40,498.40"/>
    </edge>
    <edge id=":G11_4" function="internal">
        <lane id=":G11_4_0" index="0" speed="6.51" length="9.03" shape="210.40,504.80 207.95,505.15 206.20,506.20 205.15,507.95 204.80,510.40"/>
    </edge>
    <edge id=":G11_5" function="internal">
        <lane id=":G11_5_0" index="0" speed="13.89" length="20.80" shape="210.40,504.80 189.60,504.80"/>
        <lane id=":G11_5_1" index="1" speed="13.89" length="20.80" shape="210.40,501.60 189.60,501.60"/>
    </edge>
    <edge id=":G11_7" function="internal">
        <lane id=":G11_7_0" index="0" speed="9.26" length="5.01" shape="210.40,501.60 205.44,500.89"/>
    </edge>
    <edge id=":G11_17" function="internal">
        <lane id=":G11_17_0" index="0" speed="9.26" length="14.34" shape="205.44,500.89 205.15,500.85 201.40,498.60 199.15,494.85 198.40,489.60"/>
    </edge>
    <edge id=":G11_8" function="internal">
        <lane id=":G11_8_0" index="0" speed="6.51" length="9.03" shape="204.80,489.60 205.15,492.05 206.20,493.80 207.95,494.85 210.40,495.20"/>
    </edge>
    <edge id=":G11_9" function="internal">
        <lane id=":G11_9_0" index="0" speed="13.89" length="20.80" shape="204.80,489.60 204.80,510.40"/>
        <lane id=":G11_9_1" index="1" speed="13.89" length="20.80" shape="201.60,489.60 201.60,510.40"/>
    </edge>
    <edge id=":G11_11" function="internal">
        <lane id=":G11_11_0" index="0" speed="9.26" length="5.01" shape="201.60,489.60 200.89,494.56"/>
    </edge>
    <edge id=":G11_18" function="internal">
        <lane id=":G11_18_0" index="0" speed="9.26" length="14.34" shape="200.89,494.56 200.85,494.85 198.60,498.60 194.85,500.85 189.60,501.60"/>
    </edge>
    <edge id=":G11_12" function="internal">
        <lane id=":G11_12_0" index="0" speed="6.51" length="9.03" shape="189.60,495.20 192.05,494.85 193.80,493.80 194.85,492.05 195.20,489.60"/>
    </edge>
    <edge id=":G11_13" function="internal">
        <lane id=":G11_13_0" index="0" speed="13.89" length="20.80" shape="189.60,495.20 210.40,495.20"/>
        <lane id=":G11_13_1" index="1" speed="13.89" length="20.80" shape="189.60,498.40 210.40,498.40"/>
    </edge>
    <edge id=":G11_15" function="internal">
        <lane id=":G11_15_0" index="0" speed="9.26" length="5.01" shape="189.60,498.40 194.56,499.11"/>
    </edge>
    <edge id=":G11_19" function="internal">
        <lane id=":G11_19_0" index="0" speed="9.26" length="14.34" shape="194.56,499.11 194.85,499.15 198.60,501.40 200.85,505.15 201.60,510.40"/>
    </edge>
    <edge id=":G12_0" function="internal">
        <lane id=":G12_0_0" index="0" speed="6.51" length="9.03" shape="495.20,510.40 494.85,507.95 493.80,506.20 492.05,505.15 489.60,504.80"/>
    </edge>
    <edge id=":G12_1" function="internal">
        <lane id=":G12_1_0" index="0" speed="13.89" length="20.80" shape="495.20,510.40 495.20,489.60"/>
        <lane id=":G12_1_1" index="1" speed="13.89" length="20.80" shape="498.40,510.40 498.40,489.60"/>
    </edge>
    <edge id=":G12_3" function="internal">
        <lane id=":G12_3_0" index="0" speed="9.26" length="5.01" shape="498.40,510.40 499.11,505.44"/>
    </edge>
    <edge id=":G12_16" function="internal">
        <lane id=":G12_16_0" index="0" speed="9.26" length="14.34" shape="499.11,505.44 499.15,505.15 501.40,501.40 505.15,499.15 510.40,498.40"/>
    </edge>
    <edge id=":G12_4" function="internal">
        <lane id=":G12_4_0" index="0" speed="6.51" length="9.03" shape="510.40,504.80 507.95,505.15 506.20,506.20 505.15,507.95 504.80,510.40"/>
    </edge>
    <edge id=":G12_5" function="internal">
        <lane id=":G12_5_0" index="0" speed="13.89" length="20.80" shape="510.40,504.80 489.60,504.80"/>
        <lane id=":G12_5_1" index="1" speed="13.89" length="20.80" shape="510.40,501.60 489.60,501.60"/>
    </edge>
    <edge id=":G12_7" function="internal">
        <lane id=":G12_7_0" index="0" speed="9.26" length="5.01" shape="510.40,501.60 505.44,500.89"/>
    </edge>
    <edge id=":G12_17" function="internal">
        <lane id=":G12_17_0" index="0" speed="9.26" length="14.34" shape="505.44,500.89 505.15,500.85 501.40,498.60 499.15,494.85 498.40,489.60"/>
    </edge>
    <edge id=":G12_8" function="internal">
        <lane id=":G12_8_0" index="0" speed="6.51" length="9.03" shape="504.80,489.60 505.15,492.05 506.20,493.80 507.95,494.85 510.40,495.20"/>
    </edge>
    <edge id=":G12_9" function="internal">
        <lane id=":G12_9_0" index="0" speed="13.89" length="20.80" shape="504.80,489.60 504.80,510.40"/>
        <lane id=":G12_9_1" index="1" speed="13.89" length="20.80" shape="501.60,489.60 501.60,510.40"/>
    </edge>
    <edge id=":G12_11" function="internal">
        <lane id=":G12_11_0" index="0" speed="9.26" length="5.01" shape="501.60,489.60 500.89,494.56"/>
    </edge>
    <edge id=":G12_18" function="internal">
        <lane id=":G12_18_0" index="0" speed="9.26" length="14.34" shape="500.89,494.56 500.85,494.85 498.60,498.60 494.85,500.85 489.60,501.60"/>
    </edge>
    <edge id=":G12_12" function="internal">
        <lane id=":G12_12_0" index="0" speed="6.51" length="9.03" shape="489.60,495.20 492.05,494.85 493.80,493.80 494.85,492.05 495.20,489.60"/>
    </edge>
    <edge id=":G12_13" function="internal">
        <lane id=":G12_13_0" index="0" speed="13.89" length="20.80" shape="489.60,495.20 510.40,495.20"/>
        <lane id=":G12_13_1" index="1" speed="13.89" length="20.80" shape="489.60,498.40 510.40,498.40"/>
    </edge>
    <edge id=":G12_15" function="internal">
        <lane id=":G12_15_0" index="0" speed="9.26" length="5.01" shape="489.60,498.40 494.56,499.11"/>
    </edge>
    <edge id=":G12_19" function="internal">
        <lane id=":G12_19_0" index="0" speed="9.26" length="14.34" shape="494.56,499.11 494.85,499.15 498.60,501.40 500.85,505.15 501.60,510.40"/>
    </edge>
    <edge id=":G21_0" function="internal">
        <lane id=":G21_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":G21_1" function="internal">
        <lane id=":G21_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":G21_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":G21_3" function="internal">
        <lane id=":G21_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":G21_16" function="internal">
        <lane id=":G21_16_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":G21_4" function="internal">
        <lane id=":G21_4_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":G21_5" function="internal">
        <lane id=":G21_5_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":G21_5_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":G21_7" function="internal">
        <lane id=":G21_7_0" index="0" speed="9.26" length="5.01" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":G21_17" function="internal">
        <lane id=":G21_17_0" index="0" speed="9.26" length="14.34" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":G21_8" function="internal">
        <lane id=":G21_8_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":G21_9" function="internal">
        <lane id=":G21_9_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":G21_9_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":G21_11" function="internal">
        <lane id=":G21_11_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":G21_18" function="internal">
        <lane id=":G21_18_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":G21_12" function="internal">
        <lane id=":G21_12_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":G21_13" function="internal">
        <lane id=":G21_13_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":G21_13_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":G21_15" function="internal">
        <lane id=":G21_15_0" index="0" speed="9.26" length="5.01" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":G21_19" function="internal">
        <lane id=":G21_19_0" index="0" speed="9.26" length="14.34" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":G22_0" function="internal">
        <lane id=":G22_0_0" index="0" speed="6.51" length="9.03" shape="495.20,210.40 494.85,207.95 493.80,206.20 492.05,205.15 489.60,204.80"/>
    </edge>
    <edge id=":G22_1" function="internal">
        <lane id=":G22_1_0" index="0" speed="13.89" length="20.80" shape="495.20,210.40 495.20,189.60"/>
        <lane id=":G22_1_1" index="1" speed="13.89" length="20.80" shape="498.40,210.40 498.40,189.60"/>
    </edge>
    <edge id=":G22_3" function="internal">
        <lane id=":G22_3_0" index="0" speed="9.26" length="5.01" shape="498.40,210.40 499.11,205.44"/>
    </edge>
    <edge id=":G22_16" function="internal">
        <lane id=":G22_16_0" index="0" speed="9.26" length="14.34" shape="499.11,205.44 499.15,205.15 501.40,201.40 505.15,199.15 510.40,198.40"/>
    </edge>
    <edge id=":G22_4" function="internal">
        <lane id=":G22_4_0" index="0" speed="6.51" length="9.03" shape="510.40,204.80 507.95,205.15 506.20,206.20 505.15,207.95 504.80,210.40"/>
    </edge>
    <edge id=":G22_5" function="internal">
        <lane id=":G22_5_0" index="0" speed="13.89" length="20.80" shape="510.40,204.80 489.60,204.80"/>
        <lane id=":G22_5_1" index="1" speed="13.89" length="20.80" shape="510.40,201.60 489.60,201.60"/>
    </edge>
    <edge id=":G22_7" function="internal">
        <lane id=":G22_7_0" index="0" speed="9.26" length="5.01" shape="510.40,201.60 505.44,200.89"/>
    </edge>
    <edge id=":G22_17" function="internal">
        <lane id=":G22_17_0" index="0" speed="9.26" length="14.34" shape="505.44,200.89 505.15,200.85 501.40,198.60 499.15,194.85 498.40,189.60"/>
    </edge>
    <edge id=":G22_8" function="internal">
        <lane id=":G22_8_0" index="0" speed="6.51" length="9.03" shape="504.80,189.60 505.15,192.05 506.20,193.80 507.95,194.85 510.40,195.20"/>
    </edge>
    <edge id=":G22_9" function="internal">
        <lane id=":G22_9_0" index="0" speed="13.89" length="20.80" shape="504.80,189.60 504.80,210.40"/>
        <lane id=":G22_9_1" index="1" speed="13.89" length="20.80" shape="501.60,189.60 501.60,210.40"/>
    </edge>
    <edge id=":G22_11" function="internal">
        <lane id=":G22_11_0" index="0" speed="9.26" length="5.01" shape="501.60,189.60 500.89,194.56"/>
    </edge>
    <edge id=":G22_18" function="internal">
        <lane id=":G22_18_0" index="0" speed="9.26" length="14.34" shape="500.89,194.56 500.85,194.85 498.60,198.60 494.85,200.85 489.60,201.60"/>
    </edge>
    <edge id=":G22_12" function="internal">
        <lane id=":G22_12_0" index="0" speed="6.51" length="9.03" shape="489.60,195.20 492.05,194.85 493.80,193.80 494.85,192.05 495.20,189.60"/>
    </edge>
    <edge id=":G22_13" function="internal">
        <lane id=":G22_13_0" index="0" speed="13.89" length="20.80" shape="489.60,195.20 510.40,195.20"/>
        <lane id=":G22_13_1" index="1" speed="13.89" length="20.80" shape="489.60,198.40 510.40,198.40"/>
    </edge>
    <edge id=":G22_15" function="internal">
        <lane id=":G22_15_0" index="0" speed="9.26" length="5.01" shape="489.60,198.40 494.56,199.11"/>
    </edge>
    <edge id=":G22_19" function="internal">
        <lane id=":G22_19_0" index="0" speed="9.26" length="14.34" shape="494.56,199.11 494.85,199.15 498.60,201.40 500.85,205.15 501.60,210.40"/>
    </edge>
    <edge id=":N1_0" function="internal">
        <lane id=":N1_0_0" index="0" speed="3.65" length="4.67" shape="201.60,700.00 200.80,701.20 200.00,701.60 199.20,701.20 198.40,700.00"/>
    </edge>
    <edge id=":N2_0" function="internal">
        <lane id=":N2_0_0" index="0" speed="3.65" length="4.67" shape="501.60,700.00 500.80,701.20 500.00,701.60 499.20,701.20 498.40,700.00"/>
    </edge>
    <edge id=":S1_0" function="internal">
        <lane id=":S1_0_0" index="0" speed="3.65" length="4.67" shape="198.40,0.00 199.20,-1.20 200.00,-1.60 200.80,-1.20 201.60,0.00"/>
    </edge>
    <edge id=":S2_0" function="internal">
        <lane id=":S2_0_0" index="0" speed="3.65" length="4.67" shape="498.40,0.00 499.20,-1.20 500.00,-1.60 500.80,-1.20 501.60,0.00"/>
    </edge>
    <edge id=":W1_0" function="internal">
        <lane id=":W1_0_0" index="0" speed="3.65" length="4.67" shape="0.00,501.60 -1.20,500.80 -1.60,500.00 -1.20,499.20 0.00,498.40"/>
    </edge>
    <edge id=":W2_0" function="internal">
        <lane id=":W2_0_0" index="0" speed="3.65" length="4.67" shape="0.00,201.60 -1.20,200.80 -1.60,200.00 -1.20,199.20 0.00,198.40"/>
    </edge>

    <edge id="E1G12" from="E1" to="G12" priority="-1">
        <lane id="E1G12_0" index="0" speed="13.89" length="189.60" shape="700.00,504.80 510.40,504.80"/>
        <lane id="E1G12_1" index="1" speed="13.89" length="189.60" shape="700.00,501.60 510.40,501.60"/>
    </edge>
    <edge id="E2G22" from="E2" to="G22" priority="-1">
        <lane id="E2G22_0" index="0" speed="13.89" length="189.60" shape="700.00,204.80 510.40,204.80"/>
        <lane id="E2G22_1" index="1" speed="13.89" length="189.60" shape="700.00,201.60 510.40,201.60"/>
    </edge>
    <edge id="G11G12" from="G11" to="G12" priority="-1">
        <lane id="G11G12_0" index="0" speed="13.89" length="279.20" shape="210.40,495.20 489.60,495.20"/>
        <lane id="G11G12_1" index="1" speed="13.89" length="279.20" shape="210.40,498.40 489.60,498.40"/>
    </edge>
    <edge id="G11G21" from="G11" to="G21" priority="-1">
        <lane id="G11G21_0" index="0" speed="13.89" length="279.20" shape="195.20,489.60 195.20,210.40"/>
        <lane id="G11G21_1" index="1" speed="13.89" length="279.20" shape="198.40,489.60 198.40,210.40"/>
    </edge>
    <edge id="G11N1" from="G11" to="N1" priority="-1">
        <lane id="G11N1_0" index="0" speed="13.89" length="189.60" shape="204.80,510.40 204.80,700.00"/>
        <lane id="G11N1_1" index="1" speed="13.89" length="189.60" shape="201.60,510.40 201.60,700.00"/>
    </edge>
    <edge id="G11W1" from="G11" to="W1" priority="-1">
        <lane id="G11W1_0" index="0" speed="13.89" length="189.60" shape="189.60,504.80 0.00,504.80"/>
        <lane id="G11W1_1" index="1" speed="13.89" length="189.60" shape="189.60,501.60 0.00,501.60"/>
    </edge>
    <edge id="G12E1" from="G12" to="E1" priority="-1">
        <lane id="G12E1_0" index="0" speed="13.89" length="189.60" shape="510.40,495.20 700.00,495.20"/>
        <lane id="G12E1_1" index="1" speed="13.89" length="189.60" shape="510.40,498.40 700.00,498.40"/>
    </edge>
    <edge id="G12G11" from="G12" to="G11" priority="-1">
        <lane id="G12G11_0" index="0" speed="13.89" length="279.20" shape="489.60,504.80 210.40,504.80"/>
        <lane id="G12G11_1" index="1" speed="13.89" length="279.20" shape="489.60,501.60 210.40,501.60"/>
    </edge>
    <edge id="G12G22" from="G12" to="G22" priority="-1">
        <lane id="G12G22_0" index="0" speed="13.89" length="279.20" shape="495.20,489.60 495.20,210.40"/>
        <lane id="G12G22_1" index="1" speed="13.89" length="279.20" shape="498.40,489.60 498.40,210.40"/>
    </edge>
    <edge id="G12N2" from="G12" to="N2" priority="-1">
        <lane id="G12N2_0" index="0" speed="13.89" length="189.60" shape="504.80,510.40 504.80,700.00"/>
        <lane id="G12N2_1" index="1" speed="13.89" length="189.60" shape="501.60,510.40 501.60,700.00"/>
    </edge>
    <edge id="G21G11" from="G21" to="G11" priority="-1">
        <lane id="G21G11_0" index="0" speed="13.89" length="279.20" shape="204.80,210.40 204.80,489.60"/>
        <lane id="G21G11_1" index="1" speed="13.89" length="279.20" shape="201.60,210.40 201.60,489.60"/>
    </edge>
    <edge id="G21G22" from="G21" to="G22" priority="-1">
        <lane id="G21G22_0" index="0" speed="13.89" length="279.20" shape="210.40,195.20 489.60,195.20"/>
        <lane id="G21G22_1" index="1" speed="13.89" length="279.20" shape="210.40,198.40 489.60,198.40"/>
    </edge>
    <edge id="G21S1" from="G21" to="S1" priority="-1">
        <lane id="G21S1_0" index="0" speed="13.89" length="189.60" shape="195.20,189.60 195.20,0.00"/>
        <lane id="G21S1_1" index="1" speed="13.89" length="189.60" shape="198.40,189.60 198.40,0.00"/>
    </edge>
    <edge id="G21W2" from="G21" to="W2" priority="-1">
        <lane id="G21W2_0" index="0" speed="13.89" length="189.60" shape="189.60,204.80 0.00,204.80"/>
        <lane id="G21W2_1" index="1" speed="13.89" length="189.60" shape="189.60,201.60 0.00,201.60"/>
    </edge>
    <edge id="G22E2" from="G22" to="E2" priority="-1">
        <lane id="G22E2_0" index="0" speed="13.89" length="189.60" shape="510.40,195.20 700.00,195.20"/>
        <lane id="G22E2_1" index="1" speed="13.89" length="189.60" shape="510.40,198.40 700.00,198.40"/>
    </edge>
    <edge id="G22G12" from="G22" to="G12" priority="-1">
        <lane id="G22G12_0" index="0" speed="13.89" length="279.20" shape="504.80,210.40 504.80,489.60"/>
        <lane id="G22G12_1" index="1" speed="13.89" length="279.20" shape="501.60,210.40 501.60,489.60"/>
    </edge>
    <edge id="G22G21" from="G22" to="G21" priority="-1">
        <lane id="G22G21_0" index="0" speed="13.89" length="279.20" shape="489.60,204.80 210.40,204.80"/>
        <lane id="G22G21_1" index="1" speed="13.89" length="279.20" shape="489.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="G22S2" from="G22" to="S2" priority="-1">
        <lane id="G22S2_0" index="0" speed="13.89" length="189.60" shape="495.20,189.60 495.20,0.00"/>
        <lane id="G22S2_1" index="1" speed="13.89" length="189.60" shape="498.40,189.60 498.40,0.00"/>
    </edge>
    <edge id="N1G11" from="N1" to="G11" priority="-1">
        <lane id="N1G11_0" index="0" speed="13.89" length="189.60" shape="195.20,700.00 195.20,510.40"/>
        <lane id="N1G11_1" index="1" speed="13.89" length="189.60" shape="198.40,700.00 198.40,510.40"/>
    </edge>
    <edge id="N2G12" from="N2" to="G12" priority="-1">
        <lane id="N2G12_0" index="0" speed="13.89" length="189.60" shape="495.20,700.00 495.20,510.40"/>
        <lane id="N2G12_1" index="1" speed="13.89" length="189.60" shape="498.40,700.00 498.40,510.40"/>
    </edge>
    <edge id="S1G21" from="S1" to="G21" priority="-1">
        <lane id="S1G21_0" index="0" speed="13.89" length="189.60" shape="204.80,0.00 204.80,189.60"/>
        <lane id="S1G21_1" index="1" speed="13.89" length="189.60" shape="201.60,0.00 201.60,189.60"/>
    </edge>
    <edge id="S2G22" from="S2" to="G22" priority="-1">
        <lane id="S2G22_0" index="0" speed="13.89" length="189.60" shape="504.80,0.00 504.80,189.60"/>
        <lane id="S2G22_1" index="1" speed="13.89" length="189.60" shape="501.60,0.00 501.60,189.60"/>
    </edge>
    <edge id="W1G11" from="W1" to="G11" priority="-1">
        <lane id="W1G11_0" index="0" speed="13.89" length="189.60" shape="0.00,495.20 189.60,495.20"/>
        <lane id="W1G11_1" index="1" speed="13.89" length="189.60" shape="0.00,498.40 189.60,498.40"/>
    </edge>
    <edge id="W2G21" from="W2" to="G21" priority="-1">
        <lane id="W2G21_0" index="0" speed="13.89" length="189.60" shape="0.00,195.20 189.60,195.20"/>
        <lane id="W2G21_1" index="1" speed="13.89" length="189.60" shape="0.00,198.40 189.60,198.40"/>
    </edge>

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

    <junction id="E1" type="priority" x="700.00" y="500.00" incLanes="G12E1_0 G12E1_1" intLanes=":E1_0_0" shape="700.00,500.00 700.00,493.60 700.00,500.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="700.00" y="200.00" incLanes="G22E2_0 G22E2_1" intLanes=":E2_0_0" shape="700.00,200.00 700.00,193.60 700.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="G11" type="traffic_light" x="200.00" y="500.00" incLanes="N1G11_0 N1G11_1 G12G11_0 G12G11_1 G21G11_0 G21G11_1 W1G11_0 W1G11_1" intLanes=":G11_0_0 :G11_1_0 :G11_1_1 :G11_16_0 :G11_4_0 :G11_5_0 :G11_5_1 :G11_17_0 :G11_8_0 :G11_9_0 :G11_9_1 :G11_18_0 :G11_12_0 :G11_13_0 :G11_13_1 :G11_19_0" shape="193.60,510.40 206.40,510.40 206.84,508.18 207.40,507.40 208.18,506.84 209.18,506.51 210.40,506.40 210.40,493.60 208.18,493.16 207.40,492.60 206.84,491.82 206.51,490.82 206.40,489.60 193.60,489.60 193.16,491.82 192.60,492.60 191.82,493.16 190.82,493.49 189.60,493.60 189.60,506.40 191.82,506.84 192.60,507.40 193.16,508.18 193.49,509.18">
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
    <junction id="G12" type="traffic_light" x="500.00" y="500.00" incLanes="N2G12_0 N2G12_1 E1G12_0 E1G12_1 G22G12_0 G22G12_1 G11G12_0 G11G12_1" intLanes=":G12_0_0 :G12_1_0 :G12_1_1 :G12_16_0 :G12_4_0 :G12_5_0 :G12_5_1 :G12_17_0 :G12_8_0 :G12_9_0 :G12_9_1 :G12_18_0 :G12_12_0 :G12_13_0 :G12_13_1 :G12_19_0" shape="493.60,510.40 506.40,510.40 506.84,508.18 507.40,507.40 508.18,506.84 509.18,506.51 510.40,506.40 510.40,493.60 508.18,493.16 507.40,492.60 506.84,491.82 506.51,490.82 506.40,489.60 493.60,489.60 493.16,491.82 492.60,492.60 491.82,493.16 490.82,493.49 489.60,493.60 489.60,506.40 491.82,506.84 492.60,507.40 493.16,508.18 493.49,509.18">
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
    <junction id="G21" type="traffic_light" x="200.00" y="200.00" incLanes="G11G21_0 G11G21_1 G22G21_0 G22G21_1 S1G21_0 S1G21_1 W2G21_0 W2G21_1" intLanes=":G21_0_0 :G21_1_0 :G21_1_1 :G21_16_0 :G21_4_0 :G21_5_0 :G21_5_1 :G21_17_0 :G21_8_0 :G21_9_0 :G21_9_1 :G21_18_0 :G21_12_0 :G21_13_0 :G21_13_1 :G21_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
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
    <junction id="G22" type="traffic_light" x="500.00" y="200.00" incLanes="G12G22_0 G12G22_1 E2G22_0 E2G22_1 S2G22_0 S2G22_1 G21G22_0 G21G22_1" intLanes=":G22_0_0 :G22_1_0 :G22_1_1 :G22_16_0 :G22_4_0 :G22_5_0 :G22_5_1 :G22_17_0 :G22_8_0 :G22_9_0 :G22_9_1 :G22_18_0 :G22_12_0 :G22_13_0 :G22_13_1 :G22_19_0" shape="493.60,210.40 506.40,210.40 506.84,208.18 507.40,207.40 508.18,206.84 509.18,206.51 510.40,206.40 510.40,193.60 508.18,193.16 507.40,192.60 506.84,191.82 506.51,190.82 506.40,189.60 493.60,189.60 493.16,191.82 492.60,192.60 491.82,193.16 490.82,193.49 489.60,193.60 489.60,206.40 491.82,206.84 492.60,207.40 493.16,208.18 493.49,209.18">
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
    <junction id="N1" type="priority" x="200.00" y="700.00" incLanes="G11N1_0 G11N1_1" intLanes=":N1_0_0" shape="200.00,700.00 206.40,700.00 200.00,700.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="N2" type="priority" x="500.00" y="700.00" incLanes="G12N2_0 G12N2_1" intLanes=":N2_0_0" shape="500.00,700.00 506.40,700.00 500.00,700.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S1" type="priority" x="200.00" y="0.00" incLanes="G21S1_0 G21S1_1" intLanes=":S1_0_0" shape="200.00,0.00 193.60,0.00 200.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S2" type="priority" x="500.00" y="0.00" incLanes="G22S2_0 G22S2_1" intLanes=":S2_0_0" shape="500.00,0.00 493.60,0.00 500.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W1" type="priority" x="0.00" y="500.00" incLanes="G11W1_0 G11W1_1" intLanes=":W1_0_0" shape="0.00,500.00 0.00,506.40 0.00,500.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W2" type="priority" x="0.00" y="200.00" incLanes="G21W2_0 G21W2_1" intLanes=":W2_0_0" shape="0.00,200.00 0.00,206.40 0.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":G11_16_0" type="internal" x="199.11" y="505.44" incLanes=":G11_3_0 G21G11_0 G21G11_1" intLanes=":G11_5_0 :G11_5_1 :G11_7_0 :G11_8_0 :G11_9_0 :G11_9_1 :G11_13_0 :G11_13_1 :G11_15_0"/>
    <junction id=":G11_17_0" type="internal" x="205.44" y="500.89" incLanes=":G11_7_0 W1G11_0 W1G11_1" intLanes=":G11_1_0 :G11_1_1 :G11_3_0 :G11_9_0 :G11_9_1 :G11_11_0 :G11_12_0 :G11_13_0 :G11_13_1"/>
    <junction id=":G11_18_0" type="internal" x="200.89" y="494.56" incLanes=":G11_11_0 N1G11_0 N1G11_1" intLanes=":G11_0_0 :G11_1_0 :G11_1_1 :G11_5_0 :G11_5_1 :G11_7_0 :G11_13_0 :G11_13_1 :G11_15_0"/>
    <junction id=":G11_19_0" type="internal" x="194.56" y="499.11" incLanes=":G11_15_0 G12G11_0 G12G11_1" intLanes=":G11_1_0 :G11_1_1 :G11_3_0 :G11_4_0 :G11_5_0 :G11_5_1 :G11_9_0 :G11_9_1 :G11_11_0"/>
    <junction id=":G12_16_0" type="internal" x="499.11" y="505.44" incLanes=":G12_3_0 G22G12_0 G22G12_1" intLanes=":G12_5_0 :G12_5_1 :G12_7_0 :G12_8_0 :G12_9_0 :G12_9_1 :G12_13_0 :G12_13_1 :G12_15_0"/>
    <junction id=":G12_17_0" type="internal" x="505.44" y="500.89" incLanes=":G12_7_0 G11G12_0 G11G12_1" intLanes=":G12_1_0 :G12_1_1 :G12_3_0 :G12_9_0 :G12_9_1 :G12_11_0 :G12_12_0 :G12_13_0 :G12_13_1"/>
    <junction id=":G12_18_0" type="internal" x="500.89" y="494.56" incLanes=":G12_11_0 N2G12_0 N2G12_1" intLanes=":G12_0_0 :G12_1_0 :G12_1_1 :G12_5_0 :G12_5_1 :G12_7_0 :G12_13_0 :G12_13_1 :G12_15_0"/>
    <junction id=":G12_19_0" type="internal" x="494.56" y="499.11" incLanes=":G12_15_0 E1G12_0 E1G12_1" intLanes=":G12_1_0 :G12_1_1 :G12_3_0 :G12_4_0 :G12_5_0 :G12_5_1 :G12_9_0 :G12_9_1 :G12_11_0"/>
    <junction id=":G21_16_0" type="internal" x="199.11" y="205.44" incLanes=":G21_3_0 S1G21_0 S1G21_1" intLanes=":G21_5_0 :G21_5_1 :G21_7_0 :G21_8_0 :G21_9_0 :G21_9_1 :G21_13_0 :G21_13_1 :G21_15_0"/>
    <junction id=":G21_17_0" type="internal" x="205.44" y="200.89" incLanes=":G21_7_0 W2G21_0 W2G21_1" intLanes=":G21_1_0 :G21_1_1 :G21_3_0 :G21_9_0 :G21_9_1 :G21_11_0 :G21_12_0 :G21_13_0 :G21_13_1"/>
    <junction id=":G21_18_0" type="internal" x="200.89" y="194.56" incLanes=":G21_11_0 G11G21_0 G11G21_1" intLanes=":G21_0_0 :G21_1_0 :G21_1_1 :G21_5_0 :G21_5_1 :G21_7_0 :G21_13_0 :G21_13_1 :G21_15_0"/>
    <junction id=":G21_19_0" type="internal" x="194.56" y="199.11" incLanes=":G21_15_0 G22G21_0 G22G21_1" intLanes=":G21_1_0 :G21_1_1 :G21_3_0 :G21_4_0 :G21_5_0 :G21_5_1 :G21_9_0 :G21_9_1 :G21_11_0"/>
    <junction id=":G22_16_0" type="internal" x="499.11" y="205.44" incLanes=":G22_3_0 S2G22_0 S2G22_1" intLanes=":G22_5_0 :G22_5_1 :G22_7_0 :G22_8_0 :G22_9_0 :G22_9_1 :G22_13_0 :G22_13_1 :G22_15_0"/>
    <junction id=":G22_17_0" type="internal" x="505.44" y="200.89" incLanes=":G22_7_0 G21G22_0 G21G22_1" intLanes=":G22_1_0 :G22_1_1 :G22_3_0 :G22_9_0 :G22_9_1 :G22_11_0 :G22_12_0 :G22_13_0 :G22_13_1"/>
    <junction id=":G22_18_0" type="internal" x="500.89" y="194.56" incLanes=":G22_11_0 G12G22_0 G12G22_1" intLanes=":G22_0_0 :G22_1_0 :G22_1_1 :G22_5_0 :G22_5_1 :G22_7_0 :G22_13_0 :G22_13_1 :G22_15_0"/>
    <junction id=":G22_19_0" type="internal" x="494.56" y="199.11" incLanes=":G22_15_0 E2G22_0 E2G22_1" intLanes=":G22_1_0 :G22_1_1 :G22_3_0 :G22_4_0 :G22_5_0 :G22_5_1 :G22_9_0 :G22_9_1 :G22_11_0"/>

    <connection from="E1G12" to="G12N2" fromLane="0" toLane="0" via=":G12_4_0" tl="G12" linkIndex="4" dir="r" state="o"/>
    <connection from="E1G12" to="G12G11" fromLane="0" toLane="0" via=":G12_5_0" tl="G12" linkIndex="5" dir="s" state="o"/>
    <connection from="E1G12" to="G12G11" fromLane="1" toLane="1" via=":G12_5_1" tl="G12" linkIndex="6" dir="s" state="o"/>
    <connection from="E1G12" to="G12G22" fromLane="1" toLane="1" via=":G12_7_0" tl="G12" linkIndex="7" dir="l" state="o"/>
    <connection from="E2G22" to="G22G12" fromLane="0" toLane="0" via=":G22_4_0" tl="G22" linkIndex="4" dir="r" state="o"/>
    <connection from="E2G22" to="G22G21" fromLane="0" toLane="0" via=":G22_5_0" tl="G22" linkIndex="5" dir="s" state="o"/>
    <connection from="E2G22" to="G22G21" fromLane="1" toLane="1" via=":G22_5_1" tl="G22" linkIndex="6" dir="s" state="o"/>
    <connection from="E2G22" to="G22S2" fromLane="1" toLane="1" via=":G22_7_0" tl="G22" linkIndex="7" dir="l" state="o"/>
    <connection from="G11G12" to="G12G22" fromLane="0" toLane="0" via=":G12_12_0" tl="G12" linkIndex="12" dir="r" state="o"/>
    <connection from="G11G12" to="G12E1" fromLane="0" toLane="0" via=":G12_13_0" tl="G12" linkIndex="13" dir="s" state="o"/>
    <connection from="G11G12" to="G12E1" fromLane="1" toLane="1" via=":G12_13_1" tl="G12" linkIndex="14" dir="s" state="o"/>
    <connection from="G11G12" to="G12N2" fromLane="1" toLane="1" via=":G12_15_0" tl="G12" linkIndex="15" dir="l" state="o"/>
    <connection from="G11G21" to="G21W2" fromLane="0" toLane="0" via=":G21_0_0" tl="G21" linkIndex="0" dir="r" state="O"/>
    <connection from="G11G21" to="G21S1" fromLane="0" toLane="0" via=":G21_1_0" tl="G21" linkIndex="1" dir="s" state="O"/>
    <connection from="G11G21" to="G21S1" fromLane="1" toLane="1" via=":G21_1_1" tl="G21" linkIndex="2" dir="s" state="O"/>
    <connection from="G11G21" to="G21G22" fromLane="1" toLane="1" via=":G21_3_0" tl="G21" linkIndex="3" dir="l" state="o"/>
    <connection from="G11N1" to="N1G11" fromLane="1" toLane="1" via=":N1_0_0" dir="t" state="M"/>
    <connection from="G11W1" to="W1G11" fromLane="1" toLane="1" via=":W1_0_0" dir="t" state="M"/>
    <connection from="G12E1" to="E1G12" fromLane="1" toLane="1" via=":E1_0_0" dir="t" state="M"/>
    <connection from="G12G11" to="G11N1" fromLane="0" toLane="0" via=":G11_4_0" tl="G11" linkIndex="4" dir="r" state="o"/>
    <connection from="G12G11" to="G11W1" fromLane="0" toLane="0" via=":G11_5_0" tl="G11" linkIndex="5" dir="s" state="o"/>
    <connection from="G12G11" to="G11W1" fromLane="1" toLane="1" via=":G11_5_1" tl="G11" linkIndex="6" dir="s" state="o"/>
    <connection from="G12G11" to="G11G21" fromLane="1" toLane="1" via=":G11_7_0" tl="G11" linkIndex="7" dir="l" state="o"/>
    <connection from="G12G22" to="G22G21" fromLane="0" toLane="0" via=":G22_0_0" tl="G22" linkIndex="0" dir="r" state="O"/>
    <connection from="G12G22" to="G22S2" fromLane="0" toLane="0" via=":G22_1_0" tl="G22" linkIndex="1" dir="s" state="O"/>
    <connection from="G12G22" to="G22S2" fromLane="1" toLane="1" via=":G22_1_1" tl="G22" linkIndex="2" dir="s" state="O"/>
    <connection from="G12G22" to="G22E2" fromLane="1" toLane="1" via=":G22_3_0" tl="G22" linkIndex="3" dir="l" state="o"/>
    <connection from="G12N2" to="N2G12" fromLane="1" toLane="1" via=":N2_0_0" dir="t" state="M"/>
    <connection from="G21G11" to="G11G12" fromLane="0" toLane="0" via=":G11_8_0" tl="G11" linkIndex="8" dir="r" state="O"/>
    <connection from="G21G11" to="G11N1" fromLane="0" toLane="0" via=":G11_9_0" tl="G11" linkIndex="9" dir="s" state="O"/>
    <connection from="G21G11" to="G11N1" fromLane="1" toLane="1" via=":G11_9_1" tl="G11" linkIndex="10" dir="s" state="O"/>
    <connection from="G21G11" to="G11W1" fromLane="1" toLane="1" via=":G11_11_0" tl="G11" linkIndex="11" dir="l" state="o"/>
    <connection from="G21G22" to="G22S2" fromLane="0" toLane="0" via=":G22_12_0" tl="G22" linkIndex="12" dir="r" state="o"/>
    <connection from="G21G22" to="G22E2" fromLane="0" toLane="0" via=":G22_13_0" tl="G22" linkIndex="13" dir="s" state="o"/>
    <connection from="G21G22" to="G22E2" fromLane="1" toLane="1" via=":G22_13_1" tl="G22" linkIndex="14" dir="s" state="o"/>
    <connection from="G21G22" to="G22G12" fromLane="1" toLane="1" via=":G22_15_0" tl="G22" linkIndex="15" dir="l" state="o"/>
    <connection from="G21S1" to="S1G21" fromLane="1" toLane="1" via=":S1_0_0" dir="t" state="M"/>
    <connection from="G21W2" to="W2G21" fromLane="1" toLane="1" via=":W2_0_0" dir="t" state="M"/>
    <connection from="G22E2" to="E2G22" fromLane="1" toLane="1" via=":E2_0_0" dir="t" state="M"/>
    <connection from="G22G12" to="G12E1" fromLane="0" toLane="0" via=":G12_8_0" tl="G12" linkIndex="8" dir="r" state="O"/>
    <connection from="G22G12" to="G12N2" fromLane="0" toLane="0" via=":G12_9_0" tl="G12" linkIndex="9" dir="s" state="O"/>
    <connection from="G22G12" to="G12N2" fromLane="1" toLane="1" via=":G12_9_1" tl="G12" linkIndex="10" dir="s" state="O"/>
    <connection from="G22G12" to="G12G11" fromLane="1" toLane="1" via=":G12_11_0" tl="G12" linkIndex="11" dir="l" state="o"/>
    <connection from="G22G21" to="G21G11" fromLane="0" toLane="0" via=":G21_4_0" tl="G21" linkIndex="4" dir="r" state="o"/>
    <connection from="G22G21" to="G21W2" fromLane="0" toLane="0" via=":G21_5_0" tl="G21" linkIndex="5" dir="s" state="o"/>
    <connection from="G22G21" to="G21W2" fromLane="1" toLane="1" via=":G21_5_1" tl="G21" linkIndex="6" dir="s" state="o"/>
    <connection from="G22G21" to="G21S1" fromLane="1" toLane="1" via=":G21_7_0" tl="G21" linkIndex="7" dir="l" state="o"/>
    <connection from="G22S2" to="S2G22" fromLane="1" toLane="1" via=":S2_0_0" dir="t" state="M"/>
    <connection from="N1G11" to="G11W1" fromLane="0" toLane="0" via=":G11_0_0" tl="G11" linkIndex="0" dir="r" state="O"/>
    <connection from="N1G11" to="G11G21" fromLane="0" toLane="0" via=":G11_1_0" tl="G11" linkIndex="1" dir="s" state="O"/>
    <connection from="N1G11" to="G11G21" fromLane="1" toLane="1" via=":G11_1_1" tl="G11" linkIndex="2" dir="s" state="O"/>
    <connection from="N1G11" to="G11G12" fromLane="1" toLane="1" via=":G11_3_0" tl="G11" linkIndex="3" dir="l" state="o"/>
    <connection from="N2G12" to="G12G11" fromLane="0" toLane="0" via=":G12_0_0" tl="G12" linkIndex="0" dir="r" state="O"/>
    <connection from="N2G12" to="G12G22" fromLane="0" toLane="0" via=":G12_1_0" tl="G12" linkIndex="1" dir="s" state="O"/>
    <connection from="N2G12" to="G12G22" fromLane="1" toLane="1" via=":G12_1_1" tl="G12" linkIndex="2" dir="s" state="O"/>
    <connection from="N2G12" to="G12E1" fromLane="1" toLane="1" via=":G12_3_0" tl="G12" linkIndex="3" dir="l" state="o"/>
    <connection from="S1G21" to="G21G22" fromLane="0" toLane="0" via=":G21_8_0" tl="G21" linkIndex="8" dir="r" state="O"/>
    <connection from="S1G21" to="G21G11" fromLane="0" toLane="0" via=":G21_9_0" tl="G21" linkIndex="9" dir="s" state="O"/>
    <connection from="S1G21" to="G21G11" fromLane="1" toLane="1" via=":G21_9_1" tl="G21" linkIndex="10" dir="s" state="O"/>
    <connection from="S1G21" to="G21W2" fromLane="1" toLane="1" via=":G21_11_0" tl="G21" linkIndex="11" dir="l" state="o"/>
    <connection from="S2G22" to="G22E2" fromLane="0" toLane="0" via=":G22_8_0" tl="G22" linkIndex="8" dir="r" state="O"/>
    <connection from="S2G22" to="G22G12" fromLane="0" toLane="0" via=":G22_9_0" tl="G22" linkIndex="9" dir="s" state="O"/>
    <connection from="S2G22" to="G22G12" fromLane="1" toLane="1" via=":G22_9_1" tl="G22" linkIndex="10" dir="s" state="O"/>
    <connection from="S2G22" to="G22G21" fromLane="1" toLane="1" via=":G22_11_0" tl="G22" linkIndex="11" dir="l" state="o"/>
    <connection from="W1G11" to="G11G21" fromLane="0" toLane="0" via=":G11_12_0" tl="G11" linkIndex="12" dir="r" state="o"/>
    <connection from="W1G11" to="G11G12" fromLane="0" toLane="0" via=":G11_13_0" tl="G11" linkIndex="13" dir="s" state="o"/>
    <connection from="W1G11" to="G11G12" fromLane="1" toLane="1" via=":G11_13_1" tl="G11" linkIndex="14" dir="s" state="o"/>
    <connection from="W1G11" to="G11N1" fromLane="1" toLane="1" via=":G11_15_0" tl="G11" linkIndex="15" dir="l" state="o"/>
    <connection from="W2G21" to="G21S1" fromLane="0" toLane="0" via=":G21_12_0" tl="G21" linkIndex="12" dir="r" state="o"/>
    <connection from="W2G21" to="G21G22" fromLane="0" toLane="0" via=":G21_13_0" tl="G21" linkIndex="13" dir="s" state="o"/>
    <connection from="W2G21" to="G21G22" fromLane="1" toLane="1" via=":G21_13_1" tl="G21" linkIndex="14" dir="s" state="o"/>
    <connection from="W2G21" to="G21G11" fromLane="1" toLane="1" via=":G21_15_0" tl="G21" linkIndex="15" dir="l" state="o"/>

    <connection from=":E1_0" to="E1G12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_0" to="E2G22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":G11_0" to="G11W1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G11_1" to="G11G21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G11_1" to="G11G21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G11_3" to="G11G12" fromLane="0" toLane="1" via=":G11_16_0" dir="l" state="m"/>
    <connection from=":G11_16" to="G11G12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G11_4" to="G11N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G11_5" to="G11W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G11_5" to="G11W1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G11_7" to="G11G21" fromLane="0" toLane="1" via=":G11_17_0" dir="l" state="m"/>
    <connection from=":G11_17" to="G11G21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G11_8" to="G11G12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G11_9" to="G11N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G11_9" to="G11N1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G11_11" to="G11W1" fromLane="0" toLane="1" via=":G11_18_0" dir="l" state="m"/>
    <connection from=":G11_18" to="G11W1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G11_12" to="G11G21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G11_13" to="G11G12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G11_13" to="G11G12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G11_15" to="G11N1" fromLane="0" toLane="1" via=":G11_19_0" dir="l" state="m"/>
    <connection from=":G11_19" to="G11N1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G12_0" to="G12G11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G12_1" to="G12G22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G12_1" to="G12G22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G12_3" to="G12E1" fromLane="0" toLane="1" via=":G12_16_0" dir="l" state="m"/>
    <connection from=":G12_16" to="G12E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G12_4" to="G12N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G12_5" to="G12G11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G12_5" to="G12G11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G12_7" to="G12G22" fromLane="0" toLane="1" via=":G12_17_0" dir="l" state="m"/>
    <connection from=":G12_17" to="G12G22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G12_8" to="G12E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G12_9" to="G12N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G12_9" to="G12N2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G12_11" to="G12G11" fromLane="0" toLane="1" via=":G12_18_0" dir="l" state="m"/>
    <connection from=":G12_18" to="G12G11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G12_12" to="G12G22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G12_13" to="G12E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G12_13" to="G12E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G12_15" to="G12N2" fromLane="0" toLane="1" via=":G12_19_0" dir="l" state="m"/>
    <connection from=":G12_19" to="G12N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G21_0" to="G21W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G21_1" to="G21S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G21_1" to="G21S1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G21_3" to="G21G22" fromLane="0" toLane="1" via=":G21_16_0" dir="l" state="m"/>
    <connection from=":G21_16" to="G21G22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G21_4" to="G21G11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G21_5" to="G21W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G21_5" to="G21W2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G21_7" to="G21S1" fromLane="0" toLane="1" via=":G21_17_0" dir="l" state="m"/>
    <connection from=":G21_17" to="G21S1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G21_8" to="G21G22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G21_9" to="G21G11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G21_9" to="G21G11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G21_11" to="G21W2" fromLane="0" toLane="1" via=":G21_18_0" dir="l" state="m"/>
    <connection from=":G21_18" to="G21W2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G21_12" to="G21S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G21_13" to="G21G22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G21_13" to="G21G22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G21_15" to="G21G11" fromLane="0" toLane="1" via=":G21_19_0" dir="l" state="m"/>
    <connection from=":G21_19" to="G21G11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G22_0" to="G22G21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G22_1" to="G22S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G22_1" to="G22S2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G22_3" to="G22E2" fromLane="0" toLane="1" via=":G22_16_0" dir="l" state="m"/>
    <connection from=":G22_16" to="G22E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G22_4" to="G22G12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G22_5" to="G22G21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G22_5" to="G22G21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G22_7" to="G22S2" fromLane="0" toLane="1" via=":G22_17_0" dir="l" state="m"/>
    <connection from=":G22_17" to="G22S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G22_8" to="G22E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G22_9" to="G22G12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G22_9" to="G22G12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G22_11" to="G22G21" fromLane="0" toLane="1" via=":G22_18_0" dir="l" state="m"/>
    <connection from=":G22_18" to="G22G21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":G22_12" to="G22S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":G22_13" to="G22E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G22_13" to="G22E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":G22_15" to="G22G12" fromLane="0" toLane="1" via=":G22_19_0" dir="l" state="m"/>
    <connection from=":G22_19" to="G22G12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":N1_0" to="N1G11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":N2_0" to="N2G12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":S1_0" to="S1G21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":S2_0" to="S2G22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":W1_0" to="W1G11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":W2_0" to="W2G21" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
