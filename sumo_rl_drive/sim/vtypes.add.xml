<?xml version="1.0" encoding="UTF-8"?>
<!-- Background vehicle kinds besides the car (sim/config.py VEHICLE_KINDS): SUMO's own vTypes
     of these classes, with SUMO's class defaults (length, width, speeds, acceleration). Loaded
     into every session by sim/engine.py. -->
<additional>
    <vType id="srd_truck" vClass="truck" color="200,120,40"/>
    <vType id="srd_bus" vClass="bus" color="240,200,40"/>
    <vType id="srd_motorcycle" vClass="motorcycle" color="160,60,200"/>
</additional>
