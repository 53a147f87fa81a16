std_msgs/Header header  # stamp: time of the measurement; frame_id: base
float64[4] angles_rad  # fl, fr, bl, br joint angles [rad], 0..2*pi, URDF convention
