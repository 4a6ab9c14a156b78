# boyd_floor1 — modelled on the first floor of UGA's Boyd Graduate Studies Research
# Center (thesis Figs. 4.3 and 5.4, §5.2.6): a strongly textured inner hallway (Institute
# for Artificial Intelligence: painted walls, posters, logos, flyer-covered bulletin boards,
# name plates, chairs, a bench, plants, a bookcase) and a visually repetitive outer hallway
# (cinder block, identical doors that differ only in their numbers, almost nothing else),
# joined into two loops by a short connector at the elevators. ≈71 m of corridor.
# Issue 12 rebuilt it from the plan issues 2-11 used (kept as boyd_floor1_plain, same
# layout, doors and props): every corridor is dressed like a real institutional building
# (`dressing:`, sim/world/dressing.h: block-by-block cinder and tile variation, wear, a drop
# ceiling with its services, wall fixtures, door hardware), the boards carry flyers, and
# real furniture (sweethome3d-furniture) and photo posters (scikit-image) are added after
# the old props, so the old props keep their textures. Content follows what such hallways
# contain, never a score.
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
  - {kind: bulletin_board, corridor: inner, side: left, at: 5.0, name: "bulletin board west", flyers: 20}
  - {kind: water_fountain, corridor: inner, side: left, at: 7.6, name: "water fountain inner"}
  - {kind: emergency_light, corridor: inner, side: right, at: 4.8, name: "emergency light inner west"}
  - {kind: exit_sign, corridor: inner, side: right, at: 1.6, name: "exit sign inner south", z: 2.4}
  # Inner hallway, north leg (at 9..31 -> x = at - 9).
  - {kind: poster, corridor: inner, side: left, at: 14.0, name: "poster robotics", title: "ROBOTICS", text: "Autonomous robots|in the real world"}
  - {kind: logo, corridor: inner, side: left, at: 18.2, name: "IAI logo", title: "IAI"}
  - {kind: bulletin_board, corridor: inner, side: left, at: 20.0, name: "bulletin board north", flyers: 24}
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
  # Issue 12: furniture, photo posters and another flyer board (after the old props, so
  # their textures, drawn from the seed and their place in this list, stay the same).
  # Inner hallway: a departmental hallway's furniture and notices.
  - {kind: model, corridor: inner, side: left, at: 5.0, name: "bench west", catalog: BlendSwap-CC-0, model: "Blend Swap CC-0#bench"}
  - {kind: model, corridor: inner, side: left, at: 6.3, name: "bin west", catalog: BlendSwap-CC-0, model: Dustbin}
  - {kind: poster, corridor: inner, side: left, at: 3.4, name: "poster space lecture", title: "SPACE LECTURE",
     photo: astronaut, text_source: fortunes, font: liberation_sans}
  - {kind: poster, corridor: inner, side: right, at: 8.0, name: "poster coffee hour", title: "COFFEE HOUR",
     photo: coffee, text: "Fridays 3:30 pm|Room 120|All welcome", font: p052}
  - {kind: poster, corridor: inner, side: left, at: 10.4, name: "poster astronomy", title: "ASTRONOMY NIGHT",
     photo: hubble_deep_field, text_source: literature, font: nimbus_sans}
  - {kind: bulletin_board, corridor: inner, side: right, at: 10.6, name: "bulletin board seminar", flyers: 16, z: 1.6}
  - {kind: model, corridor: inner, side: right, at: 10.2, name: "chair seminar 1", catalog: BlendSwap-CC-BY, model: "Blend Swap CC-BY#chair3"}
  - {kind: model, corridor: inner, side: right, at: 10.9, name: "chair seminar 2", catalog: BlendSwap-CC-BY, model: "Blend Swap CC-BY#chair3", yaw: 0.15}
  - {kind: model, corridor: inner, side: right, at: 11.8, name: "plant seminar", catalog: Scopia, model: Plant}
  - {kind: model, corridor: inner, side: left, at: 13.3, name: "chair north 1", catalog: BlendSwap-CC-BY, model: "Blend Swap CC-BY#chair3"}
  - {kind: model, corridor: inner, side: left, at: 14.0, name: "chair north 2", catalog: BlendSwap-CC-BY, model: "Blend Swap CC-BY#chair3", yaw: -0.1}
  - {kind: model, corridor: inner, side: right, at: 19.4, name: "bin north", catalog: BlendSwap-CC-0, model: Dustbin}
  - {kind: model, corridor: inner, side: right, at: 21.7, name: "whiteboard robotics", catalog: BlendSwap-CC-0, model: White board}
  - {kind: poster, corridor: inner, side: right, at: 24.0, name: "poster rocketry", title: "ROCKETRY CLUB",
     photo: rocket, text_source: fortunes, font: urw_gothic}
  - {kind: model, corridor: inner, side: right, at: 28.3, name: "plant north", catalog: Scopia, model: Plant}
  - {kind: model, corridor: inner, side: left, at: 29.4, name: "bookcase reading room", catalog: KatorLegaz, model: Full bookcase}
  # Outer hallway: one bin by the corner; nothing else is added.
  - {kind: model, corridor: outer, side: left, at: 21.0, name: "bin outer", catalog: BlendSwap-CC-0, model: Dustbin}
  # Connector: a bench and a plant by the elevators.
  - {kind: model, corridor: connector, side: right, at: 1.8, name: "bench elevators", catalog: BlendSwap-CC-0, model: "Blend Swap CC-0#bench"}
  - {kind: model, corridor: connector, side: left, at: 7.6, name: "plant elevators", catalog: Scopia, model: Plant}

# Dress every corridor with the defaults of sim/world/dressing.h (codes and standards cited there).
dressing: {}
