"""Benchmark: how fast each interactive panel answers a slider move, in the kernel.

Every panel builder in :mod:`heaviside.teaching.panels` (a function named ``*_panel``, keyword
arguments only, returning a :class:`heaviside.teaching.widgets.Panel`) is built with its defaults in
this plain Python process, no browser. Its FIRST control is then swept over ~100 values
across its range, and each move is timed: ``panel.set(name=value)`` (the update callback:
recompute and update the artists and the readout, then copy the figure's data into the page's
view, :class:`heaviside.teaching.widgets.FigureMirror`; a figure that stays on ipympl blits its
animated artists instead) plus, when such an ipympl figure was left stale, ``fig.canvas.draw()``
(the full Agg render the browser's redraw request costs). Median and 95th percentile per panel
are printed against the target: median <= 30 ms, p95 <= 60 ms.

The canvas is put in the state it has in a live notebook once the browser has connected
(``syncing_data_url = False``): the PNG copy ipympl keeps for a notebook without a
frontend is not paid per move in the browser, so it is not timed here. Each move's
wall-clock time and this process's CPU time are both recorded: on a machine shared with
other work the wall-clock figures grow, the CPU figures hardly move; a "floor" row (the draw
of a one-axes figure, no callback) shows what any redraw costs here.

Run:   .venv/bin/python benchmarks/bench_widgets.py            (about a minute)
       .venv/bin/python benchmarks/bench_widgets.py --profile  (cProfile of each panel missing the CPU target)
       .venv/bin/python benchmarks/bench_widgets.py --only spiral_panel

Not a test: nothing here asserts a time.
"""

from __future__ import annotations

import argparse
import cProfile
import importlib
import inspect
import io
import os
import pkgutil
import pstats
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

import heaviside.teaching.panels
from heaviside.teaching import widgets

MOVES = 100
WARM_UP_MOVES = 3
TARGET_MEDIAN_MS = 30.0
TARGET_P95_MS = 60.0


def panel_builders() -> Iterator[tuple[str, Callable[[], widgets.Panel]]]:
    """Every ``*_panel`` function in a module of :mod:`heaviside.teaching.panels`, by qualified name."""
    for info in sorted(pkgutil.iter_modules(heaviside.teaching.panels.__path__), key=lambda i: i.name):
        module = importlib.import_module(f"heaviside.teaching.panels.{info.name}")
        for name, function in inspect.getmembers(module, inspect.isfunction):
            if name.endswith("_panel") and function.__module__ == module.__name__:
                yield f"{info.name}.{name}", function


def sweep_values(control, moves: int = MOVES) -> list:
    """``moves`` settings of a control across its whole range, there and back (sliders) or cycling."""
    if hasattr(control, "options"):  # a selector: cycle through its values
        options = control.options
        values = list(options.values()) if isinstance(options, dict) else \
            [option[1] if isinstance(option, tuple) else option for option in options]
        return [values[i % len(values)] for i in range(moves)]
    half = np.linspace(control.min, control.max, moves // 2 + 1)
    there_and_back = np.concatenate([half, half[-2::-1]])[:moves]
    if isinstance(control.value, int) and not isinstance(control.value, bool):
        return [round(float(v)) for v in there_and_back]
    return [float(v) for v in there_and_back]


@dataclass
class Timing:
    """One panel's sweep: per-move wall-clock and CPU times (ms), and how many moves showed a message.

    The wall-clock time is what the student waits for; the CPU time of this process is what
    the move costs, nearly unchanged when other processes share the CPUs.
    """

    name: str
    control: str
    wall_ms: np.ndarray
    cpu_ms: np.ndarray
    messages: int
    blitted: int = 0

    @staticmethod
    def median_p95(times_ms: np.ndarray) -> tuple[float, float]:
        return float(np.median(times_ms)), float(np.percentile(times_ms, 95))

    @staticmethod
    def meets_target(times_ms: np.ndarray) -> bool:
        median, p95 = Timing.median_p95(times_ms)
        return median <= TARGET_MEDIAN_MS and p95 <= TARGET_P95_MS


def move(panel: widgets.Panel, name: str, value) -> bool:
    """One slider move as the browser sees it; True when it was blitted (no full redraw).

    The update callback runs (``panel.set``); the Panel then either blits the artists it
    animates (the figure is not stale) or leaves the figure stale for the browser's redraw
    request, which is the full ``fig.canvas.draw()`` timed here. A panel drawn in the page
    (``panel.mirror``) has sent its figure's data inside ``panel.set``: the kernel draws nothing.
    """
    panel.set(**{name: value})
    if panel.message is not None:  # a message instead of a plot: the figure keeps its last state
        return False
    if panel.mirror is not None:
        return True
    if not panel.figure.stale:
        return True
    panel.figure.canvas.draw()
    return False


def time_panel(name: str, build: Callable[[], widgets.Panel]) -> Timing:
    """Build a panel with its defaults and time a sweep of its first control."""
    panel = build()
    panel.figure.canvas.syncing_data_url = False  # as in a live notebook with the browser connected
    control_name, control = next(iter(panel.controls.items()))
    values = sweep_values(control)
    for value in values[:WARM_UP_MOVES]:
        move(panel, control_name, value)
    wall, cpu, messages, blitted = [], [], 0, 0
    for value in values:
        wall_start, cpu_start = time.perf_counter(), time.process_time()
        blitted += move(panel, control_name, value)
        cpu.append((time.process_time() - cpu_start) * 1000.0)
        wall.append((time.perf_counter() - wall_start) * 1000.0)
        messages += panel.message is not None
    return Timing(name=name, control=control_name, wall_ms=np.array(wall), cpu_ms=np.array(cpu),
                  messages=messages, blitted=blitted)


def profile_panel(name: str, build: Callable[[], widgets.Panel], lines: int = 18) -> str:
    """cProfile of one sweep of a panel (cumulative time), as text."""
    panel = build()
    panel.figure.canvas.syncing_data_url = False
    control_name, control = next(iter(panel.controls.items()))
    profiler = cProfile.Profile()
    profiler.enable()
    for value in sweep_values(control):
        move(panel, control_name, value)
    profiler.disable()
    out = io.StringIO()
    pstats.Stats(profiler, stream=out).sort_stats("cumulative").print_stats(lines)
    return f"--- profile: {name} ({control_name}) ---\n{out.getvalue()}"


def floor_timing(moves: int = MOVES) -> Timing:
    """The floor: ``canvas.draw()`` alone of a one-axes live figure with one line, a legend and labels."""
    fig, ax = widgets.live_figure()
    t = np.linspace(0.0, 10.0, 200)
    ax.plot(t, np.sin(t), label="$p$")
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel("$p$ (rad/s)")
    ax.legend()
    fig.canvas.draw()
    fig.set_layout_engine("none")
    fig.canvas.syncing_data_url = False
    wall, cpu = [], []
    for _ in range(moves):
        wall_start, cpu_start = time.perf_counter(), time.process_time()
        fig.canvas.draw()
        cpu.append((time.process_time() - cpu_start) * 1000.0)
        wall.append((time.perf_counter() - wall_start) * 1000.0)
    return Timing(name="(floor: draw of a 1-axes figure, no callback)", control="-",
                  wall_ms=np.array(wall), cpu_ms=np.array(cpu), messages=0)


def table(timings: list[Timing]) -> str:
    """The results as a Markdown table (pasted into benchmarks/README.md)."""
    rows = ["| panel | swept control | moves | blitted | messages | wall median / p95 (ms) "
            "| CPU median / p95 (ms) | target met (wall, CPU) |",
            "|---|---|---:|---:|---:|---:|---:|---|"]
    for t in timings:
        wall, cpu = Timing.median_p95(t.wall_ms), Timing.median_p95(t.cpu_ms)
        met = ", ".join("yes" if Timing.meets_target(x) else "NO" for x in (t.wall_ms, t.cpu_ms))
        rows.append(f"| `{t.name}` | `{t.control}` | {t.wall_ms.size} | {t.blitted} | {t.messages} | "
                    f"{wall[0]:.1f} / {wall[1]:.1f} | {cpu[0]:.1f} / {cpu[1]:.1f} | {met} |")
    return "\n".join(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", action="store_true", help="profile each panel that misses the target")
    parser.add_argument("--only", metavar="NAME", help="time only builders whose name contains NAME")
    args = parser.parse_args()
    builders = [(name, build) for name, build in panel_builders() if not args.only or args.only in name]
    timings = [floor_timing(), *(time_panel(name, build) for name, build in builders)]
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"{os.cpu_count()} CPUs, load average {load} (other processes inflate these times)")
    print(f"Slider latency: update callback + blit, or full fig.canvas.draw(); {MOVES} moves of each "
          f"panel's first control\n(target: median <= {TARGET_MEDIAN_MS:.0f} ms, "
          f"p95 <= {TARGET_P95_MS:.0f} ms)\n")
    print(table(timings))
    if args.profile:
        for name, build in builders:
            if not Timing.meets_target(next(t for t in timings if t.name == name).cpu_ms):
                print("\n" + profile_panel(name, build))


if __name__ == "__main__":
    main()
