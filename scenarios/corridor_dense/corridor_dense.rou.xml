<?xml version="1.0" encoding="UTF-8"?>
<!-- corridor_dense: 5 full-width rows, one 4.3-5.2 m gap each, slalom -->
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
    <vehicle id="stopped_1" type="stopped_car" route="r_east" depart="0.00" departLane="0" departPos="47.25" departSpeed="0.00">
        <stop lane="east_0" startPos="42.75" endPos="47.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_2" type="stopped_car" route="r_east" depart="0.00" departLane="3" departPos="47.25" departSpeed="0.00">
        <stop lane="east_3" startPos="42.75" endPos="47.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="206.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_1" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_3" type="stopped_car" route="r_east" depart="0.00" departLane="1" departPos="82.25" departSpeed="0.00">
        <stop lane="east_1" startPos="77.75" endPos="82.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_4" type="stopped_car" route="r_east" depart="0.00" departLane="3" departPos="82.25" departSpeed="0.00">
        <stop lane="east_3" startPos="77.75" endPos="82.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="172.25" departSpeed="0.00">
        <stop parkingArea="pa_parked_2" duration="10000"/>
    </vehicle>
    <vehicle id="parked_3" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="116.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_3" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_5" type="stopped_car" route="r_east" depart="0.00" departLane="2" departPos="117.25" departSpeed="0.00">
        <stop lane="east_2" startPos="112.75" endPos="117.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_6" type="stopped_car" route="r_west" depart="0.00" departLane="1" departPos="137.25" departSpeed="0.00">
        <stop lane="west_1" startPos="132.75" endPos="137.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_4" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="151.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_4" duration="10000"/>
    </vehicle>
    <vehicle id="parked_5" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="101.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_5" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_7" type="stopped_car" route="r_east" depart="0.00" departLane="0" departPos="187.25" departSpeed="0.00">
        <stop lane="east_0" startPos="182.75" endPos="187.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_8" type="stopped_car" route="r_east" depart="0.00" departLane="2" departPos="187.25" departSpeed="0.00">
        <stop lane="east_2" startPos="182.75" endPos="187.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_9" type="stopped_car" route="r_west" depart="0.00" departLane="1" departPos="67.25" departSpeed="0.00">
        <stop lane="west_1" startPos="62.75" endPos="67.25" duration="10000"/>
    </vehicle>
</routes>
