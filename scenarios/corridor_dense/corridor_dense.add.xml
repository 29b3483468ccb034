<?xml version="1.0" encoding="UTF-8"?>
<!-- corridor_dense: obstacles. cones = POIs (width = diameter), barriers = filled polygons;
     parked vehicles stand in the explicit <space> of their parkingArea (one each;
     the space x,y is the parked car's front bumper, vehicle angle = 180 - space angle). -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_parked_1" lane="west_0" startPos="202.09" endPos="206.59" roadsideCapacity="0">
        <space x="43.41" y="6.50" angle="225.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_2" lane="west_0" startPos="167.75" endPos="172.25" roadsideCapacity="0">
        <space x="77.75" y="6.10" angle="270.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_3" lane="east_0" startPos="112.09" endPos="116.59" roadsideCapacity="0">
        <space x="116.59" y="-13.50" angle="45.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_4" lane="east_0" startPos="147.09" endPos="151.59" roadsideCapacity="0">
        <space x="151.59" y="-13.50" angle="45.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_5" lane="west_0" startPos="97.09" endPos="101.59" roadsideCapacity="0">
        <space x="148.41" y="6.50" angle="225.00"/>
    </parkingArea>
    <poi id="cone_1" type="cone" x="80.00" y="-7.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="80.00" y="-5.60" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_3" type="cone" x="80.00" y="-4.20" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_4" type="cone" x="115.00" y="-8.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_5" type="cone" x="150.00" y="-1.00" color="orange" width="0.60" height="0.60"/>
    <poly id="barrier_1" type="barrier" shape="45.30,-10.40 45.30,-7.60 44.70,-7.60 44.70,-10.40 45.30,-10.40" fill="1" color="red"/>
    <poly id="barrier_2" type="barrier" shape="45.30,-0.20 45.30,2.40 44.70,2.40 44.70,-0.20 45.30,-0.20" fill="1" color="red"/>
    <poly id="barrier_3" type="barrier" shape="80.30,0.40 80.30,4.00 79.70,4.00 79.70,0.40 80.30,0.40" fill="1" color="red"/>
    <poly id="barrier_4" type="barrier" shape="115.30,3.10 115.30,6.10 114.70,6.10 114.70,3.10 115.30,3.10" fill="1" color="red"/>
    <poly id="barrier_5" type="barrier" shape="150.30,-5.30 150.30,-1.90 149.70,-1.90 149.70,-5.30 150.30,-5.30" fill="1" color="red"/>
    <poly id="barrier_6" type="barrier" shape="150.30,-0.00 150.30,2.40 149.70,2.40 149.70,0.00 150.30,-0.00" fill="1" color="red"/>
    <poly id="barrier_7" type="barrier" shape="185.30,-10.50 185.30,-7.10 184.70,-7.10 184.70,-10.50 185.30,-10.50" fill="1" color="red"/>
    <poly id="barrier_8" type="barrier" shape="185.30,-3.50 185.30,-0.90 184.70,-0.90 184.70,-3.50 185.30,-3.50" fill="1" color="red"/>
</additional>
