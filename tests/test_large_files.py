"""Large instance files (issue 33, Scale): a 1 000-site file loads on the fast path, the limit of 4 000 sites is reached.

A random TSPLIB file goes through ``import`` and the loader, as a user's
does. What is asserted is what the load gives and how it was read, never how
long it took: the distance table is the closure of the file's matrix (rows
checked against scipy's Dijkstra, every entry against the triangle
inequality through sampled sites), each row an ``array('d')``, and the text
was read without the pure-Python YAML reader (which reads a 1 000-site file
in tens of seconds). The closure itself is checked against networkx on small
matrices with one-way roads, roads of length 0, missing roads and unreachable
sites.
"""

from __future__ import annotations

import json
import random
from array import array
from decimal import Decimal
from fractions import Fraction
from pathlib import Path
from typing import Any

import networkx as nx
import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from scipy.sparse.csgraph import csgraph_from_masked, dijkstra

from mocct_smt import build, loader
from mocct_smt.build import NumberRow, OversizedNumber
from mocct_smt.cli import main
from mocct_smt.errors import InstanceError
from mocct_smt.limits import MAX_INPUT_BYTES, MAX_SITES
from mocct_smt.loader import build_instance, load_instance
from mocct_smt.model import Instance
from mocct_smt.routing_io import import_routing


def _tsp(path: Path, n: int, seed: int) -> Path:
    """A random EUC_2D TSPLIB file of ``n`` cities (some share a position: roads of length 0)."""
    rng = random.Random(seed)
    points = [(rng.randint(0, 10_000), rng.randint(0, 10_000)) for _ in range(n)]
    points[n // 2] = points[0]
    lines = [f"NAME: r{n}", "TYPE: TSP", f"DIMENSION: {n}", "EDGE_WEIGHT_TYPE: EUC_2D", "NODE_COORD_SECTION"]
    lines += [f"{i + 1} {x} {y}" for i, (x, y) in enumerate(points)]
    path.write_text("\n".join([*lines, "EOF", ""]))
    return path


def _imported(tmp_path: Path, n: int, seed: int) -> tuple[Path, np.ndarray]:
    """The imported instance file of a random ``n``-city TSP, and its matrix as written (rows in file order)."""
    text = import_routing(_tsp(tmp_path / f"r{n}.tsp", n, seed))
    out = tmp_path / f"r{n}.yaml"
    out.write_text(text)
    rows = [line.strip()[3:-1] for line in text.splitlines() if line.startswith("    - [")]
    return out, np.array([np.array(r.split(","), dtype=float) for r in rows])


def _check_closure(inst: Instance, matrix: np.ndarray, sources: list[int], via: list[int]) -> None:
    """``inst.dist`` is the closure of ``matrix`` (sites in the same order): rows from ``sources`` as
    scipy's Dijkstra gives them, no entry beaten by a path through a site of ``via``, none above its road."""
    dist = np.asarray(inst.dist)
    assert dist.shape == matrix.shape
    assert len(inst.dist) > build.TUPLE_ROWS and all(type(row) is array and row.typecode == "d" for row in inst.dist)
    graph = csgraph_from_masked(np.ma.masked_array(matrix, mask=np.eye(len(matrix), dtype=bool)))
    assert np.array_equal(dist[sources], dijkstra(graph, directed=True, indices=sources))
    assert (dist <= matrix).all()
    for k in via:
        assert (dist <= dist[:, k, None] + dist[None, k, :]).all()


def _without_the_reference_reader(monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(text: str, source: str) -> None:
        raise AssertionError(f"{source}: read by the pure-Python reader")

    monkeypatch.setattr(loader, "_reference", refuse)


def test_a_1000_site_tsplib_file_loads_on_the_fast_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that a random 1 000-city TSPLIB file imports and loads without the pure-Python YAML reader, its distance table
    the exact closure of its matrix, stored as array rows."""
    path, matrix = _imported(tmp_path, 1000, seed=7)
    _without_the_reference_reader(monkeypatch)
    inst = load_instance(path)
    # site order: the objects (customers c2..c1000), then the depot goal (node 1)
    order = [*range(1, 1000), 0]
    assert inst.n_sites == 1000 and inst.site_ids[-1] == "depot"
    _check_closure(inst, matrix[np.ix_(order, order)], sources=[0, 499, 999], via=random.Random(1).sample(range(1000), 40))


def test_a_file_at_the_site_limit_loads(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests that a random TSPLIB file of MAX_SITES cities imports and loads (within the input size limit), its distance
    table the closure of its matrix, held in 8 bytes an entry."""
    path, matrix = _imported(tmp_path, MAX_SITES, seed=8)
    assert path.stat().st_size < MAX_INPUT_BYTES
    _without_the_reference_reader(monkeypatch)
    inst = load_instance(path)
    order = [*range(1, MAX_SITES), 0]
    assert inst.n_sites == MAX_SITES
    assert sum(row.itemsize * len(row) for row in inst.dist) == 8 * MAX_SITES**2  # type: ignore[union-attr]
    _check_closure(inst, matrix[np.ix_(order, order)], sources=[0, 1234, MAX_SITES - 1], via=[3, 2000])


def test_a_file_past_the_site_limit_is_refused_before_its_matrix(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """Tests that a real file of MAX_SITES + 1 sites with their full distances matrix is refused with one line naming the
    file, the field, its line and the limit, exit 1, before any closure is computed."""
    n = MAX_SITES + 1
    ids = [f"c{i}" for i in range(1, n)] + ["depot"]
    path = tmp_path / "past.yaml"
    with path.open("w") as fh:
        fh.write("mode: single-only\ngoals:\n  - {id: depot}\nrobots:\n  - {id: r1, at: depot}\nobjects:\n")
        fh.writelines(f"  - {{id: {s}}}\n" for s in ids[:-1])
        fh.write(f"distances:\n  sites: [{', '.join(ids)}]\n  matrix:\n")
        ones = ["7"] * n
        for i in range(n):
            ones[i] = "0"
            fh.write("    - [" + ", ".join(ones) + "]\n")
            ones[i] = "7"
        fh.write('goal: "forall o. at(o, depot)"\n')
    assert path.stat().st_size < MAX_INPUT_BYTES

    def no_closure(weights: np.ndarray) -> np.ndarray:
        raise AssertionError("the closure of a matrix past the limit was computed")

    monkeypatch.setattr(build, "_closure", no_closure)
    code = main(["solve", str(path), "--engine", "ons"])
    out, err = capsys.readouterr()
    assert (code, out) == (1, "")
    assert err == (
        f"mocct-smt: {path}:6: objects: the instance has {n} sites (objects, goals, robot starts), more than the limit "
        f"{MAX_SITES}: its distance table of {n}² entries cannot be built\n"
    )


def _random_roads(
    rng: random.Random, k: int, integral: bool, density: float = 0.0
) -> list[list[float | int | None]]:
    lengths: list[float | int] = [0, 1, 2, 5, 10, 1000] if integral else [0, 0.1, 0.2, 0.3, 1.7, 2.25, 1e-300]
    density = density or rng.choice([0.15, 0.4, 0.9])
    return [
        [0 if i == j else (rng.choice(lengths) if rng.random() < density else None) for j in range(k)]
        for i in range(k)
    ]


def _networkx_closure(matrix: list[list[float | int | None]], exact: bool) -> list[list[float]]:
    """networkx's all-pairs Dijkstra: over floats, or (``exact``) over each length's shortest decimal as a Fraction,
    each sum then rounded once."""
    graph = nx.DiGraph()
    graph.add_nodes_from(range(len(matrix)))
    weight = (lambda v: Fraction(repr(float(v)))) if exact else float
    graph.add_weighted_edges_from(
        (i, j, weight(v)) for i, row in enumerate(matrix) for j, v in enumerate(row) if v is not None and i != j
    )
    lengths = dict(nx.all_pairs_dijkstra_path_length(graph))
    return [[float(lengths[a].get(b, np.inf)) for b in range(len(matrix))] for a in range(len(matrix))]


def _exact_closure_applies(matrix: list[list[float | int | None]]) -> bool:
    """The rule of ``build._closure``: every length a decimal of at most 15 places (its shortest ``repr``), every sum of
    two paths in units of the last place below 2**53."""
    lengths = [Decimal(repr(float(v))) for row in matrix for v in row if v is not None]
    places = max((max(0, -v.normalize().as_tuple().exponent) for v in lengths if v), default=0)  # type: ignore[operator]
    top = max(lengths, default=Decimal(0)) * 10**places
    return places <= build.EXACT_PLACES and 2 * max(len(matrix) - 1, 1) * top < 2**53


@pytest.mark.parametrize("seed", range(40))
def test_the_closure_is_exact_or_networkx_s_to_the_last_bit(seed: int) -> None:
    """Tests that the distance table is the exact closure (networkx over fractions, each length rounded once) where every
    length is a decimal of at most 15 places, and networkx's float Dijkstra to the last bit where not (1e-300): on one-way
    roads, roads of length 0, missing roads, unreachable sites, integer and decimal lengths, in a shuffled site order."""
    rng = random.Random(seed)
    # the last few: about TUPLE_ROWS sites, where the table's rows turn from tuples to arrays (few roads: networkx is slow)
    k = rng.randint(1, 14) if seed < 36 else build.TUPLE_ROWS - 1 + seed % 3
    matrix = _random_roads(rng, k, integral=seed % 2 == 0, density=0.0 if seed < 36 else 3 / k)
    sites = [f"s{i}" for i in range(k)]
    listed = sites[:]
    rng.shuffle(listed)  # the matrix's order is its own, not the sites'
    at = {s: i for i, s in enumerate(sites)}
    written = [[matrix[at[a]][at[b]] for b in listed] for a in listed]
    data = {
        "mode": "single-only",
        "goals": [{"id": sites[-1]}],
        "objects": [{"id": s} for s in sites[:-1]],
        "robots": [{"id": "r1", "at": sites[-1]}],
        "distances": {"sites": listed, "matrix": written},
        "goal": "true",
    }
    inst = build_instance(data)
    assert [list(row) for row in inst.dist] == _networkx_closure(matrix, exact=_exact_closure_applies(matrix))
    assert {type(row) for row in inst.dist} == {tuple if k <= build.TUPLE_ROWS else array}


def test_the_exact_closure_sums_decimals_exactly() -> None:
    """Tests that 0.1 then 0.2 is as long as a road of 0.3 (floats: 0.30000000000000004), and that a length of 1e-300
    (300 places) takes the float closure."""
    roads: list[list[float | int | None]] = [[0, 0.1, None], [None, 0, 0.2], [None, None, 0]]
    data = {
        "mode": "single-only", "goals": [{"id": "c"}], "objects": [{"id": "a"}, {"id": "b"}],
        "robots": [{"id": "r1", "at": "c"}], "distances": {"sites": ["a", "b", "c"], "matrix": roads}, "goal": "true",
    }
    assert build_instance(data).dist[0][2] == 0.3
    roads[1][0] = 1e-300
    assert build_instance(data).dist[0][2] == 0.1 + 0.2


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    k=st.integers(1, 7),
    places=st.integers(0, 4),
    data=st.data(),
)
def test_the_exact_closure_is_the_fractions_closure(k: int, places: int, data: st.DataObject) -> None:
    """Tests that on random decimal matrices (up to 4 places, missing roads, roads of 0) the distance table is the
    closure over exact fractions, each length rounded once to the nearest float."""
    entry = st.one_of(st.none(), st.integers(0, 10**7).map(lambda n: Decimal(n).scaleb(-places)))
    matrix = [[0 if i == j else data.draw(entry) for j in range(k)] for i in range(k)]
    sites = [f"s{i}" for i in range(k)]
    inst = build_instance({
        "mode": "single-only", "goals": [{"id": sites[-1]}], "objects": [{"id": s} for s in sites[:-1]],
        "robots": [{"id": "r1", "at": sites[-1]}], "distances": {"sites": sites, "matrix": matrix}, "goal": "true",
    })
    floats = [[None if v is None else float(v) for v in row] for row in matrix]
    assert [list(row) for row in inst.dist] == _networkx_closure(floats, exact=True)


@pytest.mark.parametrize("rows", [1, 2, 3, 7, 0])
def test_floyd_warshall_by_blocks_is_dijkstra(rows: int) -> None:
    """Tests that the blocked Floyd–Warshall (integer lengths) equals Dijkstra's lengths for any block height."""
    rng = random.Random(rows)
    for _ in range(40):
        k = rng.randint(1, 25)
        weights = np.array(_random_roads(rng, k, integral=True), dtype=float)
        weights[np.isnan(weights)] = np.inf
        np.fill_diagonal(weights, np.inf)
        assert np.array_equal(build._floyd_warshall(weights.copy(), rows), build._dijkstra(weights))


# ---------------------------------------------------------------------- the fast reader reads as the reference


_TOKENS = [
    "0", "12", "-3", "+4", "007", "1.50", ".5", "2.", "1e3", "1E-2", "null", "~", "Null", "NULL", "nul", "0x1F", "0o7",
    "1_000", "1:30", ".inf", ".nan", "true", "'5'", '"6"', "", " 7 ", "1 2", "1" * 70, "9" * 20, "1." + "0" * 70, "e5",
    "-", ".", "+", "-0", "-0.0", "1000000000000000", "1000000000000000.5", "[1]", "{a: 1}", "&x 1", "*x", "#c",
]


@st.composite
def _document(draw: st.DrawFn) -> str:
    """An instance text with a distances matrix in the shapes files have, or one a little broken."""
    k = draw(st.integers(1, 4))
    sites = [f"o{i}" for i in range(1, k)] + ["G1"]
    sep = draw(st.sampled_from([", ", ",", " , ", ",  "]))
    eol = draw(st.sampled_from(["\n", "\n", "\r\n"]))
    rows = []
    for i in range(k):
        entries = [
            "0" if i == j and draw(st.booleans()) else draw(st.sampled_from(_TOKENS)) for j in range(k)
        ]
        lead = draw(st.sampled_from(["    - [", "    - [", "  - [", "    -  [", "\t- [", "    - &r ["]))
        tail = draw(st.sampled_from(["]", "]", "] ", "]  # a comment", "],", "]\t"]))
        rows.append(lead + sep.join(entries) + tail)
    lines = [
        "name: t",
        "goals:", "  - {id: G1}",
        "objects:" if k > 1 else "objects: []", *(f"  - {{id: {s}}}" for s in sites[:-1]),
        "robots:", "  - {id: r1, at: G1}",
        "distances:", f"  sites: [{', '.join(sites)}]", *_matrix_lines(rows, draw(st.sampled_from(["block", "flow", "lines"]))),
        'goal: "true"',
    ]
    extra = draw(st.sampled_from(["", "tags: [a]", "x: |\n  - [1, 2]", "goal2: '\n    - [3, 4]'", "other:\n  - [5, 6]"]))
    if extra:
        lines.insert(draw(st.integers(0, len(lines))), extra)
    text = eol.join(lines) + eol
    if draw(st.booleans()):  # a little broken: a character in, or out
        at = draw(st.integers(0, len(text)))
        text = text[:at] + draw(st.sampled_from(["", "[", "]", ",", "\t", ":", "#", "'", "\x85", "\r", "- "])) + text[at + 1 :]
    return text


def _matrix_lines(rows: list[str], style: str) -> list[str]:
    """``matrix:`` with ``rows`` (each ``- [..]`` after its indent) as a block sequence, a flow sequence on one line, or
    a flow sequence a row a line (as JSON is written)."""
    if style == "block":
        return ["  matrix:", *rows]
    flows = [row.split("- ", 1)[-1].rstrip(",") if "- " in row else row.strip() for row in rows]
    if style == "flow":
        return ["  matrix: [" + ", ".join(flows) + "]"]
    return ["  matrix: [", *(f"    {flow}," for flow in flows[:-1]), f"    {flows[-1]}", "  ]"]


def _plain(value: Any) -> Any:
    """``value`` comparable across readers (an OversizedNumber by its digits, a Decimal by its text)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | NumberRow):  # a NumberRow reads as the list of its values
        return [_plain(v) for v in value]
    if isinstance(value, OversizedNumber):
        return ("oversized", value.digits)
    if isinstance(value, Decimal):
        return ("decimal", str(value))
    return (type(value).__name__, value)


def _outcome(read: Any, text: str) -> Any:
    try:
        return read(text, "t.yaml")
    except InstanceError as exc:
        return str(exc)


@pytest.mark.parametrize("libyaml", [True, False], ids=["libyaml", "without-libyaml"])
@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(text=_document())
# a row that starts on a line below its key: its entries are on the row's line, not the key's
@example(text='at:\n   [5, 6]\nname: t\ngoals:\n  - {id: G1}\nobjects: []\nrobots:\n  - {id: r1, at: G1}\n'
              'distances:\n  sites: [G1]\n  matrix:\n    - [0]\ngoal: "true"\n')
def test_the_fast_reader_reads_as_the_pure_python_reader(libyaml: bool, text: str) -> None:
    """Tests that the reader (rows lifted out of the text, libyaml where it reads alike, or PyYAML where there is no
    libyaml) gives what PyYAML's pure-Python reader of the whole text gives: the same refusal, or the same data with the
    same line for every field."""
    with pytest.MonkeyPatch.context() as mp:
        if not libyaml:
            mp.setattr(loader, "_FastLoader", None)
        fast = _outcome(loader.read_instance_text, text)
    reference = _outcome(loader._reference, text)
    if isinstance(reference, str) or isinstance(fast, str):
        assert fast == reference
        return
    (data, lines), (ref_data, ref_lines) = fast, reference
    assert _plain(data) == _plain(ref_data)
    assert lines.items() <= ref_lines.items()
    # a field the fast reader gives no line (an entry of a lifted row) falls back to its row's, which is its own line
    builder = build.InstanceBuilder(data, "t.yaml", lines, None)
    assert {f: builder.fail(f, "").line for f in ref_lines} == ref_lines


# ---------------------------------------------------------------------- rows read whole give what entries read one by one give

#: The first 23 are what a NumberRow holds (the limit, 1e15, and decimals about it first: the ones a check must catch).
_ROW_TOKENS = [
    "1000000000000000.4", "1000000000000000.01", "1000000000000000", "1000000000000000.0", "999999999999999.9", "1" + "0" * 20,
    "12345678901234567890.5", "0", "12", "007", "1.50", ".5", "2.", "0.000", "0.1", "0.2", "0.3", "2.25", "14142.136",
    "null", "~", "Null", "NULL", "-3", "-0.0", "+4", "1e3", "1E-2", "0x1F", ".inf", "'5'", "1 2",
]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(k=st.integers(1, 5), plain=st.booleans(), data=st.data())
def test_a_row_read_whole_is_the_row_read_entry_by_entry(k: int, plain: bool, data: st.DataObject) -> None:
    """Tests that loading a file whose matrix rows are read whole (a NumberRow: one parse of the row's text) gives the
    distance table, or the one-line refusal with its field and line, that the pure-Python reader's entries (ints,
    Decimals, nulls checked one by one) give; ``plain`` draws only tokens a NumberRow holds."""
    tokens = _ROW_TOKENS[:23] if plain else _ROW_TOKENS
    diagonal = st.sampled_from(["0", "null", "0.0", *tokens])
    rows = [[data.draw(diagonal if i == j else st.sampled_from(tokens)) for j in range(k)] for i in range(k)]
    sites = [f"o{i}" for i in range(1, k)] + ["G1"]
    text = "\n".join([
        "mode: single-only", "goals:", "  - {id: G1}", "objects:" if k > 1 else "objects: []",
        *(f"  - {{id: {s}}}" for s in sites[:-1]), "robots:", "  - {id: r1, at: G1}", "distances:",
        f"  sites: [{', '.join(sites)}]", "  matrix:", *("    - [" + ", ".join(row) + "]" for row in rows),
        'goal: "true"', "",
    ])
    source = "m.yaml"
    read, _ = loader.read_instance_text(text, source)
    if plain:
        assert all(isinstance(row, NumberRow) for row in read["distances"]["matrix"])

    def outcome(build: Any) -> Any:
        try:
            return np.asarray(build().dist).tolist()
        except InstanceError as exc:
            return str(exc)

    fast = outcome(lambda: build_instance(read, source=source, lines=loader.read_instance_text(text, source)[1], name="m"))
    ref_data, ref_lines = loader._reference(text, source)
    assert not any(isinstance(row, NumberRow) for row in ref_data["distances"]["matrix"])
    slow = outcome(lambda: build_instance(ref_data, source=source, lines=ref_lines, name="m"))
    assert fast == slow


# ---------------------------------------------------------------------- JSON read by json.loads gives what the YAML reader gives

_JSON_VALUES = [
    "1." + "0" * 62, "1" + "0" * 59, "1" + "0" * 61, "0." + "0" * 40 + "1", "-" + "1" * 60, "0", "1", "2.5", "0.1", "-0",
    "-1", "1e3", "1E-2", "NaN", "Infinity", "-Infinity", "true", "null", '"3"', "[1, 2]",
]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_json_read_by_json_loads_is_json_read_as_yaml(tmp_path_factory: pytest.TempPathFactory, data: st.DataObject) -> None:
    """Tests that a JSON instance loads (through json.loads, without line numbers) to the instance the YAML reader's data
    gives, or is refused with the YAML reader's message and line: numbers of every length and form, NaN and Infinity
    (text to YAML), escapes, non-ASCII text, a key given twice, tabs."""
    value = st.one_of(st.just("1"), st.sampled_from(_JSON_VALUES))  # half of them valid: one rule broken at a time
    names = ['"caf\u00e9"', '"a\\u00e9"', '"\\ud83d\\ude00"', '"x\\\\y"', "3"]
    fields = {
        "name": data.draw(st.one_of(st.just('"j"'), st.sampled_from(names))),
        "capacity": f'{{"solo": {data.draw(value)}, "pair": 3}}',
        "goals": '[{"id": "G1"}]',
        "robots": '[{"id": "r1", "at": "G1"}]',
        "objects": f'[{{"id": "o1", "mass": {data.draw(value)}}}]',
        "distances": f'{{"sites": ["o1", "G1"], "matrix": [[0, {data.draw(value)}], [{data.draw(value)}, 0]]}}',
        "goal": '"at(o1, G1)"',
    }
    items = [f'"{k}": {v}' for k, v in fields.items()]
    if data.draw(st.booleans()):
        items.insert(data.draw(st.integers(0, len(items))), f'"horizon": {data.draw(value)}')
    if data.draw(st.integers(0, 9)) == 0:
        items.append('"goal": "true"')  # a key given twice
    sep = data.draw(st.sampled_from([",\n", ", ", ",\n\t"]))
    text = "{" + sep.join(items) + "}\n"
    path = tmp_path_factory.mktemp("json") / "j.json"
    path.write_text(text)

    def outcome(read: Any) -> Any:
        try:
            return read()
        except InstanceError as exc:
            return str(exc)

    fast = outcome(lambda: load_instance(path))
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(loader, "_plain_json", lambda text: None)
        slow = outcome(lambda: load_instance(path))
    assert fast == slow


@pytest.mark.parametrize("style", ["block", "flow", "lines", "json", "coordinates"])
def test_every_layout_of_a_matrix_is_read_whole(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, style: str) -> None:
    """Tests that a 60-site decimal matrix written as a block sequence of rows, as one flow sequence on one line (the
    SPEC's example), as a flow sequence a row a line, as JSON, or as a block sequence beside every site's coordinates
    (rows lifted that are no matrix's), loads without the pure-Python reader and without building an entry of its rows
    one by one, to the same distance table."""
    rng = random.Random(4)
    k = 60
    rows = [", ".join("0" if i == j else f"{rng.uniform(0, 1000):.3f}" for j in range(k)) for i in range(k)]
    sites = [f"o{i}" for i in range(1, k)] + ["G1"]
    at = (lambda i: f", at: [{i}, {i / 2}]") if style == "coordinates" else (lambda i: "")
    head = ["mode: single-only", "goals:", f"  - {{id: G1{at(0)}}}", "objects:",
            *(f"  - {{id: {s}{at(i)}}}" for i, s in enumerate(sites[:-1], 1)),
            "robots:", "  - {id: r1, at: G1}", "distances:", f"  sites: [{', '.join(sites)}]"]
    if style == "json":
        objects = ", ".join(f'{{"id": "{s}"}}' for s in sites[:-1])
        text = (f'{{"mode": "single-only", "goals": [{{"id": "G1"}}], "objects": [{objects}], "robots": [{{"id": "r1", '
                f'"at": "G1"}}], "distances": {{"sites": {json.dumps(sites)}, "matrix": [\n'
                + ",\n".join(f"[{row}]" for row in rows) + ']}, "goal": "true"}\n')
    else:
        layout = "block" if style == "coordinates" else style
        text = "\n".join([*head, *_matrix_lines([f"    - [{row}]" for row in rows], layout), 'goal: "true"', ""])
    path = tmp_path / f"m.{'json' if style == 'json' else 'yaml'}"
    path.write_text(text)
    _without_the_reference_reader(monkeypatch)
    if style != "json":
        monkeypatch.setattr(loader._RowValues, "__missing__", lambda self, token: pytest.fail(f"{token} read alone"))
        read, _ = loader.read_instance_text(text, str(path))
        assert all(isinstance(row, NumberRow) for row in read["distances"]["matrix"])
    inst = load_instance(path)
    assert (inst.coords is not None) == (style == "coordinates")
    expected = [[0.0 if i == j else float(v) for j, v in enumerate(row.split(", "))] for i, row in enumerate(rows)]
    assert np.array_equal(np.asarray(inst.dist), build._closure(np.where(np.eye(k, dtype=bool), np.inf, expected)))
