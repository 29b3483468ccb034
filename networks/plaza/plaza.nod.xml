<?xml version="1.0" encoding="UTF-8"?>
<!-- Plaza: an open 50 m x 50 m area (x in [0,50], y in [0,50]) for the paper's 10x10 raster
     experiments (5 m per cell). One south-to-north edge with a single 50 m wide lane. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="S" x="25.00" y="0.00" type="dead_end"/>
    <node id="N" x="25.00" y="50.00" type="dead_end"/>
</nodes>
