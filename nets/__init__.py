"""Variable-topology recurrent nets: plain-data model, YAML files, fast runtime, seeds."""

from nets.edit import (
    add_neuron,
    add_synapse,
    add_synapses,
    next_id,
    remove_neuron,
    remove_neurons,
    remove_synapse,
    set_bias,
    set_protected,
    set_weight,
)
from nets.errors import InputError
from nets.model import ROLES, Net, Neuron, Synapse
from nets.netfile import check_net_file, dumps_net, load_net, loads_net, save_net
from nets.resolve import resolve_net
from nets.runtime import CompiledNet, compile_net
from nets.seeds import SEEDS, seed_net
from nets.transfer import TRANSFER_FUNCTIONS

compile = compile_net  # noqa: A001 - the name DESIGN.md uses: nets.compile(net)

__all__ = [
    "ROLES",
    "SEEDS",
    "TRANSFER_FUNCTIONS",
    "CompiledNet",
    "InputError",
    "Net",
    "Neuron",
    "Synapse",
    "add_neuron",
    "add_synapse",
    "add_synapses",
    "check_net_file",
    "compile",
    "compile_net",
    "dumps_net",
    "load_net",
    "loads_net",
    "next_id",
    "remove_neuron",
    "remove_neurons",
    "remove_synapse",
    "resolve_net",
    "save_net",
    "seed_net",
    "set_bias",
    "set_protected",
    "set_weight",
]
