<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 16:06:10 by Eclipse SUMO libsumo Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/libsumoConfiguration.xsd">

    <input>
        <net-file value="/tmp/ssm-probe/demo-ssm/network/road.net.xml"/>
        <additional-files value="/tmp/ssm-probe/demo-ssm/network/vehicles.add.xml"/>
    </input>

    <time>
        <begin value="0"/>
        <step-length value="0.100000"/>
    </time>

    <processing>
        <collision.action value="remove"/>
        <collision.check-junctions value="true"/>
        <collision.mingap-factor value="0"/>
        <time-to-teleport value="120.000000"/>
        <lanechange.duration value="0"/>
        <emergencydecel.warning-threshold value="0.0001"/>
    </processing>

    <report>
        <no-warnings value="true"/>
        <error-log value="/tmp/ssm-probe/demo-ssm/sumo-errors.log"/>
        <duration-log.disable value="true"/>
        <no-step-log value="true"/>
    </report>

    <ssm_device>
        <device.ssm.measures value="TTC DRAC PET"/>
        <device.ssm.thresholds value="1.5 3 2"/>
        <device.ssm.range value="100"/>
        <device.ssm.file value="/tmp/ssm-probe/demo-ssm/sumo-ssm.xml"/>
    </ssm_device>

    <random_number>
        <seed value="7"/>
    </random_number>

</configuration>
-->

<SSMLog>
    <conflict begin="38.60" end="56.50" ego="cav.ba.0" foe="hdv.ba.2">
        <minTTC time="46.90" position="1660.52,1.60" type="2" value="1.48"/>
        <maxDRAC time="46.90" position="1660.52,1.60" type="2" value="3.36"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="42.20" end="56.50" ego="cav.ba.0" foe="hdv.ba.1">
        <minTTC time="51.40" position="1571.74,1.60" type="2" value="1.42"/>
        <maxDRAC time="51.40" position="1571.74,1.60" type="2" value="3.37"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="39.90" end="64.20" ego="cav.ab.1" foe="hdv.ab.0">
        <minTTC time="47.90" position="228.69,-1.60" type="2" value="1.33"/>
        <maxDRAC time="47.90" position="228.69,-1.60" type="2" value="3.87"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="61.40" end="86.30" ego="cav.ba.1" foe="hdv.ba.5">
        <minTTC time="66.40" position="1880.98,1.60" type="2" value="1.41"/>
        <maxDRAC time="66.40" position="1880.98,1.60" type="2" value="3.51"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="71.90" end="100.50" ego="cav.ba.1" foe="hdv.ba.4">
        <minTTC time="82.90" position="1574.98,1.60" type="2" value="1.33"/>
        <maxDRAC time="82.90" position="1574.98,1.60" type="2" value="3.71"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="81.30" end="105.90" ego="cav.ba.1" foe="hdv.ba.3">
        <minTTC time="89.40" position="1443.64,1.60" type="2" value="1.29"/>
        <maxDRAC time="89.40" position="1443.64,1.60" type="2" value="4.35"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="85.30" end="114.60" ego="cav.ab.3" foe="hdv.ab.1">
        <minTTC time="95.40" position="367.01,-1.60" type="2" value="1.47"/>
        <maxDRAC time="95.40" position="367.01,-1.60" type="2" value="2.96"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="97.90" end="122.00" ego="cav.ba.3" foe="hdv.ba.6">
        <minTTC time="104.90" position="1839.09,1.60" type="2" value="1.52"/>
        <maxDRAC time="104.90" position="1839.09,1.60" type="2" value="3.40"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="98.00" end="122.30" ego="cav.ab.2" foe="hdv.ab.0">
        <minTTC time="105.90" position="755.69,-1.60" type="2" value="1.29"/>
        <maxDRAC time="105.90" position="755.69,-1.60" type="2" value="4.36"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="101.60" end="136.00" ego="cav.ba.1" foe="hdv.ba.2">
        <minTTC time="109.90" position="1033.23,1.60" type="2" value="1.42"/>
        <maxDRAC time="109.90" position="1033.23,1.60" type="2" value="3.70"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="118.50" end="141.60" ego="cav.ba.4" foe="hdv.ba.6">
        <minTTC time="124.90" position="1650.82,1.60" type="2" value="1.39"/>
        <maxDRAC time="124.90" position="1650.82,1.60" type="2" value="3.69"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="140.00" end="144.10" ego="cav.ba.2" foe="hdv.ab.0">
        <minTTC time="143.90" position="1118.99,-1.60" type="20" value="1.18"/>
        <maxDRAC time="NA" position="NA" type="NA" value="NA"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="162.00" end="179.90" ego="cav.ba.2" foe="hdv.ba.4">
        <minTTC time="170.00" position="722.86,1.60" type="2" value="1.18"/>
        <maxDRAC time="170.00" position="722.86,1.60" type="2" value="4.13"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="152.50" end="179.90" ego="cav.ba.3" foe="hdv.ba.5">
        <minTTC time="162.40" position="897.12,1.60" type="2" value="1.45"/>
        <maxDRAC time="162.40" position="897.12,1.60" type="2" value="3.09"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="157.60" end="179.90" ego="cav.ba.4" foe="hdv.ba.5">
        <minTTC time="166.40" position="855.60,1.60" type="2" value="1.51"/>
        <maxDRAC time="166.40" position="855.60,1.60" type="2" value="3.23"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="158.50" end="179.90" ego="cav.ba.5" foe="hdv.ba.10">
        <minTTC time="166.90" position="1668.57,1.60" type="2" value="1.60"/>
        <maxDRAC time="166.90" position="1668.57,1.60" type="2" value="3.23"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
</SSMLog>
