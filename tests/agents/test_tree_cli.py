"""`legged tree ...` as users script it: JSON out, clear errors with exit code 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from agents.tree.model import TREE_VERSION
from league.cli import main

TABLE_II_CSV = "A,B,C,action\nα,α,α,x\nβ,α,α,y\nγ,β,α,y\nα,γ,α,z\nα,β,β,z\n"


@pytest.fixture
def data(tmp_path):
    path = tmp_path / "t2.csv"
    path.write_text(TABLE_II_CSV, encoding="utf-8")
    return path


def run(capsys, *argv: str) -> tuple[int, str, str]:
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_gains_prints_h0_gains_and_order(capsys, data):
    rc, out, _ = run(capsys, "tree", "gains", "--data", str(data), "--target", "action")
    result = json.loads(out)
    assert rc == 0 and result["order"] == ["A", "B", "C"]
    assert result["H0"] == pytest.approx(1.5219, abs=1e-4)
    assert set(result["gains"]) == {"A", "B", "C"}


def test_ignore_drops_a_column_and_sequence_columns_are_not_attributes(capsys, tmp_path):
    path = tmp_path / "seq.csv"
    path.write_text("episode,step,A,note,action\n0,0,α,hi,x\n0,1,β,ho,y\n")
    rc, out, _ = run(capsys, "tree", "gains", "--data", str(path), "--target", "action",
                     "--ignore", "note")  # fmt: skip
    assert rc == 0 and list(json.loads(out)["gains"]) == ["A"]


@pytest.mark.parametrize("method", ["fixed", "id3", "c45"])
def test_build_stats_predict_round_trip(capsys, data, tmp_path, method):
    tree = tmp_path / "t.json"
    rc, out, _ = run(capsys, "tree", "build", "--data", str(data), "--target", "action",
                     "--method", method, "--out", str(tree))  # fmt: skip
    assert rc == 0 and json.loads(out)["leaves"] >= 3
    rc, out, _ = run(capsys, "tree", "stats", str(tree))
    stats = json.loads(out)
    assert rc == 0 and set(stats) == {"leaves", "min_depth", "mean_depth", "max_depth", "order"}
    dist = tmp_path / "d.json"
    dist.write_text(json.dumps({"A": {"α": 1.0}, "B": {"α": 0.5, "β": 0.5}, "C": {"α": 1.0}}))
    rc, out, _ = run(capsys, "tree", "predict", str(tree), "--dist", str(dist))
    result = json.loads(out)
    assert rc == 0 and sum(result["compensated"].values()) == pytest.approx(1.0)
    if method == "fixed":
        assert result["raw"] == pytest.approx({"x": 0.5, "y": 0.0, "z": 0.5})


@pytest.mark.parametrize(
    ("content", "needle"),
    [
        ("", "empty file"),
        ("A,B,action\nα,β\n", ":2: 2 values, expected 3"),
        ("A,B,act\nα,β,x\n", "no column 'action'"),
        ("A,B,action\n", "no data rows"),
    ],
)
def test_bad_data_exits_2_naming_file_and_line(capsys, tmp_path, content, needle):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    rc, out, err = run(capsys, "tree", "gains", "--data", str(path), "--target", "action")
    assert rc == 2 and out == "" and needle in err and str(path) in err


@pytest.mark.parametrize(
    ("dist", "needle"),
    [
        ({"A": {"α": 1.5, "β": -0.5}, "B": {"α": 1}, "C": {"α": 1}}, "negative"),
        ({"A": {"α": 0.5}, "B": {"α": 1}, "C": {"α": 1}}, "sum to 0.5"),
        ({"A": {"α": 1}, "B": {"α": 1}}, "no distribution for attribute(s) C"),
        ({"A": {"α": "1"}, "B": {"α": 1}, "C": {"α": 1}}, "expected a number"),
    ],
)
def test_bad_distributions_exit_2(capsys, data, tmp_path, dist, needle):
    tree = tmp_path / "t.json"
    assert (
        main(["tree", "build", "--data", str(data), "--target", "action", "--out", str(tree)]) == 0
    )
    capsys.readouterr()
    path = tmp_path / "d.json"
    path.write_text(json.dumps(dist))
    rc, _, err = run(capsys, "tree", "predict", str(tree), "--dist", str(path))
    assert rc == 2 and needle in err


def test_tree_file_of_another_version_is_refused(capsys, data, tmp_path):
    tree = tmp_path / "t.json"
    main(["tree", "build", "--data", str(data), "--target", "action", "--out", str(tree)])
    capsys.readouterr()
    doc = json.loads(tree.read_text())
    doc["version"] = TREE_VERSION + 1
    tree.write_text(json.dumps(doc))
    rc, _, err = run(capsys, "tree", "stats", str(tree))
    assert rc == 2 and f"version {TREE_VERSION + 1}" in err


def test_errors_carry_no_traceback_from_the_shell(data, tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "league", "tree", "stats", str(tmp_path / "missing.json")],
        capture_output=True, text=True,
    )  # fmt: skip
    assert done.returncode == 2 and "Traceback" not in done.stderr and "no such file" in done.stderr
