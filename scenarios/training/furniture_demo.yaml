# A TRAINING scenario (issue 13): its runs give the same/different-place pairs the verified
# profile's learned weights are fitted on (scripts/fit_weights). Never scored against: the
# world furniture_demo is not one of the suite's (boyd_floor1, aliasing_corridor, elevator_lobbies).
name: train_furniture_demo
seed: 1
world: furniture_demo
route: ../../assets/routes/furniture_demo_out_back.yaml
views: [left, right]
sim: {webcam: {color: {high_res: true}}}  # 1600x1200 companions for the text ridge
score: {tolerance_m: 1.5}
baselines: []
expect: {}
splintr:
  compare: {threshold: 0.7}
