# cascade_eval — a held-out world for evaluating the shipped object cascades (issue 7,
# docs/cascades.md). It is not boyd_floor1: other wall materials and colours (sage and
# terracotta paint, grey-blue cinder block, dark carpet), a wider and taller main hall, and
# another layout (a T-junction off a straight hall, a wing and an annex instead of two loops).
# It holds instances of every shipped detector's object: the IAI and UGA CS logos (the same
# objects as boyd_floor1's: a logo's texture is drawn from the plan seed, its name and its
# place among the posters and logos, so the seed, the names and those places are kept),
# four exit signs and four emergency lights, plus distractors (another logo, posters, signs,
# bulletin boards, fire extinguishers, a water fountain, doors with plates). Since issue 12 it
# is built the way boyd_floor1 is: dressed (sim/world/dressing.h), flyer boards, furniture and
# photo posters.
# Frame W: metres, x east, y north, z up; floor at z = 0.
# Build: splintr-sim build-world assets/hallways/cascade_eval/plan.yaml -o assets/hallways/cascade_eval/
name: cascade_eval
seed: 4242
ambient: 0.35
place_spacing: 1.0

materials:
  sage:        {kind: smooth, color: "#b7c7a8"}
  terracotta:  {kind: smooth, color: "#d8a88a"}
  block_blue:  {kind: cinder_block, color: "#aab4c0"}
  lilac:       {kind: smooth, color: "#cdbfd6"}
  carpet:      {kind: carpet, color: "#5b5f6b"}
  tile_warm:   {kind: floor_tile, color: "#b09a84"}
  ceiling:     {kind: ceiling_tile, color: "#e2e4e8"}

corridors:
  # Main hall: straight, west to east, wider and taller than boyd_floor1's.
  - {name: main, points: [[0, 0], [18, 0]], width: 2.6, height: 3.0,
     left: sage, right: terracotta, floor: carpet, ceiling: ceiling, light_spacing: 2.5}
  # Wing: north from the middle of the main hall (a T-junction).
  - {name: wing, points: [[9, 0], [9, 11]], width: 2.0, height: 2.8,
     left: block_blue, right: block_blue, floor: tile_warm, ceiling: ceiling, light_spacing: 3.0}
  # Annex: west from the wing's far end.
  - {name: annex, points: [[9, 11], [1, 11]], width: 2.2, height: 2.8,
     left: lilac, right: sage, floor: carpet, ceiling: ceiling, light_spacing: 3.0}

doors:
  - {corridor: main, side: right, at: 2.0, count: 2, spacing: 4.0, number: "301", number_step: 2}
  - {corridor: main, side: right, at: 13.0, count: 2, spacing: 3.5, number: "311", number_step: 2}
  - {corridor: main, side: left, at: 4.5, number: "302", name: "Dr. A. Rivera", color: "#4a3b2a"}
  - {corridor: main, side: left, at: 15.5, number: "314", name: "Data Lab", color: "#2f4f4f", state: ajar}
  - {corridor: wing, side: left, at: 3.0, count: 3, spacing: 3.0, number: "331", number_step: 2}
  - {corridor: wing, side: right, at: 5.0, count: 2, spacing: 4.0, number: "330", number_step: 2}
  - {corridor: annex, side: right, at: 4.0, number: "350", name: "Library", color: "#7a2f2f", state: open}

props:
  # Posters and logos first, in this order: the IAI logo is the third and the UGA CS logo the
  # seventh poster-or-logo, as in boyd_floor1 (see the header).
  - {kind: poster, corridor: main, side: left, at: 1.5, name: "poster data mining", title: "DATA MINING", text: "Tuesday 2 pm|Room 302"}
  - {kind: poster, corridor: wing, side: right, at: 2.0, name: "poster planning", title: "PLANNING", text: "Heuristic search|seminar"}
  - {kind: logo, corridor: main, side: left, at: 7.0, name: "IAI logo", title: "IAI", z: 1.7}
  - {kind: poster, corridor: main, side: right, at: 7.5, name: "poster speech", title: "SPEECH", text: "Recognition|and synthesis"}
  - {kind: poster, corridor: annex, side: left, at: 2.0, name: "poster ethics", title: "AI ETHICS", text: "Panel|Thursday"}
  - {kind: poster, corridor: annex, side: right, at: 6.5, name: "poster neural", title: "NEURAL NETS", text: "Reading group"}
  - {kind: logo, corridor: wing, side: left, at: 8.0, name: "UGA CS logo", title: "UGA CS", width: 0.4, height: 0.4, z: 1.9}
  - {kind: logo, corridor: annex, side: left, at: 5.0, name: "CASPR logo", title: "CASPR"}
  # Exit signs (high on the wall, as in boyd_floor1).
  - {kind: exit_sign, corridor: main, side: right, at: 0.8, name: "exit sign main west", z: 2.5}
  - {kind: exit_sign, corridor: main, side: left, at: 17.2, name: "exit sign main east", z: 2.6}
  - {kind: exit_sign, corridor: wing, side: right, at: 9.5, name: "exit sign wing", z: 2.3}
  - {kind: exit_sign, corridor: annex, side: left, at: 7.4, name: "exit sign annex", z: 2.4}
  # Emergency lights.
  - {kind: emergency_light, corridor: main, side: left, at: 11.5, name: "emergency light main"}
  - {kind: emergency_light, corridor: main, side: right, at: 4.0, name: "emergency light main west"}
  - {kind: emergency_light, corridor: wing, side: left, at: 6.5, name: "emergency light wing"}
  - {kind: emergency_light, corridor: annex, side: right, at: 2.5, name: "emergency light annex"}
  # Distractors.
  - {kind: bulletin_board, corridor: main, side: right, at: 10.5, name: "bulletin board main", flyers: 18}
  - {kind: bulletin_board, corridor: annex, side: left, at: 3.5, name: "bulletin board annex", z: 1.4, flyers: 12}
  - {kind: sign, corridor: main, side: left, at: 13.0, name: "department sign", title: "DEPARTMENT OF COMPUTER SCIENCE", width: 1.3, height: 0.16, z: 2.2, color: [0.35, 0.1, 0.1]}
  - {kind: sign, corridor: wing, side: right, at: 3.0, name: "wing sign", title: "ROOMS 330-339", width: 0.6, height: 0.15, z: 2.2, color: [0.15, 0.2, 0.45]}
  - {kind: fire_extinguisher, corridor: main, side: left, at: 11.0, name: "fire extinguisher main"}
  - {kind: fire_extinguisher, corridor: annex, side: right, at: 1.5, name: "fire extinguisher annex"}
  - {kind: water_fountain, corridor: wing, side: left, at: 4.7, name: "water fountain wing"}
  # Issue 12: built the way boyd_floor1 is (dressed, flyers, furniture, photo posters), after
  # the props above so their textures stay the same.
  - {kind: poster, corridor: main, side: right, at: 5.6, name: "poster photo club", title: "PHOTO CLUB",
     photo: camera, text_source: fortunes, font: dejavu_serif}
  - {kind: poster, corridor: wing, side: right, at: 7.4, name: "poster cat adoption", title: "ADOPT A CAT",
     photo: chelsea, text_source: riddles, font: free_sans}
  - {kind: model, corridor: main, side: right, at: 10.5, name: "bench main", catalog: BlendSwap-CC-0, model: "Blend Swap CC-0#bench"}
  - {kind: model, corridor: main, side: left, at: 9.6, name: "bin main", catalog: BlendSwap-CC-0, model: Dustbin}
  - {kind: model, corridor: annex, side: right, at: 5.2, name: "bookcase annex", catalog: KatorLegaz, model: Full bookcase}
  - {kind: model, corridor: wing, side: right, at: 1.0, name: "plant wing", catalog: Scopia, model: Plant}
  - {kind: model, corridor: annex, side: left, at: 1.0, name: "chair annex", catalog: BlendSwap-CC-BY, model: "Blend Swap CC-BY#chair3"}

dressing: {}
