"""Control on top of the world: the compliant impedance controller that tracks a timed joint
reference (:mod:`kinocatch.control.impedance`) and the scripted interceptor that plans one
from a launch state (:mod:`kinocatch.control.interceptor`, the residual policy's base and the
world's oracle check)."""
