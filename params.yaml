# kinocatch parameters: the `paper` profile (the full run).  Validated on load by
# src/kinocatch/params.py; profiles/<name>.yaml (e.g. profiles/ci.yaml) override keys of this file
# when KINOCATCH_PROFILE=<name> is set.  Floats are written with a dot (1.0e-3, not 1e-3).
profile: paper
seed: 0

env:
  timestep_s: 0.002          # 2 ms physics step (see README: 1 ms was checked, not needed)
  frame_skip: 10             # 50 Hz control
  max_episode_s: 1.6
  integrator: implicitfast
  cone: elliptic
  impratio: 10.0
  gravity: [0.0, 0.0, -9.81]
  soft_zone_m: 0.3           # stage-2 zone radius around the palm
  drag_buffer_s: 0.15        # post-contact cushioning window
  far_terminate_m: 0.6       # object this far behind the base plane -> episode over
  arm:
    home_q: [0.0, -0.247, 0.0, 0.909, 0.0, 1.156, -1.5]   # wrist roll pre-turned towards the catch poses (see README)
    kp: [400.0, 400.0, 300.0, 300.0, 150.0, 100.0, 60.0]       # N m / rad
    kv: [40.0, 40.0, 25.0, 25.0, 12.0, 8.0, 5.0]               # N m s / rad
    torque_limit_nm: [50.0, 50.0, 30.0, 30.0, 30.0, 20.0, 20.0]
    vel_limit_rad_s: 3.14
    acc_limit_rad_s2: 20.0
  hand:
    kp: 1.5                  # N m / rad on each finger synergy (tendon)
    force_limit_nm: 1.5
    damping: 0.08
    armature: 1.0e-3
    open_synergy: 0.0        # summed flexion (rad) of a finger when open
    closed_synergy: 4.8      # summed flexion target when closed (joint limits stop it earlier)
  contact:
    hand_solref: [0.01, 1.0]    # 4 and 8 ms went unstable for small objects squeezed by fingers
    hand_solimp: [0.95, 0.99, 0.001]
    object_solref: [0.01, 1.0]
    object_solimp: [0.95, 0.99, 0.001]
    object_condim: 6
    object_friction: [0.9, 0.02, 0.002]
    hand_friction: [1.0, 0.02, 0.002]

objects:
  mass_range_kg: [0.045, 0.055]
  scales: {smaller: 0.9, larger: 1.25}
  colors:
    smaller: [0.95, 0.8, 0.15, 1.0]
    larger: [0.85, 0.15, 0.15, 1.0]
  shapes:                    # base sizes: box edge, sphere r, ellipsoid semi-axes, (r, h) for cyl/capsule
    box: {type: box, size_mm: [25.0]}
    sphere: {type: sphere, size_mm: [27.0]}
    ellipsoid: {type: ellipsoid, size_mm: [30.0, 20.0, 25.0]}
    cylinder: {type: cylinder, size_mm: [20.0, 25.0]}
    capsule: {type: capsule, size_mm: [20.0, 20.0]}

throws:
  launch: {x: [2.0, 3.0], y: [-0.5, 0.5], z: [0.8, 1.4]}
  target: {x: [0.35, 0.60], y: [-0.25, 0.25], z: [0.35, 0.70]}
  flight_time_s: [0.55, 0.85]
  spin_rad_s: 2.0

randomization:
  observation:
    enabled: true
    arm_q_noise_rad: 0.005
    arm_qd_noise_rad_s: 0.01
    hand_q_noise_rad: 0.015
    hand_qd_noise_rad_s: 0.02
    object_pos_noise_m: 0.015
    object_vel_noise_m_s: 0.1
    proprio_delay_steps: [0, 1]
    vision_period_steps: [1, 2]
    vision_delay_steps: [1, 2]
    vision_dropout_prob: [0.005, 0.015]
  dynamics:
    enabled: true
    joint_damping_scale: [0.9, 1.1]
    joint_friction_scale: [0.9, 1.1]
    joint_armature_scale: [0.9, 1.1]
    body_inertia_scale: [0.95, 1.05]
    geom_friction_scale: [0.95, 1.05]
    actuator_gain_scale: [0.97, 1.03]
    contact_solver_scale: [0.97, 1.03]
  control:
    enabled: true
    command_delay_steps: [0, 1]
    packet_loss_prob: [0.0, 0.001]
    backlash_rad: [0.005, 0.01]
    gravity_tilt_deg: 0.2
    timing_jitter_substeps: 1

reward:
  weights:
    dist: 0.5          # stage 1
    align: 0.3
    progress: 2.0
    vel: 5.0           # stage 2 (studies/direct_give.py: scratch_soft_match)
    drag: 0.5
    impact: 1.0
    grasp: 0.5         # stage 3
    stable: 0.5
    impulse: 0.3       # penalties
    collision: 5.0
    limit: 0.2
    drop: 20.0
    success: 20.0      # terminal bonus for a strict success (see success_impact_share)
    contact_speed: 6.0 # once at first contact, per match_scale_m_s of relative contact speed
  dist_scale_m: 0.15
  vel_scale_m_s: 1.0
  match_scale_m_s: 3.0     # velocity matching and contact speed: a 5 m/s mismatch still has a gradient
  success_impact_share: 1.0  # this share of the success bonus scales with the catch's softness:
  gentle_force_n: [20.0, 40.0]  # full at <= 20 N of peak force, none at >= 40 N
  force_threshold_n: 5.0
  force_scale_n: 20.0      # r_impact = -(F_peak - threshold)_+ / scale per control step
  impulse_scale_n: 50.0
  enclosure_radius_m: 0.07
  limit_margin_rad: 0.1

success:
  palm_radius_m: 0.08
  rel_speed_m_s: 0.2
  window_s: 0.3
  net_force_window_s: 0.2
  stabilize_speed_m_s: 0.05
  rebound_delay_s: 0.02      # peak velocity is measured from first contact + this delay

scripted:
  nominal_catch_point: [0.48, 0.0, 0.55]
  object_standoff_m: 0.01
  ik_iters: 60
  ik_damping: 0.05
  normal_up_blend: 0.0
  close_distance_m: 0.12
  preshape_synergy: 1.2
  contact_palm_speed_m_s: 1.75   # the give: palm speed along the object's direction at t_c
  joint_speed_fraction: 0.95     # joint velocities of that motion within this x the limit
  give_damping: 0.1              # damped least squares for that joint velocity
  approach_time_s: 0.3           # Hermite segment that accelerates the palm into the give,
  give_lead_s: 0.05              # ... ending this long before t_c at the give's velocity
  servo_lead_s: 0.02             # reference commanded this far ahead (the servos lag it)
  cushion_time_s: 0.3            # ... and the one that brings it to rest after contact
  min_catch_time_s: 0.5
  fingers_down: true
  aim_offset_m: 0.02

env_check:
  n_scripted_throws: 200
  n_stat_throws: 2000
  throughput_steps: 3000
  render_width: 320
  render_height: 320
  filmstrip_frames: 6
  seed: 12345

train:                       # train_rl stage (SPEC 4): PPO, MlpPolicy, VecNormalize
  action_mode: cartesian     # the direct policy: joint | cartesian (chosen by studies/direct_trials.py); residual: train_residual
  total_timesteps: 600000
  n_envs: 8
  vec_env: block              # one process per core, each stepping a block of the envs (docs/design.md)
  vec_local_envs: 4           #   this many of them stepped by the trainer's own process, one worker fewer
  learning_rate: 1.0e-4
  lr_final_fraction: 0.1     # linear annealing to lr * this
  n_steps: 256
  batch_size: 512
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  net_arch: [256, 256]
  log_std_init: -2.0         # exploration noise: at -1 the noise dropped most training catches
  norm_reward: true
  clip_obs: 10.0
  checkpoint_every: 50000
  eval_every: 50000
  n_val_throws: 150           # best checkpoint by these (seed val_seed, never the test throws)
  select_by: success          # keep the checkpoint that catches most validation throws, the higher score on ties (docs/experiments/scratch_rerun.md)
  val_seed: 777
  n_test_throws: 300         # the first of evaluate.test_seed's throws (Table I's test set)
  cartesian_lin_m_s: 1.5
  cartesian_ang_rad_s: 3.0
  dls_damping: 0.05
  residual_scale_rad: 0.1    # joint corrections, rad per unit of action (studies/residual_trials.py, docs/design.md)
  residual_synergy: 1.0
  residual_give_m_s: 1.0     # 9th action: palm speed of the give, +-1 m/s around the base's
  replan_steps: [3, 6, 10, 15, 20, 25]
  residual_fit_obs: true     # the policy also sees the base's launch fit (studies/fit_features.py)
  fit_obs: true              # joint / cartesian: the policy sees the readings' launch fit (phi_k)

train_residual:              # train_residual stage: residual_rl, the train section with these keys changed
  total_timesteps: 1000000
  eval_every: 50000
  fit_obs: false
  select_by: success         # under the give-paying reward the score keeps its first, softest checkpoint (docs/experiments/residual_trials.md)

dataset:                     # build_dataset stage (SPEC 5)
  teacher: direct            # direct: train_rl's policy (the paper's); residual: train_residual's
  n_throws: 5000             # enough left after the impact-aware filter (studies/filter_sweep.py)
  seed: 31337
  horizon_pre: 35            # samples over [0, t_c]
  horizon_post: 15           # samples over [t_c, t_c + post_window_s]  -> H = 50, D = 700
  post_window_s: 0.3
  retime_tol_rad: 0.01
  interpolation: linear      # keeps the recorded reference inside the velocity/acceleration limits
  filter:                    # impact-aware filter of the successes (studies/dataset_filter.py)
    max_rel_contact_ratio: null  # relative contact speed / incoming speed, one bound for all throws
    max_peak_force_n: null
    local_ratio_quantile: 0.6    # the ratio judged among the 40 most similar throws' successes (studies/force_filter.py)
    local_neighbours: 40
    local_force_quantile: 0.7    # the peak force judged the same way (studies/force_filter.py)
    min_trajectories: 2000       # fewer left: build_dataset stops

manifold:                    # fit_manifold stage (SPEC 6): conditional autoencoder + geometry
  latent_dim: 6
  enc_hidden: [256, 256]
  dec_hidden: [256, 256, 256]
  map_hidden: [128, 128]
  out_rank: 0                # >0: factor the decoder output layer through a linear rank-k bottleneck
                             # (3x cheaper decoder; rank 64 measured rec 0.140 / gen 0.164 rad vs 0.070 / 0.139)
  epochs: 300                # 150 left the giving catches too coarse (validation throws; docs/design.md)
  batch_size: 256
  lr: 1.0e-3
  weight_decay: 0.0
  w_q: 1.0                   # channel weighting W (normalized space): joint positions
  w_qd: 0.5                  #   joint velocities
  w_tc: 0.5                  # interception-time head
  w_gen: 1.0                 # generation loss G(M(c), c)
  w_map: 1.0                 # ||M(c) - E(xi, c)||^2
  w_latent: 1.0e-3           # keeps the latent scale fixed
  l_smooth: 0.1              # l1
  l_dyn: 1.0                 # l2
  l_geo: 0.1                 # l3 (0 in the no_geo variant)
  l_tan: 0.1                 # l4 (0 in the no_geo variant)
  w_palm: 0.1                # palm-position term: the decoded palm near the catch against the data's
  palm_window: [-10, 3]      #   at these samples around the catch sample (h_pre - 1), inclusive
  palm_scale_m: 0.01         #   errors in units of this (m)
  n_neighbors: 5             # kNN pairs in (xi, c) for L_geo / L_tan
  pairs_per_batch: 64
  geo_segments: 4            # K
  acc_limit_rad_s2: 22.5     # 20 rad/s^2 per control step; timing jitter (9 substeps) -> 22.2
  val_fraction: 0.15
  test_fraction: 0.15
  split_seed: 0
  torch_threads: 2
  geodesic_points: 24        # exact discrete geodesics (figures, evaluation)
  geodesic_iters: 150
  n_geodesic_pairs: 40
  ood_threshold: 4.5         # Mahalanobis distance of x_o0 beyond which a query is flagged
  refine_steps: 6            # latent refinement of ours_refined (natural gradient)
  refine_rho: 0.5
  refine_lambda: 1.0e-2
  refine_beta: 0.1
  refine_fd_eps: 1.0e-3
  refine_halvings: 4         # backtracking: a step is halved until it lowers the cost, at most this often
  refine_impact_weight: 5.0e-3  # its relative-contact-speed^2 term at t_c (studies/refine_impact.py)
  correct_ik_iters: 20       # interception correction of the *_corrected methods (IK at t_c)
  correct_ik_damping: 0.05
  correct_rest_weight: 0.02  # pull towards the decoded catch pose

control:                     # compliant tracking controller (SPEC 7)
  soft_outer_m: 0.3          # stiffness starts dropping at this perceived palm-object distance
  soft_inner_m: 0.1          # ... and reaches soft_scale here
  soft_scale: 1.0            # 1: no softening before contact, which would delay the give (docs/design.md)
  contact_scale: 0.2         # after first contact
  recover_s: 0.25            # then back to stiff over recover_ramp_s
  recover_ramp_s: 0.3
  close_distance_m: 0.12     # the fingers close fully within this perceived palm-object distance,
  close_lead_s: 0.02         # ... this long before the reference's t_c, or on sensed contact
  preshape_synergy: 2.4      # and are half closed on the approach (studies/hand_closure.py)
  preshape_per_method:       # a method's own pre-shape (studies/hand_per_method.py); others: the above
    nearest: 2.0
    promp: 2.4
    online_opt: 1.6            # with its window, by studies/online_opt_joint.py
  touch_threshold_n: 1.0     # contact = the hand's tactile sensor above this (N), never the simulator's record

online_opt:                  # the CasADi + IPOPT direct-transcription baseline (SPEC 8)
  n_nodes: 30                # nodes over [0, t_c]
  n_post: 10
  post_time_s: 0.25
  w_acc: 1.0e-3
  w_pos: 1.0e+3
  w_normal: 10.0
  w_vel: 1.0
  velocity_match: 0.3        # palm velocity at t_c = this x object velocity
  standoff_m: 0.01
  max_iter: 100
  tol: 1.0e-4

evaluate:                    # evaluate stage (SPEC 8): Table I on the test throws
  plan_steps: [0, 8, 16, 24]  # a planning method queries its planner at these steps,
                             # each time on the LS launch-state fit of every observation so far: it
                             # starts moving at launch and refines its reference as the fit improves;
                             # chosen on validation throws (studies/validation_sweep.py; best for ours)
  plan_steps_per_method:      # the best schedule per method in the same sweep; others: plan_steps
    ours_replan: [3]          # (and then every step until contact)
    ours_replan_corrected: [3]  # ours_replan's
    nearest: [0, 8, 16]
    promp: [0, 8, 16]
    online_opt: [12]          # one IPOPT solve after a 12-step window (studies/online_opt_joint.py)
  methods: [baseline, residual_rl, ours, ours_refined, ours_stiff, ours_no_geo, ours_replan, ours_corrected,
            ours_replan_corrected, nearest, promp, online_opt]
  n_test_throws: 300         # Table I's test throws (never trained on, validated on or tuned on)
  test_seed: 2024            # the one test seed: train_rl's test episodes are its first train.n_test_throws
  n_bootstrap: 2000
  bootstrap_seed: 7
  promp_basis: 12
  promp_ridge: 1.0e-6
  n_profile_episodes: 60     # episodes per method recorded for the impact-profile figure
  filmstrip_throws: 3
  filmstrip_frames: 5
  render_width: 240
  render_height: 240
  closeup_window_s: [-0.06, 0.2]   # close-up row of the filmstrips, around first contact
  gif_window_s: [-0.2, 0.4]         # the two catch GIFs (figures/catch_<method>.gif)
  gif_fps: 10                       # one frame per 20 ms control step: 5x slow motion
  gif_max_tries: 20

sensitivity:                 # sensitivity stage (SPEC 9)
  methods: [baseline, ours, ours_stiff, ours_no_geo, ours_replan]
  n_levels: 6
  n_eval_seeds: 5
  n_throws: 40               # per (method, level, evaluation seed)
  seed: 9000                 # evaluation seeds 9000..9004: throws never used in training
  pos_max_m: 0.05
  vel_max_m_s: 0.3

compute:                     # where episodes run (results are the same for any worker count)
  workers: null              # Ray workers; null: this machine's cores (a cluster's CPUs with
                             # RAY_ADDRESS set); 1: in process, Ray never started
  min_episodes: 4            # a call with fewer episodes runs in process
  worker_restarts: 3         # a lost worker is restarted and its chunk rerun (seeded: same rows)

teachers:                    # the teacher frontier: ours distilled from teachers of every quality
  names: [direct_35, direct_55, direct_75, direct_final, residual, direct_give]
  union: true               # and ours from the union of their kept catches
  checkpoints:               # snapshots of the direct run: name -> validation success aimed at
    direct_35: 0.35
    direct_55: 0.55          # the paper's teacher caught 54.7 %
    direct_75: 0.75
  val_every: 10240           # the direct run trained again, validated every this many steps
  stop_step: 307200          # ... until here (its validation passes 75 % near 300k steps)
  give:                      # direct_give: the direct policy trained with the give term in its reward
    weight: 3.0              # per control step at full give (the success bonus is 20)
    window_s: 0.15           # paid in the last 0.15 s before contact (the palm needs about 0.1 s)
    speed_m_s: 1.0           # palm speed along the flight for the full term (the arm caps near 1.1)
    max_ratio: 0.8           # keep its most successful snapshot among those meeting the object at <= 0.8 of its speed
    val_every: 51200
  n_rollouts: 2000           # the same rollout throws for every teacher
  rollout_seed: 31337        # dataset.seed: the final teacher's rollouts are build_dataset's first
  n_kept: 500                # the gentlest catches kept per teacher (the same number for every teacher)
  keep_by: contact_ratio     # gentlest = lowest relative contact speed over incoming speed
  min_kept: 20               # fewer catches: no manifold and no ours row for that teacher
  n_test_throws: 300         # paired evaluation on Table I's test throws
