<?xml version="1.0" encoding="UTF-8"?>
<!-- corridor_sparse: obstacles. cones = POIs (width = diameter), barriers = filled polygons;
     parked vehicles stand in the explicit <space> of their parkingArea (one each;
     the space x,y is the parked car's front bumper, vehicle angle = 180 - space angle). -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_parked_1" lane="east_0" startPos="62.75" endPos="67.25" roadsideCapacity="0">
        <space x="67.25" y="-13.10" angle="90.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_2" lane="east_0" startPos="147.09" endPos="151.59" roadsideCapacity="0">
        <space x="151.59" y="-13.50" angle="45.00"/>
    </parkingArea>
    <poi id="cone_1" type="cone" x="85.00" y="-7.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="87.00" y="-8.20" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_3" type="cone" x="170.00" y="-5.50" color="orange" width="0.60" height="0.60"/>
    <poly id="barrier_1" type="barrier" shape="110.30,-13.00 110.30,-9.40 109.70,-9.40 109.70,-13.00 110.30,-13.00" fill="1" color="red"/>
    <poly id="barrier_2" type="barrier" shape="185.30,-6.00 185.30,-3.00 184.70,-3.00 184.70,-6.00 185.30,-6.00" fill="1" color="red"/>
</additional>
