# A 3 x 2 sample heightmap, 1 m cells, white = 0.2 m above the -0.5 m offset.
terrain: {type: heightmap, image: ramp.pgm, cell: 1.0, height_scale: 0.2, height_offset: -0.5}
start: {position: [0.5, 0.5]}
goals: [[1.5, 0.5]]
