<?xml version="1.0" encoding="UTF-8"?>


<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-150.00,2850.00,150.00" origBoundary="0.00,-150.00,2850.00,150.00" projParameter="!"/>

    <edge id=":END_0" function="internal">
        <lane id=":END_0_0" index="0" speed="13.89" length="0.10" shape="2550.00,1.60,3.20 2550.00,1.60,3.20"/>
    </edge>
    <edge id=":END_1" function="internal">
        <lane id=":END_1_0" index="0" speed="13.89" length="0.10" shape="2550.00,-1.60,3.20 2550.00,-1.60,3.20"/>
    </edge>
    <edge id=":G1_0" function="internal">
        <lane id=":G1_0_0" index="0" speed="13.89" length="0.10" shape="200.00,1.60 200.00,1.60"/>
    </edge>
    <edge id=":G1_1" function="internal">
        <lane id=":G1_1_0" index="0" speed="13.89" length="0.10" shape="200.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id=":G2_0" function="internal">
        <lane id=":G2_0_0" index="0" speed="13.89" length="0.10" shape="600.00,1.60,8.00 600.00,1.60,8.00"/>
    </edge>
    <edge id=":G2_1" function="internal">
        <lane id=":G2_1_0" index="0" speed="13.89" length="0.10" shape="600.00,-1.60,8.00 600.00,-1.60,8.00"/>
    </edge>
    <edge id=":G3_0" function="internal">
        <lane id=":G3_0_0" index="0" speed="13.89" length="0.10" shape="1000.00,1.60,8.00 1000.00,1.60,8.00"/>
    </edge>
    <edge id=":G3_1" function="internal">
        <lane id=":G3_1_0" index="0" speed="13.89" length="0.10" shape="1000.00,-1.60,8.00 1000.00,-1.60,8.00"/>
    </edge>
    <edge id=":G4_0" function="internal">
        <lane id=":G4_0_0" index="0" speed="11.11" length="0.10" shape="1350.00,1.60,2.70 1350.00,1.60,2.70"/>
    </edge>
    <edge id=":G4_1" function="internal">
        <lane id=":G4_1_0" index="0" speed="11.11" length="0.10" shape="1350.00,-1.60,2.70 1350.00,-1.60,2.70"/>
    </edge>
    <edge id=":G5_0" function="internal">
        <lane id=":G5_0_0" index="0" speed="11.11" length="0.10" shape="1700.00,1.60,2.70 1700.00,1.60,2.70"/>
    </edge>
    <edge id=":G5_1" function="internal">
        <lane id=":G5_1_0" index="0" speed="11.11" length="0.10" shape="1700.00,-1.60,2.70 1700.00,-1.60,2.70"/>
    </edge>
    <edge id=":G6_0" function="internal">
        <lane id=":G6_0_0" index="0" speed="13.89" length="0.10" shape="2150.00,1.60,3.20 2150.00,1.60,3.20"/>
    </edge>
    <edge id=":G6_1" function="internal">
        <lane id=":G6_1_0" index="0" speed="13.89" length="0.10" shape="2150.00,-1.60,3.20 2150.00,-1.60,3.20"/>
    </edge>
    <edge id=":TS1_0" function="internal">
        <lane id=":TS1_0_0" index="0" speed="13.89" length="14.40" shape="388.40,7.20,3.80 388.40,-7.20,3.80"/>
    </edge>
    <edge id=":TS1_1" function="internal">
        <lane id=":TS1_1_0" index="0" speed="13.89" length="14.40" shape="397.20,1.60,3.94 382.80,1.60,3.66"/>
    </edge>
    <edge id=":TS1_2" function="internal">
        <lane id=":TS1_2_0" index="0" speed="13.89" length="14.40" shape="391.60,-7.20,3.80 391.60,7.20,3.80"/>
    </edge>
    <edge id=":TS1_3" function="internal">
        <lane id=":TS1_3_0" index="0" speed="13.89" length="14.40" shape="382.80,-1.60,3.66 397.20,-1.60,3.94"/>
    </edge>
    <edge id=":TS3_0" function="internal">
        <lane id=":TS3_0_0" index="0" speed="13.89" length="14.40" shape="1168.40,7.20,6.30 1168.40,-7.20,6.30"/>
    </edge>
    <edge id=":TS3_1" function="internal">
        <lane id=":TS3_1_0" index="0" speed="13.89" length="14.40" shape="1177.20,1.60,6.16 1162.80,1.60,6.37"/>
    </edge>
    <edge id=":TS3_2" function="internal">
        <lane id=":TS3_2_0" index="0" speed="13.89" length="14.40" shape="1171.60,-7.20,6.30 1171.60,7.20,6.30"/>
    </edge>
    <edge id=":TS3_3" function="internal">
        <lane id=":TS3_3_0" index="0" speed="13.89" length="14.40" shape="1162.80,-1.60,6.37 1177.20,-1.60,6.16"/>
    </edge>
    <edge id=":TS5_0" function="internal">
        <lane id=":TS5_0_0" index="0" speed="13.89" length="14.40" shape="1948.40,7.20,0.20 1948.40,-7.20,0.20"/>
    </edge>
    <edge id=":TS5_1" function="internal">
        <lane id=":TS5_1_0" index="0" speed="13.89" length="14.40" shape="1957.20,1.60,0.31 1942.80,1.60,0.27"/>
    </edge>
    <edge id=":TS5_2" function="internal">
        <lane id=":TS5_2_0" index="0" speed="13.89" length="14.40" shape="1951.60,-7.20,0.20 1951.60,7.20,0.20"/>
    </edge>
    <edge id=":TS5_3" function="internal">
        <lane id=":TS5_3_0" index="0" speed="13.89" length="14.40" shape="1942.80,-1.60,0.27 1957.20,-1.60,0.31"/>
    </edge>

    <edge id="-m0" from="G1" to="A0" priority="3">
        <lane id="-m0_0" index="0" speed="13.89" length="200.00" shape="200.00,1.60 0.00,1.60"/>
    </edge>
    <edge id="-m1" from="TS1" to="G1" priority="3">
        <lane id="-m1_0" index="0" speed="13.89" length="182.84" shape="382.80,1.60,3.66 200.00,1.60"/>
    </edge>
    <edge id="-m10" from="EXT" to="END" priority="3">
        <lane id="-m10_0" index="0" speed="13.89" length="300.00" shape="2850.00,1.60,3.20 2550.00,1.60,3.20"/>
    </edge>
    <edge id="-m2" from="G2" to="TS1" priority="3">
        <lane id="-m2_0" index="0" speed="13.89" length="202.84" shape="600.00,1.60,8.00 397.20,1.60,3.94"/>
    </edge>
    <edge id="-m3" from="G3" to="G2" priority="3">
        <lane id="-m3_0" index="0" speed="13.89" length="400.00" shape="1000.00,1.60,8.00 600.00,1.60,8.00"/>
    </edge>
    <edge id="-m4" from="TS3" to="G3" priority="3">
        <lane id="-m4_0" index="0" speed="13.89" length="162.81" shape="1162.80,1.60,6.37 1000.00,1.60,8.00"/>
    </edge>
    <edge id="-m5" from="G4" to="TS3" priority="3">
        <lane id="-m5_0" index="0" speed="13.89" length="172.83" shape="1350.00,1.60,2.70 1177.20,1.60,6.16"/>
    </edge>
    <edge id="-m6" from="G5" to="G4" priority="3">
        <lane id="-m6_0" index="0" speed="8.33" length="350.00" shape="1700.00,1.60,2.70 1350.00,1.60,2.70"/>
    </edge>
    <edge id="-m7" from="TS5" to="G5" priority="3">
        <lane id="-m7_0" index="0" speed="13.89" length="242.81" shape="1942.80,1.60,0.27 1700.00,1.60,2.70"/>
    </edge>
    <edge id="-m8" from="G6" to="TS5" priority="3">
        <lane id="-m8_0" index="0" speed="13.89" length="192.82" shape="2150.00,1.60,3.20 1957.20,1.60,0.31"/>
    </edge>
    <edge id="-m9" from="END" to="G6" priority="3">
        <lane id="-m9_0" index="0" speed="13.89" length="400.00" shape="2550.00,1.60,3.20 2150.00,1.60,3.20"/>
    </edge>
    <edge id="TS1_N_in" from="TS1_N" to="TS1" priority="2">
        <lane id="TS1_N_in_0" index="0" speed="13.89" length="142.80" shape="388.40,150.00,3.80 388.40,7.20,3.80"/>
    </edge>
    <edge id="TS1_N_out" from="TS1" to="TS1_N" priority="2">
        <lane id="TS1_N_out_0" index="0" speed="13.89" length="142.80" shape="391.60,7.20,3.80 391.60,150.00,3.80"/>
    </edge>
    <edge id="TS1_S_in" from="TS1_S" to="TS1" priority="2">
        <lane id="TS1_S_in_0" index="0" speed="13.89" length="142.80" shape="391.60,-150.00,3.80 391.60,-7.20,3.80"/>
    </edge>
    <edge id="TS1_S_out" from="TS1" to="TS1_S" priority="2">
        <lane id="TS1_S_out_0" index="0" speed="13.89" length="142.80" shape="388.40,-7.20,3.80 388.40,-150.00,3.80"/>
    </edge>
    <edge id="TS3_N_in" from="TS3_N" to="TS3" priority="2">
        <lane id="TS3_N_in_0" index="0" speed="13.89" length="142.80" shape="1168.40,150.00,6.30 1168.40,7.20,6.30"/>
    </edge>
    <edge id="TS3_N_out" from="TS3" to="TS3_N" priority="2">
        <lane id="TS3_N_out_0" index="0" speed="13.89" length="142.80" shape="1171.60,7.20,6.30 1171.60,150.00,6.30"/>
    </edge>
    <edge id="TS3_S_in" from="TS3_S" to="TS3" priority="2">
        <lane id="TS3_S_in_0" index="0" speed="13.89" length="142.80" shape="1171.60,-150.00,6.30 1171.60,-7.20,6.30"/>
    </edge>
    <edge id="TS3_S_out" from="TS3" to="TS3_S" priority="2">
        <lane id="TS3_S_out_0" index="0" speed="13.89" length="142.80" shape="1168.40,-7.20,6.30 1168.40,-150.00,6.30"/>
    </edge>
    <edge id="TS5_N_in" from="TS5_N" to="TS5" priority="2">
        <lane id="TS5_N_in_0" index="0" speed="13.89" length="142.80" shape="1948.40,150.00,0.20 1948.40,7.20,0.20"/>
    </edge>
    <edge id="TS5_N_out" from="TS5" to="TS5_N" priority="2">
        <lane id="TS5_N_out_0" index="0" speed="13.89" length="142.80" shape="1951.60,7.20,0.20 1951.60,150.00,0.20"/>
    </edge>
    <edge id="TS5_S_in" from="TS5_S" to="TS5" priority="2">
        <lane id="TS5_S_in_0" index="0" speed="13.89" length="142.80" shape="1951.60,-150.00,0.20 1951.60,-7.20,0.20"/>
    </edge>
    <edge id="TS5_S_out" from="TS5" to="TS5_S" priority="2">
        <lane id="TS5_S_out_0" index="0" speed="13.89" length="142.80" shape="1948.40,-7.20,0.20 1948.40,-150.00,0.20"/>
    </edge>
    <edge id="m0" from="A0" to="G1" priority="3">
        <lane id="m0_0" index="0" speed="13.89" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="m1" from="G1" to="TS1" priority="3">
        <lane id="m1_0" index="0" speed="13.89" length="182.84" shape="200.00,-1.60 382.80,-1.60,3.66"/>
    </edge>
    <edge id="m10" from="END" to="EXT" priority="3">
        <lane id="m10_0" index="0" speed="13.89" length="300.00" shape="2550.00,-1.60,3.20 2850.00,-1.60,3.20"/>
    </edge>
    <edge id="m2" from="TS1" to="G2" priority="3">
        <lane id="m2_0" index="0" speed="13.89" length="202.84" shape="397.20,-1.60,3.94 600.00,-1.60,8.00"/>
    </edge>
    <edge id="m3" from="G2" to="G3" priority="3">
        <lane id="m3_0" index="0" speed="13.89" length="400.00" shape="600.00,-1.60,8.00 1000.00,-1.60,8.00"/>
    </edge>
    <edge id="m4" from="G3" to="TS3" priority="3">
        <lane id="m4_0" index="0" speed="13.89" length="162.81" shape="1000.00,-1.60,8.00 1162.80,-1.60,6.37"/>
    </edge>
    <edge id="m5" from="TS3" to="G4" priority="3">
        <lane id="m5_0" index="0" speed="13.89" length="172.83" shape="1177.20,-1.60,6.16 1350.00,-1.60,2.70"/>
    </edge>
    <edge id="m6" from="G4" to="G5" priority="3">
        <lane id="m6_0" index="0" speed="8.33" length="350.00" shape="1350.00,-1.60,2.70 1700.00,-1.60,2.70"/>
    </edge>
    <edge id="m7" from="G5" to="TS5" priority="3">
        <lane id="m7_0" index="0" speed="13.89" length="242.81" shape="1700.00,-1.60,2.70 1942.80,-1.60,0.27"/>
    </edge>
    <edge id="m8" from="TS5" to="G6" priority="3">
        <lane id="m8_0" index="0" speed="13.89" length="192.82" shape="1957.20,-1.60,0.31 2150.00,-1.60,3.20"/>
    </edge>
    <edge id="m9" from="G6" to="END" priority="3">
        <lane id="m9_0" index="0" speed="13.89" length="400.00" shape="2150.00,-1.60,3.20 2550.00,-1.60,3.20"/>
    </edge>

    <tlLogic id="TS1" type="static" programID="0" offset="0">
        <phase duration="38" state="GGrr" name="main green"/>
        <phase duration="3"  state="yyrr"/>
        <phase duration="1"  state="rrrr"/>
        <phase duration="24" state="rrGG" name="side green"/>
        <phase duration="3"  state="rryy"/>
        <phase duration="1"  state="rrrr"/>
    </tlLogic>
    <tlLogic id="TS3" type="static" programID="0" offset="25">
        <phase duration="44" state="GGrr" name="main green"/>
        <phase duration="3"  state="yyrr"/>
        <phase duration="1"  state="rrrr"/>
        <phase duration="28" state="rrGG" name="side green"/>
        <phase duration="3"  state="rryy"/>
        <phase duration="1"  state="rrrr"/>
    </tlLogic>
    <tlLogic id="TS5" type="static" programID="0" offset="40">
        <phase duration="32" state="GGrr" name="main green"/>
        <phase duration="3"  state="yyrr"/>
        <phase duration="1"  state="rrrr"/>
        <phase duration="20" state="rrGG" name="side green"/>
        <phase duration="3"  state="rryy"/>
        <phase duration="1"  state="rrrr"/>
    </tlLogic>

    <junction id="A0" type="dead_end" x="0.00" y="0.00" incLanes="-m0_0" intLanes="" shape="0.00,0.00 0.00,3.20 0.00,0.00"/>
    <junction id="END" type="priority" x="2550.00" y="0.00" z="3.20" incLanes="-m10_0 m9_0" intLanes=":END_0_0 :END_1_0" shape="2550.00,3.20,3.20 2550.00,-3.20,3.20 2550.00,3.20,3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="EXT" type="dead_end" x="2850.00" y="0.00" z="3.20" incLanes="m10_0" intLanes="" shape="2850.00,0.00,3.20 2850.00,-3.20,3.20 2850.00,0.00,3.20"/>
    <junction id="G1" type="priority" x="200.00" y="0.00" incLanes="-m1_0 m0_0" intLanes=":G1_0_0 :G1_1_0" shape="200.00,3.20 200.00,-3.20 200.00,3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="G2" type="priority" x="600.00" y="0.00" z="8.00" incLanes="-m3_0 m2_0" intLanes=":G2_0_0 :G2_1_0" shape="600.00,3.20,8.00 600.00,-3.20,8.00 600.00,3.20,8.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="G3" type="priority" x="1000.00" y="0.00" z="8.00" incLanes="-m4_0 m3_0" intLanes=":G3_0_0 :G3_1_0" shape="1000.00,3.20,8.00 1000.00,-3.20,8.00 1000.00,3.20,8.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="G4" type="priority" x="1350.00" y="0.00" z="2.70" incLanes="-m6_0 m5_0" intLanes=":G4_0_0 :G4_1_0" shape="1350.00,3.20,2.70 1350.00,-3.20,2.70 1350.00,3.20,2.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="G5" type="priority" x="1700.00" y="0.00" z="2.70" incLanes="-m7_0 m6_0" intLanes=":G5_0_0 :G5_1_0" shape="1700.00,3.20,2.70 1700.00,-3.20,2.70 1700.00,3.20,2.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="G6" type="priority" x="2150.00" y="0.00" z="3.20" incLanes="-m9_0 m8_0" intLanes=":G6_0_0 :G6_1_0" shape="2150.00,3.20,3.20 2150.00,-3.20,3.20 2150.00,3.20,3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="TS1" type="traffic_light" x="390.00" y="0.00" z="3.80" incLanes="TS1_N_in_0 -m2_0 TS1_S_in_0 m1_0" intLanes=":TS1_0_0 :TS1_1_0 :TS1_2_0 :TS1_3_0" shape="386.80,7.20,3.80 393.20,7.20,3.80 393.64,4.98,3.80 394.20,4.20,3.80 394.98,3.64,3.80 395.98,3.31,3.80 397.20,3.20,3.80 397.20,-3.20,3.80 394.98,-3.64,3.80 394.20,-4.20,3.80 393.64,-4.98,3.80 393.31,-5.98,3.80 393.20,-7.20,3.80 386.80,-7.20,3.80 386.36,-4.98,3.80 385.80,-4.20,3.80 385.02,-3.64,3.80 384.02,-3.31,3.80 382.80,-3.20,3.80 382.80,3.20,3.80 385.02,3.64,3.80 385.80,4.20,3.80 386.36,4.98,3.80 386.69,5.98,3.80">
        <request index="0" response="1010" foes="1010" cont="0"/>
        <request index="1" response="0000" foes="0101" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="TS1_N" type="dead_end" x="390.00" y="150.00" z="3.80" incLanes="TS1_N_out_0" intLanes="" shape="390.00,150.00,3.80 393.20,150.00,3.80 390.00,150.00,3.80"/>
    <junction id="TS1_S" type="dead_end" x="390.00" y="-150.00" z="3.80" incLanes="TS1_S_out_0" intLanes="" shape="390.00,-150.00,3.80 386.80,-150.00,3.80 390.00,-150.00,3.80"/>
    <junction id="TS3" type="traffic_light" x="1170.00" y="0.00" z="6.30" incLanes="TS3_N_in_0 -m5_0 TS3_S_in_0 m4_0" intLanes=":TS3_0_0 :TS3_1_0 :TS3_2_0 :TS3_3_0" shape="1166.80,7.20,6.30 1173.20,7.20,6.30 1173.64,4.98,6.30 1174.20,4.20,6.30 1174.98,3.64,6.30 1175.98,3.31,6.30 1177.20,3.20,6.30 1177.20,-3.20,6.30 1174.98,-3.64,6.30 1174.20,-4.20,6.30 1173.64,-4.98,6.30 1173.31,-5.98,6.30 1173.20,-7.20,6.30 1166.80,-7.20,6.30 1166.36,-4.98,6.30 1165.80,-4.20,6.30 1165.02,-3.64,6.30 1164.02,-3.31,6.30 1162.80,-3.20,6.30 1162.80,3.20,6.30 1165.02,3.64,6.30 1165.80,4.20,6.30 1166.36,4.98,6.30 1166.69,5.98,6.30">
        <request index="0" response="1010" foes="1010" cont="0"/>
        <request index="1" response="0000" foes="0101" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="TS3_N" type="dead_end" x="1170.00" y="150.00" z="6.30" incLanes="TS3_N_out_0" intLanes="" shape="1170.00,150.00,6.30 1173.20,150.00,6.30 1170.00,150.00,6.30"/>
    <junction id="TS3_S" type="dead_end" x="1170.00" y="-150.00" z="6.30" incLanes="TS3_S_out_0" intLanes="" shape="1170.00,-150.00,6.30 1166.80,-150.00,6.30 1170.00,-150.00,6.30"/>
    <junction id="TS5" type="traffic_light" x="1950.00" y="0.00" z="0.20" incLanes="TS5_N_in_0 -m8_0 TS5_S_in_0 m7_0" intLanes=":TS5_0_0 :TS5_1_0 :TS5_2_0 :TS5_3_0" shape="1946.80,7.20,0.20 1953.20,7.20,0.20 1953.64,4.98,0.20 1954.20,4.20,0.20 1954.98,3.64,0.20 1955.98,3.31,0.20 1957.20,3.20,0.20 1957.20,-3.20,0.20 1954.98,-3.64,0.20 1954.20,-4.20,0.20 1953.64,-4.98,0.20 1953.31,-5.98,0.20 1953.20,-7.20,0.20 1946.80,-7.20,0.20 1946.36,-4.98,0.20 1945.80,-4.20,0.20 1945.02,-3.64,0.20 1944.02,-3.31,0.20 1942.80,-3.20,0.20 1942.80,3.20,0.20 1945.02,3.64,0.20 1945.80,4.20,0.20 1946.36,4.98,0.20 1946.69,5.98,0.20">
        <request index="0" response="1010" foes="1010" cont="0"/>
        <request index="1" response="0000" foes="0101" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="TS5_N" type="dead_end" x="1950.00" y="150.00" z="0.20" incLanes="TS5_N_out_0" intLanes="" shape="1950.00,150.00,0.20 1953.20,150.00,0.20 1950.00,150.00,0.20"/>
    <junction id="TS5_S" type="dead_end" x="1950.00" y="-150.00" z="0.20" incLanes="TS5_S_out_0" intLanes="" shape="1950.00,-150.00,0.20 1946.80,-150.00,0.20 1950.00,-150.00,0.20"/>

    <connection from="-m1" to="-m0" fromLane="0" toLane="0" via=":G1_0_0" dir="s" state="M"/>
    <connection from="-m10" to="-m9" fromLane="0" toLane="0" via=":END_0_0" dir="s" state="M"/>
    <connection from="-m2" to="-m1" fromLane="0" toLane="0" via=":TS1_1_0" tl="TS1" linkIndex="1" dir="s" state="O"/>
    <connection from="-m3" to="-m2" fromLane="0" toLane="0" via=":G2_0_0" dir="s" state="M"/>
    <connection from="-m4" to="-m3" fromLane="0" toLane="0" via=":G3_0_0" dir="s" state="M"/>
    <connection from="-m5" to="-m4" fromLane="0" toLane="0" via=":TS3_1_0" tl="TS3" linkIndex="1" dir="s" state="O"/>
    <connection from="-m6" to="-m5" fromLane="0" toLane="0" via=":G4_0_0" dir="s" state="M"/>
    <connection from="-m7" to="-m6" fromLane="0" toLane="0" via=":G5_0_0" dir="s" state="M"/>
    <connection from="-m8" to="-m7" fromLane="0" toLane="0" via=":TS5_1_0" tl="TS5" linkIndex="1" dir="s" state="O"/>
    <connection from="-m9" to="-m8" fromLane="0" toLane="0" via=":G6_0_0" dir="s" state="M"/>
    <connection from="TS1_N_in" to="TS1_S_out" fromLane="0" toLane="0" via=":TS1_0_0" tl="TS1" linkIndex="2" dir="s" state="o"/>
    <connection from="TS1_S_in" to="TS1_N_out" fromLane="0" toLane="0" via=":TS1_2_0" tl="TS1" linkIndex="3" dir="s" state="o"/>
    <connection from="TS3_N_in" to="TS3_S_out" fromLane="0" toLane="0" via=":TS3_0_0" tl="TS3" linkIndex="2" dir="s" state="o"/>
    <connection from="TS3_S_in" to="TS3_N_out" fromLane="0" toLane="0" via=":TS3_2_0" tl="TS3" linkIndex="3" dir="s" state="o"/>
    <connection from="TS5_N_in" to="TS5_S_out" fromLane="0" toLane="0" via=":TS5_0_0" tl="TS5" linkIndex="2" dir="s" state="o"/>
    <connection from="TS5_S_in" to="TS5_N_out" fromLane="0" toLane="0" via=":TS5_2_0" tl="TS5" linkIndex="3" dir="s" state="o"/>
    <connection from="m0" to="m1" fromLane="0" toLane="0" via=":G1_1_0" dir="s" state="M"/>
    <connection from="m1" to="m2" fromLane="0" toLane="0" via=":TS1_3_0" tl="TS1" linkIndex="0" dir="s" state="O"/>
    <connection from="m2" to="m3" fromLane="0" toLane="0" via=":G2_1_0" dir="s" state="M"/>
    <connection from="m3" to="m4" fromLane="0" toLane="0" via=":G3_1_0" dir="s" state="M"/>
    <connection from="m4" to="m5" fromLane="0" toLane="0" via=":TS3_3_0" tl="TS3" linkIndex="0" dir="s" state="O"/>
    <connection from="m5" to="m6" fromLane="0" toLane="0" via=":G4_1_0" dir="s" state="M"/>
    <connection from="m6" to="m7" fromLane="0" toLane="0" via=":G5_1_0" dir="s" state="M"/>
    <connection from="m7" to="m8" fromLane="0" toLane="0" via=":TS5_3_0" tl="TS5" linkIndex="0" dir="s" state="O"/>
    <connection from="m8" to="m9" fromLane="0" toLane="0" via=":G6_1_0" dir="s" state="M"/>
    <connection from="m9" to="m10" fromLane="0" toLane="0" via=":END_1_0" dir="s" state="M"/>

    <connection from=":END_0" to="-m9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":END_1" to="m10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_0" to="-m0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G1_1" to="m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_0" to="-m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G2_1" to="m3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_0" to="-m3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G3_1" to="m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_0" to="-m5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G4_1" to="m6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_0" to="-m6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G5_1" to="m7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_0" to="-m8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":G6_1" to="m9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS1_0" to="TS1_S_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS1_1" to="-m1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS1_2" to="TS1_N_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS1_3" to="m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS3_0" to="TS3_S_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS3_1" to="-m4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS3_2" to="TS3_N_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS3_3" to="m5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS5_0" to="TS5_S_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS5_1" to="-m7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS5_2" to="TS5_N_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":TS5_3" to="m8" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
