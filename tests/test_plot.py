"""Tests of the figures of instances and plans (mocct_smt/plot.py, ``mocct-smt plot``)."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pytest

from mocct_smt.api import solve
from mocct_smt.cli import main
from mocct_smt.loader import load_instance
from mocct_smt.model import Instance
from mocct_smt.plan import result_to_json
from mocct_smt.plot import DPI, figure_size, plot_file, plot_plan, site_positions
from mocct_smt.validate import validate_steps

from .conftest import DOMAINS, SPEC_EXAMPLES


def _expected_px(panels: int) -> tuple[int, int]:
    w, h = figure_size(panels)
    return int(round(h * DPI)), int(round(w * DPI))


def _solved_plan(inst_path: Path, tmp_path: Path) -> tuple[Instance, Path, int]:
    inst = load_instance(inst_path)
    result = solve(inst, "exact")
    assert result.steps is not None
    validate_steps(inst, result.steps)
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps(result_to_json(inst, result)))
    return inst, plan, len(result.steps)


def test_plan_figure_is_a_png_of_the_expected_size(tmp_path: Path) -> None:
    """Tests that a plan renders to a real PNG whose pixel size matches one panel per step."""
    inst_path = SPEC_EXAMPLES / "ex02b-skim.yaml"
    _, plan, n_steps = _solved_plan(inst_path, tmp_path)
    out = tmp_path / "fig.png"
    info = plot_file(inst_path, plan, out)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = mpimg.imread(out)
    assert img.shape[:2] == _expected_px(n_steps)
    assert (info.height_px, info.width_px) == _expected_px(n_steps)
    assert info.panels == n_steps
    # not a blank canvas: several distinct colours were drawn
    assert len(np.unique(img.reshape(-1, img.shape[-1]), axis=0)) > 20


@pytest.mark.parametrize("name", ["fig1.yaml", "s2.yaml"])
def test_paper_plan_has_one_panel_per_step(name: str, tmp_path: Path) -> None:
    """Tests that the figure of a paper scenario's plan has one axes per step, titled with the step cost."""
    inst = load_instance(DOMAINS / "paper" / name)
    result = solve(inst, "exact")
    assert result.steps is not None
    checked = validate_steps(inst, result.steps)
    fig = plot_plan(inst, result.steps)
    assert len(fig.axes) == len(result.steps)
    for ax, cost in zip(fig.axes, checked.step_costs, strict=True):
        assert f"cost {cost:.1f}" in ax.get_title()
        assert ax.get_xlabel() == "x (cm)" and ax.get_ylabel() == "y (cm)"
    assert fig.legends, "the figure has a legend"
    labels = {t.get_text() for t in fig.legends[0].get_texts()}
    assert {"object (pink)", "object (yellow)", "goal", "robot", "pair transfer"} <= labels


def test_instance_alone_is_one_panel(tmp_path: Path) -> None:
    """Tests that without a plan the figure is a single panel of the initial configuration."""
    out = tmp_path / "inst.png"
    info = plot_file(DOMAINS / "paper" / "physical-both.yaml", None, out)
    assert info.panels == 1 and info.cost is None
    assert mpimg.imread(out).shape[:2] == _expected_px(1)


def test_many_steps_wrap_into_rows() -> None:
    """Tests that more than three steps wrap into rows of three panels."""
    assert figure_size(4) == (3 * 4.2, 2 * 4.2 + 0.9)
    assert figure_size(1) == (4.2, 4.2 + 0.9)


def test_travel_cost_instance_is_drawn_by_mds(tmp_path: Path) -> None:
    """Tests that an instance without coordinates is laid out from its distances (no cm unit claimed)."""
    inst = load_instance(SPEC_EXAMPLES / "ex10-roads.yaml")
    assert inst.coords is None
    pos, own = site_positions(inst)
    assert not own and pos.shape == (inst.n_sites, 2)
    fig = plot_plan(inst, solve(inst, "exact").steps)
    assert "cm" not in fig.axes[0].get_xlabel()


def test_cli_plot_writes_figure(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that `mocct-smt plot INSTANCE PLAN -o FIG.png` writes the figure and reports its panels."""
    inst_path = SPEC_EXAMPLES / "ex01-two-solos.yaml"
    _, plan, n_steps = _solved_plan(inst_path, tmp_path)
    out = tmp_path / "cli.png"
    code = main(["plot", str(inst_path), str(plan), "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 0
    assert f"{n_steps} step panel(s)" in err
    assert mpimg.imread(out).shape[:2] == _expected_px(n_steps)


def test_cli_plot_refuses_invalid_plan(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an invalid plan is refused in one line, exit 1, and no figure is written."""
    inst_path = SPEC_EXAMPLES / "ex01-two-solos.yaml"
    plan = tmp_path / "bad.json"
    plan.write_text(json.dumps({"steps": [[{"robots": ["r1"], "from": ["nowhere"], "to": "G1"}]]}))
    out = tmp_path / "bad.png"
    code = main(["plot", str(inst_path), str(plan), "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 1
    assert err.count("\n") == 1 and "nowhere" in err
    assert not out.exists()


def test_cli_plot_unknown_format(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Tests that an unknown figure extension is a usage error naming the file."""
    out = tmp_path / "fig.txt"
    code = main(["plot", str(SPEC_EXAMPLES / "ex01-two-solos.yaml"), "-o", str(out)])
    assert code == 2
    assert "unknown figure format '.txt'" in capsys.readouterr().err
    assert not out.exists()


_DEPOT_RIGHT = {
    "name": "depot-right",
    "goals": [{"id": "DEPOT", "at": [300, 150]}],
    "robots": [{"id": "r1", "at": "DEPOT"}, {"id": "r2", "at": "DEPOT"}],
    "objects": [{"id": "o1", "at": [0, 0]}, {"id": "o2", "at": [0, 300]}, {"id": "o3", "at": [150, 150]}],
    "goal": "forall o. at(o, DEPOT)",
}


@pytest.mark.parametrize("which", ["depot at the right edge", "fig1", "fig1 plan"])
def test_every_label_fits_inside_its_axes(which: str) -> None:
    """Tests that no label is clipped: every text of every panel lies inside its axes (a DEPOT goal at the right edge included), and the legend inside the figure (issue 23 item 15)."""
    if which.startswith("depot"):
        inst, steps = Instance.from_dict(_DEPOT_RIGHT), None
    else:
        inst = load_instance(DOMAINS / "paper" / "fig1.yaml")
        steps = solve(inst, "astar").steps if which == "fig1 plan" else None
    fig = plot_plan(inst, steps)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]
    for ax in fig.axes:
        frame = ax.get_window_extent(renderer)
        for text in ax.texts:
            box = text.get_window_extent(renderer)
            inside = frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0 and box.y1 <= frame.y1
            assert inside, f"label {text.get_text()!r} at {box} is outside its axes {frame}"
    (legend,) = fig.legends
    box = legend.get_window_extent(renderer)
    assert box.x0 >= 0 and box.x1 <= fig.bbox.width
