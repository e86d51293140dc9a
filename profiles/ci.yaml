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
  n_steps: 256
  batch_size: 256
  n_epochs: 1
  net_arch: [32, 32]
  checkpoint_every: 512
  eval_every: 512
  n_val_throws: 2
  n_test_throws: 4
dataset:
  n_throws: 6
