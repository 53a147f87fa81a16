std_msgs/Header header  # stamp: server time of the change; frame: map
uint64 revision  # map revision after the change
float64 resolution  # voxel edge [m]
Voxel[] voxels  # changed voxels; a voxel no longer surface has state_ 2
