"""Co-evolution of fore, middle, hind and coupling populations, on the physics-free hexapod."""

from pathlib import Path

import numpy as np
import pytest
from conftest import assert_same_run, kill_and_resume, log_without_seconds

from evo.api import evolve, resume, run_status
from evo.coevolution import CoevolutionState
from evo.coevolution_setup import coupling_rule
from evo.population import selection_rng, variation_rng
from evo.setup import prepare
from evo.tasks import task_for
from nets import Neuron, load_net, loads_net, seed_net
from nets.connector import assemble, coupling_links, coupling_net
from nets.errors import InputError

CONFIG = """\
world: none:hexapod
scenarios: [flat]
steps: 40
warmup: 5
seed: {seed}
generations: {generations}
population: {{size: 6, min_size: 3, keep_best: 1}}
variation:
  insert_synapse: {{probability: 0.1}}
  insert_neuron: {{probability: 0.05, max_hidden: 8}}
coevolution:
  fore: [seed:stick-insect]
  middle: [seed:stick-insect]
  hind: [seed:empty]
  coupling: [seed:coupling-ipsilateral]
  partners: {partners}
  teams: 2
"""


def config(tmp_path, generations=4, seed=3, partners="best", extra=""):
    path = tmp_path / f"co-{generations}-{seed}-{partners}.yaml"
    path.write_text(CONFIG.format(seed=seed, generations=generations, partners=partners) + extra)
    return path


def members(state):
    return [(name, ind) for name, inds in state.populations.items() for ind in inds]


# ---- the run ----------------------------------------------------------------------------
def test_coevolution_writes_best_nets_and_log_columns_per_population(tmp_path):
    out = tmp_path / "run"
    state = evolve(config(tmp_path), out)
    assert isinstance(state, CoevolutionState) and state.finished
    for name in ("fore", "middle", "hind", "coupling"):
        assert (out / f"best-{name}.yaml").exists()
        assert (out / "best" / name / "gen-00003.yaml").exists()
        assert load_net(out / f"best-{name}.yaml").meta["population"] == name
    hexapod = loads_net((out / "best.yaml").read_text())
    assert (len(hexapod.inputs), len(hexapod.outputs)) == (24, 18)
    assert set(hexapod.meta["team"]) == {"fore", "middle", "hind", "coupling"}
    rows = log_without_seconds(out)
    assert [int(r["generation"]) for r in rows] == [0, 1, 2, 3]
    assert {"teams", "fore_best_fitness", "coupling_population", "hind_best_synapses"} <= set(
        rows[0]
    )
    lineage = (out / "lineage.csv").read_text().splitlines()
    assert lineage[0].startswith("population,id,parent")
    assert (out / "replay.json").exists()


def test_best_partners_evaluate_one_team_per_member_less_shared_ones(tmp_path):
    state = evolve(config(tmp_path, generations=1), tmp_path / "run")
    row = state.log_rows[0]
    sizes = sum(int(row[f"{p}_population"]) for p in ("fore", "middle", "hind", "coupling"))
    # the team of the four representatives is made once for each population, run once
    assert int(row["teams"]) == sizes - 3


@pytest.mark.parametrize("relative", [False, True])
def test_member_fitness_is_mean_of_teams_that_credit_it_minus_own_costs(tmp_path, relative):
    costs = f"cost: {{neuron: 0.01, synapse: 0.001, relative: {str(relative).lower()}}}\n"
    state = evolve(config(tmp_path, generations=1, partners="mean", extra=costs), tmp_path / "r")
    teams = state.population
    for name in ("fore", "middle", "hind", "coupling"):
        for ind in state.populations[name]:
            own = [t.fitness for t in teams if t.net.meta["team"][name] == ind.id]
            hidden, synapses = ind.net.size
            cost = 0.01 * hidden + 0.001 * synapses
            expected = np.mean(own) - (abs(np.mean(own)) * cost if relative else cost)
            assert cost > 0  # every member has synapses, so the two kinds of cost differ
            assert len(own) >= 2  # teams: 2 rounds of random teams
            assert ind.fitness == pytest.approx(expected)


def test_coupling_nets_only_ever_hold_synapses_their_mode_allows(tmp_path):
    state = evolve(config(tmp_path, generations=5), tmp_path / "run")
    couplings = state.populations["coupling"]
    assert any(len(c.net.synapses) > 8 for c in couplings), "variation added coupling synapses"
    for ind in couplings:
        assert not ind.net.hidden
        coupling_links(ind.net, "ipsilateral")  # raises for any illegal synapse


def test_leg_interface_neurons_survive_and_receive_no_synapses_from_the_leg(tmp_path):
    state = evolve(config(tmp_path, generations=5), tmp_path / "run")
    for name, ind in members(state):
        if name == "coupling":
            continue
        interfaces = [n for n in ind.net.hidden if n.label in ("iface-1", "iface-2")]
        assert len(interfaces) == 2 and all(n.protected for n in interfaces)
        ids = {n.id for n in interfaces}
        assert not [s for s in ind.net.synapses if s.target in ids]


def test_frozen_legs_keep_their_own_net_and_evolve_only_their_interface_weights(tmp_path):
    path = config(tmp_path, generations=6)
    text = path.read_text().replace(
        "  fore: [seed:stick-insect]", "  fore: [{net: seed:stick-insect, frozen: true}]"
    )
    path.write_text(text)
    state = evolve(path, tmp_path / "run")
    original = seed_net("stick-insect")
    own = {(s.source, s.target): s.weight for s in original.synapses}
    changed = 0
    for ind in state.populations["fore"]:
        net = ind.net
        ifaces = {net.neuron(label).id for label in ("iface-1", "iface-2")}
        assert {
            (s.source, s.target): s.weight for s in net.synapses if s.source not in ifaces
        } == own
        assert [(n.id, n.bias) for n in net.neurons if n.id not in ifaces] == [
            (n.id, n.bias) for n in original.neurons
        ]
        changed += any(s.weight != 0.0 for s in net.synapses if s.source in ifaces)
    assert changed, "weight mutation reached the interface synapses"


def test_same_seed_same_coevolution_and_other_seed_other_one(tmp_path):
    evolve(config(tmp_path), tmp_path / "a")
    evolve(config(tmp_path), tmp_path / "b")
    evolve(config(tmp_path, seed=4), tmp_path / "c")
    assert log_without_seconds(tmp_path / "a") == log_without_seconds(tmp_path / "b")
    assert log_without_seconds(tmp_path / "a") != log_without_seconds(tmp_path / "c")


def test_one_and_two_workers_give_identical_coevolutions(tmp_path):
    evolve(config(tmp_path, generations=3, partners="random"), tmp_path / "one", jobs=1)
    evolve(config(tmp_path, generations=3, partners="random"), tmp_path / "two", jobs=2)
    assert_same_run(
        tmp_path / "one", tmp_path / "two", ("best.yaml", "best-coupling.yaml", "best-fore.yaml")
    )


def test_resumed_coevolution_continues_to_the_same_result(tmp_path):
    evolve(config(tmp_path, generations=6), tmp_path / "full")
    evolve(config(tmp_path, generations=6), tmp_path / "part", overrides={"generations": 3})
    state = resume(tmp_path / "part", generations=6)
    assert isinstance(state, CoevolutionState) and state.generation == 5
    assert_same_run(
        tmp_path / "full", tmp_path / "part", ("best.yaml", "best-hind.yaml", "lineage.csv")
    )


@pytest.mark.slow
def test_coevolution_killed_with_sigkill_and_resumed_matches_uninterrupted_run(tmp_path):
    generations = 15
    path = config(tmp_path, generations=generations)
    evolve(path, tmp_path / "full")
    out = tmp_path / "killed"
    result = kill_and_resume(path, out, after=2, generations=generations)
    assert result.returncode == 0, result.stderr
    assert_same_run(tmp_path / "full", out)


def test_control_yaml_switches_partner_choice_at_the_next_generation(tmp_path):
    out = tmp_path / "run"
    evolve(config(tmp_path, generations=2), out)
    control = (out / "control.yaml").read_text()
    assert "partners: best" in control
    (out / "control.yaml").write_text(
        control.replace("partners: best", "partners: random").replace(
            "generations: 2", "generations: 3"
        )
    )
    state = resume(out)
    assert (
        "generation 2: control.yaml: coevolution.partners: best -> random"
        in (out / "events.log").read_text()
    )
    last = state.log_rows[-1]
    # a random round makes as many teams as the largest population has members
    largest = max(int(last[f"{p}_population"]) for p in ("fore", "middle", "hind", "coupling"))
    assert int(last["teams"]) <= largest < int(state.log_rows[-2]["teams"])


def test_status_lists_the_four_populations(tmp_path):
    evolve(config(tmp_path, generations=2), tmp_path / "run")
    text = run_status(tmp_path / "run")
    assert "coevolution partners best; coupling mode ipsilateral" in text
    for name in ("fore", "middle", "hind", "coupling"):
        assert f"\n{name}" in text


# ---- bad input --------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("change", "key", "message"),
    [
        (("  hind: [seed:empty]\n", ""), "coevolution.hind", "all four populations"),
        (("world: none:hexapod", "world: rail:hind"), "world", "hexapod nets"),
        (("scenarios: [flat]", "seeds: [seed:oscillator]\nscenarios: [flat]"), "seeds", "remove"),
        (("fore: [seed:stick-insect]", "fore: [seed:coupling-none]"), "coevolution.fore[0]", ""),
        (("coupling: [seed:coupling-ipsilateral]", "coupling: [seed:empty]"), "coupling[0]", ""),
        (("partners: best", "partners: bets"), "coevolution.partners", "best"),
        (("  teams: 2", "  teams: 0"), "coevolution.teams", "between 1 and 10000"),
        (("keep_best: 1}", "keep_best: 1, reevaluate: never}"), "reevaluate", "afresh"),
    ],
)
def test_bad_coevolution_config_names_the_key(tmp_path, change, key, message):
    path = tmp_path / "bad.yaml"
    path.write_text(CONFIG.format(seed=1, generations=2, partners="best").replace(*change))
    with pytest.raises(InputError) as caught:
        prepare(path)
    assert key in (caught.value.key or "") and message in caught.value.message


def test_coupling_seed_with_a_contralateral_synapse_is_refused_in_ipsilateral_mode(tmp_path):
    net = coupling_net([("R1.foot", "L1.iface-1", 1.0)])
    from nets import save_net

    save_net(net, tmp_path / "cross.yaml")
    path = tmp_path / "cfg.yaml"
    path.write_text(
        CONFIG.format(seed=1, generations=2, partners="best").replace(
            "seed:coupling-ipsilateral", str(tmp_path / "cross.yaml")
        )
    )
    with pytest.raises(InputError, match="ipsilateral") as caught:
        prepare(path)
    assert caught.value.key == "coevolution.coupling[0]"
    path.write_text(path.read_text() + "  coupling_mode: any\n")
    assert prepare(path).populations["coupling"][0].synapses


def test_cli_reports_a_bad_coevolution_config_in_one_line_with_exit_2(tmp_path, cli):
    path = tmp_path / "bad.yaml"
    path.write_text(
        CONFIG.format(seed=1, generations=2, partners="best").replace("  hind: [seed:empty]\n", "")
    )
    result = cli("evolve", str(path), "--out", str(tmp_path / "run"))
    assert result.returncode == 2
    assert "coevolution.hind" in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "run").exists()


# ---- pieces -----------------------------------------------------------------------------
def neuron(role, label):
    return Neuron(1, role, label)


def test_coupling_rule_allows_sensor_to_interface_of_a_neighbour_only():
    ipsi, anyway = coupling_rule("ipsilateral"), coupling_rule("any")
    foot, iface = neuron("input", "R1.foot"), neuron("output", "R2.iface-1")
    across = neuron("output", "L1.iface-2")
    assert ipsi(foot, iface) and anyway(foot, iface)
    assert not ipsi(foot, across) and anyway(foot, across)
    assert not anyway(foot, neuron("output", "R1.iface-1"))  # a leg to itself
    assert not anyway(foot, neuron("hidden", ""))
    assert not anyway(neuron("hidden", ""), iface)


def test_single_runs_keep_their_generator_keys():
    draw = variation_rng(5, 2, 9).random()
    assert draw == np.random.default_rng(np.random.SeedSequence([5, 2, 2, 9])).random()
    assert variation_rng(5, 2, 9, 3).random() != draw
    firsts = {selection_rng(5, 2, p).random() for p in range(4)} | {selection_rng(5, 2).random()}
    assert len(firsts) == 5


def test_kinematic_hexapod_needs_three_feet_down_to_move():
    legs = seed_net("stick-insect")
    net = assemble(legs, legs, legs, seed_net("coupling-none"))
    task = task_for("none:hexapod")
    walked = task.run_trial(net, "flat", steps=100, warmup=5, noise=0.0, seed=1)
    again = task.run_trial(net, "flat", steps=100, warmup=5, noise=0.0, seed=1)
    assert walked.terms == again.terms
    lifted = task.run_trial(net, "low-ground", steps=100, warmup=5, noise=0.0, seed=1)
    assert lifted.terms["forward_distance"] != walked.terms["forward_distance"]


@pytest.mark.slow
def test_short_coevolution_on_the_pybullet_hexapod(tmp_path):
    path = tmp_path / "hexapod.yaml"
    text = CONFIG.format(seed=1, generations=2, partners="random")
    path.write_text(
        text.replace("world: none:hexapod", "world: hexapod")
        .replace("steps: 40", "steps: 15")
        .replace("size: 6, min_size: 3", "size: 3, min_size: 2")
    )
    state = evolve(path, tmp_path / "run", jobs=1)
    assert state.generation == 1
    assert all(not t.failed for t in state.population)
    assert "forward_distance" in state.population[0].terms


@pytest.mark.parametrize(
    "name",
    ["hexapod_coevolution", "hexapod_from_rail", "hexapod_coupling_only", "hexapod_alternation"],
)
def test_shipped_hexapod_coevolution_configs_validate(name):
    prepared = prepare(Path(__file__).parents[1] / "configs" / f"{name}.yaml")
    assert set(prepared.populations) == {"fore", "middle", "hind", "coupling"}
    for leg in ("fore", "middle", "hind"):
        for net in prepared.populations[leg]:
            assert {"iface-1", "iface-2"} <= {n.label for n in net.hidden}
