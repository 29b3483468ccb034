<?xml version="1.0" encoding="UTF-8"?>
<!-- stand: on the two-way street of ../lanes/twoway.net.xml, a car "block" parked in BA_0 (x = 100 to 104.5) and
     the car "lead" (SUMO's driver, no stop: tests/test_queue.py makes it stand with setSpeed) with its front at x = 108
     in AB_0; while lead stands beside block the street is shut. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0"/>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" sigma="0" color="200,200,200"/>
    <vehicle id="block" type="car" depart="0.00" departLane="0" departPos="100.00" departSpeed="0.00">
        <route edges="BA"/>
        <stop lane="BA_0" endPos="100.00" duration="1000.00"/>
    </vehicle>
    <vehicle id="lead" type="car" depart="0.00" departLane="0" departPos="108.00" departSpeed="0.00">
        <route edges="AB"/>
    </vehicle>
    <vehicle id="ego" type="ego_type" depart="0.00" departLane="0" departPos="50.00" departSpeed="5.00">
        <route edges="AB"/>
        <param key="goal" value="190.00,-1.75"/>
    </vehicle>
</routes>
