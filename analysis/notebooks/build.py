"""Build the analysis notebooks from the cells below; ``--execute`` also runs them.

    python analysis/notebooks/build.py --execute   # rewrites hysteresis.ipynb with outputs

The notebooks are generated rather than edited by hand so that their text and code stay
reviewable in this file; the committed ``.ipynb`` keeps the executed figures.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = Path(__file__).resolve().parent
KERNEL = {"name": "python3", "display_name": "Python 3", "language": "python"}


def md(text: str):
    return new_markdown_cell(text.strip())


def code(text: str):
    return new_code_cell(text.strip())


HYSTERESIS = [
    md(r"""
# Hysteresis of the Grinke pair and of a single neuron

Grinke et al. (2015) preprocess the robot's two ultrasonic sensors with two tanh
neurons O1, O2: each excites itself with weight $b$ and inhibits the other with weight
$c$, and each gets one input, I1 and I2. Supplementary Fig. 2 of that paper sweeps I1 up
and down for $b_1 = b_2 = 2.4$, with the inhibition $c_1 = c_2 = c$ varying over the rows
and I2 over the columns, and plots O1 and O2. This notebook redoes that grid with the
`hysteresis-pair` seed and explains what c and I2 change, then checks the sweep against
the closed form of the simplest case, one self-exciting neuron.

A sweep holds every input value for a number of net updates (`hold`) and reads the
outputs at the end; the state is *not* reset between values, so a bistable net stays on
the branch it came from. A branch switches where its output changes most between two
neighbouring sweep values (at least 0.3), located midway between them.
"""),
    code(r"""
import numpy as np
from IPython.display import Image, display

from analysis._figure import png_bytes
from analysis.drawing import draw_net
from analysis.figures import grid_figure, sweep_figure
from analysis.hysteresis import (
    SweepConfig,
    hysteresis_grid,
    single_neuron,
    single_neuron_switches,
    sweep,
)
from analysis.parameters import Axis, held, seed_parameter
from nets import seed_net


def show(figure):
    display(Image(png_bytes(figure)))


pair = seed_net("hysteresis-pair", b=2.4, c=-3.5)
show(draw_net(pair, size=(4.5, 3.5)))
"""),
    md(r"""
## The grid of supplementary Fig. 2

The supplement gives $b$ and the range of $c$ but not the scale of the inputs. We keep
the seed's input weight 1, so I1 and I2 are net inputs in the same units as $b$ and $c$,
sweep I1 over [-6, 6] and take I2 from -4 to 4. Rows: c = -0.5 ... -3.5; columns: I2.
Solid lines are the rising branch, dashed the falling one; ▲ and ▼ mark the switches.
"""),
    code(r"""
config = SweepConfig(lo=-6.0, hi=6.0, points=241, hold=60)
grid = hysteresis_grid(
    seed_net("hysteresis-pair", b=2.4),
    rows=Axis(name="c", values=[-0.5, -1.5, -2.5, -3.5], vary=seed_parameter("c")),
    columns=Axis(name="I2", values=[-4.0, -1.0, 0.0, 1.0, 4.0], vary=held("I2")),
    input="I1",
    outputs=["O1", "O2"],
    config=config,
)
show(grid_figure(grid, title="I1 swept up and down; b1 = b2 = 2.4, c1 = c2 = c"))
"""),
    code(r"""
star = single_neuron_switches(2.4)[0]
print(f"single neuron with self weight 2.4: switches at +-{star:.4f}, loop width {2 * star:.4f}")
print()
print("O1 loop width (rows c, columns I2); O2 switching too is marked *")
up, down = grid.switches("O1")
o2_switches = ~np.isnan(grid.widths("O2"))
header = "".join(f"{'I2=' + format(v, 'g'):>10}" for v in grid.columns.values)
print(f"{'':>8}{header}")
for r, c in enumerate(grid.rows.values):
    cells = "".join(
        f"{grid.widths('O1')[r, k]:>9.2f}{'*' if o2_switches[r, k] else ' '}"
        for k in range(len(grid.columns.values))
    )
    print(f"{'c=' + format(c, 'g'):>8}{cells}")
print()
print("O1 switch up / down at I2 = 0, against the two regimes' widths:")
k = list(grid.columns.values).index(0.0)
for r, c in enumerate(grid.rows.values):
    regime = (
        f"O2 free, flip-flop: 2 (I* + |c|) = {2 * (star - c):.2f}"
        if o2_switches[r, k]
        else f"O2 held: 2 I* = {2 * star:.2f}"
    )
    print(
        f"  c = {c:5.1f}: {up[r, k]:6.2f} / {down[r, k]:6.2f}   width {up[r, k] - down[r, k]:.2f}"
        f"   {regime}"
    )
"""),
    md(r"""
## What c and I2 change

Two regimes show up, and which one a panel is in depends on whether O2 is held by its
own input or is free to follow O1.

* **O2 held (large |I2|, left and right columns).** O2 sits at ±1 whatever I1 does, so
  O1 is a single self-exciting neuron with the constant extra input $c \cdot O_2$. Its
  loop keeps the single-neuron width $2 I^* \approx 1.66$ and only moves: by $-c$ when
  O2 is high (I2 = 4), by $+c$ when it is low (I2 = -4). This is the supplement's
  "O2 is basically unaffected" and "I2 brings O2 to a different baseline": inhibition
  decouples the outputs and the onset of O1's hysteresis depends on c.
* **O2 free (I2 near 0, and I2 = ±1 once |c| is large).** When O1 switches on it
  inhibits O2 enough to switch O2 off, which removes O2's inhibition of O1: the double
  inhibition O1 ⊣ O2 ⊣ O1 acts as extra self-excitation and the pair is a flip-flop. O1
  then has to overcome the full inhibition $|c|$ to switch, and the loop widens to
  $2 (I^* + |c|)$ (8.66 at c = -3.5), with O2 switching in mirror image (the starred
  cells). This is the "more complex" panel c = -3.5, I2 = 0 of the supplement.

So making c more negative widens the loop where O2 is free and shifts it where O2 is held;
I2 decides which regime a given c falls into (for I2 ≥ 0, with O2 starting high, O2
follows O1 once $|c| > I_2 + I^*$). Without enough positive feedback there is no loop at
all: near zero input the pair is bistable only once $b + |c| > 1$.
"""),
    md(r"""
## One neuron: the switching points in closed form

A tanh neuron $o \leftarrow \tanh(w\,o + I)$ with $w > 1$ has three fixed points for
small |I|. Two of them meet and vanish where the slope $w (1 - o^2)$ of the map equals 1,
at $o^* = \pm\sqrt{1 - 1/w}$, so the branches switch at

$$I^* = \pm\left(w \sqrt{1 - 1/w} - \operatorname{atanh}\sqrt{1 - 1/w}\right).$$

The sweeps below (step 0.02) put their switches within half a step of these values.
"""),
    code(r"""
fine = SweepConfig(lo=-3.0, hi=3.0, points=301, hold=100)
show(
    sweep_figure(
        sweep(single_neuron(2.4), input="I", outputs=["O"], config=fine),
        size=(5.5, 3.5),
        title="one neuron, self weight 2.4",
    )
)

weights = np.linspace(1.2, 4.4, 17)
measured = [sweep(single_neuron(w), input="I", outputs=["O"], config=fine).loop() for w in weights]
exact = np.array([single_neuron_switches(w) for w in weights])
ups = np.array([m.switch_up for m in measured])
downs = np.array([m.switch_down for m in measured])
error = max(np.abs(ups - exact[:, 0]).max(), np.abs(downs - exact[:, 1]).max())
print(f"largest |sweep - closed form|: {error:.4f} (half a step: {fine.resolution / 2:.4f})")
"""),
    code(r"""
from analysis._figure import new_figure

figure = new_figure(5.5, 3.5)
ax = figure.add_subplot()
w_line = np.linspace(1.01, 4.5, 300)
line = np.array([single_neuron_switches(w) for w in w_line])
ax.plot(w_line, line[:, 0], "-", color="#1b9e77", label="closed form, up")
ax.plot(w_line, line[:, 1], "--", color="#1b9e77", label="closed form, down")
ax.plot(weights, [m.switch_up for m in measured], "^", color="black", ms=5, label="sweep, up")
ax.plot(weights, [m.switch_down for m in measured], "v", color="black", ms=5, label="sweep, down")
ax.set_xlabel("self weight w")
ax.set_ylabel("switching input I*")
ax.grid(alpha=0.3)
ax.legend(fontsize="small")
show(figure)
"""),
    md(r"""
## Why the hold matters

Just past a switching point the state moves slowly through the bottleneck left by the
vanished fixed points, so a short hold reads the output before the jump has happened and
the measured switch lags behind $I^*$. With this step size about 50 updates per value
are enough for w = 2.4.
"""),
    code(r"""
star = single_neuron_switches(2.4)[0]
for hold in (5, 10, 20, 50, 100):
    loop = sweep(
        single_neuron(2.4),
        input="I",
        outputs=["O"],
        config=SweepConfig(lo=-3.0, hi=3.0, points=301, hold=hold),
    ).loop()
    print(f"hold {hold:>3}: switch up at {loop.switch_up:.3f}  (closed form {star:.3f})")
"""),
]


STIMULATION = [
    md(r"""
# Lesion and stimulation study of a walking leg

The thesis analysed evolved leg controllers by removing synapses (lesion) and by setting
neuron activities during a trial (stimulation). This notebook studies the shipped
`stick-insect` seed, a designed (not evolved) swing/stance controller for one leg on the
rail (`rail:hind`, flat ground): a bistable state neuron (12, `swing-state`) switched by
the TC angle and by foot contact. Every trial uses the same world, scenario and seed,
so differences come from the manipulation alone.
"""),
    code(r"""
from IPython.display import Image, display

from analysis._figure import new_figure, png_bytes
from analysis.drawing import draw_net
from analysis.experiments import Clamp, Trial, every_synapse, lesion_study
from analysis.figures import sweep_figure
from analysis.hysteresis import SweepConfig, sweep
from nets import seed_net


def show(figure):
    display(Image(png_bytes(figure)))


leg = seed_net("stick-insect")
trial = Trial(world="rail:hind", scenario="flat", steps=200, seed=0)
show(draw_net(leg))
"""),
    md(r"""
## Which synapses can it not walk without?

One trial per single synapse lesion, ranked by the change in forward distance.
"""),
    code(r"""
rows = lesion_study(leg, trial, every_synapse(leg))
print(f"intact forward distance: {rows[0].intact:.3f}")
for row in rows:
    print(f"  {row.lesion.label:<26} {row.lesioned:8.3f}  change {row.effect:+.3f}")

figure = new_figure(6.0, 3.8)
ax = figure.add_subplot()
labels = [row.lesion.label.replace("synapse ", "").replace(" (delay 0)", "") for row in rows]
ax.barh(labels[::-1], [row.effect for row in rows][::-1], color="#2166ac")
ax.set_xlabel("change in forward distance")
ax.grid(alpha=0.3, axis="x")
show(figure)
"""),
    md(r"""
The leg cannot walk without the foot sensor's path to the state neuron (4 → 11 → 12;
without 11 → 12 it slides back) or without the state neuron's drives to the CTr and FTi
motors (12 → 14 → 6, 12 → 15 → 7): each of these lesions takes away most of the forward
distance. Without the TC angle's path to the state neuron (1 → 8 → 12) the leg covers
half the distance. The drive to the TC motor (12 → 13 → 5) and the state neuron's
self-excitation (12 → 12) matter little in this trial (on other seeds the self-excitation's
lesion costs up to two thirds: the small effects depend on the trial). The copies of the
CTr and FTi angles (2 → 9, 3 → 10) lead nowhere, so removing them changes nothing.

## What clamping the foot sensor does

A single trial cannot tell an effect from the trial's noise, so each manipulation runs on
ten trials (seeds 0-9), the intact net on the same ten: the change comes with a 95 %
interval. From step 100 on, the foot sensor is held at 0 (the leg never feels the
ground); for comparison it is held at 1 (contact) for two steps only.
"""),
    code(r"""
from analysis.experiments import compare_repeated

k_state = leg.index_of("swing-state")
dead = [Clamp(neuron="foot", value=0.0, start=100)]
blink = [Clamp(neuron="foot", value=1.0, start=100, end=102)]
for name, clamps in (("foot dead from step 100", dead), ("foot at contact, steps 100-101", blink)):
    result = compare_repeated(leg, trial, 10, clamps=clamps, record=True)
    change = result.difference("forward_distance")
    print(f"{name}: forward distance change {change.describe()} over 10 trials")
result = compare_repeated(leg, trial, 1, clamps=dead, record=True).first
figure = new_figure(7.0, 3.5)
ax = figure.add_subplot()
ax.axvspan(100, len(result.intact.trace.time), color="#fdd49e", alpha=0.5, lw=0)
ax.plot(result.intact.trace.neurons[:, k_state], color="#aaaaaa", ls="--", label="intact")
ax.plot(result.manipulated.trace.neurons[:, k_state], color="#1b9e77", label="foot dead")
ax.set_xlabel("step")
ax.set_ylabel("swing-state output")
ax.legend(fontsize="small")
show(figure)
"""),
    md(r"""
A dead foot sensor stops the walk: its interval lies far from zero. Two steps of false
contact change nothing the ten trials can tell (the interval holds zero). The state
neuron is a hysteresis inside the controller; sweeping
the TC angle input with the foot held (0: in the air, 0.5: contact) shows its switching
points and how contact moves them from the anterior (-1) to the posterior (+1) end of
the TC range (the figure shows the sweep with contact).
"""),
    code(r"""
for foot in (0.0, 0.5):
    result = sweep(
        leg,
        input="TC-angle",
        outputs=["swing-state"],
        settings={"foot": foot},
        config=SweepConfig(lo=-1.0, hi=1.0, points=101, hold=40),
    )
    loop = result.loop()
    print(f"foot = {foot}: switch up {loop.switch_up:.2f}, switch down {loop.switch_down:.2f}")
show(sweep_figure(result, size=(5.5, 3.5)))
"""),
]


NOTEBOOKS = {"hysteresis.ipynb": HYSTERESIS, "stimulation.ipynb": STIMULATION}


def build(name: str):
    """A fresh, unexecuted notebook object."""
    notebook = new_notebook(cells=[nbformat.from_dict(c) for c in NOTEBOOKS[name]])
    notebook.metadata["kernelspec"] = KERNEL
    notebook.metadata["language_info"] = {"name": "python"}
    return notebook


def execute(notebook, *, timeout: int = 300):
    """Run every cell in order with the ``python3`` kernel (from ipykernel)."""
    from nbclient import NotebookClient

    NotebookClient(
        notebook,
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(HERE)}},
    ).execute()
    return notebook


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--execute", action="store_true", help="run the notebooks too")
    args = parser.parse_args(argv)
    for name in NOTEBOOKS:
        notebook = build(name)
        if args.execute:
            execute(notebook)
        nbformat.write(notebook, HERE / name)
        print(f"wrote {HERE / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
