#!/usr/bin/python3
"""The JSON lines of browser_bench.mjs (stdin) as a Markdown table, with the medians of each
configuration and the threaded build's speed-up over the single-threaded one."""

import json
import statistics
import sys

rows = [json.loads(line) for line in sys.stdin if line.startswith("{")]
groups = {}
for r in rows:
    if "error" in r:
        print(f"error: {r['error']}")
        continue
    key = ("isolated" if r["isolated"] else "plain") + (", threaded" if r["threaded"] else ", single-threaded")
    groups.setdefault(key, []).append(r)
print("| page | runs | first image ms | frames per second | render ms (worker) | round trip ms |")
print("|---|---|---|---|---|---|")
medians = {}
for key, rs in groups.items():
    m = {f: statistics.median(r[f] for r in rs)
         for f in ("firstImageMs", "framesPerSecond", "medianRenderMs", "medianRoundTripMs")}
    medians[key] = m
    print(f"| {key} | {len(rs)} | {m['firstImageMs']:.0f} | {m['framesPerSecond']:.1f} | "
          f"{m['medianRenderMs']:.2f} | {m['medianRoundTripMs']:.2f} |")
one, two = medians.get("isolated, single-threaded"), medians.get("isolated, threaded")
if one and two:
    print(f"\nthreaded / single-threaded (isolated page, frames per second): "
          f"{two['framesPerSecond'] / one['framesPerSecond']:.2f}x; render time "
          f"{one['medianRenderMs'] / two['medianRenderMs']:.2f}x")
