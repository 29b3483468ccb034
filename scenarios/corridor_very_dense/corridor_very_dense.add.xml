<?xml version="1.0" encoding="UTF-8"?>
<!-- corridor_very_dense: obstacles. cones = POIs (width = diameter), barriers = filled polygons;
     parked vehicles stand in the explicit <space> of their parkingArea (one each;
     the space x,y is the parked car's front bumper, vehicle angle = 180 - space angle). -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_parked_1" lane="west_0" startPos="211.75" endPos="216.25" roadsideCapacity="0">
        <space x="33.75" y="6.10" angle="270.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_2" lane="west_0" startPos="190.09" endPos="194.59" roadsideCapacity="0">
        <space x="55.41" y="6.50" angle="225.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_3" lane="west_0" startPos="169.75" endPos="174.25" roadsideCapacity="0">
        <space x="75.75" y="6.10" angle="270.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_4" lane="east_0" startPos="96.09" endPos="100.59" roadsideCapacity="0">
        <space x="100.59" y="-13.50" angle="45.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_5" lane="east_0" startPos="138.09" endPos="142.59" roadsideCapacity="0">
        <space x="142.59" y="-13.50" angle="45.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_6" lane="east_0" startPos="159.09" endPos="163.59" roadsideCapacity="0">
        <space x="163.59" y="-13.50" angle="45.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_7" lane="west_0" startPos="85.09" endPos="89.59" roadsideCapacity="0">
        <space x="160.41" y="6.50" angle="225.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_8" lane="west_0" startPos="64.75" endPos="69.25" roadsideCapacity="0">
        <space x="180.75" y="6.10" angle="270.00"/>
    </parkingArea>
    <parkingArea id="pa_parked_9" lane="east_0" startPos="201.75" endPos="206.25" roadsideCapacity="0">
        <space x="206.25" y="-13.10" angle="90.00"/>
    </parkingArea>
    <poi id="cone_1" type="cone" x="78.00" y="-7.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_2" type="cone" x="78.00" y="-5.60" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_3" type="cone" x="78.00" y="-4.20" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_4" type="cone" x="99.00" y="-8.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_5" type="cone" x="141.00" y="-8.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_6" type="cone" x="162.00" y="-1.00" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_7" type="cone" x="204.00" y="-11.40" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_8" type="cone" x="204.00" y="-10.10" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_9" type="cone" x="204.00" y="-8.60" color="orange" width="0.60" height="0.60"/>
    <poly id="barrier_1" type="barrier" shape="36.30,-7.10 36.30,-4.10 35.70,-4.10 35.70,-7.10 36.30,-7.10" fill="1" color="red"/>
    <poly id="barrier_2" type="barrier" shape="36.30,0.40 36.30,4.00 35.70,4.00 35.70,0.40 36.30,0.40" fill="1" color="red"/>
    <poly id="barrier_3" type="barrier" shape="57.30,-10.40 57.30,-7.60 56.70,-7.60 56.70,-10.40 57.30,-10.40" fill="1" color="red"/>
    <poly id="barrier_4" type="barrier" shape="57.30,-0.20 57.30,2.40 56.70,2.40 56.70,-0.20 57.30,-0.20" fill="1" color="red"/>
    <poly id="barrier_5" type="barrier" shape="78.30,0.40 78.30,4.00 77.70,4.00 77.70,0.40 78.30,0.40" fill="1" color="red"/>
    <poly id="barrier_6" type="barrier" shape="99.30,3.10 99.30,6.10 98.70,6.10 98.70,3.10 99.30,3.10" fill="1" color="red"/>
    <poly id="barrier_7" type="barrier" shape="120.30,-10.50 120.30,-7.10 119.70,-7.10 119.70,-10.50 120.30,-10.50" fill="1" color="red"/>
    <poly id="barrier_8" type="barrier" shape="120.30,-3.50 120.30,-0.90 119.70,-0.90 119.70,-3.50 120.30,-3.50" fill="1" color="red"/>
    <poly id="barrier_9" type="barrier" shape="141.30,3.10 141.30,6.10 140.70,6.10 140.70,3.10 141.30,3.10" fill="1" color="red"/>
    <poly id="barrier_10" type="barrier" shape="162.30,-5.30 162.30,-1.90 161.70,-1.90 161.70,-5.30 162.30,-5.30" fill="1" color="red"/>
    <poly id="barrier_11" type="barrier" shape="162.30,-0.00 162.30,2.40 161.70,2.40 161.70,0.00 162.30,-0.00" fill="1" color="red"/>
    <poly id="barrier_12" type="barrier" shape="183.30,-7.10 183.30,-4.10 182.70,-4.10 182.70,-7.10 183.30,-7.10" fill="1" color="red"/>
    <poly id="barrier_13" type="barrier" shape="183.30,0.40 183.30,4.00 182.70,4.00 182.70,0.40 183.30,0.40" fill="1" color="red"/>
    <poly id="barrier_14" type="barrier" shape="204.30,-3.90 204.30,-0.50 203.70,-0.50 203.70,-3.90 204.30,-3.90" fill="1" color="red"/>
</additional>
