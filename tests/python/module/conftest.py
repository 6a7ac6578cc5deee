"""Where the tests find the tree and leme-cli (CTest sets them; scripts/env.sh too)."""
import os

import pytest

SOURCE = os.environ.get("LEME_SOURCE_DIR",
                        os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
                            os.path.abspath(__file__))))))


@pytest.fixture
def scenario():
    return lambda name: os.path.join(SOURCE, "scenarios", name)


@pytest.fixture
def leme_cli():
    return os.environ.get("LEME_CLI", "leme-cli")
