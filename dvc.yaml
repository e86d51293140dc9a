# The pipeline: each stage is a papermill-executed notebook (python -m kinocatch.notebook runs
# papermill with kernel python3 into notebooks/executed/).  Profile: KINOCATCH_PROFILE
# (default: the paper profile of params.yaml; see README "Profiles").  Every output is
# persist: DVC would delete them before a stage runs; instead the runner keeps a copy and puts
# it back if the stage fails, and a profile other than paper writes under runs/<profile>/.
plots:
  - success rate (training episodes and validation):
      template: linear
      x: step
      y:
        plots/train/learning_curve.csv: success_rate
        plots/train/validation.csv: val_success_rate
  - peak contact force (N):
      x: step
      y:
        plots/train/learning_curve.csv: peak_force_n
  - episode return:
      x: step
      y:
        plots/train/learning_curve.csv: ep_return
  - reward per stage:
      x: step
      y:
        plots/train/learning_curve.csv: [reward_s1, reward_s2, reward_s3, reward_pen, reward_success]

stages:
  env_check:
    cmd: python -m kinocatch.notebook notebooks/00_env_check.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/io.py
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/00_env_check.ipynb
      - assets
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - env_check
    outs:
      - notebooks/executed/00_env_check.ipynb: {cache: false, persist: true}
      - figures/object_variants.png: {cache: false, persist: true}
      - figures/object_variants.pdf: {cache: false, persist: true}
      - figures/throw_statistics.png: {cache: false, persist: true}
      - figures/throw_statistics.pdf: {cache: false, persist: true}
      - figures/scripted_catch.png: {cache: false, persist: true}
      - figures/scripted_catch.pdf: {cache: false, persist: true}
    metrics:
      - metrics/env_check.json: {cache: false, persist: true}
  train_rl:
    # checkpoints/train_rl/ (git-ignored) is deliberately not an output: DVC leaves it alone,
    # so an interrupted run resumes from it; a fresh clone does not need it
    cmd: python -m kinocatch.notebook notebooks/01_train_rl.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/evaluation
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/01_train_rl.ipynb
      - assets
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - train
      - evaluate.test_seed       # train_rl's test episodes are Table I's first throws
      - evaluate.n_bootstrap     # the paired margin over the zero-action base
      - evaluate.bootstrap_seed
    outs:
      - models/direct_policy: {cache: false, persist: true}
      - notebooks/executed/01_train_rl.ipynb: {cache: false, persist: true}
      - figures/train_curves.png: {cache: false, persist: true}
      - figures/train_curves.pdf: {cache: false, persist: true}
      - results/train_test_episodes.csv: {cache: false, persist: true}
    plots:
      - plots/train/learning_curve.csv: {cache: false, persist: true}
      - plots/train/validation.csv: {cache: false, persist: true}
    metrics:
      - metrics/train.json: {cache: false, persist: true}
  train_residual:
    # residual_rl, this artifact's extra baseline (not the paper's): the same notebook, the
    # train section with train_residual's keys over it; checkpoints/train_residual/ as above
    cmd: python -m kinocatch.notebook notebooks/01_train_rl.ipynb -p policy residual
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/evaluation
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/01_train_rl.ipynb
      - assets
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      # the train section but its action_mode (train_residual trains the residual mode)
      - train.total_timesteps
      - train.n_envs
      - train.vec_env
      - train.vec_local_envs
      - train.learning_rate
      - train.lr_final_fraction
      - train.n_steps
      - train.batch_size
      - train.n_epochs
      - train.gamma
      - train.gae_lambda
      - train.clip_range
      - train.ent_coef
      - train.vf_coef
      - train.max_grad_norm
      - train.net_arch
      - train.log_std_init
      - train.norm_reward
      - train.clip_obs
      - train.checkpoint_every
      - train.eval_every
      - train.n_val_throws
      - train.select_by
      - train.val_seed
      - train.n_test_throws
      - train.cartesian_lin_m_s
      - train.cartesian_ang_rad_s
      - train.dls_damping
      - train.residual_scale_rad
      - train.residual_synergy
      - train.residual_give_m_s
      - train.replan_steps
      - train.residual_fit_obs
      - train.fit_obs
      - train_residual
      - evaluate.test_seed       # train_rl's test episodes are Table I's first throws
      - evaluate.n_bootstrap     # the paired margin over the zero-action base
      - evaluate.bootstrap_seed
    outs:
      - models/residual_policy: {cache: false, persist: true}
      - notebooks/executed/01_train_residual.ipynb: {cache: false, persist: true}
      - figures/train_curves_residual.png: {cache: false, persist: true}
      - figures/train_curves_residual.pdf: {cache: false, persist: true}
      - results/train_residual_test_episodes.csv: {cache: false, persist: true}
    plots:
      - plots/train_residual/learning_curve.csv: {cache: false, persist: true}
      - plots/train_residual/validation.csv: {cache: false, persist: true}
    metrics:
      - metrics/train_residual.json: {cache: false, persist: true}
  build_dataset:
    cmd: python -m kinocatch.notebook notebooks/02_build_dataset.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/manifold
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/02_build_dataset.ipynb
      - assets
      - models/${dataset.teacher}_policy  # only the teacher's policy is read
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - train
      - train_residual
      - dataset
    outs:
      - data/dataset.npz: {cache: false, persist: true}
      - data/dataset_card.md: {cache: false, persist: true}
      - notebooks/executed/02_build_dataset.ipynb: {cache: false, persist: true}
      - figures/dataset_coverage.png: {cache: false, persist: true}
      - figures/dataset_coverage.pdf: {cache: false, persist: true}
      - figures/dataset_filter.png: {cache: false, persist: true}
      - figures/dataset_filter.pdf: {cache: false, persist: true}
    metrics:
      - metrics/dataset.json: {cache: false, persist: true}
  fit_manifold:
    cmd: python -m kinocatch.notebook notebooks/03_fit_manifold.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/io.py
      - src/kinocatch/manifold
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/03_fit_manifold.ipynb
      - data/dataset.npz
    params:
      - seed
      - env
      - objects
      - dataset
      - manifold
    outs:
      - models/manifold: {cache: false, persist: true}
      - notebooks/executed/03_fit_manifold.ipynb: {cache: false, persist: true}
      - figures/manifold_training.png: {cache: false, persist: true}
      - figures/manifold_training.pdf: {cache: false, persist: true}
      - figures/manifold_latent.png: {cache: false, persist: true}
      - figures/manifold_latent.pdf: {cache: false, persist: true}
      - figures/manifold_reconstructions.png: {cache: false, persist: true}
      - figures/manifold_reconstructions.pdf: {cache: false, persist: true}
      - figures/manifold_interpolation.png: {cache: false, persist: true}
      - figures/manifold_interpolation.pdf: {cache: false, persist: true}
    plots:
      - plots/manifold/history.csv: {cache: false, persist: true, x: epoch, y: val_gen}
    metrics:
      - metrics/manifold.json: {cache: false, persist: true}
  evaluate:
    cmd: python -m kinocatch.notebook notebooks/04_evaluate.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/evaluation
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/manifold
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/04_evaluate.ipynb
      - models/direct_policy
      - models/residual_policy
      - models/manifold
      - data/dataset.npz
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - train
      - train_residual
      - dataset
      - manifold
      - control
      - online_opt
      - evaluate
      - replay
    outs:
      - notebooks/executed/04_evaluate.ipynb: {cache: false, persist: true}
      - results/eval_episodes.csv: {cache: false, persist: true}
      - tables/table1.md: {cache: false, persist: true}
      - tables/table1.csv: {cache: false, persist: true}
      - tables/table1.tex: {cache: false, persist: true}
      - tables/per_variant.md: {cache: false, persist: true}
      - tables/per_variant.csv: {cache: false, persist: true}
      - figures/impact_profiles.png: {cache: false, persist: true}
      - figures/catch_baseline.gif: {cache: false, persist: true}
      - figures/catch_ours.gif: {cache: false, persist: true}
      - figures/impact_profiles.pdf: {cache: false, persist: true}
      - figures/catch_sequences.png: {cache: false, persist: true}
      - figures/catch_sequences.pdf: {cache: false, persist: true}
      - results/replay.json: {cache: false, persist: true}
    metrics:
      - metrics/eval.json: {cache: false, persist: true}
  sensitivity:
    cmd: python -m kinocatch.notebook notebooks/05_sensitivity.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/evaluation
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/manifold
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/05_sensitivity.ipynb
      - models/direct_policy
      - models/residual_policy
      - models/manifold
      - data/dataset.npz
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - train
      - train_residual
      - dataset
      - manifold
      - control
      - evaluate.plan_steps
      - evaluate.plan_steps_per_method
      - evaluate.promp_basis
      - evaluate.promp_ridge
      - online_opt
      - sensitivity
    outs:
      - notebooks/executed/05_sensitivity.ipynb: {cache: false, persist: true}
      - results/sensitivity_runs.csv: {cache: false, persist: true}
      - figures/sensitivity.png: {cache: false, persist: true}
      - figures/sensitivity.pdf: {cache: false, persist: true}
    metrics:
      - metrics/sensitivity.json: {cache: false, persist: true}
  teacher_policies:
    # the frontier's policy teachers that no other stage makes: snapshots of the direct run
    # (trained again, deterministic) and direct_give; the runs sit in checkpoints/teachers/
    # (git-ignored, not an output), so a run that stopped after training picks up from there
    cmd: python -m kinocatch.notebook notebooks/06_teacher_policies.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/06_teacher_policies.ipynb
      - assets
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - train
      - teachers.names
      - teachers.checkpoints
      - teachers.val_every
      - teachers.stop_step
      - teachers.give
    outs:
      - models/teachers: {cache: false, persist: true}
      - notebooks/executed/06_teacher_policies.ipynb: {cache: false, persist: true}
      - figures/teacher_validation.png: {cache: false, persist: true}
      - figures/teacher_validation.pdf: {cache: false, persist: true}
    plots:
      - plots/teachers: {cache: false, persist: true}
    metrics:
      - metrics/teacher_policies.json: {cache: false, persist: true}
  teacher:
    # one teacher of the frontier: its rollouts, kept catches, manifold and paired test rows
    foreach: ${teachers.names}
    do:
      cmd: python -m kinocatch.notebook notebooks/07_teacher.ipynb -p teacher ${item}
      deps:
        - src/kinocatch/__init__.py
        - src/kinocatch/artifacts.py
        - src/kinocatch/control
        - src/kinocatch/evaluation
        - src/kinocatch/io.py
        - src/kinocatch/learn
        - src/kinocatch/manifold
        - src/kinocatch/methods
        - src/kinocatch/notebook.py
        - src/kinocatch/params
        - src/kinocatch/runtime
        - src/kinocatch/world
        - notebooks/07_teacher.ipynb
        - assets
        - models/teachers
        - models/direct_policy
        - models/residual_policy
      params:
        - seed
        - env
        - objects
        - throws
        - randomization
        - reward
        - success
        - scripted
        - train
        - train_residual
        - dataset
        - manifold
        - control
        - evaluate.test_seed
        - evaluate.n_bootstrap
        - evaluate.bootstrap_seed
        - evaluate.plan_steps
        - evaluate.plan_steps_per_method
        - teachers
      outs:
        - teachers/${item}: {cache: false, persist: true}
        - notebooks/executed/07_teacher@${item}.ipynb: {cache: false, persist: true}
  teacher_union:
    # ours from the union of the policy teachers' kept catches, against direct_final
    cmd: python -m kinocatch.notebook notebooks/07_teacher.ipynb -p teacher union
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/evaluation
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/manifold
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/07_teacher.ipynb
      - assets
      - teachers/direct_35/data/dataset.npz
      - teachers/direct_55/data/dataset.npz
      - teachers/direct_75/data/dataset.npz
      - teachers/direct_final/data/dataset.npz
      - teachers/residual/data/dataset.npz
      - teachers/direct_give/data/dataset.npz
      - teachers/direct_final/test_episodes.csv
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - train
      - dataset
      - manifold
      - control
      - evaluate.test_seed
      - evaluate.n_bootstrap
      - evaluate.bootstrap_seed
      - evaluate.plan_steps
      - evaluate.plan_steps_per_method
      - teachers
    outs:
      - teachers/union: {cache: false, persist: true}
      - notebooks/executed/07_teacher_union.ipynb: {cache: false, persist: true}
  frontier:
    cmd: python -m kinocatch.notebook notebooks/08_frontier.ipynb
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/artifacts.py
      - src/kinocatch/control
      - src/kinocatch/evaluation
      - src/kinocatch/io.py
      - src/kinocatch/learn
      - src/kinocatch/methods
      - src/kinocatch/notebook.py
      - src/kinocatch/params
      - src/kinocatch/report
      - src/kinocatch/runtime
      - src/kinocatch/world
      - notebooks/08_frontier.ipynb
      - metrics/teacher_policies.json
      - teachers/direct_35/metrics.json
      - teachers/direct_55/metrics.json
      - teachers/direct_75/metrics.json
      - teachers/direct_final/metrics.json
      - teachers/residual/metrics.json
      - teachers/direct_give/metrics.json
      - teachers/union/metrics.json
    params:
      - teachers
    outs:
      - notebooks/executed/08_frontier.ipynb: {cache: false, persist: true}
      - tables/teachers.md: {cache: false, persist: true}
      - figures/teacher_frontier.png: {cache: false, persist: true}
      - figures/teacher_frontier.pdf: {cache: false, persist: true}
    metrics:
      - metrics/teachers.json: {cache: false, persist: true}
  report:
    cmd: python -m kinocatch.report
    deps:
      - src/kinocatch/__init__.py
      - src/kinocatch/io.py
      - src/kinocatch/params
      - src/kinocatch/report
      - metrics/env_check.json
      - metrics/train.json
      - metrics/train_residual.json
      - metrics/dataset.json
      - metrics/manifold.json
      - metrics/eval.json
      - metrics/sensitivity.json
      - metrics/teachers.json
      - tables/teachers.md
      - benchmarks/results/synthesis.json  # read for the latency claim (written by make bench)
      - studies/results/train_rerun.json  # other train_rl runs, for the policy-margin claim
      - tables/table1.md
      - results/replay.json  # drawn as figures/replay.html
      - notebooks/executed/00_env_check.ipynb
      - notebooks/executed/01_train_rl.ipynb
      - notebooks/executed/01_train_residual.ipynb
      - notebooks/executed/02_build_dataset.ipynb
      - notebooks/executed/03_fit_manifold.ipynb
      - notebooks/executed/04_evaluate.ipynb
      - notebooks/executed/05_sensitivity.ipynb
      - notebooks/executed/06_teacher_policies.ipynb
      - notebooks/executed/07_teacher@direct_35.ipynb
      - notebooks/executed/07_teacher@direct_55.ipynb
      - notebooks/executed/07_teacher@direct_75.ipynb
      - notebooks/executed/07_teacher@direct_final.ipynb
      - notebooks/executed/07_teacher@residual.ipynb
      - notebooks/executed/07_teacher@direct_give.ipynb
      - notebooks/executed/07_teacher_union.ipynb
      - notebooks/executed/08_frontier.ipynb
    outs:
      - REPORT.md: {cache: false, persist: true}
      - figures/replay.html: {cache: false, persist: true}
