# ci profile: tiny sizes, numbers meaningless, every stage and artifact exercised.
# Selected with KINOCATCH_PROFILE=ci; keys here override params.yaml.
env_check:
  n_scripted_throws: 6
  n_stat_throws: 200
  throughput_steps: 200
  render_width: 96
  render_height: 96
  filmstrip_frames: 3
