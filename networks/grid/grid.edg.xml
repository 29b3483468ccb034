<?xml version="1.0" encoding="UTF-8"?>
<!-- Edge id XY runs from junction X to junction Y (e.g. A0B0: (0,0) -> (100,0)). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="A0A1" from="A0" to="A1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="A0B0" from="A0" to="B0" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="A1A0" from="A1" to="A0" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="A1A2" from="A1" to="A2" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="A1B1" from="A1" to="B1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="A2A1" from="A2" to="A1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="A2B2" from="A2" to="B2" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B0A0" from="B0" to="A0" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B0B1" from="B0" to="B1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B0C0" from="B0" to="C0" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B1A1" from="B1" to="A1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B1B0" from="B1" to="B0" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B1B2" from="B1" to="B2" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B1C1" from="B1" to="C1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B2A2" from="B2" to="A2" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B2B1" from="B2" to="B1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="B2C2" from="B2" to="C2" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="C0B0" from="C0" to="B0" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="C0C1" from="C0" to="C1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="C1B1" from="C1" to="B1" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="C1C0" from="C1" to="C0" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="C1C2" from="C1" to="C2" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="C2B2" from="C2" to="B2" numLanes="2" speed="13.89" width="3.50"/>
    <edge id="C2C1" from="C2" to="C1" numLanes="2" speed="13.89" width="3.50"/>
</edges>
