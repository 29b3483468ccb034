<?xml version="1.0" encoding="UTF-8"?>
<!-- follow: a car SUMO drives at 6 m/s (its vType's top speed) eastbound from x = 60 on AB; an automated vehicle of a
     marked vType follows it from x = 20 at 8 m/s to the end of AB; a car SUMO drives comes the other way on BA. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vType id="slow" length="4.5" width="1.8" maxSpeed="6.0" accel="2.5" decel="4.5" sigma="0" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <vehicle id="lead" type="slow" depart="0.00" departLane="0" departPos="60.00" departSpeed="6.00">
        <route edges="AB"/>
    </vehicle>
    <vehicle id="auto" type="auto" depart="0.00" departLane="0" departPos="20.00" departSpeed="8.00">
        <route edges="AB"/>
    </vehicle>
    <vehicle id="oncoming" type="car" depart="3.00" departLane="0" departPos="20.00" departSpeed="10.00">
        <route edges="BA"/>
    </vehicle>
</routes>
