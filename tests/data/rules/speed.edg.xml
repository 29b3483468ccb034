<?xml version="1.0" encoding="UTF-8"?>
<!-- two 3.5 m lanes per direction; 13.89 m/s on A-B, 8.33 m/s on B-C -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="fast" from="A" to="B" numLanes="2" speed="13.89" width="3.50" priority="1"/>
    <edge id="slow" from="B" to="C" numLanes="2" speed="8.33" width="3.50" priority="1"/>
    <edge id="slow_back" from="C" to="B" numLanes="2" speed="8.33" width="3.50" priority="1"/>
    <edge id="fast_back" from="B" to="A" numLanes="2" speed="13.89" width="3.50" priority="1"/>
</edges>
