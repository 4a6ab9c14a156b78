name: elevator_lobbies
ambient: 0.35
lights:
  - {p: [1.25, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [3.75, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [6.25, 0, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [1.25, 20, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [3.75, 20, 2.7], color: [1, 1, 1], intensity: 0.55}
  - {p: [6.25, 20, 2.7], color: [1, 1, 1], intensity: 0.55}
doors:
  []
props:
  - {label: 1, name: lobby 5 elevator A, kind: elevator_door, p: [2.5, 1.49, 1.05], yaw: -1.570796, size: [1.1, 2.1], text: ""}
  - {label: 2, name: lobby 5 elevator B, kind: elevator_door, p: [5.5, 1.49, 1.05], yaw: -1.570796, size: [1.1, 2.1], text: ""}
  - {label: 3, name: lobby 5 sign, kind: sign, p: [4, -1.495, 2], yaw: 1.570796, size: [0.6, 0.15], text: "ELEVATORS"}
  - {label: 4, name: lobby 5 exit sign, kind: exit_sign, p: [7, -1.47, 2.4], yaw: 1.570796, size: [0.32, 0.2], text: "EXIT"}
  - {label: 5, name: lobby 5 fire extinguisher, kind: fire_extinguisher, p: [1.5, -1.4, 1.2], yaw: 1.570796, size: [0.16, 0.6], text: ""}
  - {label: 6, name: lobby 6 elevator A, kind: elevator_door, p: [2.5, 21.49, 1.05], yaw: -1.570796, size: [1.1, 2.1], text: ""}
  - {label: 7, name: lobby 6 elevator B, kind: elevator_door, p: [5.5, 21.49, 1.05], yaw: -1.570796, size: [1.1, 2.1], text: ""}
  - {label: 8, name: lobby 6 sign, kind: sign, p: [4, 18.505, 2], yaw: 1.570796, size: [0.6, 0.15], text: "ELEVATORS"}
  - {label: 9, name: lobby 6 exit sign, kind: exit_sign, p: [7, 18.53, 2.4], yaw: 1.570796, size: [0.32, 0.2], text: "EXIT"}
  - {label: 10, name: lobby 6 fire extinguisher, kind: fire_extinguisher, p: [1.5, 18.6, 1.2], yaw: 1.570796, size: [0.16, 0.6], text: ""}
places:
  - {id: 0, x: 0, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 1, x: 1, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 2, x: 2, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 3, x: 3, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 4, x: 4, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 5, x: 5, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 6, x: 6, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 7, x: 7, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 8, x: 8, y: 0, yaw: 0, corridor: lobby_5}
  - {id: 9, x: 0, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 10, x: 1, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 11, x: 2, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 12, x: 3, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 13, x: 4, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 14, x: 5, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 15, x: 6, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 16, x: 7, y: 20, yaw: 0, corridor: lobby_6}
  - {id: 17, x: 8, y: 20, yaw: 0, corridor: lobby_6}
edges:
  - [0, 1]
  - [1, 2]
  - [2, 3]
  - [3, 4]
  - [4, 5]
  - [5, 6]
  - [6, 7]
  - [7, 8]
  - [9, 10]
  - [10, 11]
  - [11, 12]
  - [12, 13]
  - [13, 14]
  - [14, 15]
  - [15, 16]
  - [16, 17]
