<?xml version="1.0" encoding="UTF-8"?>
<!-- tls: a crossroads with a traffic light at C (0, 0); arms 150 m long. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="C" x="0.00" y="0.00" type="traffic_light"/>
    <node id="W" x="-150.00" y="0.00" type="dead_end"/>
    <node id="E" x="150.00" y="0.00" type="dead_end"/>
    <node id="N" x="0.00" y="150.00" type="dead_end"/>
    <node id="S" x="0.00" y="-150.00" type="dead_end"/>
</nodes>
