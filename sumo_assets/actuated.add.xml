<?xml version="1.0" encoding="UTF-8"?>
<!-- SUMO's own gap-based actuated control of the same two phases, as a reference controller:
     each green lasts 5-50 s and is extended while vehicles keep arriving at the detectors that SUMO
     places on the incoming lanes (gap 3 s); the yellow is 2 s, as for the agent.
     Used by make_env(tls_program="actuated"). -->
<additional>
    <tlLogic id="C" type="actuated" programID="actuated" offset="0">
        <param key="max-gap" value="3.0"/>
        <param key="detector-gap" value="2.0"/>
        <param key="passing-time" value="2.0"/>
        <phase duration="30" minDur="5" maxDur="50" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="yyyyrrrryyyyrrrr"/>
        <phase duration="30" minDur="5" maxDur="50" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrryyyyrrrryyyy"/>
    </tlLogic>
</additional>
