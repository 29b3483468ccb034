<?xml version="1.0" encoding="UTF-8"?>
<!-- drop: a two-lane street AB that narrows to one lane BC at the priority node B. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A" x="0.00" y="0.00" type="priority"/>
    <node id="B" x="200.00" y="0.00" type="priority"/>
    <node id="C" x="300.00" y="0.00" type="priority"/>
</nodes>
