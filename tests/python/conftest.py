import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))


@pytest.fixture
def scenario():
    return lambda name: str(ROOT / "scenarios" / name)


@pytest.fixture
def out(tmp_path):
    return str(tmp_path / "out")
