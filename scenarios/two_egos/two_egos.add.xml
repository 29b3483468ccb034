<?xml version="1.0" encoding="UTF-8"?>
<!-- two_egos (the field of the generator on the plaza, density dense, seed 3): parked vehicles stand in their parkingArea's explicit space (front bumper x,y; vehicle angle = 180 - space angle); cones are POIs (width = diameter); barriers are polygons -->
<additional>
    <parkingArea id="pa_parked_0" lane="plaza_0" startPos="36.91" endPos="41.41" roadsideCapacity="0">
        <space x="11.04" y="37.57" angle="315.00"/>
    </parkingArea>
    <poi id="cone_2" type="cone" x="6.84" y="19.89" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_4" type="cone" x="46.44" y="14.86" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_5" type="cone" x="34.22" y="15.26" color="orange" width="0.60" height="0.60"/>
    <poly id="barrier_6" type="barrier" shape="28.02,24.10 29.58,22.75 29.98,23.20 28.42,24.55 28.02,24.10" fill="1" color="red"/>
    <poi id="cone_7" type="cone" x="45.28" y="11.24" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_8" type="cone" x="15.51" y="36.36" color="orange" width="0.60" height="0.60"/>
    <parkingArea id="pa_parked_9" lane="plaza_0" startPos="17.76" endPos="22.26" roadsideCapacity="0">
        <space x="39.85" y="18.42" angle="315.00"/>
    </parkingArea>
    <poi id="cone_10" type="cone" x="15.22" y="42.44" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_12" type="cone" x="36.85" y="28.15" color="orange" width="0.60" height="0.60"/>
    <poi id="cone_13" type="cone" x="38.63" y="4.04" color="orange" width="0.60" height="0.60"/>
</additional>
