<?xml version="1.0" encoding="UTF-8"?>
<!-- drop_right: the ego starts at x = 20 (centre) in the right lane AB_0, the one that leads on, and drives to (290, -1.75) on BC. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0"/>
    <route id="r_ego" edges="AB BC"/>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="0" departPos="22.25" departSpeed="10.00">
        <param key="start" value="20.00,-5.25,90.00"/>
        <param key="goal" value="290.00,-1.75"/>
    </vehicle>
</routes>
