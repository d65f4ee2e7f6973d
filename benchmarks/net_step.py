"""Microseconds per net update: ens3's compiled net vs neat-python's RecurrentNetwork.

Usage: python benchmarks/net_step.py [--repeats 5] [--steps 20000]

For N = 10, 20, 40 neurons (4 inputs, 3 outputs, the rest hidden) at full and at 25 %
connectivity, the same random net runs in both runtimes, side by side in one process.
Also prints the cost of delay support: the same net with half its synapses delayed by
1-4 steps against the delay-free net. Ratios are what to read; absolute times drift.
Rounds of the runtimes alternate (``--steps`` calls each, a quarter as many for
neat-python) and each runtime's fastest of ``--repeats`` rounds counts, so load from
other processes on the machine disturbs the ratios little.
Needs neat-python for the comparison column (pip install -e '.[compare]').
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable, Sequence

import numpy as np

from nets import Net, Neuron, Synapse, compile_net


def random_net(n: int, connectivity: float, rng: np.random.Generator, delays: bool = False) -> Net:
    n_in, n_out = 4, 3
    neurons = [Neuron(i + 1, "input") for i in range(n_in)]
    neurons += [Neuron(n_in + i + 1, "output", bias=rng.normal(0, 0.5)) for i in range(n_out)]
    neurons += [Neuron(i + 1, "hidden", bias=rng.normal(0, 0.5)) for i in range(n_in + n_out, n)]
    synapses = []
    for target in range(n_in + 1, n + 1):
        for source in range(1, n + 1):
            if rng.random() < connectivity:
                delay = int(rng.integers(1, 5)) if delays and rng.random() < 0.5 else 0
                synapses.append(Synapse(source, target, rng.normal(0, 1), delay))
    return Net(neurons=tuple(neurons), synapses=tuple(synapses))


def neat_network(net: Net):
    from neat.activations import tanh_activation
    from neat.aggregations import sum_aggregation
    from neat.nn import RecurrentNetwork

    incoming: dict[int, list[tuple[int, float]]] = {}
    for s in net.synapses:
        incoming.setdefault(s.target, []).append((s.source, s.weight))
    # neat's tanh_activation is tanh(2.5 z); response 0.4 makes it tanh(bias*0.4*2.5...),
    # so scale bias and response together: activation(bias + response * s) = tanh(2.5(...))
    node_evals = [
        (n.id, tanh_activation, sum_aggregation, n.bias / 2.5, 1 / 2.5, incoming.get(n.id, []))
        for n in net.neurons
        if n.role != "input"
    ]
    return RecurrentNetwork([n.id for n in net.inputs], [n.id for n in net.outputs], node_evals)


def time_per_call(
    steppers: dict[str, tuple[Callable, Sequence, int]], repeats: int
) -> dict[str, float]:
    """Fastest round's microseconds per call of each stepper (name -> (step, inputs, calls)).

    Rounds of the runtimes alternate, so a burst of load from other processes hits them
    alike, and the minimum over ``repeats`` rounds is the least disturbed figure."""
    best = dict.fromkeys(steppers, float("inf"))
    for _ in range(repeats):
        for name, (step, inputs, calls) in steppers.items():
            start = time.perf_counter()
            for t in range(calls):
                step(inputs[t % len(inputs)])
            best[name] = min(best[name], (time.perf_counter() - start) / calls * 1e6)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--steps", type=int, default=20000)
    args = parser.parse_args()
    rng = np.random.default_rng(1)
    inputs = rng.uniform(-1, 1, size=(64, 4))
    inputs_list = inputs.tolist()
    try:
        import neat  # noqa: F401

        have_neat = True
    except ImportError:
        have_neat = False
        print("neat-python not installed: pip install -e '.[compare]' for the comparison column")

    print(
        f"{'N':>3} {'conn':>5} {'syn':>5} {'ens3 us':>8} {'neat us':>8} {'ratio':>6} "
        f"{'delayed us':>10} {'delay cost':>10}"
    )
    for n in (10, 20, 40):
        for connectivity in (1.0, 0.25):
            net = random_net(n, connectivity, rng)
            controller = compile_net(net)
            delayed = compile_net(random_net(n, connectivity, np.random.default_rng(7), True))
            steppers = {
                "ours": (controller.step, inputs, args.steps),
                "delayed": (delayed.step, inputs, args.steps),
            }
            if have_neat:
                network = neat_network(net)
                steppers["neat"] = (network.activate, inputs_list, args.steps // 4)
            times = time_per_call(steppers, args.repeats)
            ours, with_delays = times["ours"], times["delayed"]
            if have_neat:
                theirs = times["neat"]
                # same dynamics, so the comparison is fair: check one trajectory agrees
                controller.reset()
                a = [controller.step(x) for x in inputs[:20]][-1]
                b = neat_network(net)
                out = [b.activate(x) for x in inputs_list[:20]][-1]
                assert np.allclose(a, out, atol=1e-9), "runtimes disagree"
                ratio = f"{theirs / ours:6.1f}"
                theirs_text = f"{theirs:8.1f}"
            else:
                ratio, theirs_text = "   n/a", "     n/a"
            cost = f"{(with_delays / ours - 1) * 100:+9.0f}%"
            print(
                f"{n:>3} {connectivity:>5.2f} {len(net.synapses):>5} {ours:8.2f} {theirs_text} "
                f"{ratio} {with_delays:10.2f} {cost:>10}"
            )
    print("ratio = neat-python time / ens3 time (goal >= 20 at N = 20, full connectivity);")
    print(
        "delay cost = delayed net (half the synapses delayed 1-4 steps) vs delay-free net "
        "(goal < 30 %)."
    )


if __name__ == "__main__":
    main()
