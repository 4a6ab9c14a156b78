# dressing_demo — an L-shaped institutional hallway with the plan's `dressing:` on
# (sim/world/dressing.h): a painted concrete-block leg and a painted-drywall leg meeting at a
# corner with corner guards, a 2 x 2 ft lay-in ceiling with troffers, diffusers, returns,
# sprinklers, smoke detectors and speakers, doors with levers, kick plates, closers and
# vision lites, and the wall fixtures of a US school or university corridor. Every default
# density and size comes from the codes and standards cited in sim/world/dressing.h.
# Frame W: metres, x east, y north, z up; floor at z = 0.
# Build: splintr-sim build-world assets/hallways/dressing_demo/plan.yaml -o assets/hallways/dressing_demo/
name: fire_door_demo
seed: 2031
ambient: 0.35
place_spacing: 1.0

materials:
  cmu:        {kind: cinder_block, color: "#dcd6c6"}    # painted CMU, 8 x 16 in blocks
  drywall:    {kind: smooth, color: "#e4dccb"}          # painted gypsum board
  drywall_b:  {kind: smooth, color: "#c9d2d6"}
  vct:        {kind: floor_tile, color: "#b9b2a3"}      # 12 in vinyl composition tile
  act:        {kind: ceiling_tile, color: "#eeede8"}    # 2 x 2 ft mineral-fibre lay-in

corridors:
  # South leg: concrete block, 16 m east.
  - {name: block_hall, points: [[0, 0], [16, 0]], width: 2.0, height: 2.75,
     left: cmu, right: cmu, floor: vct, ceiling: act, light_spacing: 2.44}
  # East leg: painted drywall, 12 m north from the corner; handrails on its east wall.
  - {name: paint_hall, points: [[16, 0], [16, 12]], width: 2.0, height: 2.75,
     left: drywall, right: drywall_b, floor: vct, ceiling: act, light_spacing: 2.44,
     dressing: {fixtures: {handrails: right}}}

doors:
  - {corridor: block_hall, side: left,  at: 2.0, count: 4, spacing: 3.4, number: "140", number_step: 2}
  - {corridor: block_hall, side: right, at: 3.6, count: 3, spacing: 3.8, number: "141", number_step: 2, color: "#5b6d7a"}
  - {corridor: paint_hall, side: left,  at: 2.5, number: "150", name: "Chemistry Lab", color: "#7a2f2f", state: ajar}
  - {corridor: paint_hall, side: left,  at: 7.0, number: "152", name: "Dr. A. Moreno", color: "#6b4a2f"}
  - {corridor: paint_hall, side: right, at: 4.6, number: "151", name: "Storage", color: "#6b4a2f", hinge: end}
  - {corridor: paint_hall, side: right, at: 9.4, number: "153", name: "Seminar", color: "#3f566e", state: open}

props:
  - {kind: exit_sign, corridor: block_hall, side: left, at: 0.8, name: "exit sign west", z: 2.45}
  - {kind: exit_sign, corridor: paint_hall, side: right, at: 11.4, name: "exit sign north", z: 2.45}
  - {kind: fire_extinguisher, corridor: block_hall, side: right, at: 9.6, name: "fire extinguisher block hall"}
  - {kind: emergency_light, corridor: block_hall, side: left, at: 12.2, name: "emergency light block hall"}
  - {kind: fire_door, corridor: block_hall, at: 13.0, name: "smoke barrier door"}
  - {kind: water_fountain, corridor: paint_hall, side: left, at: 10.3, name: "water fountain paint hall"}

dressing: {}
