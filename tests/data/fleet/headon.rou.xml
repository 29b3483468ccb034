<?xml version="1.0" encoding="UTF-8"?>
<!-- headon: two automated vehicles meet on the street of one lane per direction; a car stands in the eastbound lane
     (front at x = 100), so the eastbound one can pass it only over the westbound one's lane. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vType id="car" length="4.5" width="1.8" maxSpeed="13.89" vClass="passenger" speedFactor="1" color="200,200,200"/>
    <vehicle id="parked" type="car" depart="0.00" departLane="0" departPos="100.00" departSpeed="0.00">
        <route edges="AB"/>
        <stop lane="AB_0" endPos="100.00" duration="1000.00"/>
    </vehicle>
    <vehicle id="east" type="auto" depart="0.00" departLane="0" departPos="12.25" departSpeed="8.00">
        <route edges="AB"/>
        <param key="goal" value="180.00,-1.75"/>
    </vehicle>
    <vehicle id="west" type="auto" depart="0.00" departLane="0" departPos="12.25" departSpeed="8.00">
        <route edges="BA"/>
        <param key="goal" value="20.00,1.75"/>
    </vehicle>
</routes>
