<?xml version="1.0" encoding="UTF-8"?>
<!-- two_egos: the field of the generator on the plaza, density dense, seed 3 (obstacles from the seed), with two egos
     whose diagonals cross in the middle of the field: ego_a south-west to north-east, ego_b south-east to north-west.
     Both are marked for the planner (param acodwa = 1): "run" without an ego option drives both. -->
<routes>
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="obstacle_car" length="4.5" width="1.8" vClass="passenger" color="0,120,255"/>
    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200" lcStrategic="-1"/>
    <route id="r_plaza" edges="plaza"/>
    <vehicle id="ego_a" type="ego_type" route="r_plaza" depart="0.00" departLane="0" departPos="4.75" departPosLat="12.50" departSpeed="2.78">
        <param key="acodwa" value="1"/>
        <param key="start" value="12.50,2.50,90.00"/>
        <param key="goal" value="32.50,47.50"/>
    </vehicle>
    <vehicle id="ego_b" type="ego_type" route="r_plaza" depart="0.00" departLane="0" departPos="4.75" departPosLat="-7.50" departSpeed="2.78">
        <param key="acodwa" value="1"/>
        <param key="start" value="32.50,2.50,90.00"/>
        <param key="goal" value="12.50,47.50"/>
    </vehicle>
    <vehicle id="parked_0" type="obstacle_car" route="r_plaza" depart="0.00" departLane="0" departPos="41.41" departSpeed="0.00">
        <stop parkingArea="pa_parked_0" duration="100000"/>
    </vehicle>
    <vehicle id="stopped_1" type="obstacle_car" route="r_plaza" depart="0.00" departLane="0" departPos="11.26" departSpeed="0.00">
        <stop lane="plaza_0" startPos="6.76" endPos="11.26" duration="100000"/>
    </vehicle>
    <vehicle id="stopped_3" type="obstacle_car" route="r_plaza" depart="0.00" departLane="0" departPos="31.33" departSpeed="0.00">
        <stop lane="plaza_0" startPos="26.83" endPos="31.33" duration="100000"/>
    </vehicle>
    <vehicle id="parked_9" type="obstacle_car" route="r_plaza" depart="0.00" departLane="0" departPos="22.26" departSpeed="0.00">
        <stop parkingArea="pa_parked_9" duration="100000"/>
    </vehicle>
    <vehicle id="stopped_11" type="obstacle_car" route="r_plaza" depart="0.00" departLane="0" departPos="22.53" departSpeed="0.00">
        <stop lane="plaza_0" startPos="18.03" endPos="22.53" duration="100000"/>
    </vehicle>
</routes>
