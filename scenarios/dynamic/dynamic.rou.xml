<?xml version="1.0" encoding="UTF-8"?>
<!-- dynamic: obstacle field in eastbound lanes 0-2, traffic in lane 3 and westbound, cars parking in and out at the kerb during the first 60 s -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="stopped_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>
    <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>
    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200" lcStrategic="-1" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
    <vType id="parker_car" length="4.5" width="1.8" vClass="passenger" color="150,0,255" maxSpeed="8.33" lcStrategic="-1" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
    <route id="r_ego" edges="east"/>
    <route id="r_east" edges="east"/>
    <route id="r_west" edges="west"/>
    <vehicle id="ego" type="ego_type" route="r_ego" depart="0.00" departLane="1" departPos="12.25" departSpeed="2.78">
        <param key="start" value="10.00,-7.00,90.00"/>
        <param key="goal" value="230.00,-7.00"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="30.00" departSpeed="0.00">
        <stop parkingArea="pa_parked_1" duration="10000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="75.00" departSpeed="0.00">
        <stop parkingArea="pa_parked_2" duration="10000"/>
    </vehicle>
    <vehicle id="parker_1" type="parker_car" route="r_east" depart="0.00" departLane="0" departPos="5.00" departSpeed="5.00">
        <stop parkingArea="pa_dyn_3" duration="15"/>
    </vehicle>
    <vehicle id="stopped_1" type="stopped_car" route="r_east" depart="0.00" departLane="0" departPos="100.00" departSpeed="0.00">
        <stop lane="east_0" startPos="95.50" endPos="100.00" duration="10000"/>
    </vehicle>
    <vehicle id="parked_3" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="123.59" departSpeed="0.00">
        <stop parkingArea="pa_parked_3" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_2" type="stopped_car" route="r_east" depart="0.00" departLane="1" departPos="148.25" departSpeed="0.00">
        <stop lane="east_1" startPos="143.75" endPos="148.25" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_3" type="stopped_car" route="r_east" depart="0.00" departLane="0" departPos="172.25" departSpeed="0.00">
        <stop lane="east_0" startPos="167.75" endPos="172.25" duration="10000"/>
    </vehicle>
    <vehicle id="parked_4" type="parked_car" route="r_east" depart="0.00" departLane="0" departPos="196.25" departSpeed="0.00">
        <stop parkingArea="pa_parked_4" duration="10000"/>
    </vehicle>
    <vehicle id="stopped_4" type="stopped_car" route="r_east" depart="0.00" departLane="1" departPos="196.25" departSpeed="0.00">
        <stop lane="east_1" startPos="191.75" endPos="196.25" duration="10000"/>
    </vehicle>
    <vehicle id="traffic_e3_pre0" type="traffic_car" route="r_east" depart="0.00" departLane="3" departPos="45.00" departSpeed="10.00"/>
    <vehicle id="traffic_e3_pre1" type="traffic_car" route="r_east" depart="0.00" departLane="3" departPos="105.00" departSpeed="10.00"/>
    <vehicle id="traffic_e3_pre2" type="traffic_car" route="r_east" depart="0.00" departLane="3" departPos="165.00" departSpeed="10.00"/>
    <vehicle id="traffic_e3_pre3" type="traffic_car" route="r_east" depart="0.00" departLane="3" departPos="225.00" departSpeed="10.00"/>
    <vehicle id="traffic_w_pre0" type="traffic_car" route="r_west" depart="0.00" departLane="0" departPos="40.00" departSpeed="10.00"/>
    <vehicle id="traffic_w_pre1" type="traffic_car" route="r_west" depart="0.00" departLane="1" departPos="80.00" departSpeed="10.00"/>
    <vehicle id="traffic_w_pre2" type="traffic_car" route="r_west" depart="0.00" departLane="0" departPos="120.00" departSpeed="10.00"/>
    <vehicle id="traffic_w_pre3" type="traffic_car" route="r_west" depart="0.00" departLane="1" departPos="160.00" departSpeed="10.00"/>
    <vehicle id="traffic_w_pre4" type="traffic_car" route="r_west" depart="0.00" departLane="0" departPos="200.00" departSpeed="10.00"/>
    <vehicle id="traffic_w_pre5" type="traffic_car" route="r_west" depart="0.00" departLane="1" departPos="240.00" departSpeed="10.00"/>
    <flow id="traffic_w0" type="traffic_car" route="r_west" begin="0.00" end="300.00" vehsPerHour="400" departLane="0" departSpeed="max"/>
    <flow id="traffic_e3" type="traffic_car" route="r_east" begin="1.00" end="300.00" vehsPerHour="500" departLane="3" departSpeed="max"/>
    <vehicle id="parker_2" type="parker_car" route="r_east" depart="3.00" departLane="0" departPos="0.00" departSpeed="5.00">
        <stop parkingArea="pa_dyn_4" duration="10"/>
    </vehicle>
    <flow id="traffic_w1" type="traffic_car" route="r_west" begin="3.00" end="300.00" vehsPerHour="400" departLane="1" departSpeed="max"/>
    <vehicle id="parker_3" type="parker_car" route="r_east" depart="12.00" departLane="0" departPos="0.00" departSpeed="5.00">
        <stop parkingArea="pa_dyn_1" duration="12"/>
    </vehicle>
    <vehicle id="parker_4" type="parker_car" route="r_east" depart="25.00" departLane="0" departPos="0.00" departSpeed="5.00">
        <stop parkingArea="pa_dyn_2" duration="10"/>
    </vehicle>
</routes>
