# A 2-stop boyd_floor1 run for the TUM export fixture (tests/testbed/CMakeLists.txt): frames
# and depth exported, one profile, no baselines or image-level protocol, no expectations. The
# depth camera sits on the webcam's tripod, tilted with it (the thesis's level Kinect shares
# no view with the webcam, so its registered depth would be empty).
world: boyd_floor1
route: ../../../assets/routes/boyd_floor1_loop.yaml
max_stops: 2
export_frames: true
profiles: [thesis]
score: {image_level: false}
sim: {depth: {mount: {z_m: 0.9, pitch_up_rad: 0.7854}}}
