<?xml version="1.0" encoding="UTF-8"?>
<!-- merge: a van stands in the right lane AB_0 (front at x = 100); agent a stands behind it with its front-right corner
     0.28 m from the van's rear, turned 0.3 rad left, its nose 1.1 m over the lane line; agent b stands beside it in AB_1,
     its front 1.0 m behind a's, 0.11 m from a's side: a cannot go round the van past b, and b cannot pass a's nose
     without leaving the road. Both drive to (180, -1.6) in AB_1. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vType id="van" length="6.0" width="2.2" maxSpeed="13.89" accel="2.0" decel="4.5" vClass="delivery" speedFactor="1" color="200,200,200"/>
    <vehicle id="stopped" type="van" depart="0.00" departLane="0" departPos="100.00" departSpeed="0.00">
        <route edges="AB"/>
        <stop lane="AB_0" endPos="100.00" duration="1000.00"/>
    </vehicle>
    <vehicle id="a" type="auto" depart="0.00" departLane="0" departPos="50.00" departSpeed="0.00">
        <route edges="AB"/>
        <param key="start" value="91.30,-3.615,72.81"/>
        <param key="goal" value="180.00,-1.60"/>
    </vehicle>
    <vehicle id="b" type="auto" depart="0.00" departLane="1" departPos="50.00" departSpeed="0.00">
        <route edges="AB"/>
        <param key="start" value="90.20,-1.300,90.00"/>
        <param key="goal" value="180.00,-1.60"/>
    </vehicle>
</routes>
