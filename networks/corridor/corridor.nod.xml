<?xml version="1.0" encoding="UTF-8"?>
<!-- Corridor: a straight 250 m urban road along the x axis (y = 0 is the centre line between
     the directions). Eastbound edge "east" (4 lanes, right of the centre line: y < 0),
     westbound edge "west" (2 lanes, y > 0). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="W" x="0.00" y="0.00" type="dead_end"/>
    <node id="E" x="250.00" y="0.00" type="dead_end"/>
</nodes>
