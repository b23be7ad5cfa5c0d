# Per-frame state of the lanegeo localizer.
uint8 INITIALIZING=0
uint8 TRACKING=1
uint8 DEGRADED=2
uint8 LOST=3

std_msgs/Header header           # stamp = the detection frame's stamp
uint8 state                      # INITIALIZING, TRACKING, DEGRADED or LOST
string reason                    # why the state is what it is (empty when TRACKING)
float64 pseudo_entropy           # S_i of the detections (Eq. 7), <= 0
float64 search_x_m               # tuned DC-SAC search area Phi_i (Eq. 8): |dx| bound, m
float64 search_y_m               # |dy| bound, m
float64 search_yaw_rad           # |dyaw| bound, rad
uint32 detection_points          # DA-LMR points of the detections
uint32 map_points                # map points in the local search region
uint32 inliers                   # associated detection points
float64 correction_x_m           # applied correction DeltaT* (vehicle frame), m
float64 correction_y_m
float64 correction_yaw_rad
float64 processing_time_ms       # time spent on this frame
uint64 frames_dropped            # frames dropped so far, all reasons
