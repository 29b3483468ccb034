<?xml version="1.0" encoding="UTF-8"?>
<!-- fleet: three automated vehicles of a flow whose vType is marked for the planner (acodwa = 1) drive east on AB,
     three human-driven cars of a flow drive west on BA (their vType car is what run automate=car hands to the planner). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <flow id="auto" type="auto" begin="0" period="3" number="3" departLane="0" departPos="110" departSpeed="8">
        <route edges="AB"/>
    </flow>
    <flow id="human" type="car" begin="1" period="3" number="3" departLane="0" departPos="110" departSpeed="8">
        <route edges="BA"/>
    </flow>
</routes>
