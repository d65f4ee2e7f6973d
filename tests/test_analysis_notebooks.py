"""The analysis notebooks run top to bottom and the committed copies are current."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat", reason="the notebooks need the analysis extra")

NOTEBOOKS = Path(__file__).resolve().parents[1] / "analysis" / "notebooks"


def load_builder():
    spec = importlib.util.spec_from_file_location("notebook_build", NOTEBOOKS / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def builder():
    return load_builder()


def code_outputs(notebook) -> list[dict]:
    return [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.outputs]


def test_hysteresis_notebook_runs_top_to_bottom_and_draws_figures(builder):
    notebook = builder.execute(builder.build("hysteresis.ipynb"))
    outputs = code_outputs(notebook)
    assert not [o for o in outputs if o.get("output_type") == "error"]
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) >= 4  # net, grid, one sweep, switch points against w
    text = "".join(o.get("text", "") for o in outputs)
    assert "largest |sweep - closed form|" in text


def test_stimulation_notebook_runs_top_to_bottom_and_draws_figures(builder):
    notebook = builder.execute(builder.build("stimulation.ipynb"))
    outputs = code_outputs(notebook)
    assert not [o for o in outputs if o.get("output_type") == "error"]
    assert len([o for o in outputs if "image/png" in o.get("data", {})]) >= 4
    text = "".join(o.get("text", "") for o in outputs)
    assert "foot dead from step 100: forward distance change -" in text
    assert "foot at contact, steps 100-101: forward distance change" in text


@pytest.mark.parametrize("name", ["hysteresis.ipynb", "stimulation.ipynb"])
def test_committed_notebooks_match_their_builder_and_keep_figures(builder, name):
    committed = nbformat.read(NOTEBOOKS / name, as_version=4)
    fresh = builder.build(name)
    assert [c.source for c in committed.cells] == [c.source for c in fresh.cells], (
        "run: python analysis/notebooks/build.py --execute"
    )
    assert any("image/png" in o.get("data", {}) for o in code_outputs(committed))
