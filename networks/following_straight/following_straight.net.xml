<?xml version="1.0" encoding="UTF-8"?>


<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,4000.00,0.00" origBoundary="0.00,0.00,4000.00,0.00" projParameter="!"/>

    <edge id=":S1_0" function="internal">
        <lane id=":S1_0_0" index="0" speed="13.89" length="0.10" shape="1000.00,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id=":S2_0" function="internal">
        <lane id=":S2_0_0" index="0" speed="13.89" length="0.10" shape="2000.00,-1.60,10.00 2000.00,-1.60,10.00"/>
    </edge>
    <edge id=":S3_0" function="internal">
        <lane id=":S3_0_0" index="0" speed="13.89" length="0.10" shape="3000.00,-1.60,10.00 3000.00,-1.60,10.00"/>
    </edge>

    <edge id="f0" from="S0" to="S1" priority="3">
        <lane id="f0_0" index="0" speed="13.89" length="1000.00" shape="0.00,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id="f1" from="S1" to="S2" priority="3">
        <lane id="f1_0" index="0" speed="13.89" length="1000.05" shape="1000.00,-1.60 2000.00,-1.60,10.00"/>
    </edge>
    <edge id="f2" from="S2" to="S3" priority="3">
        <lane id="f2_0" index="0" speed="13.89" length="1000.00" shape="2000.00,-1.60,10.00 3000.00,-1.60,10.00"/>
    </edge>
    <edge id="f3" from="S3" to="S4" priority="3">
        <lane id="f3_0" index="0" speed="13.89" length="1000.05" shape="3000.00,-1.60,10.00 4000.00,-1.60"/>
    </edge>

    <junction id="S0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="S1" type="priority" x="1000.00" y="0.00" incLanes="f0_0" intLanes=":S1_0_0" shape="1000.00,0.00 1000.00,-3.20 1000.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S2" type="priority" x="2000.00" y="0.00" z="10.00" incLanes="f1_0" intLanes=":S2_0_0" shape="2000.00,0.00,10.00 2000.00,-3.20,10.00 2000.00,0.00,10.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S3" type="priority" x="3000.00" y="0.00" z="10.00" incLanes="f2_0" intLanes=":S3_0_0" shape="3000.00,0.00,10.00 3000.00,-3.20,10.00 3000.00,0.00,10.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="S4" type="dead_end" x="4000.00" y="0.00" incLanes="f3_0" intLanes="" shape="4000.00,-3.20 4000.00,0.00"/>

    <connection from="f0" to="f1" fromLane="0" toLane="0" via=":S1_0_0" dir="s" state="M"/>
    <connection from="f1" to="f2" fromLane="0" toLane="0" via=":S2_0_0" dir="s" state="M"/>
    <connection from="f2" to="f3" fromLane="0" toLane="0" via=":S3_0_0" dir="s" state="M"/>

    <connection from=":S1_0" to="f1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S2_0" to="f2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S3_0" to="f3" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
