# furniture_demo — a short departmental hallway with real furniture, photo posters and a
# flyer-covered cork board (issue 12): Sweet Home 3D catalog models from Debian's
# sweethome3d-furniture (CC0 and CC-BY 3.0), scikit-image's sample photographs, fortune-mod's
# text in fonts-* typefaces. Every third-party work is listed in ATTRIBUTION beside the world.
name: furniture_demo
seed: 12
ambient: 0.35
materials:
  paint:   {kind: smooth, color: "#e4e0d4"}
  vinyl:   {kind: floor_tile, color: "#bdb6a6"}
  ceiling: {kind: ceiling_tile, color: "#ecebe6"}
corridors:
  - {name: hall, points: [[0, 0], [14, 0]], width: 2.4, height: 2.8,
     left: paint, right: paint, floor: vinyl, ceiling: ceiling, light_spacing: 2.5}
doors:
  - {corridor: hall, side: left, at: 1.4, number: "1201", name: "Seminar Room"}
  - {corridor: hall, side: left, at: 8.8, number: "1203", state: ajar}
  - {corridor: hall, side: right, at: 12.6, number: "1204", name: "Robotics Lab"}
props:
  # Left wall: a photo poster, the notice board over a bench with a bin beside it, a bookcase.
  - {kind: poster, corridor: hall, side: left, at: 3.0, name: "poster space lecture", title: "SPACE LECTURE",
     photo: astronaut, text_source: fortunes, font: liberation_sans}
  - {kind: bulletin_board, corridor: hall, side: left, at: 5.4, name: "notice board", flyers: 16, z: 1.55}
  - {kind: model, corridor: hall, side: left, at: 5.4, name: "bench", catalog: BlendSwap-CC-0, model: "Blend Swap CC-0#bench"}
  - {kind: model, corridor: hall, side: left, at: 6.65, name: "bin", catalog: BlendSwap-CC-0, model: Dustbin}
  - {kind: model, corridor: hall, side: left, at: 11.2, name: "bookcase", catalog: KatorLegaz, model: Full bookcase}
  # Right wall: two chairs by the seminar room, a plant, a whiteboard on its stand, a poster.
  - {kind: model, corridor: hall, side: right, at: 2.2, name: "chair 1", catalog: BlendSwap-CC-BY,
     model: "Blend Swap CC-BY#chair3"}
  - {kind: model, corridor: hall, side: right, at: 2.8, name: "chair 2", catalog: BlendSwap-CC-BY,
     model: "Blend Swap CC-BY#chair3", yaw: 0.12}
  - {kind: model, corridor: hall, side: right, at: 4.6, name: "plant", catalog: Scopia, model: Plant}
  - {kind: poster, corridor: hall, side: right, at: 6.6, name: "poster coffee hour", title: "COFFEE HOUR",
     photo: coffee, text: "Fridays 3:30 pm|Room 1203|All welcome", font: p052}
  - {kind: model, corridor: hall, side: right, at: 9.0, name: "whiteboard", catalog: BlendSwap-CC-0, model: White board}
  - {kind: exit_sign, corridor: hall, side: right, at: 13.6, name: "exit sign", z: 2.45}
