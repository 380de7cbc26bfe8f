#!/usr/bin/python3
"""Charts from phongrast's benchmark results.

    scripts/plot_bench.py [--out DIR] [--title TEXT] RESULTS.json [RESULTS.json ...]

Each RESULTS.json is either Google Benchmark's JSON output of build/phongrast_bench
(--benchmark_out=FILE --benchmark_out_format=json) or the --json output of
build/phongrast_bench_llvmpipe; the kind is told by the content. Writes, for
what the inputs hold:

  isa_speedup.png     per-ISA kernels' speed-up over the scalar reference renderer
                      (Reference/<scene>/<shading> over Kernel/<scene>/<shading>/<isa>/<path>,
                      the faster of the forward and deferred paths), one thread
  scaling.png         N threads over one thread (Scaling/<scene>/<shading>/threads:N)
  vs_llvmpipe.png     phongrast's speed-up over Mesa llvmpipe per benchmark frame,
                      with the project's 8x goal
  frame_ms.png        milliseconds per 1920x1080 frame (Frame/<scene>/<shading>/threads:N)

Uses Debian's python3-matplotlib (hence /usr/bin/python3: a python3 earlier on
PATH may lack it). The machine's name for the titles comes from the benchmark
context (host, CPUs) unless --title gives one.
"""

import argparse
import json
import os
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

SHADINGS = ["flat", "gouraud", "phong"]
ISAS = ["scalar", "sse4", "avx2", "avx512"]


class Results:
    def __init__(self):
        self.times = {}  # benchmark name -> real time in ms
        self.counters = {}  # benchmark name -> {counter: value}
        self.context = {}
        self.llvmpipe = None  # the llvmpipe bench's JSON

    def add(self, path):
        with open(path) as f:
            data = json.load(f)
        if "llvmpipe" in data and "results" in data:
            self.llvmpipe = data
            return
        if "benchmarks" not in data:
            raise SystemExit(f"{path}: neither Google Benchmark JSON nor phongrast_bench_llvmpipe --json output")
        self.context = data.get("context", self.context)
        to_ms = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
        for b in data["benchmarks"]:
            if b.get("error_occurred") or b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
                continue
            name = b.get("run_name", b["name"])
            name = re.sub(r"/(real_time|manual_time)$", "", name)
            self.times[name] = b["real_time"] * to_ms[b.get("time_unit", "ns")]
            self.counters[name] = {k: v for k, v in b.items() if isinstance(v, (int, float))}

    def machine(self):
        c = self.context
        if not c:
            return ""
        return f"{c.get('host_name', '?')}, {c.get('num_cpus', '?')} CPUs at {c.get('mhz_per_cpu', '?')} MHz"


def scenes_in(names, prefix):
    seen = []
    for n in names:
        if n.startswith(prefix):
            scene = n[len(prefix):].split("/")[0]
            if scene not in seen:
                seen.append(scene)
    return seen


def grouped_bars(ax, groups, series, values, ylabel, baseline=None):
    """groups: x labels; series: legend labels; values[s][g]: bar height or None."""
    width = 0.8 / max(len(series), 1)
    for i, s in enumerate(series):
        xs = [g + (i - (len(series) - 1) / 2) * width for g in range(len(groups))]
        hs = [values[s].get(g, 0.0) or 0.0 for g in range(len(groups))]
        bars = ax.bar(xs, hs, width, label=s)
        for bar, h in zip(bars, hs):
            if h:
                ax.annotate(f"{h:.3g}", (bar.get_x() + bar.get_width() / 2, h), ha="center", va="bottom", fontsize=6,
                            rotation=90 if len(series) > 3 else 0)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(groups, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel(ylabel)
    if baseline is not None:
        ax.axhline(baseline[0], color="grey", linestyle="--", linewidth=1, label=baseline[1])
    ax.legend(fontsize=8)
    ax.grid(axis="y", alpha=0.3)


def save(fig, out, name, written):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)


def plot_isa_speedup(r, out, title, written):
    groups, values = [], defaultdict(dict)
    for scene in scenes_in(r.times, "Kernel/"):
        for shading in SHADINGS:
            ref = r.times.get(f"Reference/{scene}/{shading}")
            if ref is None:
                continue
            g = len(groups)
            for isa in ISAS:
                paths = [r.times.get(f"Kernel/{scene}/{shading}/{isa}/{p}") for p in ("forward", "deferred")]
                paths = [t for t in paths if t]
                if paths:
                    values[isa][g] = ref / min(paths)
            groups.append(f"{scene}\n{shading}")
    if not groups:
        return
    series = [isa for isa in ISAS if values[isa]]
    fig, ax = plt.subplots(figsize=(max(8, len(groups) * 0.9), 4.5))
    grouped_bars(ax, groups, series, values, "speed-up over the scalar reference", (1.0, "reference"))
    ax.set_yscale("log")
    ax.set_title(f"Kernels per ISA, one thread, 1920x1080\n{title}", fontsize=9)
    save(fig, out, "isa_speedup.png", written)


def threads_label(t):
    return f"{t} thread{'s' if t > 1 else ''}"


def plot_per_thread_count(r, prefix, value_of, ylabel, title):
    """One group per scene and shading, one bar per thread count, from
    <prefix><scene>/<shading>/threads:N; value_of(name) is the bar or None."""
    groups, values, threads = [], defaultdict(dict), set()
    for scene in scenes_in(r.times, prefix):
        for shading in SHADINGS:
            found = False
            for bench in r.times:
                m = re.fullmatch(rf"{re.escape(prefix + scene)}/{shading}/threads:(\d+)", bench)
                value = value_of(bench) if m else None
                if value is not None:
                    threads.add(int(m.group(1)))
                    values[threads_label(int(m.group(1)))][len(groups)] = value
                    found = True
            if found:
                groups.append(f"{scene}\n{shading}")
    if not groups:
        return None
    fig, ax = plt.subplots(figsize=(max(8, len(groups) * 0.9), 4.5))
    grouped_bars(ax, groups, [threads_label(t) for t in sorted(threads)], values, ylabel)
    ax.set_title(title, fontsize=9)
    return fig


def plot_scaling(r, out, title, written):
    fig = plot_per_thread_count(r, "Scaling/", lambda b: r.counters[b].get("speedup"),
                                "speed-up over one thread", f"Scaling (1 thread is the control, ideally 1)\n{title}")
    if fig:
        save(fig, out, "scaling.png", written)


def plot_llvmpipe(r, out, title, written):
    if not r.llvmpipe:
        return
    j = r.llvmpipe
    scenes = []
    for res in j["results"]:
        if res["scene"] not in scenes:
            scenes.append(res["scene"])
    values = defaultdict(dict)
    for res in j["results"]:
        values[res["shading"]][scenes.index(res["scene"])] = res["speedup"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    grouped_bars(ax, scenes, [s for s in SHADINGS if values[s]], values, "llvmpipe time / phongrast time", (8.0, "goal: 8x"))
    ax.set_yscale("log")
    ax.set_title(f"phongrast vs Mesa llvmpipe, {j['width']}x{j['height']} RGBA8, {j['threads']} threads, "
                 f"median of {j['frames']}\n{title}", fontsize=9)
    save(fig, out, "vs_llvmpipe.png", written)


def plot_frame_ms(r, out, title, written):
    fig = plot_per_thread_count(r, "Frame/", lambda b: r.times[b], "ms per frame",
                                f"1920x1080 frames into RGBA8\n{title}")
    if fig:
        save(fig, out, "frame_ms.png", written)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("results", nargs="+", help="Google Benchmark JSON or phongrast_bench_llvmpipe --json output")
    p.add_argument("--out", default=".", help="directory for the PNGs (default: .)")
    p.add_argument("--title", help="the machine, as the charts should name it")
    a = p.parse_args()
    r = Results()
    for path in a.results:
        try:
            r.add(path)
        except (OSError, json.JSONDecodeError) as e:
            raise SystemExit(f"plot_bench.py: {path}: {e}")
    os.makedirs(a.out, exist_ok=True)
    title = a.title or r.machine() or "unnamed machine"
    written = []
    for plot in (plot_isa_speedup, plot_scaling, plot_llvmpipe, plot_frame_ms):
        plot(r, a.out, title, written)
    if not written:
        raise SystemExit("plot_bench.py: nothing to plot: the inputs hold none of Kernel/, Scaling/, Frame/ or llvmpipe results")
    for w in written:
        print(f"wrote {w}", file=sys.stderr)


if __name__ == "__main__":
    main()
