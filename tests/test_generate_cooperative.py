"""Tests of the cooperative lab family: ``generate --family cooperative`` and the shipped ``domains/cooperative/``."""

from __future__ import annotations

import importlib.util
import math
import shlex
from pathlib import Path

import pytest

from mocct_smt import Instance, load_instance
from mocct_smt.cli import main
from mocct_smt.errors import UsageError
from mocct_smt.generate import cooperative_instance

from .conftest import DOMAINS

COOP = DOMAINS / "cooperative"


def _make() -> object:
    spec = importlib.util.spec_from_file_location("coop_make", COOP / "make.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_same_seed_gives_the_same_instance() -> None:
    """Tests that the generator is deterministic and a different seed changes the layout."""
    assert cooperative_instance(20, 3, 4) == cooperative_instance(20, 3, 4)
    assert cooperative_instance(20, 3, 4)["objects"] != cooperative_instance(20, 3, 5)["objects"]


@pytest.mark.parametrize(("n", "heavy", "light"), [(15, 0.2, 0.1), (40, 0.5, 0.0), (10, 0.0, 0.3)])
def test_masses_follow_the_shares(n: int, heavy: float, light: float) -> None:
    """Tests that the shares of heavy (mass 2, above C1 = 1, within C2 = 3) and light (0.5) objects are as asked."""
    data = cooperative_instance(n, 2, 0, heavy=heavy, light=light)
    masses = [o["mass"] for o in data["objects"]]
    assert masses.count(2) == round(heavy * n) and masses.count(0.5) == round(light * n)
    assert masses.count(1) == n - round(heavy * n) - round(light * n)
    assert data["capacity"] == {"solo": 1, "pair": 3}


@pytest.mark.parametrize(("clusters", "radius"), [(3, 45.0), (1, 10.0), (6, 90.0)])
def test_objects_lie_in_their_clusters(clusters: int, radius: float) -> None:
    """Tests that objects handed to one centre (in turn) lie within twice the radius of each other, and inside the arena."""
    data = cooperative_instance(18, 2, 1, clusters=clusters, radius=radius)
    pts = [o["at"] for o in data["objects"]]
    for c in range(clusters):
        mine = pts[c::clusters]
        assert all(math.dist(a, b) <= 2 * radius + 0.2 for a in mine for b in mine)
    assert all(0 <= v <= 600 for p in pts for v in p)


def test_robots_spread_and_several_goals() -> None:
    """Tests that robots may start spread over the arena (at points, not at G1) and that with several goal sites every
    object may end at any of them."""
    data = cooperative_instance(12, 4, 2, robots_at="spread", goals=3, combine="sum")
    assert all(isinstance(r["at"], list) for r in data["robots"])
    assert [g["id"] for g in data["goals"]] == ["G1", "G2", "G3"]
    assert data["goal"] == "forall o. (at(o, G1) | at(o, G2) | at(o, G3))"
    inst = Instance.from_dict(data)
    assert inst.combine.value == "sum" and inst.n_robots == 4


@pytest.mark.parametrize(
    ("kw", "flag"),
    [({"clusters": 30}, "--clusters"), ({"radius": 400.0}, "--cluster-radius"), ({"heavy": 0.7, "light": 0.5}, "--heavy"),
     ({"robots_at": "corner"}, "--robots-at")],
)
def test_bad_options_are_usage_errors_naming_the_option(kw: dict[str, object], flag: str) -> None:
    """Tests that an option out of range is a usage error that names it."""
    with pytest.raises(UsageError, match=flag):
        cooperative_instance(20, 2, 0, **kw)  # type: ignore[arg-type]


def test_the_command_line_writes_the_family_and_its_header_reproduces_it(tmp_path: Path) -> None:
    """Tests that ``generate --family cooperative`` with every option of the family writes an instance that loads, and
    that the command quoted in its first line writes the same file again."""
    opts = [
        "--family", "cooperative", "--objects", "22", "--robots", "3", "--seed", "5", "--combine", "sum",
        "--clusters", "4", "--cluster-radius", "60", "--heavy", "0.3", "--light", "0.2", "--robots-at", "spread",
        "--goals", "2", "--tail-length", "120", "--side", "500",
    ]
    first = tmp_path / "a.yaml"
    assert main(["generate", *opts, "-o", str(first)]) == 0
    inst = load_instance(first)
    assert inst.n_objects == 22 and inst.n_robots == 3
    header = first.read_text().splitlines()[0]
    assert "cooperative lab setting: 500 x 500 arena" in header
    argv = shlex.split(header.removeprefix("# mocct-smt ").split(" (cooperative")[0])
    second = tmp_path / "b.yaml"
    assert main([*argv, "-o", str(second)]) == 0
    assert second.read_text() == first.read_text()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--family", "cooperative", "--goal-at", "random"], "--goal-at applies to --family paper only"),
        (["--family", "cooperative", "--mode", "pair-only"], "--mode applies to --family paper only"),
        (["--heavy", "0.3"], "--heavy applies to --family cooperative only"),
        (["--robots-at", "spread"], "--robots-at applies to --family cooperative only"),
        (["--family", "cooperative", "--objects", "4", "--clusters", "5"], "--clusters must be a whole number from 1"),
    ],
)
def test_the_other_familys_options_are_one_line_usage_errors(
    args: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that an option of the other family, or a cluster count above the objects, exits 2 with one line naming
    the option, and writes nothing."""
    out = tmp_path / "x.yaml"
    argv = ["generate", "--objects", "10", *args, "-o", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
    assert not out.exists()


def test_the_shipped_family_is_current(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that ``domains/cooperative/make.py`` writes every shipped file byte for byte, that every shipped file is
    one of its family, and that the benchmark's instances are among them."""
    make = _make()
    monkeypatch.setattr(make, "HERE", tmp_path)
    assert make.main() == 0  # type: ignore[attr-defined]
    shipped = sorted(p.name for p in COOP.glob("*.yaml"))
    assert shipped == sorted(p.name for p in tmp_path.glob("*.yaml"))
    for name in shipped:
        assert (tmp_path / name).read_bytes() == (COOP / name).read_bytes(), name
    bench = make.BENCH  # type: ignore[attr-defined]
    assert len(bench) == 10 and all((COOP / f"{stem}.yaml").exists() for stem in bench)
