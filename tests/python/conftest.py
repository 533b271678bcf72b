# SPDX-License-Identifier: MIT
# Shared fixtures of the Python module's tests (run by CTest as python.pytest with PYTHONPATH
# at build/python and MESHDIFF_CLI at the command line tool of the same build).
import os
import pathlib
import shutil

import pytest

import meshdiff

HERE = pathlib.Path(__file__).resolve().parent


def data_dir():
    d = os.environ.get("MESHDIFF_DATA")
    path = pathlib.Path(d) if d else HERE.parents[2] / "shared" / "data"
    return path if path.is_dir() else None


@pytest.fixture
def data():
    d = data_dir()
    if d is None:
        pytest.skip("the shared meshes are absent (set MESHDIFF_DATA to ../shared/data)")
    return d


@pytest.fixture
def cli():
    path = os.environ.get("MESHDIFF_CLI") or shutil.which("meshdiff")
    if not path:
        pytest.skip("no meshdiff command line tool (set MESHDIFF_CLI)")
    return path


@pytest.fixture(scope="session")
def sphere():
    return meshdiff.load("gen:icosphere?subdivisions=4")


@pytest.fixture(scope="session")
def coarse_sphere():
    return meshdiff.load("gen:icosphere?subdivisions=2")
