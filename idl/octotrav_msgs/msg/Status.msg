std_msgs/Header header  # stamp: server time; frame_id: the map frame
uint64 revision  # map revision
float64 resolution  # voxel edge [m]
geometry_msgs/Point bounds_min  # lower corner of known space [m, map]
geometry_msgs/Point bounds_max  # upper corner of known space [m, map]
uint64 leaf_nodes  # leaf nodes of the octree
uint64 occupied_voxels  # equation (2) occupied leaves
uint64 free_voxels  # equation (2) free leaves
uint64 surface_voxels  # occupied leaves with free space above
uint64 traversable  # surface voxels traversable
uint64 non_traversable  # surface voxels non-traversable
uint64 unknown_surface  # surface voxels unknown
uint64 touched  # voxels touched by tactile contacts
uint64 scans  # scans folded in since start
uint64 poses  # poses accepted since start
uint64 flipper_states  # flipper states accepted since start
uint64 tactile_frames  # tactile frames accepted since start
float64 scan_rate_hz  # scans received per second, recent average [Hz]
float64 pose_rate_hz  # poses received per second [Hz]
float64 flipper_rate_hz  # flipper states received per second [Hz]
float64 tactile_rate_hz  # tactile frames received per second [Hz]
RefusedCount[] refused  # refused inputs and requests by reason
string last_error  # message of the last refusal, empty when none
