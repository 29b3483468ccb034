<?xml version="1.0" encoding="UTF-8"?>
<!-- speed: a straight street along the x axis, fast (13.89 m/s) from A to B, slow (8.33 m/s) from B to C. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A" x="0.00" y="0.00" type="dead_end"/>
    <node id="B" x="150.00" y="0.00" type="priority"/>
    <node id="C" x="300.00" y="0.00" type="dead_end"/>
</nodes>
