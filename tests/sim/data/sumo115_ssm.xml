<?xml version="1.0" encoding="UTF-8"?>

<!-- Real output of SUMO 1.15.0's SSM device (Debian 12 package), options
     device.ssm.measures "TTC DRAC PET", device.ssm.thresholds "1.5 3.0 2.0", on the project's road
     (2 km, one lane per direction, netconvert opposites.guess, 0.1 s steps), CAV vType with
     param has.ssm.device=true. The <conflict> elements of four runs, copied unchanged, with the
     generator's configuration comment left out: -->
<SSMLog>
    <!-- libsumo, hand-driven CAVs (speed mode 0): c1 closing on the 5 m/s HDV h1 (logged for its
         DRAC 4.24; min TTC 1.67 s is above 1.5); c2 in the oncoming lane facing h2 (type 20). -->
    <conflict begin="3.30" end="39.90" ego="c1" foe="h1">
        <minTTC time="5.20" position="317.20,-1.60" type="2" value="1.67"/>
        <maxDRAC time="5.20" position="317.20,-1.60" type="2" value="4.24"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="15.10" end="39.90" ego="c2" foe="h2">
        <minTTC time="17.00" position="1081.22,1.60" type="20" value="1.17"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <!-- libsumo, two equipped CAVs, cav.a closing on cav.b: one encounter, one record per ego. -->
    <conflict begin="0.00" end="29.90" ego="cav.a" foe="cav.b">
        <minTTC time="1.70" position="548.50,-1.60" type="2" value="1.47"/>
        <maxDRAC time="1.60" position="548.00,-1.60" type="2" value="4.40"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="0.00" end="29.90" ego="cav.b" foe="cav.a">
        <minTTC time="1.70" position="548.50,-1.60" type="3" value="1.47"/>
        <maxDRAC time="1.60" position="548.00,-1.60" type="3" value="4.40"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <!-- sumo binary, 300 s of flows (seed 4), CAVs overtaking with LC2013 through the oncoming lane. -->
    <conflict begin="224.90" end="225.50" ego="cav.ba.6" foe="hdv.ab.16">
        <minTTC time="225.30" position="602.43,-1.60" type="20" value="1.35"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="231.00" end="231.80" ego="cav.ba.9" foe="hdv.ab.9">
        <minTTC time="231.60" position="1284.31,-1.60" type="20" value="1.20"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <!-- libsumo, CAV c returning 2 m in front of the 14 m/s HDV h and braking at 20 m/s² to 4 m/s:
         c is the leader (type 3). -->
    <conflict begin="8.50" end="29.90" ego="c" foe="h">
        <minTTC time="9.20" position="219.80,-1.60" type="3" value="0.67"/>
        <maxDRAC time="9.20" position="219.80,-1.60" type="3" value="2.70"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
</SSMLog>
