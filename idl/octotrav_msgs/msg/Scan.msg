std_msgs/Header header  # stamp: time of the scan; frame_id: the map frame
geometry_msgs/Pose sensor_pose  # T_W_S: sensor pose in the map frame [m]
float32[] points  # x0 y0 z0 x1 y1 z1 ... [m, sensor frame]; size a multiple of 3
