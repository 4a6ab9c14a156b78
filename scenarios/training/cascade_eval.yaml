# A TRAINING scenario (issue 13): its runs give the same/different-place pairs the verified
# profile's learned weights are fitted on (scripts/fit_weights). Never scored against: the
# world cascade_eval is not one of the suite's (boyd_floor1, aliasing_corridor, elevator_lobbies).
name: train_cascade_eval
seed: 1
world: cascade_eval
route: ../../assets/routes/cascade_eval_tour.yaml
views: [left, right]
sim: {webcam: {color: {high_res: true}}}  # 1600x1200 companions for the text ridge
score: {tolerance_m: 1.5}
baselines: []
expect: {}
splintr:
  compare: {threshold: 0.7}
