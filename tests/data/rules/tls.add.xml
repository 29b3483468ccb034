<?xml version="1.0" encoding="UTF-8"?>
<!-- A fixed program for the light at C: north-south green for 12 s (so west-east, the ego's
     direction, is red), 3 s yellow, then west-east green. Link indices: W2C->C2S 12,
     W2C->C2E 13 (lane 0) and 14 (lane 1), W2C->C2N 15; N2C 0-3, E2C 4-7, S2C 8-11. -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <tlLogic id="C" type="static" programID="fixed" offset="0">
        <phase duration="12" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="100" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
</additional>
