# boyd_floor1 — modelled on the first floor of UGA's Boyd Graduate Studies Research
# Center (thesis Figs. 4.3 and 5.4): a strongly textured inner hallway (Institute for
# Artificial Intelligence: painted walls, posters, logos, bulletin boards, name plates)
# and a visually repetitive outer hallway (cinder block, identical doors that differ
# only in their numbers), joined into two loops by a short connector. ≈71 m of corridor.
# Frame W: metres, x east, y north, z up; floor at z = 0.
# Build: splintr-sim build-world assets/hallways/boyd_floor1/plan.yaml -o assets/hallways/boyd_floor1/
name: boyd_floor1
seed: 4242
ambient: 0.35
place_spacing: 1.0

materials:
  cinder:        {kind: cinder_block, color: "#d9d3c3"}
  iai_cream:     {kind: smooth, color: "#efe6c8"}
  iai_blue:      {kind: smooth, color: "#b9c9dc"}
  connector_grey: {kind: smooth, color: "#b8b6b0"}
  vinyl:         {kind: floor_tile, color: "#c9c2b4"}
  vinyl_dark:    {kind: floor_tile, color: "#9a958c"}
  ceiling:       {kind: ceiling_tile, color: "#ecebe6"}

corridors:
  # Outer hallway: south leg then east leg, cinder block on both sides.
  - {name: outer, points: [[0, 0], [22, 0], [22, 9]], width: 2.0, height: 2.8,
     left: cinder, right: cinder, floor: vinyl_dark, ceiling: ceiling, light_spacing: 3.0}
  # Inner hallway (IAI): west leg then north leg, painted.
  - {name: inner, points: [[0, 0], [0, 9], [22, 9]], width: 2.0, height: 2.8,
     left: iai_cream, right: iai_blue, floor: vinyl, ceiling: ceiling, light_spacing: 3.0}
  # Connector between them (elevators).
  - {name: connector, points: [[11, 0], [11, 9]], width: 2.0, height: 2.8,
     left: connector_grey, right: connector_grey, floor: vinyl, ceiling: ceiling, light_spacing: 3.0}

doors:
  # Outer hallway: identical doors, numbers only.
  - {corridor: outer, side: left,  at: 2.5,  count: 3, spacing: 3.0, number: "1101", number_step: 2}
  - {corridor: outer, side: left,  at: 13.5, count: 3, spacing: 3.0, number: "1107", number_step: 2}
  - {corridor: outer, side: right, at: 4.0,  count: 6, spacing: 3.0, number: "1100", number_step: 2}
  - {corridor: outer, side: left,  at: 25.0, count: 2, spacing: 3.0, number: "1113", number_step: 2}
  - {corridor: outer, side: right, at: 24.0, count: 3, spacing: 3.0, number: "1112", number_step: 2}
  # Inner hallway: offices with name plates, varied colours and states.
  - {corridor: inner, side: right, at: 3.0,  number: "111", name: "Dr. W. D. Potter", color: "#6b4a2f", state: closed}
  - {corridor: inner, side: right, at: 6.5,  number: "113", name: "AI Lab", color: "#5d6f48", state: ajar}
  - {corridor: inner, side: left,  at: 12.0, number: "121", name: "Dr. S. Thompson", color: "#6b4a2f"}
  - {corridor: inner, side: left,  at: 16.0, number: "123", name: "Graduate Office", color: "#7a2f2f", state: open}
  - {corridor: inner, side: left,  at: 24.0, number: "127", name: "Robotics Lab", color: "#3f566e"}
  - {corridor: inner, side: left,  at: 28.0, number: "129", name: "Dr. K. Rasheed", color: "#6b4a2f"}
  - {corridor: inner, side: right, at: 13.0, number: "120", name: "Seminar Room", color: "#7a2f2f"}
  - {corridor: inner, side: right, at: 17.0, number: "122", name: "Dr. M. Covington", color: "#6b4a2f", hinge: end}
  - {corridor: inner, side: right, at: 23.0, number: "126", name: "Dr. F. Maier", color: "#5d6f48"}
  - {corridor: inner, side: right, at: 27.0, number: "128", name: "Reading Room", color: "#3f566e", state: ajar}

props:
  # Inner hallway, west leg.
  - {kind: poster, corridor: inner, side: left, at: 2.0, name: "poster AI seminar", title: "AI SEMINAR", text: "Friday 3:30 pm|Room 120"}
  - {kind: bulletin_board, corridor: inner, side: left, at: 5.0, name: "bulletin board west"}
  - {kind: water_fountain, corridor: inner, side: left, at: 7.6, name: "water fountain inner"}
  - {kind: emergency_light, corridor: inner, side: right, at: 4.8, name: "emergency light inner west"}
  - {kind: exit_sign, corridor: inner, side: right, at: 1.6, name: "exit sign inner south", z: 2.4}
  # Inner hallway, north leg (at 9..31 -> x = at - 9).
  - {kind: poster, corridor: inner, side: left, at: 14.0, name: "poster robotics", title: "ROBOTICS", text: "Autonomous robots|in the real world"}
  - {kind: logo, corridor: inner, side: left, at: 18.2, name: "IAI logo", title: "IAI"}
  - {kind: bulletin_board, corridor: inner, side: left, at: 20.0, name: "bulletin board north"}
  - {kind: poster, corridor: inner, side: left, at: 22.0, name: "poster logic programming", title: "PROLOG", text: "Logic programming|workshop"}
  - {kind: poster, corridor: inner, side: left, at: 26.0, name: "poster genetic algorithms", title: "GENETIC ALGORITHMS", text: "Evolutionary|computation"}
  - {kind: exit_sign, corridor: inner, side: left, at: 30.4, name: "exit sign inner east", z: 2.4}
  - {kind: poster, corridor: inner, side: right, at: 15.0, name: "poster vision", title: "COMPUTER VISION", text: "Place recognition|Colloquium"}
  - {kind: fire_extinguisher, corridor: inner, side: right, at: 18.6, name: "fire extinguisher inner"}
  - {kind: sign, corridor: inner, side: right, at: 25.0, name: "IAI sign", title: "INSTITUTE FOR ARTIFICIAL INTELLIGENCE", width: 1.4, height: 0.16, z: 2.15}
  - {kind: emergency_light, corridor: inner, side: right, at: 29.5, name: "emergency light inner north"}
  - {kind: logo, corridor: inner, side: right, at: 20.5, name: "UGA CS logo", title: "UGA CS", width: 0.4, height: 0.4}
  # Outer hallway: sparse, repetitive.
  - {kind: fire_extinguisher, corridor: outer, side: right, at: 11.5, name: "fire extinguisher outer"}
  - {kind: emergency_light, corridor: outer, side: left, at: 17.9, name: "emergency light outer"}
  - {kind: exit_sign, corridor: outer, side: right, at: 29.8, name: "exit sign outer east", z: 2.4}
  # Connector: elevators.
  - {kind: elevator_door, corridor: connector, side: left, at: 3.5, name: "elevator A"}
  - {kind: elevator_door, corridor: connector, side: left, at: 5.5, name: "elevator B"}
  - {kind: sign, corridor: connector, side: right, at: 4.5, name: "elevator sign", title: "ELEVATORS", width: 0.6, height: 0.15, z: 2.0, color: [0.15, 0.2, 0.45]}
  - {kind: fire_extinguisher, corridor: connector, side: right, at: 6.5, name: "fire extinguisher connector"}
