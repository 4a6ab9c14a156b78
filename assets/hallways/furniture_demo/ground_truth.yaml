name: furniture_demo
ambient: 0.35
lights:
  - {p: [1.25, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [3.75, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [6.25, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [8.75, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [11.25, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [13.75, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
doors:
  - {id: door 1201, room_number: 1201, hinge: [0.9499998, 1.2, 0], open_sign: 1, state: closed}
  - {id: door 1203, room_number: 1203, hinge: [8.35, 1.2, 0], open_sign: 1, state: ajar}
  - {id: door 1204, room_number: 1204, hinge: [12.15, -1.2, 0], open_sign: -1, state: closed}
props:
  - {label: 1, name: room plate 1201, kind: room_plate, p: [2.06, 1.194, 1.6], yaw: -1.570796, size: [0.15, 0.12], text: "1201"}
  - {label: 2, name: name plate 1201, kind: name_plate, p: [2.06, 1.194, 1.46], yaw: -1.570796, size: [0.25, 0.06], text: "Seminar Room"}
  - {label: 3, name: room plate 1203, kind: room_plate, p: [9.46, 1.194, 1.6], yaw: -1.570796, size: [0.15, 0.12], text: "1203"}
  - {label: 4, name: room plate 1204, kind: room_plate, p: [13.26, -1.194, 1.6], yaw: 1.570796, size: [0.15, 0.12], text: "1204"}
  - {label: 5, name: name plate 1204, kind: name_plate, p: [13.26, -1.194, 1.46], yaw: 1.570796, size: [0.25, 0.06], text: "Robotics Lab"}
  - {label: 6, name: poster space lecture, kind: poster, p: [3, 1.195, 1.6], yaw: -1.570796, size: [0.6, 0.9], text: "SPACE LECTURE"}
  - {label: 7, name: notice board, kind: bulletin_board, p: [5.400001, 1.18, 1.55], yaw: -1.570796, size: [1.2, 0.9], text: "GUEST LECTURE|SPACE LECTURE|LOST CAT|SPACE LECTURE|BAKE SALE|ROOM FOR RENT|GUEST LECTURE|PHOTO CLUB|COFFEE HOUR|CHOIR REHEARSAL"}
  - {label: 8, name: bench, kind: model, p: [5.400001, 0.9605001, 0.254], yaw: -1.570796, size: [1.701, 0.508], text: "", depth: 0.459, model: "Blend Swap CC-0#bench"}
  - {label: 9, name: bin, kind: model, p: [6.650001, 1.0735, 0.175], yaw: -1.570796, size: [0.233, 0.35], text: "", depth: 0.233, model: "Blend Swap CC-0#dustbin"}
  - {label: 10, name: bookcase, kind: model, p: [11.2, 1.0165, 1.105], yaw: -1.570796, size: [0.898, 2.21], text: "", depth: 0.347, model: "Kator Legaz#full-bookcase"}
  - {label: 11, name: chair 1, kind: model, p: [2.2, -0.9380001, 0.453], yaw: 1.570796, size: [0.433, 0.906], text: "", depth: 0.504, model: "Blend Swap CC-BY#chair3"}
  - {label: 12, name: chair 2, kind: model, p: [2.8, -0.9138946, 0.453], yaw: 1.690796, size: [0.433, 0.906], text: "", depth: 0.504, model: "Blend Swap CC-BY#chair3"}
  - {label: 13, name: plant, kind: model, p: [4.6, -0.8650001, 0.29], yaw: 1.570796, size: [0.59, 0.58], text: "", depth: 0.65, model: "Scopia#maceta"}
  - {label: 14, name: poster coffee hour, kind: poster, p: [6.6, -1.195, 1.6], yaw: 1.570796, size: [0.6, 0.9], text: "COFFEE HOUR"}
  - {label: 15, name: whiteboard, kind: model, p: [9, -0.9144601, 0.645], yaw: 1.570796, size: [1.2465, 1.29], text: "", depth: 0.55108, model: "Blend Swap CC-0#whiteBoard"}
  - {label: 16, name: exit sign, kind: exit_sign, p: [13.6, -1.17, 2.45], yaw: 1.570796, size: [0.32, 0.2], text: "EXIT"}
places:
  - {id: 0, x: 0, y: 0, yaw: 0, corridor: hall}
  - {id: 1, x: 1, y: 0, yaw: 0, corridor: hall}
  - {id: 2, x: 2, y: 0, yaw: 0, corridor: hall}
  - {id: 3, x: 3, y: 0, yaw: 0, corridor: hall}
  - {id: 4, x: 4, y: 0, yaw: 0, corridor: hall}
  - {id: 5, x: 5, y: 0, yaw: 0, corridor: hall}
  - {id: 6, x: 6, y: 0, yaw: 0, corridor: hall}
  - {id: 7, x: 7, y: 0, yaw: 0, corridor: hall}
  - {id: 8, x: 8, y: 0, yaw: 0, corridor: hall}
  - {id: 9, x: 9, y: 0, yaw: 0, corridor: hall}
  - {id: 10, x: 10, y: 0, yaw: 0, corridor: hall}
  - {id: 11, x: 11, y: 0, yaw: 0, corridor: hall}
  - {id: 12, x: 12, y: 0, yaw: 0, corridor: hall}
  - {id: 13, x: 13, y: 0, yaw: 0, corridor: hall}
  - {id: 14, x: 14, y: 0, yaw: 0, corridor: hall}
edges:
  - [0, 1]
  - [1, 2]
  - [2, 3]
  - [3, 4]
  - [4, 5]
  - [5, 6]
  - [6, 7]
  - [7, 8]
  - [8, 9]
  - [9, 10]
  - [10, 11]
  - [11, 12]
  - [12, 13]
  - [13, 14]
