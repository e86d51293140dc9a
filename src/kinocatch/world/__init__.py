"""The simulated world: robot and hand model, objects, throws, randomization, the catching
env with its reward and metrics, kinematics, the compliant controller and the scripted base
planner."""
