import sys, math
ay, ayaw, bx, by, byaw = (float(v) for v in sys.argv[1:6])
def sumo_angle(yaw): return 90.0 - math.degrees(yaw)
# a: front centre at (94.95, ay)
afx, afy = 93.45, ay
acx, acy = afx - 2.25*math.cos(ayaw), afy - 2.25*math.sin(ayaw)
bcx, bcy = bx - 2.25*math.cos(byaw), by - 2.25*math.sin(byaw)
print(f'''<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="auto" length="4.5" width="1.8" maxSpeed="13.89" accel="2.5" decel="4.5" vClass="passenger" speedFactor="1" color="0,200,0">
        <param key="acodwa" value="1"/>
    </vType>
    <vType id="van" length="6.0" width="2.2" maxSpeed="13.89" accel="2.0" decel="4.5" vClass="delivery" speedFactor="1" color="200,200,200"/>
    <vehicle id="stopped" type="van" depart="0.00" departLane="0" departPos="100.00" departSpeed="0.00">
        <route edges="AB"/>
        <stop lane="AB_0" endPos="100.00" duration="1000.00"/>
    </vehicle>
    <vehicle id="a" type="auto" depart="0.00" departLane="0" departPos="50.00" departSpeed="0.00">
        <route edges="AB"/>
        <param key="start" value="{acx:.2f},{acy:.3f},{sumo_angle(ayaw):.2f}"/>
        <param key="goal" value="180.00,-1.60"/>
    </vehicle>
    <vehicle id="b" type="auto" depart="0.00" departLane="1" departPos="50.00" departSpeed="0.00">
        <route edges="AB"/>
        <param key="start" value="{bcx:.2f},{bcy:.3f},{sumo_angle(byaw):.2f}"/>
        <param key="goal" value="180.00,-1.60"/>
    </vehicle>
</routes>''')
