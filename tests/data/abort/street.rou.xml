<?xml version="1.0" encoding="UTF-8"?>
<!-- a two-way street, one 3.2 m lane each way: three cars parked in the ego's lane at x 70.5-95 m and no
     traffic in sight when the ego arrives; as it pulls out to pass, a car appears 90 m ahead in the oncoming
     lane at 50 km/h (out of a side street), too soon for the pass to be completed -->
<routes>
  <vType id="ego_type" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" color="0,200,0"/>
  <vType id="parked_car" length="4.5" width="1.8" vClass="passenger" color="255,200,0"/>
  <vType id="traffic_car" length="4.5" width="1.8" vClass="passenger" color="200,200,200" decel="4.5"/>
  <route id="r_east" edges="east"/>
  <route id="r_west" edges="west"/>
  <vehicle id="p1" type="parked_car" route="r_east" depart="0" departPos="75" departSpeed="0"><stop lane="east_0" endPos="75" duration="100000"/></vehicle>
  <vehicle id="p2" type="parked_car" route="r_east" depart="0" departPos="82.5" departSpeed="0"><stop lane="east_0" endPos="82.5" duration="100000"/></vehicle>
  <vehicle id="p3" type="parked_car" route="r_east" depart="0" departPos="95" departSpeed="0"><stop lane="east_0" endPos="95" duration="100000"/></vehicle>
  <vehicle id="ego" type="ego_type" route="r_east" depart="0" departPos="20" departSpeed="5"><param key="goal" value="185,-1.6"/></vehicle>
  <vehicle id="onc" type="traffic_car" route="r_west" depart="8" departPos="50" departSpeed="13.89"/>
</routes>
