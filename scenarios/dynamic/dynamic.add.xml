<?xml version="1.0" encoding="UTF-8"?>
<!-- dynamic: obstacles. cones = POIs (width = diameter), barriers = filled polygons;
     parked vehicles stand in the explicit <space> of their parkingArea (one each;
     the space x,y is the parked car's front bumper, vehicle angle = 180 - space angle). -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_parked_1" lane="east_0" startPos="25.50" endPos="30.00" roadsideCapacity="0">
        <space x="30.00" y="-14.10" angle="90.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_2" lane="east_0" startPos="70.50" endPos="75.00" roadsideCapacity="0">
        <space x="75.00" y="-14.10" angle="90.00"/>
    </parkingArea>
    <parkingArea id="pa_dyn_1" lane="east_0" startPos="33.50" endPos="38.00" roadsideCapacity="0">
        <space x="38.00" y="-14.10" angle="90.00"/>
    </parkingArea>
    <parkingArea id="pa_dyn_2" lane="east_0" startPos="41.50" endPos="46.00" roadsideCapacity="0">
        <space x="46.00" y="-14.10" angle="90.00"/>
    </parkingArea>
    <parkingArea id="pa_dyn_3" lane="east_0" startPos="49.50" endPos="54.00" roadsideCapacity="0">
        <space x="54.00" y="-14.10" angle="90.00"/>
    </parkingArea>
    <parkingArea id="pa_dyn_4" lane="east_0" startPos="57.50" endPos="62.00" roadsideCapacity="0">
        <space x="62.00" y="-14.10" angle="90.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_3" lane="east_0" startPos="119.09" endPos="123.59" roadsideCapacity="0">
        <space x="123.59" y="-13.50" angle="45.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_4" lane="east_0" startPos="191.75" endPos="196.25" roadsideCapacity="0">
        <space x="196.25" y="-13.10" angle="90.00"/>
    </parkingArea>
    <poi id="cone_1" type="cone" x="122.00" y="-5.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="122.00" y="-3.90" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_3" type="cone" x="146.00" y="-6.90" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_4" type="cone" x="194.00" y="-11.40" color="orange" width="0.60" height="0.60"/>
    <poly id="barrier_1" type="barrier" shape="98.05,-6.90 98.05,-3.90 97.45,-3.90 97.45,-6.90 98.05,-6.90" fill="1" color="red"/>
    <poly id="barrier_2" type="barrier" shape="146.30,-6.20 146.30,-3.80 145.70,-3.80 145.70,-6.20 146.30,-6.20" fill="1" color="red"/>
    <poly id="barrier_3" type="barrier" shape="170.30,-10.90 170.30,-8.30 169.70,-8.30 169.70,-10.90 170.30,-10.90" fill="1" color="red"/>
</additional>
