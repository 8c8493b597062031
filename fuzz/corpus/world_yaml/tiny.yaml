# A tiny world using every kind of element (tests/worlds/importers_test.cpp pins it).
name: tiny
description: a 20 x 10 m test world
bounds: {min: [0, 0], max: [20, 10]}
terrain: {type: flat, height: 0.0, cell: 2.0}
boxes:
  - {pose: [5, 5, 1], size: [1, 4, 2], name: block}
  - {pose: [15, 2, 0.5, 0.7853981634], size: [2, 0.2, 1]}
cylinders:
  - {center: [10, 8, 1.5], radius: 0.5, height: 3, name: pillar}
  - {center: [10, 2, 3.5], radius: 1.5, height: 2, name: canopy}   # above the vehicle
meshes:
  - {file: cube.obj, pose: [17, 8, 0.5], scale: 1, name: crate}
  - {file: cube.obj, pose: [3, 8, 1, 0, 0, 1.5707963268], scale: [2, 1, 2]}
start: {position: [1, 5], yaw: 0}
goals: [[9, 5], [19, 5]]
