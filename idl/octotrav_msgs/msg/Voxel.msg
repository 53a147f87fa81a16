bool found  # a surface voxel answered (false: the query point, state unknown)
uint16[3] key  # OctoMap key of the voxel (x, y, z) [voxel index]
geometry_msgs/Point center  # voxel centre [m, map frame]
int8 state  # 0 traversable, 1 non_traversable, 2 unknown
float32 t  # traversability cost in [0, 1], NaN when unknown
float32 sigma2  # variance of t_, NaN when unknown
uint8 flags  # bit 0: touched by a tactile contact
