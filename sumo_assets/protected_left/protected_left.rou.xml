<?xml version="1.0" encoding="UTF-8"?>
<!-- The morning peak at the protected-left junction, 7:00-8:00 (25200-28800 s of the day), as a city
     model would hand it over: vehicle types of its own with a vClass and no mass (SUMO gives each vClass
     its default mass), <flow> elements per movement and a few <trip>s. -->
<routes>
    <vType id="commuter" vClass="passenger"/>
    <vType id="delivery" vClass="truck" length="9.0"/>
    <vType id="citybus" vClass="bus"/>
    <flow id="Ns" type="commuter" from="N2J" to="J2S" begin="25200" end="28800" vehsPerHour="396" departLane="best" departSpeed="max"/>
    <flow id="Nr" type="commuter" from="N2J" to="J2W" begin="25200" end="28800" vehsPerHour="108" departLane="best" departSpeed="max"/>
    <flow id="Nl" type="commuter" from="N2J" to="J2E" begin="25200" end="28800" vehsPerHour="132" departLane="best" departSpeed="max"/>
    <flow id="Ns_truck" type="delivery" from="N2J" to="J2S" begin="25200" end="28800" probability="0.008" departLane="best" departSpeed="max"/>
    <flow id="Es" type="commuter" from="E2J" to="J2W" begin="25200" end="28800" vehsPerHour="264" departLane="best" departSpeed="max"/>
    <flow id="Er" type="commuter" from="E2J" to="J2N" begin="25200" end="28800" vehsPerHour="72" departLane="best" departSpeed="max"/>
    <flow id="El" type="commuter" from="E2J" to="J2S" begin="25200" end="28800" vehsPerHour="88" departLane="best" departSpeed="max"/>
    <flow id="Es_truck" type="delivery" from="E2J" to="J2W" begin="25200" end="28800" probability="0.008" departLane="best" departSpeed="max"/>
    <flow id="Ss" type="commuter" from="S2J" to="J2N" begin="25200" end="28800" vehsPerHour="330" departLane="best" departSpeed="max"/>
    <flow id="Sr" type="commuter" from="S2J" to="J2E" begin="25200" end="28800" vehsPerHour="90" departLane="best" departSpeed="max"/>
    <flow id="Sl" type="commuter" from="S2J" to="J2W" begin="25200" end="28800" vehsPerHour="110" departLane="best" departSpeed="max"/>
    <flow id="Ss_truck" type="delivery" from="S2J" to="J2N" begin="25200" end="28800" probability="0.008" departLane="best" departSpeed="max"/>
    <flow id="Ws" type="commuter" from="W2J" to="J2E" begin="25200" end="28800" vehsPerHour="297" departLane="best" departSpeed="max"/>
    <flow id="Wr" type="commuter" from="W2J" to="J2S" begin="25200" end="28800" vehsPerHour="81" departLane="best" departSpeed="max"/>
    <flow id="Wl" type="commuter" from="W2J" to="J2N" begin="25200" end="28800" vehsPerHour="99" departLane="best" departSpeed="max"/>
    <flow id="Ws_truck" type="delivery" from="W2J" to="J2E" begin="25200" end="28800" probability="0.008" departLane="best" departSpeed="max"/>
    <flow id="Ns_bus" type="citybus" from="N2J" to="J2S" begin="25260" end="28800" period="600" departLane="best"/>
    <flow id="Es_bus" type="citybus" from="E2J" to="J2W" begin="25500" end="28800" number="6" departLane="best"/>
    <trip id="t0" type="delivery" depart="25230.0" from="W2J" to="J2N" departLane="best"/>
    <trip id="t1" type="delivery" depart="25845.5" from="W2J" to="J2N" departLane="best"/>
    <trip id="t2" type="delivery" depart="26410.0" from="W2J" to="J2N" departLane="best"/>
    <trip id="t3" type="delivery" depart="27995.0" from="W2J" to="J2N" departLane="best"/>
</routes>
