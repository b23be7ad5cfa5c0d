# One detected lane marking: a polyline in the vehicle frame (x forward, y left, metres).
uint8 UNKNOWN=0
uint8 SOLID=1
uint8 DASHED=2

uint8 type                       # UNKNOWN, SOLID or DASHED
geometry_msgs/Point[] points     # vehicle frame, m; z is ignored
float32 confidence               # [0, 1]
