# The pipeline: each stage is a papermill-executed notebook (python -m kinocatch.notebook runs
# papermill with kernel python3 into notebooks/executed/).  Profile: KINOCATCH_PROFILE
# (default: the paper profile of params.yaml; see README "Parameter profiles").
stages:
  env_check:
    cmd: python -m kinocatch.notebook notebooks/00_env_check.ipynb
    deps:
      - notebooks/00_env_check.ipynb
      - src/kinocatch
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
