"""ReadingHistory: a sensor's last few readings at once, for a learner with temporal context."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S


class ReadingHistory(LeafSystem):
    """Stacks the reading of this 20 Hz tick with those of the ``count - 1`` ticks before it.

    .. pydrake_system::

        name: ReadingHistory
        input_ports:
        - reading
        output_ports:
        - history

    ``reading`` is a vector (pass ``shape`` = (n,)) or an abstract numpy image (``shape`` =
    (H, W, C), ``dtype`` uint8); ``history`` is the readings concatenated along their last axis,
    newest first: (n * count,) or (H, W, C * count), of ``dtype``. It is direct feedthrough of
    ``reading`` and a discrete state of the older readings, which a periodic discrete update
    at the ticks shifts; a consumer's update at the same tick reads the state from before it,
    so at tick k the output is [x_k, x_k-1, ...]. Until a run has ``count`` ticks the missing
    older readings are its first reading (an initialization event stores it), the same as
    learning.dataset.stack_history at an episode's start. A NaN reading stays in the history
    for ``count`` ticks (the policy then gives NaN, which the selector never picks).
    """

    def __init__(self, shape, count=2, dtype=np.float64):
        super().__init__()
        if count != int(count) or count < 2:
            raise ValueError(f"a ReadingHistory holds count >= 2 readings, got {count!r}")
        self._shape, self._count, self._dtype = tuple(shape), int(count), np.dtype(dtype)
        self._size = int(np.prod(self._shape))
        out_shape = (*self._shape[:-1], self._shape[-1] * self._count)
        if len(self._shape) == 1:
            self._reading = self.DeclareVectorInputPort("reading", self._size)
            self.DeclareVectorOutputPort("history", out_shape[0], self._calc_vector)
        else:
            self._reading = self.DeclareAbstractInputPort(
                "reading", AbstractValue.Make(np.zeros(self._shape, self._dtype)))
            self.DeclareAbstractOutputPort(
                "history", lambda: AbstractValue.Make(np.zeros(out_shape, self._dtype)),
                self._calc_image)
        self._older = self.DeclareDiscreteState(self._size * (self._count - 1))
        self.DeclareInitializationDiscreteUpdateEvent(self._fill)
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._shift)

    def _now(self, context):
        reading = np.asarray(self._reading.Eval(context))
        if reading.shape != self._shape:
            raise ValueError(f"{self.get_name()}: reading of shape {reading.shape}, expected "
                             f"{self._shape}")
        return reading

    def _stacked(self, context):
        older = context.get_discrete_state(self._older).get_value()
        parts = [self._now(context)] + [
            older[j * self._size:(j + 1) * self._size].reshape(self._shape)
            for j in range(self._count - 1)]
        return np.concatenate(parts, -1).astype(self._dtype)

    def _calc_vector(self, context, output):
        output.SetFromVector(self._stacked(context))

    def _calc_image(self, context, output):
        output.set_value(self._stacked(context))

    def _fill(self, context, discrete_state):
        discrete_state.set_value(self._older, np.tile(self._now(context).ravel(),
                                                      self._count - 1).astype(float))

    def _shift(self, context, discrete_state):
        older = context.get_discrete_state(self._older).get_value()
        discrete_state.set_value(self._older, np.r_[self._now(context).ravel().astype(float),
                                                    older[:-self._size]])
