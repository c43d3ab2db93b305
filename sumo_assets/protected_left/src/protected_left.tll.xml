<?xml version="1.0" encoding="UTF-8"?>
<!-- Four greens: North-South through and right, North-South left (protected), then the same East-West.
     Link indices 0-3 come from N2J, 4-7 from E2J, 8-11 from S2J, 12-15 from W2J (right, through, through, left).
     Each change shows the program's own 3 s yellow; an all-red second closes each axis. -->
<tlLogics>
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
</tlLogics>
