# ci profile: tiny sizes, numbers meaningless, every stage and artifact exercised.
# Selected with KINOCATCH_PROFILE=ci; keys here override params.yaml.
env_check:
  n_scripted_throws: 6
  n_stat_throws: 200
  throughput_steps: 200
  render_width: 96
  render_height: 96
  filmstrip_frames: 3
train:
  total_timesteps: 1024
  n_envs: 2
  vec_local_envs: 1
  n_steps: 256
  batch_size: 256
  n_epochs: 1
  net_arch: [32, 32]
  checkpoint_every: 512
  eval_every: 512
  n_val_throws: 2
  n_test_throws: 4
train_residual:
  total_timesteps: 1024
  eval_every: 512
dataset:
  teacher: residual          # a 1024-step direct policy catches nothing; the scripted base does
  n_throws: 12
  filter:
    max_rel_contact_ratio: 1.0
    max_peak_force_n: 200.0
    local_ratio_quantile: 1.0   # ranked (the code path runs), nothing removed
    local_force_quantile: 1.0   # the same
    min_trajectories: 0
manifold:
  enc_hidden: [32]
  dec_hidden: [32, 32]
  map_hidden: [16]
  epochs: 3
  batch_size: 32
  n_neighbors: 2
  pairs_per_batch: 16
  geodesic_points: 6
  geodesic_iters: 5
  n_geodesic_pairs: 2
online_opt:
  n_nodes: 8
  max_iter: 20
evaluate:
  n_test_throws: 2
  n_bootstrap: 50
  n_profile_episodes: 2
  filmstrip_throws: 1
  filmstrip_frames: 2
  render_width: 64
  render_height: 64
  gif_window_s: [-0.04, 0.04]
  gif_max_tries: 1
sensitivity:
  methods: [baseline, ours, ours_once]
  readings: [launch, window_4, window_all, per_reading]
  full_levels: [launch]
  n_levels: 2
  n_eval_seeds: 2
  n_throws: 1
compute:
  min_episodes: 12           # build_dataset's 12 rollouts fan out, so the pipeline runs the Ray
                             # path; the smaller calls run in process (no Ray start per stage)
teachers:
  val_every: 512
  stop_step: 1024
  give:
    val_every: 512
  n_rollouts: 10             # under compute.min_episodes: the teachers run in process (no Ray start)
  n_kept: 6
  min_kept: 4
  n_test_throws: 2
