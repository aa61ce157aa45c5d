#!/usr/bin/env python3
"""Reads gazecast-logger recordings (JSON lines) for the deployment tests.

  recording.py complete REC --devices N [--timeout S]
      Waits until the recording is complete: its newest status lists N devices, none of them still in a
      reach ("active"), and it holds every forecast that status counts as published. Exit 1 on timeout.
  recording.py latency --sensors REC --clients REC [--label TEXT] [--max-p99-ms MS]
      Forecast latency, end to end: from the arrival of a hands sample at a logger beside the player (the
      moment it was published, give or take a local hop) to the arrival of the forecast stamped with it at
      a logger beside the clients. Both loggers read one clock (one machine). Prints percentiles in ms;
      exit 1 if the p99 is over MS.
  recording.py drift REC [--window S] [--json FILE]
      Forecast latency over time from one logger that records both hands and forecasts: p50 and p99 of the
      first and of the last S seconds (default 60), from the hands sample's arrival to its forecast's.
"""
import argparse
import json
import sys
import time


def samples(path, topic):
    with open(path, encoding="utf-8") as f:
        for line in f:
            try:
                j = json.loads(line)
            except ValueError:  # the line the logger is writing now
                continue
            if j.get("topic") == topic:
                yield j


def stamp_ns(header):
    return header["stamp"]["sec"] * 1_000_000_000 + header["stamp"]["nanosec"]


def completeness(path, devices):
    statuses = list(samples(path, "status"))
    forecasts = sum(1 for _ in samples(path, "forecast"))
    if not statuses:
        return False, f"no status yet, {forecasts} forecasts"
    s = statuses[-1]["sample"]
    states = {d["device_id"]: d["state"] for d in s["devices"]}
    published = s["forecasts_published"]
    text = f"{forecasts} forecasts recorded of {published} published; devices {states}"
    done = len(states) == devices and "active" not in states.values() and forecasts == published > 0
    return done, text


def complete(args):
    deadline = time.monotonic() + args.timeout
    while True:
        done, text = completeness(args.recording, args.devices)
        if done or time.monotonic() >= deadline:
            print(("complete: " if done else "incomplete: ") + text)
            return 0 if done else 1
        time.sleep(0.2)


def percentile(values, p):
    values = sorted(values)
    return values[min(len(values) - 1, int(p * len(values)))]


def latency(args):
    published = {}
    for j in samples(args.sensors, "hands"):
        published[(j["sample"]["device_id"], stamp_ns(j["sample"]["header"]))] = j["received"]
    ms = []
    for j in samples(args.clients, "forecast"):
        key = (j["sample"]["device_id"], stamp_ns(j["sample"]["header"]))
        if key in published:
            ms.append((j["received"] - published[key]) * 1000.0)
    if not ms:
        print(f"{args.label}: no forecast matched a recorded hands sample")
        return 1
    print(f"{args.label}: forecast latency over {len(ms)} forecasts: p50 {percentile(ms, 0.5):.1f} ms, "
          f"p90 {percentile(ms, 0.9):.1f} ms, p99 {percentile(ms, 0.99):.1f} ms, max {max(ms):.1f} ms")
    if args.max_p99_ms is not None and percentile(ms, 0.99) > args.max_p99_ms:
        print(f"{args.label}: p99 over {args.max_p99_ms:g} ms")
        return 1
    return 0


def latencies(path):
    """(arrival time, latency in ms) of every forecast whose hands sample is in the same recording."""
    arrived = {}
    for j in samples(path, "hands"):
        arrived[(j["sample"]["device_id"], stamp_ns(j["sample"]["header"]))] = j["received"]
    out = []
    for j in samples(path, "forecast"):
        key = (j["sample"]["device_id"], stamp_ns(j["sample"]["header"]))
        if key in arrived:
            out.append((j["received"], (j["received"] - arrived[key]) * 1000.0))
    return out


def drift(args):
    values = latencies(args.recording)
    if not values:
        print("drift: no forecast matched a recorded hands sample")
        return 1
    start, end = values[0][0], values[-1][0]
    first = [ms for t, ms in values if t < start + args.window]
    last = [ms for t, ms in values if t >= end - args.window]
    result = {"forecasts": len(values), "seconds": end - start, "window_s": args.window,
              "first": {"forecasts": len(first), "p50_ms": percentile(first, 0.5), "p99_ms": percentile(first, 0.99)},
              "last": {"forecasts": len(last), "p50_ms": percentile(last, 0.5), "p99_ms": percentile(last, 0.99)}}
    print(f"drift: {len(values)} forecasts over {end - start:.0f} s; first {args.window:.0f} s p50 "
          f"{result['first']['p50_ms']:.1f} ms p99 {result['first']['p99_ms']:.1f} ms; last {args.window:.0f} s "
          f"p50 {result['last']['p50_ms']:.1f} ms p99 {result['last']['p99_ms']:.1f} ms")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=2)
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True)
    c = commands.add_parser("complete")
    c.add_argument("recording")
    c.add_argument("--devices", type=int, required=True)
    c.add_argument("--timeout", type=float, default=60.0)
    c.set_defaults(run=complete)
    lat = commands.add_parser("latency")
    lat.add_argument("--sensors", required=True)
    lat.add_argument("--clients", required=True)
    lat.add_argument("--label", default="forecast latency")
    lat.add_argument("--max-p99-ms", type=float)
    lat.set_defaults(run=latency)
    d = commands.add_parser("drift")
    d.add_argument("recording")
    d.add_argument("--window", type=float, default=60.0)
    d.add_argument("--json")
    d.set_defaults(run=drift)
    args = parser.parse_args()
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
