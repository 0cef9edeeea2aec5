# Where the build and the source are: ctest passes them as environment variables.
import os
import pathlib
import subprocess

import pytest

BUILD = pathlib.Path(os.environ.get("TORSION_BUILD_DIR", "build")).resolve()
SOURCE = pathlib.Path(os.environ.get("TORSION_SOURCE_DIR", ".")).resolve()


def app(name):
    return str(BUILD / "apps" / name)


def model_path(name):
    return str(SOURCE / "models" / (name + ".yaml"))


def run(*args):
    """Runs a command line program; returns (status, stdout, stderr)."""
    done = subprocess.run(list(args), capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


@pytest.fixture
def paths():
    return {"build": BUILD, "source": SOURCE}
