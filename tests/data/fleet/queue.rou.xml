<?xml version="1.0" encoding="UTF-8"?>
<!-- queue: a car SUMO drives stops in the eastbound lane (front at x = 112) for 4 s, 3 m past a car parked in the
     westbound lane (x = 100 to 104.5), so the street is shut while it stands; three automated vehicles of a marked flow follow
     it at 10 m/s, one every 1.5 s, and brake behind it one after another. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <vehicle id="block" type="car" depart="0.00" departLane="0" departPos="100.00" departSpeed="0.00">
        <route edges="BA"/>
        <stop lane="BA_0" endPos="100.00" duration="1000.00"/>
    </vehicle>
    <vehicle id="lead" type="car" depart="0.00" departLane="0" departPos="55.00" departSpeed="10.00">
        <route edges="AB"/>
        <stop lane="AB_0" endPos="112.00" duration="4.00"/>
    </vehicle>
    <flow id="auto" type="auto" begin="0" period="1.5" number="3" departLane="0" departPos="30" departSpeed="10">
        <route edges="AB"/>
    </flow>
</routes>
