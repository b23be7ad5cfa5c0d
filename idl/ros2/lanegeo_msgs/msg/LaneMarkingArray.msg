# The lane markings of one camera frame.
std_msgs/Header header           # stamp = capture time, frame_id = vehicle frame
LaneMarking[] markings
