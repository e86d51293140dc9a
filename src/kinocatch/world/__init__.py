"""The simulated world: robot and hand model, objects, throws, randomization, perception, the
catching env with its reward and metrics, kinematics and contact probes."""
