# elevator_lobbies — two elevator lobbies identical in every way but their paint colour
# (thesis §4.2, Fig. 4.2: Boyd's fifth floor pink/orange, sixth floor smoky grey). The
# lobbies are not connected (different floors); move between them by kidnapping.
name: elevator_lobbies
seed: 11
ambient: 0.35
materials:
  paint_fifth: {kind: smooth, color: "#e8b49a"}
  paint_sixth: {kind: smooth, color: "#a9aaad"}
  vinyl:       {kind: floor_tile, color: "#c9c2b4"}
  ceiling:     {kind: ceiling_tile, color: "#ecebe6"}
corridors:
  - {name: lobby_5, points: [[0, 0], [8, 0]], width: 3.0, height: 2.8,
     left: paint_fifth, right: paint_fifth, floor: vinyl, ceiling: ceiling, light_spacing: 2.5}
  - {name: lobby_6, points: [[0, 20], [8, 20]], width: 3.0, height: 2.8,
     left: paint_sixth, right: paint_sixth, floor: vinyl, ceiling: ceiling, light_spacing: 2.5}
props:
  - {kind: elevator_door, corridor: lobby_5, side: left, at: 2.5, name: "lobby 5 elevator A"}
  - {kind: elevator_door, corridor: lobby_5, side: left, at: 5.5, name: "lobby 5 elevator B"}
  - {kind: sign, corridor: lobby_5, side: right, at: 4.0, name: "lobby 5 sign", title: "ELEVATORS", z: 2.0, color: [0.15, 0.2, 0.45]}
  - {kind: exit_sign, corridor: lobby_5, side: right, at: 7.0, name: "lobby 5 exit sign", z: 2.4}
  - {kind: fire_extinguisher, corridor: lobby_5, side: right, at: 1.5, name: "lobby 5 fire extinguisher"}
  - {kind: elevator_door, corridor: lobby_6, side: left, at: 2.5, name: "lobby 6 elevator A"}
  - {kind: elevator_door, corridor: lobby_6, side: left, at: 5.5, name: "lobby 6 elevator B"}
  - {kind: sign, corridor: lobby_6, side: right, at: 4.0, name: "lobby 6 sign", title: "ELEVATORS", z: 2.0, color: [0.15, 0.2, 0.45]}
  - {kind: exit_sign, corridor: lobby_6, side: right, at: 7.0, name: "lobby 6 exit sign", z: 2.4}
  - {kind: fire_extinguisher, corridor: lobby_6, side: right, at: 1.5, name: "lobby 6 fire extinguisher"}
