<?xml version="1.0" encoding="UTF-8"?>



<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="5.00" minGap="2.50" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" color="179,179,179" accel="2.6" decel="4.5" sigma="0.5"/>
    <vehicle id="bg0" type="car" depart="0.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2B2 B2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg1" type="car" depart="3.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg2" type="car" depart="6.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg3" type="car" depart="9.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg4" type="car" depart="12.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg5" type="car" depart="15.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg6" type="car" depart="18.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1"/>
    </vehicle>
    <vehicle id="bg7" type="car" depart="21.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg8" type="car" depart="24.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg9" type="car" depart="27.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg10" type="car" depart="30.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3C3 C3D3 D3ND"/>
    </vehicle>
    <vehicle id="bg11" type="car" depart="33.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg12" type="car" depart="36.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg13" type="car" depart="39.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg14" type="car" depart="42.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg15" type="car" depart="45.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg16" type="car" depart="48.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg17" type="car" depart="51.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2C1 C1B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg18" type="car" depart="54.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg19" type="car" depart="57.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg20" type="car" depart="60.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg21" type="car" depart="63.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg22" type="car" depart="66.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg23" type="car" depart="69.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3C3 C3NC"/>
    </vehicle>
    <vehicle id="bg24" type="car" depart="72.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg25" type="car" depart="75.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg26" type="car" depart="78.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg27" type="car" depart="81.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg28" type="car" depart="84.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg29" type="car" depart="87.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg30" type="car" depart="90.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg31" type="car" depart="93.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg32" type="car" depart="96.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg33" type="car" depart="99.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg34" type="car" depart="102.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg35" type="car" depart="105.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg36" type="car" depart="108.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg37" type="car" depart="111.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg38" type="car" depart="114.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg39" type="car" depart="117.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg40" type="car" depart="120.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg41" type="car" depart="123.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg42" type="car" depart="126.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg43" type="car" depart="129.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg44" type="car" depart="132.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg45" type="car" depart="135.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg46" type="car" depart="138.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1E1"/>
    </vehicle>
    <vehicle id="bg47" type="car" depart="141.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg48" type="car" depart="144.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg49" type="car" depart="147.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg50" type="car" depart="150.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg51" type="car" depart="153.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg52" type="car" depart="156.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg53" type="car" depart="159.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2E2"/>
    </vehicle>
    <vehicle id="bg54" type="car" depart="162.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg55" type="car" depart="165.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg56" type="car" depart="168.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg57" type="car" depart="171.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3NC"/>
    </vehicle>
    <vehicle id="bg58" type="car" depart="174.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg59" type="car" depart="177.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg60" type="car" depart="180.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3NC"/>
    </vehicle>
    <vehicle id="bg61" type="car" depart="183.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg62" type="car" depart="186.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="bg63" type="car" depart="189.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="bg64" type="car" depart="192.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2C2 C2B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg65" type="car" depart="195.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg66" type="car" depart="198.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg67" type="car" depart="201.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg68" type="car" depart="204.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg69" type="car" depart="207.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0SB"/>
    </vehicle>
    <vehicle id="bg70" type="car" depart="210.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg71" type="car" depart="213.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg72" type="car" depart="216.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg73" type="car" depart="219.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg74" type="car" depart="222.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg75" type="car" depart="225.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg76" type="car" depart="228.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg77" type="car" depart="231.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg78" type="car" depart="234.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg79" type="car" depart="237.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg80" type="car" depart="240.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg81" type="car" depart="243.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg82" type="car" depart="246.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg83" type="car" depart="249.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2C2 C2D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg84" type="car" depart="252.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg85" type="car" depart="255.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg86" type="car" depart="258.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg87" type="car" depart="261.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg88" type="car" depart="264.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg89" type="car" depart="267.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg90" type="car" depart="270.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg91" type="car" depart="273.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2W2"/>
    </vehicle>
    <vehicle id="bg92" type="car" depart="276.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0C1 C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg93" type="car" depart="279.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg94" type="car" depart="282.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg95" type="car" depart="285.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg96" type="car" depart="288.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg97" type="car" depart="291.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg98" type="car" depart="294.00" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg99" type="car" depart="297.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg100" type="car" depart="300.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3D3 D3ND"/>
    </vehicle>
    <vehicle id="bg101" type="car" depart="303.00" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg102" type="car" depart="306.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg103" type="car" depart="309.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="bg104" type="car" depart="312.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg105" type="car" depart="315.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg106" type="car" depart="318.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg107" type="car" depart="321.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2W2"/>
    </vehicle>
    <vehicle id="bg108" type="car" depart="324.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg109" type="car" depart="327.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg110" type="car" depart="330.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg111" type="car" depart="333.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg112" type="car" depart="336.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg113" type="car" depart="339.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg114" type="car" depart="342.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg115" type="car" depart="345.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg116" type="car" depart="348.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg117" type="car" depart="351.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg118" type="car" depart="354.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg119" type="car" depart="357.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg120" type="car" depart="360.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg121" type="car" depart="363.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg122" type="car" depart="366.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg123" type="car" depart="369.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg124" type="car" depart="372.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg125" type="car" depart="375.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg126" type="car" depart="378.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg127" type="car" depart="381.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg128" type="car" depart="384.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg129" type="car" depart="387.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="bg130" type="car" depart="390.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg131" type="car" depart="393.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1E1"/>
    </vehicle>
    <vehicle id="bg132" type="car" depart="396.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg133" type="car" depart="399.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg134" type="car" depart="402.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg135" type="car" depart="405.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg136" type="car" depart="408.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg137" type="car" depart="411.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg138" type="car" depart="414.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg139" type="car" depart="417.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg140" type="car" depart="420.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg141" type="car" depart="423.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg142" type="car" depart="426.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg143" type="car" depart="429.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg144" type="car" depart="432.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg145" type="car" depart="435.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg146" type="car" depart="438.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg147" type="car" depart="441.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2A3 A3W3"/>
    </vehicle>
    <vehicle id="bg148" type="car" depart="444.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg149" type="car" depart="447.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg150" type="car" depart="450.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg151" type="car" depart="453.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg152" type="car" depart="456.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3W3"/>
    </vehicle>
    <vehicle id="bg153" type="car" depart="459.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg154" type="car" depart="462.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg155" type="car" depart="465.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg156" type="car" depart="468.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="bg157" type="car" depart="471.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg158" type="car" depart="474.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg159" type="car" depart="477.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg160" type="car" depart="480.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg161" type="car" depart="483.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg162" type="car" depart="486.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg163" type="car" depart="489.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg164" type="car" depart="492.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg165" type="car" depart="495.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg166" type="car" depart="498.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg167" type="car" depart="501.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg168" type="car" depart="504.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg169" type="car" depart="507.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg170" type="car" depart="510.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg171" type="car" depart="513.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg172" type="car" depart="516.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg173" type="car" depart="519.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg174" type="car" depart="522.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg175" type="car" depart="525.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg176" type="car" depart="528.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg177" type="car" depart="531.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg178" type="car" depart="534.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg179" type="car" depart="537.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg180" type="car" depart="540.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg181" type="car" depart="543.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg182" type="car" depart="546.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg183" type="car" depart="549.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg184" type="car" depart="552.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg185" type="car" depart="555.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg186" type="car" depart="558.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg187" type="car" depart="561.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="bg188" type="car" depart="564.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg189" type="car" depart="567.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2B2 B2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg190" type="car" depart="570.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg191" type="car" depart="573.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg192" type="car" depart="576.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg193" type="car" depart="579.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="bg194" type="car" depart="582.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg195" type="car" depart="585.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg196" type="car" depart="588.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg197" type="car" depart="591.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3B2 B2B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg198" type="car" depart="594.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg199" type="car" depart="597.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg200" type="car" depart="600.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg201" type="car" depart="603.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2W2"/>
    </vehicle>
    <vehicle id="bg202" type="car" depart="606.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg203" type="car" depart="609.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg204" type="car" depart="612.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg205" type="car" depart="615.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg206" type="car" depart="618.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg207" type="car" depart="621.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3NC"/>
    </vehicle>
    <vehicle id="bg208" type="car" depart="624.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg209" type="car" depart="627.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1B1 B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg210" type="car" depart="630.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg211" type="car" depart="633.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg212" type="car" depart="636.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg213" type="car" depart="639.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg214" type="car" depart="642.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg215" type="car" depart="645.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1E1"/>
    </vehicle>
    <vehicle id="bg216" type="car" depart="648.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg217" type="car" depart="651.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg218" type="car" depart="654.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="bg219" type="car" depart="657.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1C1 C1D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg220" type="car" depart="660.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg221" type="car" depart="663.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0C0 C0B0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg222" type="car" depart="666.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg223" type="car" depart="669.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg224" type="car" depart="672.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0 A0SA"/>
    </vehicle>
    <vehicle id="bg225" type="car" depart="675.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0A1 A1A2 A2W2"/>
    </vehicle>
    <vehicle id="bg226" type="car" depart="678.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2A3 A3W3"/>
    </vehicle>
    <vehicle id="bg227" type="car" depart="681.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg228" type="car" depart="684.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg229" type="car" depart="687.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg230" type="car" depart="690.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="bg231" type="car" depart="693.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="bg232" type="car" depart="696.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg233" type="car" depart="699.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2A3 A3W3"/>
    </vehicle>
    <vehicle id="bg234" type="car" depart="702.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="bg235" type="car" depart="705.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg236" type="car" depart="708.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg237" type="car" depart="711.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1W1"/>
    </vehicle>
    <vehicle id="bg238" type="car" depart="714.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg239" type="car" depart="717.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg240" type="car" depart="720.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg241" type="car" depart="723.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg242" type="car" depart="726.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="bg243" type="car" depart="729.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg244" type="car" depart="732.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="bg245" type="car" depart="735.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg246" type="car" depart="738.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1W1"/>
    </vehicle>
    <vehicle id="bg247" type="car" depart="741.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0B1 B1B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg248" type="car" depart="744.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg249" type="car" depart="747.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg250" type="car" depart="750.00" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg251" type="car" depart="753.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg252" type="car" depart="756.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="bg253" type="car" depart="759.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg254" type="car" depart="762.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="bg255" type="car" depart="765.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg256" type="car" depart="768.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg257" type="car" depart="771.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg258" type="car" depart="774.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg259" type="car" depart="777.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg260" type="car" depart="780.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="bg261" type="car" depart="783.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg262" type="car" depart="786.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg263" type="car" depart="789.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg264" type="car" depart="792.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg265" type="car" depart="795.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="bg266" type="car" depart="798.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg267" type="car" depart="801.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg268" type="car" depart="804.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0C0 C0B0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg269" type="car" depart="807.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg270" type="car" depart="810.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg271" type="car" depart="813.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg272" type="car" depart="816.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="bg273" type="car" depart="819.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg274" type="car" depart="822.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg275" type="car" depart="825.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg276" type="car" depart="828.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg277" type="car" depart="831.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg278" type="car" depart="834.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2C2 C2D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg279" type="car" depart="837.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg280" type="car" depart="840.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg281" type="car" depart="843.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg282" type="car" depart="846.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg283" type="car" depart="849.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg284" type="car" depart="852.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg285" type="car" depart="855.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg286" type="car" depart="858.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg287" type="car" depart="861.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="bg288" type="car" depart="864.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg289" type="car" depart="867.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg290" type="car" depart="870.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3NC"/>
    </vehicle>
    <vehicle id="bg291" type="car" depart="873.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="bg292" type="car" depart="876.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="bg293" type="car" depart="879.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg294" type="car" depart="882.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg295" type="car" depart="885.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg296" type="car" depart="888.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg297" type="car" depart="891.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg298" type="car" depart="894.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg299" type="car" depart="897.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg300" type="car" depart="900.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3C3 C3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg301" type="car" depart="903.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg302" type="car" depart="906.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg303" type="car" depart="909.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg304" type="car" depart="912.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg305" type="car" depart="915.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg306" type="car" depart="918.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg307" type="car" depart="921.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg308" type="car" depart="924.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg309" type="car" depart="927.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg310" type="car" depart="930.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3C3 C3D3 D3ND"/>
    </vehicle>
    <vehicle id="bg311" type="car" depart="933.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg312" type="car" depart="936.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0B0 B0SB"/>
    </vehicle>
    <vehicle id="bg313" type="car" depart="939.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1A0 A0B0 B0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg314" type="car" depart="942.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="bg315" type="car" depart="945.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0B0 B0A0 A0SA"/>
    </vehicle>
    <vehicle id="bg316" type="car" depart="948.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg317" type="car" depart="951.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="bg318" type="car" depart="954.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg319" type="car" depart="957.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg320" type="car" depart="960.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg321" type="car" depart="963.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg322" type="car" depart="966.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg323" type="car" depart="969.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="bg324" type="car" depart="972.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1C1 C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg325" type="car" depart="975.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg326" type="car" depart="978.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="bg327" type="car" depart="981.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="bg328" type="car" depart="984.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg329" type="car" depart="987.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="bg330" type="car" depart="990.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg331" type="car" depart="993.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg332" type="car" depart="996.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="bg333" type="car" depart="999.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg334" type="car" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="bg335" type="car" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg336" type="car" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg337" type="car" depart="1011.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg338" type="car" depart="1014.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg339" type="car" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg340" type="car" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg341" type="car" depart="1023.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="bg342" type="car" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg343" type="car" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg344" type="car" depart="1032.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg345" type="car" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="bg346" type="car" depart="1038.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg347" type="car" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg348" type="car" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg349" type="car" depart="1047.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3NC"/>
    </vehicle>
    <vehicle id="bg350" type="car" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="bg351" type="car" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg352" type="car" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="bg353" type="car" depart="1059.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg354" type="car" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="bg355" type="car" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg356" type="car" depart="1068.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1E1"/>
    </vehicle>
    <vehicle id="bg357" type="car" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg358" type="car" depart="1074.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg359" type="car" depart="1077.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg360" type="car" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg361" type="car" depart="1083.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg362" type="car" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg363" type="car" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3C3 C3D3 D3ND"/>
    </vehicle>
    <vehicle id="bg364" type="car" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3"/>
    </vehicle>
    <vehicle id="bg365" type="car" depart="1095.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg366" type="car" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3C3 C3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg367" type="car" depart="1101.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="bg368" type="car" depart="1104.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg369" type="car" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg370" type="car" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg371" type="car" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3B3 B3B2 B2B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="bg372" type="car" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg373" type="car" depart="1119.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg374" type="car" depart="1122.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg375" type="car" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="bg376" type="car" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg377" type="car" depart="1131.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg378" type="car" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg379" type="car" depart="1137.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="bg380" type="car" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg381" type="car" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="bg382" type="car" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg383" type="car" depart="1149.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    </vehicle>
    <vehicle id="bg384" type="car" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg385" type="car" depart="1155.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg386" type="car" depart="1158.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg387" type="car" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg388" type="car" depart="1164.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg389" type="car" depart="1167.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg390" type="car" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="bg391" type="car" depart="1173.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg392" type="car" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="bg393" type="car" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg394" type="car" depart="1182.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg395" type="car" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3C3 C3D3 D3ND"/>
    </vehicle>
    <vehicle id="bg396" type="car" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="bg397" type="car" depart="1191.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1W1"/>
    </vehicle>
    <vehicle id="bg398" type="car" depart="1194.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg399" type="car" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg400" type="car" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg401" type="car" depart="1203.00" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg402" type="car" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg403" type="car" depart="1209.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="bg404" type="car" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D2 D2E2"/>
    </vehicle>
    <vehicle id="bg405" type="car" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg406" type="car" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg407" type="car" depart="1221.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg408" type="car" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="bg409" type="car" depart="1227.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg410" type="car" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2B3 B3NB"/>
    </vehicle>
    <vehicle id="bg411" type="car" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1"/>
    </vehicle>
    <vehicle id="bg412" type="car" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg413" type="car" depart="1239.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg414" type="car" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg415" type="car" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="W3A3 A3A2 A2A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg416" type="car" depart="1248.00" departLane="best" departSpeed="max">
        <route edges="E2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="bg417" type="car" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg418" type="car" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2C1 C1C0 C0SC"/>
    </vehicle>
    <vehicle id="bg419" type="car" depart="1257.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg420" type="car" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="bg421" type="car" depart="1263.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg422" type="car" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="bg423" type="car" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg424" type="car" depart="1272.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2W2"/>
    </vehicle>
    <vehicle id="bg425" type="car" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="bg426" type="car" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="bg427" type="car" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3NC"/>
    </vehicle>
    <vehicle id="bg428" type="car" depart="1284.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg429" type="car" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2A1 A1A0 A0W0"/>
    </vehicle>
    <vehicle id="bg430" type="car" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0C0 C0B0 B0A0 A0W0"/>
    </vehicle>
    <vehicle id="bg431" type="car" depart="1293.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0E0"/>
    </vehicle>
    <vehicle id="bg432" type="car" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1B0 B0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg433" type="car" depart="1299.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1W1"/>
    </vehicle>
    <vehicle id="bg434" type="car" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3NC"/>
    </vehicle>
    <vehicle id="bg435" type="car" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2C2 C2D2 D2E2"/>
    </vehicle>
    <vehicle id="bg436" type="car" depart="1308.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg437" type="car" depart="1311.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg438" type="car" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg439" type="car" depart="1317.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="bg440" type="car" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg441" type="car" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg442" type="car" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3ND"/>
    </vehicle>
    <vehicle id="bg443" type="car" depart="1329.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="bg444" type="car" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2B2 B2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg445" type="car" depart="1335.00" departLane="best" departSpeed="max">
        <route edges="W2A2 A2B2 B2C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg446" type="car" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1C2 C2B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg447" type="car" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2A3 A3W3"/>
    </vehicle>
    <vehicle id="bg448" type="car" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="bg449" type="car" depart="1347.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg450" type="car" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0B0 B0B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg451" type="car" depart="1353.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2B2 B2A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg452" type="car" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1B2 B2A2 A2W2"/>
    </vehicle>
    <vehicle id="bg453" type="car" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg454" type="car" depart="1362.00" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0E0"/>
    </vehicle>
    <vehicle id="bg455" type="car" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="bg456" type="car" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2"/>
    </vehicle>
    <vehicle id="bg457" type="car" depart="1371.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg458" type="car" depart="1374.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg459" type="car" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg460" type="car" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="bg461" type="car" depart="1383.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1C1 C1C2 C2C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg462" type="car" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg463" type="car" depart="1389.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg464" type="car" depart="1392.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="bg465" type="car" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3W3"/>
    </vehicle>
    <vehicle id="bg466" type="car" depart="1398.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg467" type="car" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0 D0SD"/>
    </vehicle>
    <vehicle id="bg468" type="car" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="bg469" type="car" depart="1407.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1E1"/>
    </vehicle>
    <vehicle id="bg470" type="car" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg471" type="car" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0SA"/>
    </vehicle>
    <vehicle id="bg472" type="car" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1C1 C1D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="bg473" type="car" depart="1419.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="bg474" type="car" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="SAA0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="bg475" type="car" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0SA"/>
    </vehicle>
    <vehicle id="bg476" type="car" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg477" type="car" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0A1 A1A2 A2A3 A3NA"/>
    </vehicle>
    <vehicle id="bg478" type="car" depart="1434.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1B0 B0C0 C0SC"/>
    </vehicle>
    <vehicle id="bg479" type="car" depart="1437.00" departLane="best" departSpeed="max">
        <route edges="E0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg480" type="car" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="bg481" type="car" depart="1443.00" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="bg482" type="car" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="W1A1 A1B1 B1B0 B0SB"/>
    </vehicle>
    <vehicle id="bg483" type="car" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg484" type="car" depart="1452.00" departLane="best" departSpeed="max">
        <route edges="SDD0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3NA"/>
    </vehicle>
    <vehicle id="bg485" type="car" depart="1455.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2W2"/>
    </vehicle>
    <vehicle id="bg486" type="car" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="NBB3 B3B2 B2B1 B1B0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg487" type="car" depart="1461.00" departLane="best" departSpeed="max">
        <route edges="NDD3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="bg488" type="car" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="SCC0 C0C1 C1C2 C2C3 C3B3 B3NB"/>
    </vehicle>
    <vehicle id="bg489" type="car" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="SBB0 B0C0 C0D0 D0SD"/>
    </vehicle>
    <vehicle id="bg490" type="car" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="E1D1 D1D2 D2D3 D3E3"/>
    </vehicle>
    <vehicle id="bg491" type="car" depart="1473.00" departLane="best" departSpeed="max">
        <route edges="NAA3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="bg492" type="car" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="NCC3 C3C2 C2C1 C1B1 B1A1 A1W1"/>
    </vehicle>
    <vehicle id="bg493" type="car" depart="1479.00" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3W3"/>
    </vehicle>
    <vehicle id="bg494" type="car" depart="1482.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="bg495" type="car" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="bg496" type="car" depart="1488.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="bg497" type="car" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="bg498" type="car" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="W0A0 A0B0 B0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="bg499" type="car" depart="1497.00" departLane="best" departSpeed="max">
        <route edges="E3D3 D3C3 C3B3 B3NB"/>
    </vehicle>
</routes>
