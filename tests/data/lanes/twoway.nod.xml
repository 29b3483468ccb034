<?xml version="1.0" encoding="UTF-8"?>
<!-- twoway: a straight two-way street along the x axis, one 3.5 m lane per direction. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A" x="0.00" y="0.00" type="dead_end"/>
    <node id="B" x="200.00" y="0.00" type="dead_end"/>
</nodes>
