# kinocatch parameters: the `paper` profile (the full run).  Validated on load by the schema in
# src/kinocatch/params/; profiles/<name>.yaml (e.g. profiles/ci.yaml) override keys of this file
# when KINOCATCH_PROFILE=<name> is set.  Floats are written with a dot (1.0e-3, not 1e-3); lists
# are in block style, as `dvc exp run -S` writes them back, so a sweep changes one line.
# Each entry's comment starts with where its value comes from (tests/test_params.py checks it):
#   [fixed: paper]  the paper's number or setup     [fixed: robot]  the robot and the world
#   [tuned: studies/<study>.py]  chosen on validation throws by that study (docs/experiments/)
#   [choice]  set by design, not tuned on data
profile: paper
seed: 0  # [choice]

env:
  timestep_s: 0.002          # [choice] 2 ms physics step (docs/design.md: 1 ms changed nothing measured)
  frame_skip: 10             # [fixed: paper] 50 Hz control
  max_episode_s: 1.6  # [choice]
  integrator: implicitfast  # [choice]
  cone: elliptic  # [choice]
  impratio: 10.0  # [choice]
  gravity:  # [fixed: robot]
  - 0.0
  - 0.0
  - -9.81
  soft_zone_m: 0.3           # [fixed: paper] stage-2 zone radius around the palm
  drag_buffer_s: 0.15        # [choice] post-contact cushioning window
  far_terminate_m: 0.6       # [choice] object this far behind the base plane -> episode over
  arm:
    home_q:  # [choice] the paper's home pose, the wrist roll pre-turned towards the catch poses
    - 0.0
    - -0.247
    - 0.0
    - 0.909
    - 0.0
    - 1.156
    - -1.5
    kp:  # [choice] N m / rad
    - 400.0
    - 400.0
    - 300.0
    - 300.0
    - 150.0
    - 100.0
    - 60.0
    kv:  # [choice] N m s / rad
    - 40.0
    - 40.0
    - 25.0
    - 25.0
    - 12.0
    - 8.0
    - 5.0
    torque_limit_nm:  # [fixed: robot]
    - 50.0
    - 50.0
    - 30.0
    - 30.0
    - 30.0
    - 20.0
    - 20.0
    vel_limit_rad_s: 3.14  # [fixed: robot]
    acc_limit_rad_s2: 20.0  # [fixed: robot]
  hand:
    kp: 1.5                  # [choice] N m / rad on each finger synergy (tendon)
    force_limit_nm: 1.5  # [choice]
    damping: 0.08  # [choice]
    armature: 1.0e-3  # [choice]
    open_synergy: 0.0        # [choice] summed flexion (rad) of a finger when open
    closed_synergy: 4.8      # [choice] summed flexion target when closed (joint limits stop it earlier)
  contact:
    hand_solref:  # [choice] 4 and 8 ms went unstable for small objects squeezed by fingers
    - 0.01
    - 1.0
    hand_solimp:  # [choice]
    - 0.95
    - 0.99
    - 0.001
    object_solref:  # [choice]
    - 0.01
    - 1.0
    object_solimp:  # [choice]
    - 0.95
    - 0.99
    - 0.001
    object_condim: 6  # [choice]
    object_friction:  # [choice]
    - 0.9
    - 0.02
    - 0.002
    hand_friction:  # [choice]
    - 1.0
    - 0.02
    - 0.002
objects:
  mass_range_kg:  # [fixed: paper]
  - 0.045
  - 0.055
  scales:
    smaller: 0.9  # [fixed: paper]
    larger: 1.25  # [fixed: paper]
  colors:
    smaller:  # [choice]
    - 0.95
    - 0.8
    - 0.15
    - 1.0
    larger:  # [choice]
    - 0.85
    - 0.15
    - 0.15
    - 1.0
  shapes:                    # base sizes: box edge, sphere r, ellipsoid semi-axes, (r, h) for cyl/capsule
    box:
      type: box  # [fixed: paper]
      size_mm:  # [fixed: paper]
      - 25.0
    sphere:
      type: sphere  # [fixed: paper]
      size_mm:  # [fixed: paper]
      - 27.0
    ellipsoid:
      type: ellipsoid  # [fixed: paper]
      size_mm:  # [fixed: paper]
      - 30.0
      - 20.0
      - 25.0
    cylinder:
      type: cylinder  # [fixed: paper]
      size_mm:  # [fixed: paper]
      - 20.0
      - 25.0
    capsule:
      type: capsule  # [fixed: paper]
      size_mm:  # [fixed: paper]
      - 20.0
      - 20.0
throws:
  launch:
    x:  # [fixed: paper]
    - 2.0
    - 3.0
    y:  # [fixed: paper]
    - -0.5
    - 0.5
    z:  # [fixed: paper]
    - 0.8
    - 1.4
  target:
    x:  # [fixed: paper]
    - 0.35
    - 0.60
    y:  # [fixed: paper]
    - -0.25
    - 0.25
    z:  # [fixed: paper]
    - 0.35
    - 0.70
  flight_time_s:  # [fixed: paper]
  - 0.55
  - 0.85
  spin_rad_s: 2.0  # [fixed: paper]

randomization:
  observation:
    enabled: true  # [fixed: paper]
    arm_q_noise_rad: 0.005  # [fixed: paper]
    arm_qd_noise_rad_s: 0.01  # [fixed: paper]
    hand_q_noise_rad: 0.015  # [fixed: paper]
    hand_qd_noise_rad_s: 0.02  # [fixed: paper]
    object_pos_noise_m: 0.015  # [fixed: paper]
    object_vel_noise_m_s: 0.1  # [fixed: paper]
    proprio_delay_steps:  # [fixed: paper]
    - 0
    - 1
    vision_period_steps:  # [fixed: paper]
    - 1
    - 2
    vision_delay_steps:  # [fixed: paper]
    - 1
    - 2
    vision_dropout_prob:  # [fixed: paper]
    - 0.005
    - 0.015
  dynamics:
    enabled: true  # [fixed: paper]
    joint_damping_scale:  # [fixed: paper]
    - 0.9
    - 1.1
    joint_friction_scale:  # [fixed: paper]
    - 0.9
    - 1.1
    joint_armature_scale:  # [fixed: paper]
    - 0.9
    - 1.1
    body_inertia_scale:  # [fixed: paper]
    - 0.95
    - 1.05
    geom_friction_scale:  # [fixed: paper]
    - 0.95
    - 1.05
    actuator_gain_scale:  # [fixed: paper]
    - 0.97
    - 1.03
    contact_solver_scale:  # [fixed: paper]
    - 0.97
    - 1.03
  control:
    enabled: true  # [fixed: paper]
    command_delay_steps:  # [fixed: paper]
    - 0
    - 1
    packet_loss_prob:  # [fixed: paper]
    - 0.0
    - 0.001
    backlash_rad:  # [fixed: paper]
    - 0.005
    - 0.01
    gravity_tilt_deg: 0.2  # [fixed: paper]
    timing_jitter_substeps: 1  # [fixed: paper]

reward:
  weights:
    dist: 0.5          # [choice] stage 1
    align: 0.3  # [choice]
    progress: 2.0  # [choice]
    vel: 5.0           # [tuned: studies/direct_give.py] stage 2 (studies/direct_give.py: scratch_soft_match)
    drag: 0.5  # [choice]
    impact: 1.0  # [choice]
    grasp: 0.5         # [choice] stage 3
    stable: 0.5  # [choice]
    impulse: 0.3       # [choice] penalties
    collision: 5.0  # [choice]
    limit: 0.2  # [choice]
    drop: 20.0  # [choice]
    success: 20.0      # [choice] terminal bonus for a strict success (see success_impact_share)
    contact_speed: 6.0 # [tuned: studies/direct_give.py] once at first contact, per match_scale_m_s of relative contact speed
  dist_scale_m: 0.15  # [choice]
  vel_scale_m_s: 1.0  # [choice]
  match_scale_m_s: 3.0     # [choice] velocity matching and contact speed: a 5 m/s mismatch still has a gradient
  success_impact_share: 1.0  # [tuned: studies/direct_give.py] this share of the success bonus scales with the catch's softness:
  gentle_force_n:  # [tuned: studies/direct_give.py] full at <= 20 N of peak force, none at >= 40 N
  - 20.0
  - 40.0
  force_threshold_n: 5.0  # [choice]
  force_scale_n: 20.0      # [choice] r_impact = -(F_peak - threshold)_+ / scale per control step
  impulse_scale_n: 50.0  # [choice]
  enclosure_radius_m: 0.07  # [choice]
  limit_margin_rad: 0.1  # [choice]

success:
  palm_radius_m: 0.08  # [choice]
  rel_speed_m_s: 0.2  # [choice]
  window_s: 0.3  # [choice]
  net_force_window_s: 0.2  # [choice]
  stabilize_speed_m_s: 0.05  # [choice]
  rebound_delay_s: 0.02      # [choice] peak velocity is measured from first contact + this delay

scripted:
  nominal_catch_point:  # [choice]
  - 0.48
  - 0.0
  - 0.55
  object_standoff_m: 0.01  # [choice]
  ik_iters: 60  # [choice]
  ik_damping: 0.05  # [choice]
  normal_up_blend: 0.0  # [choice]
  close_distance_m: 0.12  # [choice]
  preshape_synergy: 1.2  # [choice]
  contact_palm_speed_m_s: 1.75   # [tuned: studies/give_sweep.py] the give: palm speed along the object's direction at t_c
  joint_speed_fraction: 0.95     # [choice] joint velocities of that motion within this x the limit
  give_damping: 0.1              # [choice] damped least squares for that joint velocity
  approach_time_s: 0.3           # [choice] Hermite segment that accelerates the palm into the give,
  give_lead_s: 0.05              # [choice] ... ending this long before t_c at the give's velocity
  servo_lead_s: 0.02             # [choice] reference commanded this far ahead (the servos lag it)
  cushion_time_s: 0.3            # [choice] ... and the one that brings it to rest after contact
  min_catch_time_s: 0.5  # [choice]
  fingers_down: true  # [choice]
  aim_offset_m: 0.02  # [choice]

env_check:
  n_scripted_throws: 200  # [choice]
  n_stat_throws: 2000  # [choice]
  throughput_steps: 3000  # [choice]
  render_width: 320  # [choice]
  render_height: 320  # [choice]
  filmstrip_frames: 6  # [choice]
  seed: 12345  # [choice]

train:                       # train_rl stage: PPO, MlpPolicy, VecNormalize
  action_mode: cartesian     # [tuned: studies/direct_trials.py] the direct policy: joint | cartesian (chosen by studies/direct_trials.py); residual: train_residual
  total_timesteps: 600000  # [tuned: studies/direct_give.py]
  n_envs: 8  # [choice]
  vec_env: block              # [choice] one process per core, each stepping a block of the envs (docs/design.md)
  vec_local_envs: 4           # [choice] this many of them stepped by the trainer's own process, one worker fewer
  learning_rate: 1.0e-4  # [choice]
  lr_final_fraction: 0.1     # [choice] linear annealing to lr * this
  n_steps: 256  # [choice]
  batch_size: 512  # [choice]
  n_epochs: 5  # [choice]
  gamma: 0.99  # [choice]
  gae_lambda: 0.95  # [choice]
  clip_range: 0.2  # [choice]
  ent_coef: 0.0  # [choice]
  vf_coef: 0.5  # [choice]
  max_grad_norm: 0.5  # [choice]
  net_arch:  # [choice]
  - 256
  - 256
  log_std_init: -2.0         # [choice] exploration noise: at -1 the noise dropped most training catches
  norm_reward: true  # [choice]
  clip_obs: 10.0  # [choice]
  checkpoint_every: 50000  # [choice]
  eval_every: 50000  # [choice]
  n_val_throws: 150           # [choice] best checkpoint by these (seed val_seed, never the test throws)
  select_by: success          # [choice] keep the checkpoint that catches most validation throws, the higher score on ties (docs/experiments/scratch_rerun.md)
  val_seed: 777  # [choice]
  n_test_throws: 300         # [choice] the first of evaluate.test_seed's throws (Table I's test set)
  cartesian_lin_m_s: 1.5  # [choice]
  cartesian_ang_rad_s: 3.0  # [choice]
  dls_damping: 0.05  # [choice]
  residual_scale_rad: 0.1    # [tuned: studies/residual_trials.py] joint corrections, rad per unit of action (studies/residual_trials.py, docs/design.md)
  residual_synergy: 1.0  # [choice]
  residual_give_m_s: 1.0     # [choice] 9th action: palm speed of the give, +-1 m/s around the base's
  replan_steps:  # [choice]
  - 3
  - 6
  - 10
  - 15
  - 20
  - 25
  residual_fit_obs: true     # [tuned: studies/fit_features.py] the policy also sees the base's launch fit (studies/fit_features.py)
  fit_obs: true              # [tuned: studies/fit_features.py] joint / cartesian: the policy sees the readings' launch fit (phi_k)

train_residual:              # train_residual stage: residual_rl, the train section with these keys changed
  total_timesteps: 1000000  # [choice]
  eval_every: 50000  # [choice]
  fit_obs: false  # [choice]
  select_by: success         # [tuned: studies/residual_selection.py] under the give-paying reward the score keeps its first, softest checkpoint (docs/experiments/residual_trials.md)

dataset:                     # build_dataset stage
  teacher: direct            # [tuned: studies/residual_teacher.py] direct: train_rl's policy (the paper's); residual: train_residual's
  n_throws: 5000             # [tuned: studies/filter_sweep.py] enough left after the impact-aware filter (studies/filter_sweep.py)
  seed: 31337  # [choice]
  horizon_pre: 35            # [choice] samples over [0, t_c]
  horizon_post: 15           # [choice] samples over [t_c, t_c + post_window_s]  -> H = 50, D = 700
  post_window_s: 0.3  # [choice]
  interpolation: linear      # [choice] keeps the recorded reference inside the velocity/acceleration limits
  filter:                    # impact-aware filter of the successes (studies/dataset_filter.py)
    max_rel_contact_ratio:  # [tuned: studies/dataset_filter.py] relative contact speed / incoming speed, one bound for all throws
    max_peak_force_n:  # [tuned: studies/dataset_filter.py]
    local_ratio_quantile: 0.6    # [tuned: studies/force_filter.py] the ratio judged among the 40 most similar throws' successes (studies/force_filter.py)
    local_neighbours: 40  # [tuned: studies/dataset_filter.py]
    local_force_quantile: 0.7    # [tuned: studies/force_filter.py] the peak force judged the same way (studies/force_filter.py)
    min_trajectories: 2000       # [tuned: studies/filter_sweep.py] fewer left: build_dataset stops

manifold:                    # fit_manifold stage: conditional autoencoder + geometry
  latent_dim: 6  # [fixed: paper]
  enc_hidden:  # [choice]
  - 256
  - 256
  dec_hidden:  # [choice]
  - 256
  - 256
  - 256
  map_hidden:  # [choice]
  - 128
  - 128
  out_rank: 0                # [choice] >0: factor the decoder output layer through a linear rank-k bottleneck
                             # (3x cheaper decoder; rank 64 measured rec 0.140 / gen 0.164 rad vs 0.070 / 0.139)
  epochs: 300                # [choice] 150 left the giving catches too coarse (validation throws; docs/design.md)
  batch_size: 256  # [choice]
  lr: 1.0e-3  # [choice]
  weight_decay: 0.0  # [choice]
  w_q: 1.0                   # [choice] channel weighting W (normalized space): joint positions
  w_qd: 0.5                  # [choice] joint velocities
  w_tc: 0.5                  # [choice] interception-time head
  w_gen: 1.0                 # [choice] generation loss G(M(c), c)
  w_map: 1.0                 # [choice] ||M(c) - E(xi, c)||^2
  w_latent: 1.0e-3           # [choice] keeps the latent scale fixed
  l_smooth: 0.1              # [choice] l1
  l_dyn: 1.0                 # [choice] l2
  l_geo: 0.1                 # [choice] l3 (0 in the no_geo variant)
  l_tan: 0.1                 # [choice] l4 (0 in the no_geo variant)
  w_palm: 0.1                # [choice] palm-position term: the decoded palm near the catch against the data's
  palm_window:  # [choice] at these samples around the catch sample (h_pre - 1), inclusive
  - -10
  - 3
  palm_scale_m: 0.01         # [choice] errors in units of this (m)
  n_neighbors: 5             # [choice] kNN pairs in (xi, c) for L_geo / L_tan
  pairs_per_batch: 64  # [choice]
  geo_segments: 4            # [fixed: paper] K
  acc_limit_rad_s2: 22.5     # [choice] 20 rad/s^2 per control step; timing jitter (9 substeps) -> 22.2
  val_fraction: 0.15  # [choice]
  test_fraction: 0.15  # [choice]
  split_seed: 0  # [choice]
  torch_threads: 2  # [choice]
  geodesic_points: 24        # [choice] exact discrete geodesics (figures, evaluation)
  geodesic_iters: 150  # [choice]
  n_geodesic_pairs: 40  # [choice]
  ood_threshold: 4.5         # [choice] Mahalanobis distance of x_o0 beyond which a query is flagged
  refine_steps: 6            # [tuned: studies/refine_impact.py] latent refinement of ours_refined (natural gradient)
  refine_rho: 0.5  # [choice]
  refine_lambda: 1.0e-2  # [choice]
  refine_beta: 0.1  # [choice]
  refine_fd_eps: 1.0e-3  # [choice]
  refine_halvings: 4         # [choice] backtracking: a step is halved until it lowers the cost, at most this often
  refine_impact_weight: 5.0e-3  # [tuned: studies/refine_impact.py] its relative-contact-speed^2 term at t_c (studies/refine_impact.py)
  correct_ik_iters: 20       # [choice] interception correction of the *_corrected methods (IK at t_c)
  correct_ik_damping: 0.05  # [choice]
  correct_rest_weight: 0.02  # [choice] pull towards the decoded catch pose

control:                     # compliant tracking controller
  soft_outer_m: 0.3          # [choice] stiffness starts dropping at this perceived palm-object distance
  soft_inner_m: 0.1          # [choice] ... and reaches soft_scale here
  soft_scale: 1.0            # [tuned: studies/give_sweep.py] 1: no softening before contact, which would delay the give (docs/design.md)
  contact_scale: 0.2         # [choice] after first contact
  recover_s: 0.25            # [choice] then back to stiff over recover_ramp_s
  recover_ramp_s: 0.3  # [choice]
  close_distance_m: 0.12     # [tuned: studies/hand_closure.py] the fingers close fully within this perceived palm-object distance,
  close_lead_s: 0.02         # [choice] ... this long before the reference's t_c, or on sensed contact
  preshape_synergy: 2.4      # [tuned: studies/hand_closure.py] and are half closed on the approach (studies/hand_closure.py)
  preshape_per_method:       # a method's own pre-shape (studies/hand_per_method.py); others: the above
    nearest: 2.0  # [tuned: studies/hand_per_method.py]
    promp: 2.4  # [tuned: studies/hand_per_method.py]
    online_opt: 1.6            # [tuned: studies/online_opt_joint.py] with its window, by studies/online_opt_joint.py
  touch_threshold_n: 1.0     # [choice] contact = the hand's tactile sensor above this (N), never the simulator's record

online_opt:                  # the CasADi + IPOPT direct-transcription baseline
  n_nodes: 30                # [choice] nodes over [0, t_c]
  n_post: 10  # [choice]
  post_time_s: 0.25  # [choice]
  w_acc: 1.0e-3  # [choice]
  w_pos: 1.0e+3  # [choice]
  w_normal: 10.0  # [choice]
  w_vel: 1.0  # [choice]
  velocity_match: 0.3        # [choice] palm velocity at t_c = this x object velocity
  standoff_m: 0.01  # [choice]
  max_iter: 100  # [choice]
  tol: 1.0e-4  # [choice]

evaluate:                    # evaluate stage: Table I on the test throws
  plan_steps:  # [tuned: studies/validation_sweep.py] a planning method queries its planner at these steps,
                             # each time on the LS launch-state fit of every observation so far: it
                             # starts moving at launch and refines its reference as the fit improves;
                             # chosen on validation throws (studies/validation_sweep.py; best for ours)
  - 0
  - 8
  - 16
  - 24
  plan_steps_per_method:      # the best schedule per method in the same sweep; others: plan_steps
    ours_once:  # [fixed: paper] one synthesis from the launch reading
    - 0
    ours_replan:  # [tuned: studies/validation_sweep.py] (and then every step until contact)
    - 3
    ours_replan_corrected:  # [tuned: studies/validation_sweep.py] ours_replan's
    - 3
    nearest:  # [tuned: studies/validation_sweep.py]
    - 0
    - 8
    - 16
    promp:  # [tuned: studies/validation_sweep.py]
    - 0
    - 8
    - 16
    online_opt:  # [tuned: studies/online_opt_joint.py] one IPOPT solve after a 12-step window (studies/online_opt_joint.py)
    - 12
  methods:  # [choice]
  - baseline
  - residual_rl
  - ours
  - ours_once
  - ours_refined
  - ours_stiff
  - ours_no_geo
  - ours_replan
  - ours_corrected
  - ours_replan_corrected
  - nearest
  - promp
  - online_opt
  fit_forgetting: 1.0  # [tuned: studies/estimator_forgetting.py] the planning methods' launch fit weighs a reading forgetting^age
  fit_reset_sigma: 4.0  # [tuned: studies/estimator_forgetting.py] ... and restarts when this many noise levels off (null: never)
  fit_reset_count: 3  # [tuned: studies/estimator_forgetting.py] ... for this many readings in a row
  n_test_throws: 300         # [choice] Table I's test throws (never trained on, validated on or tuned on)
  test_seed: 2024            # [choice] the one test seed: train_rl's test episodes are its first train.n_test_throws
  n_bootstrap: 2000  # [choice]
  bootstrap_seed: 7  # [choice]
  promp_basis: 12  # [choice]
  promp_ridge: 1.0e-6  # [choice]
  n_profile_episodes: 60     # [choice] episodes per method recorded for the impact-profile figure
  filmstrip_throws: 3  # [choice]
  filmstrip_frames: 5  # [choice]
  render_width: 240  # [choice]
  render_height: 240  # [choice]
  closeup_window_s:  # [choice] close-up row of the filmstrips, around first contact
  - -0.06
  - 0.2
  gif_window_s:  # [choice] the two catch GIFs (figures/catch_<method>.gif)
  - -0.2
  - 0.4
  gif_fps: 10                       # [choice] one frame per 20 ms control step: 5x slow motion
  gif_max_tries: 20  # [choice]

replay:                      # evaluate stage: the 3D replay page (figures/replay.html)
  methods:  # [choice] shown side by side; the first two sort the test throws into four outcomes
  - baseline
  - ours
  per_outcome: 1  # [choice] throws recorded per outcome: both catch, only one, the other, neither
  speeds:  # [choice] playback speeds offered (1 = real time)
  - 1.0
  - 0.25
sensitivity:                 # sensitivity stage
  methods:  # [choice] the paper's plan-once pipeline, the re-querying and re-planning ones, both policies, the optimizer
  - baseline
  - residual_rl
  - ours
  - ours_once
  - ours_replan
  - online_opt
  readings:  # [choice] how long the error lasts, each its own curve (window_0 is launch)
  - launch
  - window_4
  - window_8
  - window_16
  - window_24
  - window_all
  - per_reading
  full_levels:  # [choice] run at every level; the other readings at level 1 (the duration figure)
  - launch
  - window_24
  - window_all
  - per_reading
  n_levels: 6  # [choice]
  n_eval_seeds: 5  # [choice]
  n_throws: 40               # [choice] per (method, level, evaluation seed)
  seed: 9000                 # [choice] evaluation seeds 9000..9004: throws never used in training
  pos_max_m: 0.05  # [fixed: paper]
  vel_max_m_s: 0.3  # [fixed: paper]

compute:                     # where episodes run (results are the same for any worker count)
  workers:  # [choice] Ray workers; null: this machine's cores (a cluster's CPUs with
                             # RAY_ADDRESS set); 1: in process, Ray never started
  min_episodes: 4            # [choice] a call with fewer episodes runs in process
  worker_restarts: 3         # [choice] a lost worker is restarted and its chunk rerun (seeded: same rows)

teachers:                    # the teacher frontier: ours distilled from teachers of every quality
  names:  # [choice]
  - direct_35
  - direct_55
  - direct_75
  - direct_final
  - residual
  - direct_give
  union: true               # [choice] and ours from the union of their kept catches
  checkpoints:               # snapshots of the direct run: name -> validation success aimed at
    direct_35: 0.35  # [choice]
    direct_55: 0.55          # [fixed: paper] the paper's teacher caught 54.7 %
    direct_75: 0.75  # [choice]
  val_every: 10240           # [choice] the direct run trained again, validated every this many steps
  stop_step: 307200          # [choice] ... until here (its validation passes 75 % near 300k steps)
  give:                      # direct_give: the direct policy trained with the give term in its reward
    weight: 3.0              # [choice] per control step at full give (the success bonus is 20)
    window_s: 0.15           # [choice] paid in the last 0.15 s before contact (the palm needs about 0.1 s)
    speed_m_s: 1.0           # [choice] palm speed along the flight for the full term (the arm caps near 1.1)
    max_ratio: 0.8           # [choice] keep its most successful snapshot among those meeting the object at <= 0.8 of its speed
    val_every: 51200  # [choice]
  n_rollouts: 2000           # [choice] the same rollout throws for every teacher
  rollout_seed: 31337        # [choice] dataset.seed: the final teacher's rollouts are build_dataset's first
  n_kept: 500                # [choice] the gentlest catches kept per teacher (the same number for every teacher)
  keep_by: contact_ratio     # [choice] gentlest = lowest relative contact speed over incoming speed
  min_kept: 20               # [choice] fewer catches: no manifold and no ours row for that teacher
  n_test_throws: 300         # [choice] paired evaluation on Table I's test throws
