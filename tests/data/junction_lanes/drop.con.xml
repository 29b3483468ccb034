<?xml version="1.0" encoding="UTF-8"?>
<!-- only the right lane AB_0 leads on to BC: AB_1 ends at B -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="AB" to="BC" fromLane="0" toLane="0"/>
</connections>
