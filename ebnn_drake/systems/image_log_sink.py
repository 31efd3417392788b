"""ImageLogSink: samples image ports at 20 Hz (renders them) and optionally keeps them."""

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S


class ImageLogSink(LeafSystem):
    """Evaluates each image input at every 20 Hz tick, like VectorLogSink for images.

    .. pydrake_system::

        name: ImageLogSink
        input_ports:
        - <name 0>
        - ...
        output_ports: []

    Evaluating a camera's ``image`` port is what makes RgbdSensor render, so this sink is
    what keeps both cameras rendering every tick when no policy reads them (e.g. the expert
    driving). With ``keep=True`` it stores copies in ``times`` and ``images[name]``; with an
    ``on_tick(time, {name: image})`` callback, it hands each tick's images over instead (the
    data collector writes them to shards). Like a VectorLogSink, it publishes before the
    discrete updates of its tick: the images at ``times[k]`` are the ones the controllers
    read at that tick.
    """

    def __init__(self, names, keep=False, on_tick=None):
        super().__init__()
        self._ports = {name: self.DeclareAbstractInputPort(name, AbstractValue.Make(object()))
                       for name in names}
        self._keep, self._on_tick = keep, on_tick
        self.times, self.images = [], {name: [] for name in names}
        self.DeclarePeriodicPublishEvent(TICK_S, 0.0, self._sample)

    def _sample(self, context):
        frames = {name: port.Eval(context) for name, port in self._ports.items()}
        if self._keep:
            self.times.append(context.get_time())
            for name, image in frames.items():
                self.images[name].append(image.copy())
        if self._on_tick is not None:
            self._on_tick(context.get_time(), frames)
