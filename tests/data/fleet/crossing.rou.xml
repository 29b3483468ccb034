<?xml version="1.0" encoding="UTF-8"?>
<!-- crossing: an automated vehicle of a marked vType drives the main road W2C -> C2E of the priority junction
     (tests/data/rules/priority.net.xml) from x = -100 at 10 m/s to the end of C2E; a car SUMO drives crosses the
     junction ahead of it on the minor road S2C -> C2N, from y = -40 at 10 m/s, and is through it by t = 5 s. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vType id="car" length="4.5" width="1.8" maxSpeed="10.0" accel="2.5" decel="4.5" sigma="0" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <vehicle id="cross" type="car" depart="0.00" departLane="1" departPos="125.00" departSpeed="10.00">
        <route edges="S2C C2N"/>
    </vehicle>
    <vehicle id="auto" type="auto" depart="0.00" departLane="1" departPos="75.00" departSpeed="10.00">
        <route edges="W2C C2E"/>
    </vehicle>
</routes>
