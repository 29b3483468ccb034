<?xml version="1.0" encoding="UTF-8"?>
<!-- corridor_sparse: about 10 scattered obstacles on the 6-lane corridor -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="stopped_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>
    <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>
    <route id="r_ego" edges="east"/>
    <route id="r_east" edges="east"/>
    <route id="r_west" edges="west"/>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="1" departPos="12.25" departSpeed="2.78">
        <param key="start" value="10.00,-7.00,90.00"/>
        <param key="goal" value="230.00,-7.00"/>
    </vehicle>
    <vehicle id="stopped_1" type="stopped_car" route="r_east" depart="0.00" departLane="2" departPos="42.25" departSpeed="0.00">
        <stop lane="east_2" startPos="37.75" endPos="42.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="67.25" departSpeed="0.00">
        <stop parkingArea="pa_parked_1" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_2" type="stopped_car" route="r_east" depart="0.00" departLane="1" departPos="132.25" departSpeed="0.00">
        <stop lane="east_1" startPos="127.75" endPos="132.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="151.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_2" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_3" type="stopped_car" route="r_west" depart="0.00" departLane="1" departPos="52.25" departSpeed="0.00">
        <stop lane="west_1" startPos="47.75" endPos="52.25" duration="10000"/>
    </vehicle>
</routes>
