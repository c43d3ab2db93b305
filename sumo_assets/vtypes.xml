<?xml version="1.0" encoding="UTF-8"?>
<!-- Vehicle types of the kit. Masses are set explicitly (SUMO's default truck is 4500 kg); the
     heterogeneous mix of the paper uses all four, the homogeneous mix only "car".
     Emission classes are SUMO's HBEFA 4.2 subsegments (https://sumo.dlr.de/docs/Models/Emissions/HBEFA4-based.html). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" vClass="passenger" length="5.0" minGap="2.5" maxSpeed="13.89" accel="2.6" decel="4.5" mass="1500"
           emissionClass="HBEFA4/PC_petrol_Euro-6ab" guiShape="passenger" color="0.2,0.4,0.9"/>
    <vType id="truck" vClass="truck" length="7.5" minGap="2.5" maxSpeed="13.89" accel="1.3" decel="4.0" mass="8000"
           emissionClass="HBEFA4/RT_gt7_5-12t_Euro-VI_A-C" guiShape="truck" color="0.6,0.4,0.2"/>
    <vType id="bus" vClass="bus" length="12.0" minGap="2.5" maxSpeed="13.89" accel="1.2" decel="4.0" mass="12000"
           emissionClass="HBEFA4/UBus_Midi_le15t_Euro-VI_A-C" guiShape="bus" color="0.9,0.6,0.1"/>
    <vType id="motorcycle" vClass="motorcycle" length="2.2" minGap="2.0" maxSpeed="13.89" accel="4.0" decel="7.0" mass="200"
           emissionClass="HBEFA4/MC_4S_gt250cc_Euro-5" guiShape="motorcycle" color="0.2,0.7,0.3"/>
</routes>
