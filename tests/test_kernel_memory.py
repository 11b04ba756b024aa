"""A lesson kernel returns freed memory after every cell (heaviside.teaching.kernel_memory)."""

import ctypes.util
import types

import IPython
import pytest
from IPython.core.events import EventManager, available_events

from heaviside.teaching import kernel_memory

GLIBC = ctypes.util.find_library("c") is not None and kernel_memory._malloc_trim() is not None


def fake_shell():
    shell = types.SimpleNamespace()
    shell.events = EventManager(shell, available_events)
    return shell


@pytest.mark.skipif(not GLIBC, reason="the C library has no malloc_trim")
def test_the_trim_is_registered_once_after_every_cell(monkeypatch):
    shell = fake_shell()
    monkeypatch.setattr(IPython, "get_ipython", lambda: shell)
    assert kernel_memory.release_after_every_cell() is True
    assert kernel_memory.release_after_every_cell() is True
    assert shell.events.callbacks["post_run_cell"].count(kernel_memory._after_cell) == 1


@pytest.mark.skipif(not GLIBC, reason="the C library has no malloc_trim")
def test_freed_memory_goes_back_to_the_system():
    def resident_kib():
        return int(open("/proc/self/status").read().split("VmRSS:")[1].split()[0])

    blocks = [bytearray(2000) for _ in range(50_000)]   # ~100 MiB of small blocks, below mmap's threshold
    keep = blocks[-1]                                     # one block at the top keeps the heap from shrinking
    del blocks
    before = resident_kib()
    assert kernel_memory.release_freed_memory() is True
    assert resident_kib() < before - 50_000               # most of the 100 MiB is back
    assert len(keep) == 2000


def test_outside_ipython_nothing_is_registered(monkeypatch):
    monkeypatch.setattr(IPython, "get_ipython", lambda: None)
    assert kernel_memory.release_after_every_cell() is False
