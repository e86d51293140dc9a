# The pipeline: each stage is a papermill-executed notebook (python -m kinocatch.notebook runs
# papermill with kernel python3 into notebooks/executed/).  Profile: KINOCATCH_PROFILE
# (default: the paper profile of params.yaml; see README "Parameter profiles").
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
      - notebooks/00_env_check.ipynb
      - src/kinocatch/__init__.py
      - src/kinocatch/params.py
      - src/kinocatch/assets.py
      - src/kinocatch/objects.py
      - src/kinocatch/throws.py
      - src/kinocatch/randomization.py
      - src/kinocatch/reward.py
      - src/kinocatch/metrics.py
      - src/kinocatch/env.py
      - src/kinocatch/kinematics.py
      - src/kinocatch/scripted.py
      - src/kinocatch/evaluation.py
      - src/kinocatch/throughput.py
      - src/kinocatch/io.py
      - src/kinocatch/notebook.py
      - src/kinocatch/plotting.py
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
      - notebooks/executed/00_env_check.ipynb:
          cache: false
      - figures/object_variants.png:
          cache: false
      - figures/object_variants.pdf:
          cache: false
      - figures/throw_statistics.png:
          cache: false
      - figures/throw_statistics.pdf:
          cache: false
      - figures/scripted_catch.png:
          cache: false
      - figures/scripted_catch.pdf:
          cache: false
    metrics:
      - metrics/env_check.json:
          cache: false
  train_rl:
    # checkpoints/train_rl/ (git-ignored) is deliberately not an output: DVC leaves it alone,
    # so an interrupted run resumes from it; a fresh clone does not need it
    cmd: python -m kinocatch.notebook notebooks/01_train_rl.ipynb
    deps:
      - notebooks/01_train_rl.ipynb
      - src/kinocatch/__init__.py
      - src/kinocatch/params.py
      - src/kinocatch/assets.py
      - src/kinocatch/objects.py
      - src/kinocatch/throws.py
      - src/kinocatch/randomization.py
      - src/kinocatch/reward.py
      - src/kinocatch/metrics.py
      - src/kinocatch/env.py
      - src/kinocatch/kinematics.py
      - src/kinocatch/scripted.py
      - src/kinocatch/evaluation.py
      - src/kinocatch/io.py
      - src/kinocatch/notebook.py
      - src/kinocatch/plotting.py
      - src/kinocatch/actions.py
      - src/kinocatch/training.py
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
    outs:
      - models/policy:
          cache: false
      - notebooks/executed/01_train_rl.ipynb:
          cache: false
      - figures/train_curves.png:
          cache: false
      - figures/train_curves.pdf:
          cache: false
      - results/train_test_episodes.csv:
          cache: false
    plots:
      - plots/train/learning_curve.csv:
          cache: false
      - plots/train/validation.csv:
          cache: false
    metrics:
      - metrics/train.json:
          cache: false
  build_dataset:
    cmd: python -m kinocatch.notebook notebooks/02_build_dataset.ipynb
    deps:
      - notebooks/02_build_dataset.ipynb
      - src/kinocatch/__init__.py
      - src/kinocatch/params.py
      - src/kinocatch/assets.py
      - src/kinocatch/objects.py
      - src/kinocatch/throws.py
      - src/kinocatch/randomization.py
      - src/kinocatch/reward.py
      - src/kinocatch/metrics.py
      - src/kinocatch/env.py
      - src/kinocatch/kinematics.py
      - src/kinocatch/scripted.py
      - src/kinocatch/evaluation.py
      - src/kinocatch/io.py
      - src/kinocatch/notebook.py
      - src/kinocatch/plotting.py
      - src/kinocatch/actions.py
      - src/kinocatch/training.py
      - src/kinocatch/dataset.py
      - src/kinocatch/impact_filter.py
      - assets
      - models/policy
    params:
      - seed
      - env
      - objects
      - throws
      - randomization
      - reward
      - success
      - scripted
      - train.action_mode
      - dataset
    outs:
      - data/dataset.npz:
          cache: false
      - data/dataset_card.md:
          cache: false
      - notebooks/executed/02_build_dataset.ipynb:
          cache: false
      - figures/dataset_coverage.png:
          cache: false
      - figures/dataset_coverage.pdf:
          cache: false
      - figures/dataset_filter.png:
          cache: false
      - figures/dataset_filter.pdf:
          cache: false
    metrics:
      - metrics/dataset.json:
          cache: false
  fit_manifold:
    cmd: python -m kinocatch.notebook notebooks/03_fit_manifold.ipynb
    deps:
      - notebooks/03_fit_manifold.ipynb
      - src/kinocatch/__init__.py
      - src/kinocatch/params.py
      - src/kinocatch/assets.py
      - src/kinocatch/objects.py
      - src/kinocatch/throws.py
      - src/kinocatch/randomization.py
      - src/kinocatch/reward.py
      - src/kinocatch/metrics.py
      - src/kinocatch/env.py
      - src/kinocatch/kinematics.py
      - src/kinocatch/scripted.py
      - src/kinocatch/evaluation.py
      - src/kinocatch/io.py
      - src/kinocatch/notebook.py
      - src/kinocatch/plotting.py
      - src/kinocatch/dataset.py
      - src/kinocatch/manifold.py
      - src/kinocatch/geometry.py
      - src/kinocatch/manifold_plots.py
      - data/dataset.npz
    params:
      - seed
      - env
      - objects
      - dataset
      - manifold
    outs:
      - models/manifold:
          cache: false
      - notebooks/executed/03_fit_manifold.ipynb:
          cache: false
      - figures/manifold_training.png:
          cache: false
      - figures/manifold_training.pdf:
          cache: false
      - figures/manifold_latent.png:
          cache: false
      - figures/manifold_latent.pdf:
          cache: false
      - figures/manifold_reconstructions.png:
          cache: false
      - figures/manifold_reconstructions.pdf:
          cache: false
      - figures/manifold_interpolation.png:
          cache: false
      - figures/manifold_interpolation.pdf:
          cache: false
    plots:
      - plots/manifold/history.csv:
          cache: false
          x: epoch
          y: val_gen
    metrics:
      - metrics/manifold.json:
          cache: false
  evaluate:
    cmd: python -m kinocatch.notebook notebooks/04_evaluate.ipynb
    deps:
      - notebooks/04_evaluate.ipynb
      - src/kinocatch/__init__.py
      - src/kinocatch/params.py
      - src/kinocatch/assets.py
      - src/kinocatch/objects.py
      - src/kinocatch/throws.py
      - src/kinocatch/randomization.py
      - src/kinocatch/reward.py
      - src/kinocatch/metrics.py
      - src/kinocatch/env.py
      - src/kinocatch/kinematics.py
      - src/kinocatch/scripted.py
      - src/kinocatch/evaluation.py
      - src/kinocatch/io.py
      - src/kinocatch/notebook.py
      - src/kinocatch/plotting.py
      - src/kinocatch/actions.py
      - src/kinocatch/training.py
      - src/kinocatch/dataset.py
      - src/kinocatch/manifold.py
      - src/kinocatch/synthesis.py
      - src/kinocatch/baselines.py
      - src/kinocatch/control.py
      - src/kinocatch/methods.py
      - src/kinocatch/online_opt.py
      - src/kinocatch/fk_torch.py
      - src/kinocatch/reporting.py
      - src/kinocatch/eval_plots.py
      - models/policy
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
      - dataset
      - manifold
      - control
      - online_opt
      - evaluate
    outs:
      - notebooks/executed/04_evaluate.ipynb:
          cache: false
      - results/eval_episodes.csv:
          cache: false
      - tables/table1.md:
          cache: false
      - tables/table1.csv:
          cache: false
      - tables/table1.tex:
          cache: false
      - tables/per_variant.md:
          cache: false
      - tables/per_variant.csv:
          cache: false
      - figures/impact_profiles.png:
          cache: false
      - figures/impact_profiles.pdf:
          cache: false
      - figures/catch_sequences.png:
          cache: false
      - figures/catch_sequences.pdf:
          cache: false
    metrics:
      - metrics/eval.json:
          cache: false
  sensitivity:
    cmd: python -m kinocatch.notebook notebooks/05_sensitivity.ipynb
    deps:
      - notebooks/05_sensitivity.ipynb
      - src/kinocatch/__init__.py
      - src/kinocatch/params.py
      - src/kinocatch/assets.py
      - src/kinocatch/objects.py
      - src/kinocatch/throws.py
      - src/kinocatch/randomization.py
      - src/kinocatch/reward.py
      - src/kinocatch/metrics.py
      - src/kinocatch/env.py
      - src/kinocatch/kinematics.py
      - src/kinocatch/scripted.py
      - src/kinocatch/evaluation.py
      - src/kinocatch/io.py
      - src/kinocatch/notebook.py
      - src/kinocatch/plotting.py
      - src/kinocatch/actions.py
      - src/kinocatch/training.py
      - src/kinocatch/dataset.py
      - src/kinocatch/manifold.py
      - src/kinocatch/synthesis.py
      - src/kinocatch/baselines.py
      - src/kinocatch/control.py
      - src/kinocatch/methods.py
      - src/kinocatch/online_opt.py
      - src/kinocatch/fk_torch.py
      - src/kinocatch/sensitivity.py
      - models/policy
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
      - dataset
      - manifold
      - control
      - evaluate.estimate_steps
      - evaluate.estimate_steps_per_method
      - evaluate.promp_basis
      - evaluate.promp_ridge
      - online_opt
      - sensitivity
    outs:
      - notebooks/executed/05_sensitivity.ipynb:
          cache: false
      - results/sensitivity_runs.csv:
          cache: false
      - figures/sensitivity.png:
          cache: false
      - figures/sensitivity.pdf:
          cache: false
    metrics:
      - metrics/sensitivity.json:
          cache: false
  report:
    cmd: python -m kinocatch.report
    deps:
      - src/kinocatch/report.py
      - src/kinocatch/reporting.py
      - src/kinocatch/io.py
      - src/kinocatch/params.py
      - metrics/env_check.json
      - metrics/train.json
      - metrics/dataset.json
      - metrics/manifold.json
      - metrics/eval.json
      - metrics/sensitivity.json
      - benchmarks/results/synthesis.json  # read for the latency claim (written by make bench)
      - tables/table1.md
      - notebooks/executed/00_env_check.ipynb
      - notebooks/executed/01_train_rl.ipynb
      - notebooks/executed/02_build_dataset.ipynb
      - notebooks/executed/03_fit_manifold.ipynb
      - notebooks/executed/04_evaluate.ipynb
      - notebooks/executed/05_sensitivity.ipynb
    outs:
      - REPORT.md:
          cache: false
