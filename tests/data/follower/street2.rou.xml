<?xml version="1.0" encoding="UTF-8"?>
<!-- two lanes each way: three cars parked in the ego's outer lane at 48-66 m, and a car coming from behind in the
     inner lane at the speed limit, which reaches the parked row as the ego does; no oncoming traffic -->
<routes>
    <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
    <vType id="obstacle_car" length="4.5" width="1.8" minGap="0.50" vClass="passenger" color="0,120,255"/>
    <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200" lcKeepRight="0" lcSpeedGain="0"/>
    <route id="r_fwd" edges="fwd"/>
    <route id="r_back" edges="back"/>
    <vehicle id="ego" type="ego_type" route="r_fwd" depart="0.00" departLane="0" departPos="10.00" departPosLat="0.00" departSpeed="2.78">
        <param key="start" value="7.75,-4.80,90.00"/>
        <param key="goal" value="150.00,-4.80"/>
    </vehicle>
    <vehicle id="parked_0" type="obstacle_car" route="r_fwd" depart="0.00" departLane="0" departPos="53.00" departPosLat="-0.65" departSpeed="0.00">
        <stop lane="fwd_0" startPos="48.50" endPos="53.00" duration="100000"/>
    </vehicle>
    <vehicle id="parked_1" type="obstacle_car" route="r_fwd" depart="0.00" departLane="0" departPos="59.00" departPosLat="-0.65" departSpeed="0.00">
        <stop lane="fwd_0" startPos="54.50" endPos="59.00" duration="100000"/>
    </vehicle>
    <vehicle id="parked_2" type="obstacle_car" route="r_fwd" depart="0.00" departLane="0" departPos="65.50" departPosLat="-0.65" departSpeed="0.00">
        <stop lane="fwd_0" startPos="61.00" endPos="65.50" duration="100000"/>
    </vehicle>
    <vehicle id="onc" type="traffic_car" route="r_back" depart="0.00" departLane="1" departPos="base" departSpeed="max"/>
    <vehicle id="fast" type="traffic_car" route="r_fwd" depart="6.80" departLane="1" departPos="base" departSpeed="max"/>
</routes>
