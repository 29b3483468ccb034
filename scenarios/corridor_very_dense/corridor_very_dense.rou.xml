<?xml version="1.0" encoding="UTF-8"?>
<!-- corridor_very_dense: 9 full-width rows 21 m apart, one 4.3-5.2 m gap each, tight slalom -->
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
    <vehicle id="stopped_1" type="stopped_car" route="r_east" depart="0.00" departLane="1" departPos="38.25" departSpeed="0.00">
        <stop lane="east_1" startPos="33.75" endPos="38.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_2" type="stopped_car" route="r_east" depart="0.00" departLane="3" departPos="38.25" departSpeed="0.00">
        <stop lane="east_3" startPos="33.75" endPos="38.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="216.25" departSpeed="0.00">
        <stop parkingArea="pa_parked_1" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_3" type="stopped_car" route="r_east" depart="0.00" departLane="0" departPos="59.25" departSpeed="0.00">
        <stop lane="east_0" startPos="54.75" endPos="59.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_4" type="stopped_car" route="r_east" depart="0.00" departLane="3" departPos="59.25" departSpeed="0.00">
        <stop lane="east_3" startPos="54.75" endPos="59.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="194.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_2" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_5" type="stopped_car" route="r_east" depart="0.00" departLane="1" departPos="80.25" departSpeed="0.00">
        <stop lane="east_1" startPos="75.75" endPos="80.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_6" type="stopped_car" route="r_east" depart="0.00" departLane="3" departPos="80.25" departSpeed="0.00">
        <stop lane="east_3" startPos="75.75" endPos="80.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_3" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="174.25" departSpeed="0.00">
        <stop parkingArea="pa_parked_3" duration="10000"/>
    </vehicle>
    <vehicle id="parked_4" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="100.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_4" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_7" type="stopped_car" route="r_east" depart="0.00" departLane="2" departPos="101.25" departSpeed="0.00">
        <stop lane="east_2" startPos="96.75" endPos="101.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_8" type="stopped_car" route="r_west" depart="0.00" departLane="1" departPos="153.25" departSpeed="0.00">
        <stop lane="west_1" startPos="148.75" endPos="153.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_9" type="stopped_car" route="r_east" depart="0.00" departLane="0" departPos="122.25" departSpeed="0.00">
        <stop lane="east_0" startPos="117.75" endPos="122.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_10" type="stopped_car" route="r_east" depart="0.00" departLane="2" departPos="122.25" departSpeed="0.00">
        <stop lane="east_2" startPos="117.75" endPos="122.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_11" type="stopped_car" route="r_west" depart="0.00" departLane="1" departPos="132.25" departSpeed="0.00">
        <stop lane="west_1" startPos="127.75" endPos="132.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_5" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="142.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_5" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_12" type="stopped_car" route="r_east" depart="0.00" departLane="2" departPos="143.25" departSpeed="0.00">
        <stop lane="east_2" startPos="138.75" endPos="143.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_13" type="stopped_car" route="r_west" depart="0.00" departLane="1" departPos="111.25" departSpeed="0.00">
        <stop lane="west_1" startPos="106.75" endPos="111.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_6" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="163.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_6" duration="10000"/>
    </vehicle>
    <vehicle id="parked_7" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="89.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_7" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_14" type="stopped_car" route="r_east" depart="0.00" departLane="1" departPos="185.25" departSpeed="0.00">
        <stop lane="east_1" startPos="180.75" endPos="185.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_15" type="stopped_car" route="r_east" depart="0.00" departLane="3" departPos="185.25" departSpeed="0.00">
        <stop lane="east_3" startPos="180.75" endPos="185.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_8" type="parked_car" route="r_west" depart="0.00" departLane="0" departPos="69.25" departSpeed="0.00">
        <stop parkingArea="pa_parked_8" duration="10000"/>
    </vehicle>
    <vehicle id="parked_9" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="206.25" departSpeed="0.00">
        <stop parkingArea="pa_parked_9" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_16" type="stopped_car" route="r_west" depart="0.00" departLane="1" departPos="48.25" departSpeed="0.00">
        <stop lane="west_1" startPos="43.75" endPos="48.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_17" type="stopped_car" route="r_west" depart="0.00" departLane="0" departPos="48.25" departSpeed="0.00">
        <stop lane="west_0" startPos="43.75" endPos="48.25" duration="10000"/>
    </vehicle>
</routes>
