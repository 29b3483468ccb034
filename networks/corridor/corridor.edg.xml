<?xml version="1.0" encoding="UTF-8"?>
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- eastbound: lane 0 (outermost, y=-12.25) ... lane 3 (next to the centre line, y=-1.75) -->
    <edge id="east" from="W" to="E" numLanes="4" speed="13.89" width="3.50" priority="1"/>
    <!-- westbound: lane 0 (outermost, y=+5.25), lane 1 (next to the centre line, y=+1.75) -->
    <edge id="west" from="E" to="W" numLanes="2" speed="13.89" width="3.50" priority="1"/>
</edges>
