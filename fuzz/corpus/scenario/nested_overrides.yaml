#set faults[1].severity=0.5
#set faults[2]={type: contact_loss}
#set randomize={wall_yaw_deg: 2}
#set mission.trajectory=[1, 2]
name: nested
faults: [{type: slip, severity: 0.2}, {type: sensor_bias}]
