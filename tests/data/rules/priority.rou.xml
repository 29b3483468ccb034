<?xml version="1.0" encoding="UTF-8"?>
<!-- priority: the ego crosses the main road from the minor road S2C while a car on the main
     road (W2C -> C2E, right of way) reaches the junction at about the same time. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0"/>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <route id="r_ego" edges="S2C C2N"/>
    <route id="r_main" edges="W2C C2E"/>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="0" departPos="54.50" departSpeed="10.00">
        <param key="start" value="5.25,-97.75,0.00"/>
        <param key="goal" value="5.25,40.00"/>
    </vehicle>
    <vehicle id="foe" type="car" route="r_main" depart="0.00" departLane="0" departPos="63.00" departSpeed="13.89"/>
</routes>
