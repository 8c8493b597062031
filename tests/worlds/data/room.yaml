# ROS map_server map: 10 x 8 pixels of 0.5 m, a closed room with one interior wall.
image: room.pgm
resolution: 0.5
origin: [-1.0, -2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
