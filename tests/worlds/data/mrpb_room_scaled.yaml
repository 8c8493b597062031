# The MRPB-style room at twice its resolution, its second test alone.
name: scaled room
base: mrpb_room/map.yaml
base_options: {scale: 2, scenario_index: 1}
