"""The one mapping from core failures to Python exceptions, including caught panics."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
import ukiyoe as ue


def test_bad_input_is_value_error() -> None:
    with pytest.raises(ValueError, match="invalid width: got 0"):
        ue._ukiyoe._raise_for_test("bad_input")


def test_no_adapter_is_a_runtime_error_with_the_fix() -> None:
    assert issubclass(ue.NoAdapterError, RuntimeError)
    with pytest.raises(ue.NoAdapterError) as error:
        ue._ukiyoe._raise_for_test("no_adapter")
    assert "mesa-vulkan-drivers" in str(error.value)
    assert "UKIYOE_ADAPTER" in str(error.value)


def test_display_error_is_a_runtime_error() -> None:
    assert issubclass(ue.DisplayError, RuntimeError)
    with pytest.raises(ue.DisplayError, match="display error"):
        ue._ukiyoe._raise_for_test("display")


def test_internal_errors_ask_for_a_report() -> None:
    with pytest.raises(RuntimeError, match="please report") as error:
        ue._ukiyoe._raise_for_test("device")
    assert type(error.value) is RuntimeError


def test_a_panic_becomes_a_runtime_error_not_a_panic_exception() -> None:
    with pytest.raises(RuntimeError, match="internal error in ukiyoe-core: test panic") as error:
        ue._ukiyoe._raise_for_test("panic")
    assert type(error.value) is RuntimeError


def test_unknown_kind() -> None:
    with pytest.raises(ValueError, match="kind must be one of"):
        ue._ukiyoe._raise_for_test("other")  # type: ignore[arg-type]


def test_an_unmatched_adapter_name_raises_no_adapter_error() -> None:
    # A child process: the adapter is chosen when a renderer opens its device.
    code = (
        "import ukiyoe\n"
        "try:\n"
        "    ukiyoe.Renderer(16, 16)\n"
        "except ukiyoe.NoAdapterError as e:\n"
        "    print('NoAdapterError:', e)\n"
    )
    env = dict(os.environ, UKIYOE_ADAPTER="no-such-adapter-anywhere")
    result = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("NoAdapterError:")
    assert "UKIYOE_ADAPTER" in result.stdout and "no-such-adapter-anywhere" in result.stdout
