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
      - checkpoints/train_rl:
          cache: false
          persist: true       # kept between runs: an interrupted run resumes from it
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
    metrics:
      - metrics/dataset.json:
          cache: false
