# aliasing_corridor — a long, visually repetitive corridor: cinder block, identical doors
# every 3 m on both sides that differ only in their room numbers (perceptual aliasing).
name: aliasing_corridor
seed: 7
ambient: 0.35
materials:
  cinder:  {kind: cinder_block, color: "#d9d3c3"}
  vinyl:   {kind: floor_tile, color: "#9a958c"}
  ceiling: {kind: ceiling_tile, color: "#ecebe6"}
corridors:
  - {name: hall, points: [[0, 0], [30, 0]], width: 2.0, height: 2.8,
     left: cinder, right: cinder, floor: vinyl, ceiling: ceiling, light_spacing: 3.0}
doors:
  - {corridor: hall, side: left,  at: 1.5, count: 10, spacing: 3.0, number: "201", number_step: 2}
  - {corridor: hall, side: right, at: 1.5, count: 10, spacing: 3.0, number: "200", number_step: 2}
