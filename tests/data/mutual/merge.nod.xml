<?xml version="1.0" encoding="UTF-8"?>
<!-- merge: a straight one-way street of two 3.2 m lanes from A (0, 0) to B (200, 0). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A" x="0.00" y="0.00" type="priority"/>
    <node id="B" x="200.00" y="0.00" type="priority"/>
</nodes>
