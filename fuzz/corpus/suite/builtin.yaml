entries:
  - world: tiny.map
  - world: room/map.yaml
    label: forest
