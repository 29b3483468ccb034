<?xml version="1.0" encoding="UTF-8"?>
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="plaza" from="S" to="N" numLanes="1" speed="13.89" priority="1" spreadType="center">
        <lane index="0" width="50.00" speed="13.89"/>
    </edge>
</edges>
