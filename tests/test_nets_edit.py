"""Hand edits on nets: the narrowed output keeps its net's switching on a smaller range."""

from __future__ import annotations

import numpy as np
import pytest

from nets import InputError, Net, Neuron, Synapse, compile_net
from nets.edit import narrow_output


def bistable_leg() -> Net:
    """One sensor driving a self-exciting motor: a hysteresis switch between -1 and +1."""
    return Net(
        neurons=(
            Neuron(1, "input", "angle"),
            Neuron(2, "output", "motor", bias=0.1),
            Neuron(3, "output", "other"),
        ),
        synapses=(Synapse(1, 2, -4.0), Synapse(2, 2, 3.0), Synapse(2, 3, 1.0)),
    )


def outputs(net: Net, drive: list[float]) -> np.ndarray:
    controller = compile_net(net)
    return np.array([np.array(controller.step([x]), dtype=float) for x in drive])


def test_a_narrowed_switch_keeps_its_switching_one_step_later_on_the_new_range():
    net = bistable_leg()
    drive = [1.0] * 8 + [-1.0] * 8 + [0.05] * 8 + [1.0] * 8
    before = outputs(net, drive)[:, 0]
    narrowed = narrow_output(net, "motor", -0.6, 0.0)
    after = outputs(narrowed, drive)
    # the switch still saturates at both ends and holds its state on a weak input (hysteresis)
    assert before.min() < -0.99 and before.max() > 0.99
    ends = np.where(before[:-1] > 0, 0.0, -0.6)
    settled = np.abs(np.diff(before)) < 1e-3
    assert np.allclose(after[1:, 0][settled], ends[settled], atol=0.01)
    # everything the motor drove before is driven by its drive now: 'other' is unchanged
    assert np.allclose(after[:, 1], outputs(net, drive)[:, 1])
    drive_neuron = narrowed.neuron("motor-drive")
    assert drive_neuron.role == "hidden" and drive_neuron.bias == 0.1


def test_narrow_output_refuses_a_hidden_neuron_or_a_range_tanh_cannot_reach():
    with pytest.raises(InputError, match="expected an output neuron"):
        narrow_output(bistable_leg(), "angle", -0.5, 0.5)
    with pytest.raises(InputError, match="-1 < low < high < 1"):
        narrow_output(bistable_leg(), "motor", -1.0, 0.0)
