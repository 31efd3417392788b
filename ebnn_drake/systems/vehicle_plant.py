"""VehiclePlant: the continuous-time rally car."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ebnn_drake.dynamics import NUM_CONTROLS, NUM_STATES, vehicle_derivatives, vehicle_params


class NonFiniteControlError(RuntimeError):
    """A NaN or inf control reached the plant."""


class VehiclePlant(LeafSystem):
    """Dynamic bicycle with Pacejka tyres and first-order roll (see ebnn_drake.dynamics).

    .. pydrake_system::

        name: VehiclePlant
        input_ports:
        - control
        output_ports:
        - state

    ``control`` is [steer, throttle], each clamped to [-1, 1]; ``state`` is the 7-vector
    [p_x, p_y, yaw, roll, V_x, V_y, yaw_rate]. A non-finite control raises
    NonFiniteControlError; the runner names the system that produced it.
    """

    def __init__(self, vehicle_config=None, initial_state=None):
        super().__init__()
        self._params = vehicle_params(vehicle_config)
        self._control = self.DeclareVectorInputPort("control", NUM_CONTROLS)
        initial = np.zeros(NUM_STATES) if initial_state is None else initial_state
        state = self.DeclareContinuousState(BasicVector(np.asarray(initial, dtype=float)))
        self.DeclareStateOutputPort("state", state)

    def DoCalcTimeDerivatives(self, context, derivatives):
        u = self._control.Eval(context)
        if not np.all(np.isfinite(u)):
            raise NonFiniteControlError(
                f"non-finite control {u.tolist()} reached {self.get_name()} at "
                f"t={context.get_time():.3f} s")
        x = context.get_continuous_state_vector().CopyToVector()
        xdot = vehicle_derivatives(x[None, :], u[None, :], self._params)[0]
        derivatives.get_mutable_vector().SetFromVector(xdot)

    def set_initial_state(self, context, x0):
        """Writes the 7-vector x0 into this plant's (sub)context."""
        context.SetContinuousState(np.asarray(x0, dtype=float))
