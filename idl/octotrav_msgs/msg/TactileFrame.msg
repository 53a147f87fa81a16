std_msgs/Header header  # stamp: time of the frame; frame_id: pad frame
string module_id  # id of the module: MAC address of its radio, "a4:cf:12:00:00:01"
uint16 rows  # contact points along the pad's x axis (15 chassis, 4 flipper)
uint16 cols  # contact points along the pad's y axis (15 chassis, 4 flipper)
float32[] raw  # rows_ * cols_ raw readings, row-major [sensor counts]
