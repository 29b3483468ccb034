<?xml version="1.0" encoding="UTF-8"?>
<!-- Grid: 3x3 junctions A0..C2 (column A,B,C = x 0,100,200; row 0,1,2 = y 0,100,200),
     100 m blocks, 2 lanes of 3.5 m per direction, 13.89 m/s. Generated once with netgenerate
     (grid, 3 junctions per side, 100 m, 2 lanes, priority junctions, no turnarounds; the exact
     command is in ../README.md), exported as plain XML with netconvert; the centre junction B1
     was then set to traffic_light by hand. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A0" x="0.00" y="0.00" type="priority"/>
    <node id="A1" x="0.00" y="100.00" type="priority"/>
    <node id="A2" x="0.00" y="200.00" type="priority"/>
    <node id="B0" x="100.00" y="0.00" type="priority"/>
    <node id="B1" x="100.00" y="100.00" type="traffic_light"/>
    <node id="B2" x="100.00" y="200.00" type="priority"/>
    <node id="C0" x="200.00" y="0.00" type="priority"/>
    <node id="C1" x="200.00" y="100.00" type="priority"/>
    <node id="C2" x="200.00" y="200.00" type="priority"/>
</nodes>
