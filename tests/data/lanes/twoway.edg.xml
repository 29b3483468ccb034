<?xml version="1.0" encoding="UTF-8"?>
<!-- one 3.5 m lane per direction: AB (eastbound, y = -1.75) and BA (westbound, y = +1.75) -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="AB" from="A" to="B" numLanes="1" speed="13.89" width="3.50" priority="1"/>
    <edge id="BA" from="B" to="A" numLanes="1" speed="13.89" width="3.50" priority="1"/>
</edges>
