<?xml version="1.0" encoding="UTF-8"?>
<!-- paper_5_fast: paper Table 3 start/target on the 10x10 raster (5 m cells), 5 one-cell blocks, initial speed 50 km/h -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <route id="r_ego" edges="plaza"/>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="0" departPos="4.75" departSpeed="13.89">
        <param key="start" value="12.50,2.50,51.04"/>
        <param key="goal" value="32.50,47.50"/>
    </vehicle>
</routes>
