<?xml version="1.0" encoding="UTF-8"?>
<!-- twoway: the ego drives east on AB; a car stands in its lane (stopped at 100 m) for the whole run. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0"/>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <vehicle id="parked" type="car" depart="0.00" departLane="0" departPos="100.00" departSpeed="0.00">
        <route edges="AB"/>
        <stop lane="AB_0" endPos="100.00" duration="1000.00"/>
    </vehicle>
    <vehicle id="ego" type="ego_type" depart="0.00" departLane="0" departPos="12.25" departSpeed="8.00">
        <route edges="AB"/>
        <param key="start" value="10.00,-1.75,90.00"/>
        <param key="goal" value="180.00,-1.75"/>
    </vehicle>
</routes>
