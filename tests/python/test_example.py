"""The worked example (runtime/python/examples/random_search.py) runs to completion, as a user runs it,
and its random search does not lose what it started with."""
import pathlib
import runpy

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_random_search_example_runs_and_improves():
    example = runpy.run_path(str(ROOT / "runtime" / "python" / "examples" / "random_search.py"))
    first, best = example["main"](["--iterations", "4", "--episode-s", "15"])
    assert best >= first
    assert best < 0.0
