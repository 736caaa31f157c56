<?xml version="1.0" encoding="UTF-8"?>

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car_idm" length="4.80" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" width="1.80" carFollowModel="IDM" accel="2.0" decel="3.5" tau="1.2"/>
    <vehicle id="h0" type="car_idm" depart="0.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vType id="car" length="4.50" speedFactor="normc(1.00,0.10,0.20,2.00)" vClass="passenger" width="1.80" accel="2.6" decel="4.5" sigma="0.5" sigmaStep="1" tau="1.0"/>
    <vehicle id="h1" type="car" depart="0.30" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h2" type="car" depart="1.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h3" type="car" depart="2.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h4" type="car_idm" depart="2.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h5" type="car" depart="2.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h6" type="car_idm" depart="4.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h7" type="car" depart="7.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h8" type="car" depart="7.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h9" type="car" depart="8.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h10" type="car" depart="8.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h11" type="car" depart="9.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h12" type="car" depart="9.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h13" type="car" depart="9.20" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h14" type="car_idm" depart="9.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h15" type="car" depart="9.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h16" type="car_idm" depart="10.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h17" type="car" depart="13.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h18" type="car_idm" depart="14.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h19" type="car" depart="16.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h20" type="car_idm" depart="16.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h21" type="car" depart="17.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h22" type="car_idm" depart="17.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h23" type="car_idm" depart="19.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h24" type="car_idm" depart="19.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h25" type="car_idm" depart="21.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vType id="truck" length="12.00" maxSpeed="25.00" speedFactor="normc(1.00,0.05,0.20,2.00)" vClass="truck" width="2.50" accel="1.0" decel="3.5" sigma="0.3" sigmaStep="1"/>
    <vehicle id="h26" type="truck" depart="21.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h27" type="car" depart="22.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h28" type="car" depart="22.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h29" type="car_idm" depart="23.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h30" type="car_idm" depart="23.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h31" type="car_idm" depart="23.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h32" type="truck" depart="24.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h33" type="car" depart="24.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h34" type="car_idm" depart="24.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h35" type="car" depart="25.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h36" type="car" depart="27.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h37" type="car" depart="27.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h38" type="car" depart="27.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h39" type="car" depart="29.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h40" type="car" depart="31.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h41" type="car" depart="32.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h42" type="truck" depart="33.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h43" type="truck" depart="33.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h44" type="car" depart="35.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h45" type="car" depart="37.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h46" type="car" depart="40.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h47" type="truck" depart="41.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h48" type="car_idm" depart="42.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h49" type="car" depart="42.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h50" type="car_idm" depart="43.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h51" type="car_idm" depart="44.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h52" type="car_idm" depart="45.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h53" type="car" depart="45.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h54" type="car" depart="45.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h55" type="car_idm" depart="45.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h56" type="car" depart="45.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h57" type="car" depart="46.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h58" type="car" depart="46.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h59" type="car" depart="47.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h60" type="car" depart="48.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h61" type="car_idm" depart="49.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h62" type="car" depart="49.10" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h63" type="truck" depart="51.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h64" type="car" depart="52.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h65" type="car" depart="52.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h66" type="car" depart="52.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h67" type="car" depart="53.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h68" type="car_idm" depart="53.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h69" type="car" depart="53.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h70" type="car_idm" depart="54.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h71" type="truck" depart="54.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h72" type="car" depart="55.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h73" type="car" depart="58.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h74" type="car" depart="58.10" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h75" type="car" depart="59.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h76" type="car_idm" depart="59.10" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h77" type="car_idm" depart="59.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h78" type="truck" depart="62.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h79" type="car" depart="62.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h80" type="car" depart="62.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h81" type="car_idm" depart="64.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h82" type="car" depart="64.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h83" type="car" depart="64.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h84" type="car_idm" depart="65.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h85" type="car" depart="65.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h86" type="car" depart="65.90" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h87" type="car" depart="66.10" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h88" type="car_idm" depart="66.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h89" type="car" depart="67.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h90" type="car" depart="67.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h91" type="car_idm" depart="68.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h92" type="car_idm" depart="69.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h93" type="car" depart="69.70" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h94" type="car_idm" depart="70.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h95" type="car_idm" depart="71.10" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h96" type="car" depart="72.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h97" type="car_idm" depart="73.10" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h98" type="car" depart="73.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h99" type="car_idm" depart="74.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h100" type="car" depart="75.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h101" type="car" depart="77.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h102" type="car" depart="77.90" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h103" type="car" depart="79.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h104" type="car" depart="81.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h105" type="car" depart="83.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h106" type="car" depart="84.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h107" type="car" depart="85.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h108" type="car" depart="86.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h109" type="car" depart="86.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h110" type="car_idm" depart="86.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h111" type="car" depart="87.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h112" type="car" depart="87.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h113" type="car" depart="88.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h114" type="car_idm" depart="88.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h115" type="car_idm" depart="89.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h116" type="car" depart="90.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h117" type="car" depart="91.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h118" type="car" depart="91.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h119" type="car_idm" depart="91.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h120" type="car" depart="91.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h121" type="car" depart="91.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h122" type="car_idm" depart="92.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h123" type="car_idm" depart="94.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h124" type="car" depart="94.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h125" type="car" depart="96.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h126" type="truck" depart="96.30" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h127" type="car_idm" depart="96.90" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h128" type="car" depart="97.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h129" type="truck" depart="98.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h130" type="truck" depart="98.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h131" type="truck" depart="100.50" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h132" type="car" depart="101.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h133" type="car_idm" depart="103.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h134" type="car_idm" depart="103.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h135" type="car" depart="104.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h136" type="car_idm" depart="105.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h137" type="car" depart="106.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h138" type="car_idm" depart="106.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h139" type="car_idm" depart="107.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h140" type="car_idm" depart="110.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h141" type="car_idm" depart="111.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h142" type="truck" depart="111.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h143" type="car" depart="111.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h144" type="car" depart="111.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h145" type="car" depart="112.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h146" type="car" depart="112.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h147" type="car" depart="113.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h148" type="car_idm" depart="114.20" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h149" type="car" depart="114.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h150" type="car" depart="115.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h151" type="truck" depart="115.20" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h152" type="car_idm" depart="115.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h153" type="car" depart="117.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h154" type="car" depart="119.20" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h155" type="car_idm" depart="120.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h156" type="car" depart="120.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h157" type="car" depart="122.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h158" type="car_idm" depart="122.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h159" type="car_idm" depart="123.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h160" type="truck" depart="124.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h161" type="car" depart="126.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h162" type="truck" depart="126.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h163" type="car" depart="128.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h164" type="car" depart="129.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h165" type="car" depart="129.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h166" type="truck" depart="130.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h167" type="car" depart="131.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h168" type="car" depart="131.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h169" type="car_idm" depart="132.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h170" type="car" depart="132.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h171" type="car" depart="135.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h172" type="car_idm" depart="135.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h173" type="car" depart="135.90" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h174" type="car" depart="136.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h175" type="car" depart="137.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h176" type="car" depart="138.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h177" type="car_idm" depart="138.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h178" type="car" depart="138.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h179" type="car" depart="140.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h180" type="truck" depart="140.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h181" type="car" depart="141.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h182" type="car_idm" depart="141.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h183" type="car" depart="141.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h184" type="car" depart="141.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h185" type="car" depart="143.20" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h186" type="car_idm" depart="143.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h187" type="car" depart="144.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h188" type="car" depart="144.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h189" type="truck" depart="144.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h190" type="car_idm" depart="144.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h191" type="car" depart="144.70" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h192" type="car" depart="145.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h193" type="car_idm" depart="145.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h194" type="car" depart="146.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h195" type="car_idm" depart="146.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h196" type="car" depart="147.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h197" type="car" depart="149.80" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h198" type="truck" depart="150.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h199" type="truck" depart="151.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h200" type="car_idm" depart="154.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h201" type="car" depart="155.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h202" type="car" depart="155.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h203" type="car_idm" depart="156.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h204" type="car" depart="158.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h205" type="car_idm" depart="159.80" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h206" type="car_idm" depart="160.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h207" type="car_idm" depart="161.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h208" type="car" depart="161.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h209" type="car" depart="162.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h210" type="car" depart="162.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h211" type="car_idm" depart="164.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h212" type="car" depart="165.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h213" type="car_idm" depart="165.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h214" type="car_idm" depart="167.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h215" type="car" depart="167.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h216" type="car" depart="168.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h217" type="car" depart="171.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h218" type="truck" depart="171.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h219" type="car" depart="172.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h220" type="car" depart="173.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h221" type="truck" depart="173.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h222" type="car" depart="174.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h223" type="car" depart="175.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h224" type="car" depart="175.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h225" type="truck" depart="176.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h226" type="car" depart="178.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h227" type="car" depart="178.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h228" type="car" depart="179.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h229" type="car" depart="180.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h230" type="truck" depart="181.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h231" type="car" depart="181.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h232" type="car" depart="181.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h233" type="car" depart="181.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h234" type="truck" depart="182.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h235" type="car" depart="183.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h236" type="car" depart="183.70" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h237" type="car" depart="184.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h238" type="truck" depart="185.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h239" type="car" depart="185.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h240" type="car_idm" depart="185.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h241" type="truck" depart="188.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h242" type="car" depart="188.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h243" type="car_idm" depart="188.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h244" type="truck" depart="189.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h245" type="car_idm" depart="191.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h246" type="car" depart="192.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h247" type="car" depart="193.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h248" type="car_idm" depart="193.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h249" type="car" depart="193.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h250" type="car_idm" depart="193.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h251" type="car" depart="193.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h252" type="car" depart="193.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h253" type="truck" depart="194.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h254" type="car" depart="195.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h255" type="car" depart="197.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h256" type="car" depart="200.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h257" type="car" depart="200.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h258" type="car" depart="205.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h259" type="car" depart="206.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h260" type="car" depart="206.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h261" type="car_idm" depart="207.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h262" type="truck" depart="210.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h263" type="car_idm" depart="216.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h264" type="car_idm" depart="217.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h265" type="truck" depart="225.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h266" type="truck" depart="227.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h267" type="car" depart="227.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h268" type="car_idm" depart="228.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h269" type="car_idm" depart="230.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h270" type="car" depart="230.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h271" type="car" depart="231.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h272" type="car" depart="232.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h273" type="car_idm" depart="235.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h274" type="car" depart="237.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h275" type="car" depart="239.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h276" type="car_idm" depart="243.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h277" type="car_idm" depart="249.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h278" type="car" depart="254.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h279" type="car_idm" depart="261.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h280" type="car_idm" depart="262.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h281" type="car_idm" depart="262.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h282" type="truck" depart="268.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h283" type="car" depart="269.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h284" type="truck" depart="269.10" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h285" type="car_idm" depart="269.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h286" type="car_idm" depart="271.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h287" type="car_idm" depart="274.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h288" type="car_idm" depart="281.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h289" type="car" depart="283.30" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h290" type="car" depart="286.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h291" type="car_idm" depart="288.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h292" type="car" depart="289.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h293" type="car" depart="290.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h294" type="car_idm" depart="294.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h295" type="truck" depart="295.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h296" type="car" depart="297.30" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h297" type="car_idm" depart="301.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h298" type="car_idm" depart="302.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h299" type="car" depart="303.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h300" type="car" depart="304.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h301" type="car_idm" depart="305.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h302" type="car" depart="305.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h303" type="car" depart="314.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h304" type="car" depart="314.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h305" type="car_idm" depart="315.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h306" type="car" depart="316.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h307" type="car" depart="318.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h308" type="car" depart="321.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h309" type="truck" depart="322.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h310" type="car_idm" depart="322.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h311" type="car" depart="323.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h312" type="car" depart="324.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h313" type="car" depart="329.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h314" type="car" depart="331.80" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h315" type="car" depart="340.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h316" type="car_idm" depart="345.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h317" type="car" depart="345.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h318" type="car" depart="346.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h319" type="car" depart="352.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h320" type="car" depart="353.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h321" type="car_idm" depart="356.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h322" type="car" depart="356.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h323" type="car_idm" depart="359.10" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h324" type="car_idm" depart="360.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h325" type="truck" depart="376.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h326" type="car" depart="376.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h327" type="car_idm" depart="380.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h328" type="car" depart="380.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h329" type="car_idm" depart="382.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h330" type="car_idm" depart="383.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h331" type="car" depart="386.30" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h332" type="car" depart="387.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h333" type="car" depart="388.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h334" type="car" depart="389.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h335" type="truck" depart="393.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h336" type="car_idm" depart="395.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h337" type="car_idm" depart="395.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h338" type="car" depart="398.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h339" type="car_idm" depart="399.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h340" type="car" depart="400.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h341" type="car" depart="403.50" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h342" type="car_idm" depart="404.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h343" type="car" depart="404.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h344" type="truck" depart="404.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h345" type="car_idm" depart="405.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h346" type="car" depart="405.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h347" type="car" depart="405.20" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h348" type="car" depart="406.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h349" type="car_idm" depart="406.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h350" type="car_idm" depart="406.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h351" type="car" depart="407.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h352" type="car" depart="407.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h353" type="car" depart="407.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h354" type="car" depart="409.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h355" type="car" depart="409.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h356" type="car" depart="411.20" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h357" type="car" depart="416.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h358" type="car" depart="416.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h359" type="car" depart="417.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h360" type="car_idm" depart="419.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h361" type="car" depart="420.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h362" type="car_idm" depart="422.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h363" type="car" depart="422.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h364" type="car_idm" depart="423.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h365" type="car" depart="423.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h366" type="car" depart="424.50" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h367" type="car" depart="424.70" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h368" type="car" depart="425.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h369" type="truck" depart="426.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h370" type="car_idm" depart="427.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h371" type="car" depart="429.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h372" type="car" depart="431.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h373" type="car_idm" depart="431.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h374" type="car" depart="432.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h375" type="car" depart="434.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h376" type="car" depart="435.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h377" type="car" depart="436.50" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h378" type="car_idm" depart="436.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h379" type="car_idm" depart="437.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h380" type="car" depart="442.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h381" type="car" depart="442.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h382" type="car" depart="442.50" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h383" type="car_idm" depart="443.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h384" type="car_idm" depart="445.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h385" type="car" depart="445.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h386" type="car_idm" depart="445.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h387" type="car" depart="445.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h388" type="truck" depart="445.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h389" type="car" depart="446.00" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h390" type="car_idm" depart="446.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h391" type="car" depart="450.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h392" type="car" depart="450.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h393" type="car_idm" depart="451.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h394" type="car_idm" depart="452.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h395" type="car" depart="453.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h396" type="car" depart="455.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h397" type="car" depart="455.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h398" type="truck" depart="456.50" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h399" type="car" depart="457.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h400" type="car_idm" depart="458.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h401" type="car_idm" depart="458.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h402" type="car" depart="461.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h403" type="car" depart="461.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h404" type="car" depart="462.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h405" type="truck" depart="462.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h406" type="car_idm" depart="464.50" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h407" type="car" depart="464.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h408" type="car_idm" depart="465.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h409" type="car_idm" depart="468.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h410" type="car" depart="468.50" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h411" type="car_idm" depart="468.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h412" type="car" depart="469.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h413" type="car" depart="471.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h414" type="car_idm" depart="474.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h415" type="car" depart="477.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h416" type="car" depart="478.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h417" type="car_idm" depart="478.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h418" type="car_idm" depart="479.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h419" type="truck" depart="479.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h420" type="car" depart="480.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h421" type="car" depart="480.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h422" type="truck" depart="481.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h423" type="car" depart="483.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h424" type="car" depart="484.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h425" type="car" depart="484.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h426" type="car" depart="484.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h427" type="car" depart="484.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h428" type="car" depart="485.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h429" type="car" depart="486.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h430" type="car" depart="486.90" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h431" type="car" depart="487.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h432" type="car_idm" depart="488.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h433" type="car" depart="489.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h434" type="car" depart="489.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h435" type="car" depart="494.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h436" type="car" depart="494.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h437" type="car_idm" depart="495.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h438" type="car_idm" depart="499.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h439" type="car_idm" depart="500.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h440" type="truck" depart="502.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h441" type="car" depart="502.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h442" type="car" depart="503.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h443" type="car" depart="503.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h444" type="car" depart="504.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h445" type="car_idm" depart="505.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h446" type="car" depart="505.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h447" type="truck" depart="506.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h448" type="car_idm" depart="506.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h449" type="car" depart="507.10" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h450" type="car_idm" depart="508.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h451" type="car_idm" depart="508.80" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h452" type="car" depart="509.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h453" type="car_idm" depart="510.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h454" type="car_idm" depart="510.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h455" type="car" depart="514.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h456" type="truck" depart="514.30" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h457" type="car" depart="518.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h458" type="car_idm" depart="518.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h459" type="car_idm" depart="520.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h460" type="car" depart="520.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h461" type="car" depart="522.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h462" type="car" depart="522.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h463" type="car" depart="525.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h464" type="car" depart="526.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h465" type="car" depart="528.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h466" type="car_idm" depart="528.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h467" type="car" depart="528.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h468" type="car_idm" depart="529.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h469" type="car" depart="529.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h470" type="car" depart="530.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h471" type="car" depart="531.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h472" type="car_idm" depart="531.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h473" type="car_idm" depart="532.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h474" type="car_idm" depart="533.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h475" type="car" depart="534.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h476" type="car" depart="535.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h477" type="car" depart="536.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h478" type="car" depart="536.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h479" type="car" depart="540.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h480" type="car" depart="540.90" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h481" type="car" depart="541.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h482" type="car_idm" depart="543.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h483" type="car_idm" depart="544.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h484" type="car" depart="544.70" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h485" type="car_idm" depart="544.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h486" type="car" depart="545.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h487" type="car" depart="546.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h488" type="car" depart="547.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h489" type="car" depart="547.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h490" type="car_idm" depart="550.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h491" type="truck" depart="550.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h492" type="truck" depart="550.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h493" type="truck" depart="550.50" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h494" type="car_idm" depart="550.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h495" type="car" depart="551.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h496" type="car" depart="552.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h497" type="car_idm" depart="552.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h498" type="car_idm" depart="552.50" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h499" type="car" depart="552.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h500" type="car" depart="554.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h501" type="car" depart="554.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h502" type="truck" depart="555.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h503" type="car" depart="556.40" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h504" type="car_idm" depart="556.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h505" type="car" depart="557.20" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h506" type="car" depart="557.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h507" type="car" depart="558.40" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h508" type="car" depart="559.80" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h509" type="car" depart="560.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h510" type="car" depart="561.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h511" type="car_idm" depart="562.00" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h512" type="car_idm" depart="562.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h513" type="car" depart="562.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h514" type="car" depart="563.30" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h515" type="car_idm" depart="564.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h516" type="car" depart="564.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h517" type="car" depart="564.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h518" type="car_idm" depart="566.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h519" type="car" depart="568.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h520" type="car_idm" depart="568.80" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h521" type="car_idm" depart="568.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h522" type="car" depart="569.60" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h523" type="car" depart="569.70" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h524" type="car" depart="570.00" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h525" type="car" depart="570.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h526" type="car" depart="571.10" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h527" type="car_idm" depart="572.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h528" type="car" depart="573.60" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h529" type="truck" depart="574.30" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h530" type="car_idm" depart="576.50" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h531" type="car" depart="579.40" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h532" type="car" depart="579.90" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h533" type="car" depart="580.80" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h534" type="car" depart="584.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge off0"/>
    </vehicle>
    <vehicle id="h535" type="car" depart="584.70" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a off1"/>
    </vehicle>
    <vehicle id="h536" type="car" depart="585.60" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h537" type="car" depart="590.70" departLane="best" departSpeed="max">
        <route edges="on0 main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h538" type="car" depart="590.80" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h539" type="car" depart="592.30" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h540" type="car" depart="594.10" departLane="best" departSpeed="max">
        <route edges="on1 mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h541" type="car_idm" depart="594.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h542" type="car" depart="595.90" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
    <vehicle id="h543" type="car_idm" depart="599.20" departLane="best" departSpeed="max">
        <route edges="main0a main0a-AddedOffRampEdge main0b main1a-AddedOnRampEdge main1a main1b mainend-AddedOnRampEdge mainend"/>
    </vehicle>
</routes>
