<?xml version="1.0" encoding="UTF-8"?>
<!-- junction: two marked vehicles cross the priority junction of tests/data/rules/priority.net.xml at about the same
     time: `major` on the main road W2C -> C2E (right of way, links "M") from x = -70 (front) on W2C_0 at 10 m/s, `minor`
     on the minor road S2C -> C2N (links "m") from y = -80.5 (front) on S2C_0 at 10 m/s; each front is 74.35 m from
     where its body would meet the other's lane, so at their speeds both reach it at t = 7.4 s. Goals: their routes' ends. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vehicle id="major" type="auto" depart="0.00" departLane="0" departPos="80.00" departSpeed="10.00">
        <route edges="W2C C2E"/>
    </vehicle>
    <vehicle id="minor" type="auto" depart="0.00" departLane="0" departPos="69.50" departSpeed="10.00">
        <route edges="S2C C2N"/>
    </vehicle>
</routes>
